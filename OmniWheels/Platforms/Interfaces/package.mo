within OmniWheels.Platforms;
package Interfaces "Partial platform and kinematics blocks"
  extends OmniWheels.Icons.Interfaces;
  annotation (Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Platforms.Interfaces.PartialPlatform\">PartialPlatform</a>
(chassis, replaceable wheels and drives, the outputs the checks read) and the interfaces of the
inverse and forward kinematics blocks.
</p>
</html>"));
end Interfaces;
