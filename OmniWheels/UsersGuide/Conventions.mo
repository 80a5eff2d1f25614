within OmniWheels.UsersGuide;
class Conventions "Frames, units and sign conventions"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<h4>Frames</h4>
<ul>
<li><strong>World</strong>: x forward, y left, z up; the ground is the plane
z = 0. Planar quantities are resolved in world axes; angles are measured
about +z (counter-clockwise seen from above).</li>
<li><strong>Vehicle</strong>: origin at the platform centre, x forward, y left,
z up. <em>L</em> is the half wheelbase and <em>W</em> the half track
(distances from the platform centre to the wheel contact points along x and y).</li>
<li><strong>Wheel</strong>: as in TYDEX, the C (carrier) axes are fixed to the
wheel carrier with x<sub>C</sub> parallel to the road in the wheel plane and the
origin at the wheel centre; the W axes have their origin at the road contact
point. The roller axis is <code>We_fw = Rot(&delta;)*We_x</code>, with &delta;
measured about +z from the wheel's forward axis.</li>
</ul>
<h4>Sign conventions</h4>
<ul>
<li>As in the MSL, a <strong>flow variable is positive when it flows into the
component</strong>: <code>frame_a.fx</code> is the force exerted <em>on</em> the
component at <code>frame_a</code>; <code>flange_a.tau</code> the torque exerted
on the component at <code>flange_a</code>. The flows at a connection sum to
zero.</li>
<li>Relative quantities of a two-port component are <em>b minus a</em>, e.g.
<code>phi_rel = flange_b.phi - flange_a.phi</code>.</li>
<li>A force source's <code>tau</code> or <code>f</code> is the torque or force
it exerts on what it is connected to, so its flange carries <code>flange.tau =
-tau</code>.</li>
<li>Penetration is counted positive into the ground; contact forces vanish when
the penetration is not positive.</li>
</ul>
<h4>Units</h4>
<p>
All quantities are SI, typed with <a href=\"modelica://OmniWheels.Units\">Units</a>;
angles are in rad (displayed in deg). Dimensionless parameters have
<code>unit=\"1\"</code>.
</p>
</html>"));
end Conventions;
