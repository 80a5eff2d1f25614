within OmniWheels.Tires;
package Examples "Runnable tire examples: the curve, the load interpolation, tire rigs"
  extends OmniWheels.Icons.ExamplesPackage;

  annotation (Documentation(info="<html>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Example</th><th>Shows</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.CharacteristicCurve\">CharacteristicCurve</a></td>
  <td>Figure 4: the steady-state curve over slip</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.LoadInterpolation\">LoadInterpolation</a></td>
  <td>Figure 5: eq. (3) over the load</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.TireOnRig\">TireOnRig</a></td>
  <td>the tire on a rig with prescribed speed, spin and load: a longitudinal slip sweep</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.TireLateralSlip\">TireLateralSlip</a></td>
  <td>the same rig sweeping the lateral slip</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.TireSlipStep\">TireSlipStep</a></td>
  <td>a step in slip: the first-order rise of eq. (2)</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Examples.TireLiftOff\">TireLiftOff</a></td>
  <td>a driven, side-slipping tire lifted off the ground</td></tr>
</table>
</html>"));
end Examples;
