within OmniWheels;
package Interfaces "Connectors and partial base classes"
  extends OmniWheels.Icons.Interfaces;

  annotation (Documentation(info="<html>
<h4>Connectors</h4>
<p>
The connectors have the variable names and units of their MSL and
PlanarMechanics counterparts, so that models written against those libraries
connect to this one in a tool where both are loaded:
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Connector</th><th>Potential variables</th><th>Flow variables</th><th>Shaped like</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Interfaces.Frame\">Frame</a>,
  <a href=\"modelica://OmniWheels.Interfaces.Frame_a\">Frame_a</a>,
  <a href=\"modelica://OmniWheels.Interfaces.Frame_b\">Frame_b</a></td>
  <td>x, y, phi</td><td>fx, fy, t</td><td>PlanarMechanics.Interfaces.Frame</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Interfaces.Flange_a\">Flange_a</a>,
  <a href=\"modelica://OmniWheels.Interfaces.Flange_b\">Flange_b</a></td>
  <td>phi</td><td>tau</td><td>Modelica.Mechanics.Rotational.Interfaces.Flange_a/b</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Interfaces.RealInput\">RealInput</a>,
  <a href=\"modelica://OmniWheels.Interfaces.RealOutput\">RealOutput</a></td>
  <td>(signal)</td><td>&ndash;</td><td>Modelica.Blocks.Interfaces.RealInput/RealOutput</td></tr>
</table>
<p>
Every physical connector is balanced: it has as many flow variables as
potential variables (3/3 for a frame, 1/1 for a flange), as Modelica 3
requires.
</p>
<h4>Sign conventions</h4>
<ul>
<li>A <strong>flow variable is positive when it flows into the component</strong>
through the connector: <code>frame_a.fx</code> is the force that the rest of the
model exerts <em>on</em> the component at <code>frame_a</code>, and
<code>flange_a.tau</code> the torque exerted on the component at
<code>flange_a</code>. At a connection point the flows sum to zero.</li>
<li>Planar frames are <strong>resolved in world axes</strong>: x forward, y left
(z up, out of the plane); <code>phi</code> is the rotation of the frame about +z
from the world x axis, and the torque <code>t</code> acts about +z.</li>
<li>The <code>_a</code> and <code>_b</code> variants are identical apart from their
icons (filled vs. open), as in the MSL; by convention a component's relative
quantities are <em>b minus a</em>.</li>
</ul>
<p>
The 3-D wheel-carrier connector (position plus three orientation angles
against force and torque vectors) is added with the wheel models.
</p>
</html>"));
end Interfaces;
