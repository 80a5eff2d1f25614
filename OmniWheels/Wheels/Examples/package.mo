within OmniWheels.Wheels;
package Examples "Wheel test rigs"
  extends OmniWheels.Icons.ExamplesPackage;

  annotation (Documentation(info="<html>
<p>
Each wheel type on the same rig: a carrier moved from rest to a constant
velocity and an axle driven from rest to a constant speed
(<a href=\"modelica://OmniWheels.Wheels.Examples.PartialWheelRig\">PartialWheelRig</a>).
</p>
</html>"));
end Examples;
