within OmniWheels.Tires;
package Functions "TMeasy characteristic curve and load interpolation"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
Pure functions of the Rill/TMeasy tire model. They carry no state and no
<code>assert</code>: the models that call them check their parameters
(see <a href=\"modelica://OmniWheels.Tires.BaseClasses.CurveTableCheck\">CurveTableCheck</a>),
so that a wrong value is reported once, with the parameter's name.
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Function</th><th>Computes</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a></td>
  <td>the steady-state force <em>F(s)</em> of Figure 4</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForceOverSlip\">steadyStateForceOverSlip</a></td>
  <td>the secant <em>F(s)/s</em>, finite at <em>s</em> = 0 (used by the tire dynamics)</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Functions.loadDependency\">loadDependency</a></td>
  <td>eq. (3): the quadratic in <em>Fz</em> through 0 and the two load tables (dF0, FM, FS)</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Tires.Functions.linearLoadDependency\">linearLoadDependency</a></td>
  <td>the straight line through the two load tables (the slips sM, sS)</td></tr>
</table>
</html>"));
end Functions;
