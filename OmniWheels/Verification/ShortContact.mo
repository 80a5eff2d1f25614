within OmniWheels.Verification;
model ShortContact "Mass rebounding from a thin elastic fence: a 3 ms contact in 10 s"
  extends OmniWheels.Icons.VerificationModel;
  parameter Units.Mass m=1 "Mass" annotation (Dialog(group="Mass"));
  parameter Units.TranslationalSpringConstant c(min=0)=1e6
    "Stiffness of the fence" annotation (Dialog(group="Fence"));
  parameter Units.Position x_w=5 "Position of the fence"
    annotation (Dialog(group="Fence"));
  parameter Units.Distance w=5e-3
    "Fence thickness: it yields completely if stretched further"
    annotation (Dialog(group="Fence"));
  parameter Units.Position x0=0 "Initial position" annotation (Dialog(group="Initialization"));
  parameter Units.Velocity v0=1 "Initial velocity, towards the fence"
    annotation (Dialog(group="Initialization"));

  Units.Position x(start=x0, fixed=true) "Position of the mass";
  Units.Velocity v(start=v0, fixed=true) "Velocity of the mass (= der(x))";
  Units.Position pen "Penetration into the fence (= x - x_w)";
  Units.Force F "Force exerted by the fence on the mass";
equation
  assert(v0 > 0 and x0 < x_w,
    "ShortContact: needs v0 > 0 and x0 < x_w (got v0 = " + String(v0) + ", x0 = "
    + String(x0) + ", x_w = " + String(x_w) + ")");
  assert(v0*sqrt(m/c) < w,
    "ShortContact: the maximum penetration v0*sqrt(m/c) = " + String(v0*sqrt(m/c))
    + " m must stay below the fence thickness w = " + String(w) + " m");
  pen = x - x_w;
  der(x) = v;
  m*der(v) = F;
  // Plain ifs: entering the fence is a state event. A solver without event
  // detection whose step jumps from pen < 0 to pen > w never sees a force.
  // Nested rather than "pen > 0 and pen < w", so that every tool locates each
  // relation on its own (UsersGuide.ToolNeutralModelica).
  F = if pen > 0 then (if pen < w then -c*pen else 0) else 0;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,20},{100,4}}, textColor={64,64,64}, textString="no components: m*der(v) = F, fence of stiffness c and thickness w at x_w,"),
      Text(extent={{-100,0},{100,-16}}, textColor={64,64,64}, textString="F = -c*pen while 0 < pen < w (nested ifs; equations)")}),
    experiment(StartTime=0, StopTime=10, Interval=0.01, Tolerance=1e-9),
    Documentation(info="<html>
<h4>Setup</h4>
<p>
A mass <code>m</code> = 1 kg starts at <code>x0</code> = 0 with
<code>v0</code> = 1 m/s towards a thin elastic fence at <code>x_w</code> = 5 m:
a spring of stiffness <code>c</code> = 1e6 N/m that acts only over its
thickness <code>w</code> = 5 mm (past that it has yielded and exerts no force).
The mass penetrates at most <code>v0*sqrt(m/c)</code> = 1 mm, well inside the
fence, and rebounds.
</p>
<p>
The contact lasts about 3.1 ms out of 10 s. A solver that steps over it
without event detection (for instance with the step of (stop - start)/50 =
0.2 s that fmpy's Model Exchange loop allows) lands beyond the fence, sees
no force, and lets the mass run on to <code>x = 10 m</code>. With event
detection the crossing of <code>pen = 0</code> is located and the rebound is
resolved.
</p>
<h4>Closed-form solution</h4>
<pre>
  t_in  = (x_w - x0)/v0                 contact start    (5 s)
  tc    = pi*sqrt(m/c)                  contact duration (3.14159e-3 s)
  t_out = t_in + tc                     contact end
  t &lt;= t_in:          x = x0 + v0*t,  v = v0
  t_in &lt; t &lt; t_out:   x = x_w + v0/wc*sin(wc*(t - t_in)),  wc = sqrt(c/m)
  t &gt;= t_out:         x = x_w - v0*(t - t_out),  v = -v0
  x(10 s) = 3.14159e-3 m
</pre>
<p>
There is no gravity or damping, so the half period is exact and the mass
leaves with exactly <code>-v0</code>.
</p>
<h4>Signals to compare</h4>
<p><code>x</code>, <code>v</code>, <code>F</code> (its pulse has impulse
<code>-2*m*v0</code>).</p>
</html>"));
end ShortContact;
