within OmniWheels.Examples;
package BaseClasses "Partial examples: a platform driven through its inverse kinematics, the command left to the example"
  extends OmniWheels.Icons.BaseClasses;
  annotation (Documentation(info="<html>
<p>
The parts the platform examples share: a platform (single-roller or, swapped by one
<code>redeclare</code>, individual-roller wheels) whose wheel speed commands come from
its inverse kinematics; each example adds the command source that feeds them.
</p>
</html>"));
end BaseClasses;
