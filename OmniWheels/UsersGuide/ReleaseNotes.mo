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
<li>Empty packages <code>Tires</code>, <code>Wheels</code>,
<code>Platforms</code> and <code>Examples</code>, to be filled.</li>
</ul>
</html>"));
end ReleaseNotes;
