within OmniWheels;
package Verification "Models with closed-form solutions that check a simulation tool chain"
  extends OmniWheels.Icons.VerificationPackage;

  annotation (Documentation(info="<html>
<p>
Small models whose solution is known in closed form (or from an independent
computation described in the model's documentation). They check that a tool
chain &ndash; compiler, translator, FMU export, solver and event handling &ndash;
simulates the features that the wheel models rely on before those are
trusted to it:
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Model</th><th>Checks</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Verification.InertiaConstantTorque\">InertiaConstantTorque</a></td>
  <td>rotational flanges, <code>connect()</code>, flow sign convention, parameter propagation</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Verification.PlanarSpringDamper\">PlanarSpringDamper</a></td>
  <td>planar frames, a two-frame force element, a planar body; damped oscillation</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Verification.NonlinearAlgebraicLoop\">NonlinearAlgebraicLoop</a></td>
  <td>an implicit nonlinear equation that must be solved iteratively at each step</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Verification.BouncingBall\">BouncingBall</a></td>
  <td>state events of a compliant contact (start and end of contact)</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Verification.ShortContact\">ShortContact</a></td>
  <td>a contact of about 3 ms in 10 s that a solver without event detection steps over</td></tr>
</table>
<p>
Each model carries an <code>experiment</code> annotation; its documentation
gives the closed-form solution and the signals to compare.
</p>
</html>"));
end Verification;
