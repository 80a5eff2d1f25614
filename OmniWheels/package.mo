within;
package OmniWheels "Omnidirectional (Mecanum and omni) wheels, tires and platforms for planar vehicle dynamics"
  extends OmniWheels.Icons.Package;

  annotation (
    version="0.1.0",
    versionDate="2026-12-13",
    Documentation(info="<html>
<h4>OmniWheels</h4>
<p>
A free Modelica library for the dynamic simulation of vehicles on
omnidirectional wheels: Mecanum wheels (rollers at 45&deg;) and omni-wheels
(rollers at 0&deg;). It follows V. K&aacute;lm&aacute;n, <em>Omnidirectional
Wheel Simulation &ndash; a Practical Approach</em>, and builds its wheels on a
Rill/TMeasy tire model, with two wheel models that replace each other:
</p>
<ul>
<li>a <strong>single-roller wheel</strong>: one continuous contact whose force acts
only along the roller axis, and</li>
<li>an <strong>individual-roller wheel</strong>: <em>n</em> rollers on the hub, each
with its own spin, contact and tire forces.</li>
</ul>
<p>
The library stands alone: it does not use the Modelica Standard Library,
but its units (<a href=\"modelica://OmniWheels.Units\">Units</a>) and connectors
(<a href=\"modelica://OmniWheels.Interfaces\">Interfaces</a>) have the same names,
units and sign conventions as the MSL and PlanarMechanics ones, so that MSL
components can be connected to it in a tool where the MSL is loaded.
</p>
<p>
Start with the <a href=\"modelica://OmniWheels.UsersGuide\">UsersGuide</a>.
The <a href=\"modelica://OmniWheels.Verification\">Verification</a> models have
closed-form solutions and are used to check the simulation tool chain.
</p>
</html>"),
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-60,60},{60,-60}}, lineColor={64,64,64},
        fillColor={160,160,164}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-20,20},{20,-20}}, lineColor={64,64,64},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Polygon(points={{-50,20},{-30,50},{-20,44},{-40,14},{-50,20}},
        lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Polygon(points={{30,-50},{50,-20},{40,-14},{20,-44},{30,-50}},
        lineColor={0,0,0}, fillColor={64,64,64}, fillPattern=FillPattern.Solid)}));
end OmniWheels;
