within OmniWheels.Tires;
package BaseClasses "Building blocks of the tire models (checks, curve at load, dynamics, contact)"
  extends OmniWheels.Icons.BaseClasses;

  annotation (Documentation(info="<html>
<p>
Parts from which the tire models are assembled, and which a wheel model with
a force along one axis only (the single-roller omni/Mecanum wheel of section
2.3.2) reuses without the combined-slip tire:
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Class</th><th>Does</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.CurveTableCheck\">CurveTableCheck</a></td>
  <td>asserts that one load table is valid, naming the parameter</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.LoadDependentCurve\">LoadDependentCurve</a></td>
  <td>the curve parameters of one direction at the current load (eq. 3), with the checks</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.FirstOrderDeflection\">FirstOrderDeflection</a></td>
  <td>eq. (2) in one direction, with the tire deflection as state</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.VerticalContact\">VerticalContact</a></td>
  <td>the normal force from penetration; never pulls, zero at lift-off</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a></td>
  <td>the complete force along one axis: slip of eqs. (5)/(6), curve at load, dynamics</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.PartialContactTire\">PartialContactTire</a></td>
  <td>a tire with contact, rolling radius and slip velocities; the force law is
  left to the extending class (a single-roller tire adds a DirectionalTireForce)</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.BaseClasses.PartialRillTire\">PartialRillTire</a></td>
  <td>PartialContactTire with slips, both curves and both deflections; the
  combination of the two directions is left to the extending class</td></tr>
</table>
<p>
Variables marked <em>input</em> in these models are set by equations of the
enclosing model (they are not connectors): the wheel models compute the
contact kinematics from their frames.
</p>
</html>"));
end BaseClasses;
