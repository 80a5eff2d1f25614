within OmniWheels;
package Tires "Rill/TMeasy tire models"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
The Rill/TMeasy tire of section 2.2.1 of the paper (Hirschberg, Rill,
Weinfurter, <em>Tire model TMeasy</em>, Vehicle System Dynamics 45(S), 2007;
Rill 1994), from which both omni-wheel models are built. The package holds the
characteristic curve (<a href=\"modelica://OmniWheels.Tires.Functions\">Functions</a>),
the tire data (<a href=\"modelica://OmniWheels.Tires.Records\">Records</a>), the
combined-slip tire <a href=\"modelica://OmniWheels.Tires.TMeasyTire\">TMeasyTire</a>
behind the interface
<a href=\"modelica://OmniWheels.Tires.Interfaces.PartialTire\">PartialTire</a>,
the parts a wheel with a force along one axis only reuses
(<a href=\"modelica://OmniWheels.Tires.BaseClasses\">BaseClasses</a>, in particular
<a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a>),
and <a href=\"modelica://OmniWheels.Tires.Examples\">Examples</a> with a tire rig.
</p>

<h4>Frames and signs</h4>
<p>
Forces and velocities are resolved in the TYDEX W axes at the contact point:
x forward in the wheel plane, y to the left, z up. The tire gets the velocity
of the wheel centre (<code>vx</code>, <code>vy</code>, <code>vz</code>), its
height <code>h</code> above the ground and the wheel spin <code>omega</code>
(positive rolling forward) and returns the force of the ground <em>on the
wheel</em> (<code>fx</code>, <code>fy</code>, <code>fz</code>) and the rolling
radius <code>rD</code>. The slip velocities of the contact point are
<code>vSx = vx - rD*omega</code>, <code>vSy = vy</code>; the forces oppose them.
</p>

<h4>Equations</h4>
<pre>
  p   = R0 - h                                   penetration
  fz  = max(cz*p + dz*der(p), 0) if p &gt; 0, else 0   contact: never pulls, zero at lift-off
  rD  = R0 - p/3                                 dynamic rolling radius (Rill)
  sx  = -vSx/(rD*|omega| + vNum),  sy = -vSy/(rD*|omega| + vNum)          eq. (5)
  y(Fz) = xi*((2*y1 - y2/2) - (y1 - y2/2)*xi),  xi = Fz/FzNom              eq. (3), y = dF0, FM, FS
  y(Fz) = y1 + (y2 - y1)*(xi - 1)                                          y = sM, sS
  F(s)  = dF0*s/(1 + sigma*(sigma + dF0*sM/FM - 2)),  sigma = |s|/sM       0 &lt;= |s| &lt;= sM
        = sign(s)*(FM - (FM - FS)*sigma^2*(3 - 2*sigma)),  sigma = (|s| - sM)/(sS - sM)
        = sign(s)*FS                                                       |s| &gt;= sS
</pre>
<p>
Combined slip, in TMeasy's generalised form (see
<a href=\"modelica://OmniWheels.Tires.TMeasyTire\">TMeasyTire</a>): the slips are
normalised by <code>sHatX</code>, <code>sHatY</code>, combined to
<code>s = sqrt((sx/sHatX)^2 + (sy/sHatY)^2)</code> with the direction
<code>phi</code>, and one curve with direction-blended parameters gives
<code>Fx = F(s)*cos(phi)</code>, <code>Fy = F(s)*sin(phi)</code>. Pure slip
reduces exactly to the one-directional curve; the maximum and sliding forces
are blended on ellipses, so the force never leaves the friction ellipse
(semi-axes <code>FMx</code>, <code>FMy</code>).
</p>
<p>
First-order dynamics, eq. (2), per direction, with the deflection
<code>e</code> as state (<a href=\"modelica://OmniWheels.Tires.BaseClasses.FirstOrderDeflection\">FirstOrderDeflection</a>):
</p>
<pre>
  F = c*e + d*der(e),    der(e) = -(k*vS + c*e)/(k + d),    k = (F(s)/s)/(sHat*(rD*|omega| + vNum))
</pre>
<p>
In steady state <code>F</code> is the curve's force. At a constant slip the
deflection is a first-order lag with the <strong>time constant</strong>
<code>tau = (k + d)/c</code>, for small slip
<code>tau = (dF0/(rD*|omega| + vNum) + d)/c</code> (relaxation length
<code>dF0/c + rD*|omega|*d/c</code>): 0.115 s longitudinally with Table 1, the
typical c = 1e5 N/m, d = 1500 N s/m and 5 m/s. At standstill the time constant
grows with <code>1/vNum</code> and the tire holds the vehicle like a spring.
</p>

<h4>Parameters (record <a href=\"modelica://OmniWheels.Tires.Records.TireData\">TireData</a>)</h4>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Name</th><th>Unit</th><th>Meaning</th><th>Default</th></tr>
<tr><td>FzNom</td><td>N</td><td>load of the first tables</td><td>3000</td></tr>
<tr><td>xNom, x2Nom</td><td>(table)</td><td>longitudinal curve at FzNom, 2*FzNom</td><td>Table 1; see TireData</td></tr>
<tr><td>yNom, y2Nom</td><td>(table)</td><td>lateral curve at FzNom, 2*FzNom</td><td>Table 1; see TireData</td></tr>
<tr><td>&nbsp;&nbsp;.dF0</td><td>N</td><td>initial slope dF/ds</td><td>50000 / 40000</td></tr>
<tr><td>&nbsp;&nbsp;.sM</td><td>1</td><td>slip of the maximum force</td><td>0.15 / 0.21</td></tr>
<tr><td>&nbsp;&nbsp;.FM</td><td>N</td><td>maximum force</td><td>3000 / 2750</td></tr>
<tr><td>&nbsp;&nbsp;.sS</td><td>1</td><td>slip where sliding begins</td><td>0.4 / 0.6</td></tr>
<tr><td>&nbsp;&nbsp;.FS</td><td>N</td><td>sliding force</td><td>2800 / 2500</td></tr>
<tr><td>cx, cy</td><td>N/m</td><td>tire stiffness, eq. (2)</td><td>1e5</td></tr>
<tr><td>dx, dy</td><td>N s/m</td><td>tire damping, eq. (2)</td><td>1500</td></tr>
<tr><td>cz, dz</td><td>N/m, N s/m</td><td>vertical contact</td><td>2e5, 500</td></tr>
<tr><td>R0</td><td>m</td><td>unloaded radius</td><td>0.3</td></tr>
<tr><td>vNum</td><td>m/s</td><td>v_num of eq. (5)</td><td>0.01</td></tr>
</table>
<p>
Invalid data stops the simulation at its start with a message that names the
parameter and its allowed range: <code>dF0 &gt; 0</code>, <code>FM &gt; 0</code>,
<code>0 &lt;= FS &lt;= FM</code>, <code>sM &gt; 0</code>, <code>sS &gt; sM</code> in
every table, <code>FzNom &gt; 0</code>, stiffnesses and dampings
<code>&gt;= 0</code>, <code>R0 &gt; 0</code>, <code>vNum &gt; 0</code>, and slips
that stay valid down to zero load.
</p>

<h4>Not modelled</h4>
<p>
Camber, rolling resistance, bore torque and the self-aligning torque (the
paper does not investigate them), and a friction coefficient other than the
one of the tables (scale <code>FM</code>, <code>FS</code> and
<code>dF0</code> for another road).
</p>
</html>"));
end Tires;
