within OmniWheels.UsersGuide;
class ReleaseNotes "Release notes"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<h4>Version 0.1.0 (2026-12-13)</h4>
<p>First skeleton of the library:</p>
<ul>
<li>SI types (<code>Units</code>), icons (<code>Icons</code>) and the User's Guide.</li>
<li>Planar frame connectors <code>Frame</code>, <code>Frame_a</code>,
<code>Frame_b</code>; rotational flanges <code>Flange_a</code>,
<code>Flange_b</code>; signal connectors <code>RealInput</code>,
<code>RealOutput</code>; partial base classes.</li>
<li><code>Verification</code> models with closed-form solutions: an inertia
under constant torque, a planar spring-damper, a nonlinear algebraic loop, a
bouncing ball and a short contact.</li>
<li><code>Tires</code>: the Rill/TMeasy tire (characteristic curve, two load
tables with the quadratic interpolation of eq. (3), combined slip, first-order
deflection dynamics, compliant vertical contact) and its test rigs.</li>
<li><code>Interfaces.Carrier</code>: a balanced 3D carrier connector (position,
yaw-pitch-roll angles, cut-force and cut-torque in world axes).</li>
<li><code>Wheels</code>: a regular wheel, the single-roller and the
individual-roller omnidirectional wheels on a common interface, ideal speed
and torque drives, prescribed and free carriers, test rigs.</li>
<li>Empty packages <code>Platforms</code> and <code>Examples</code>, to be
filled.</li>
</ul>
</html>"));
end ReleaseNotes;
