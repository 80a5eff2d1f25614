within OmniWheels.Verification;
model BouncingBall "Mass dropped onto a compliant ground: contact start and end are state events"
  extends OmniWheels.Icons.VerificationModel;
  parameter Units.Mass m=1 "Mass of the ball" annotation (Dialog(group="Ball"));
  parameter Units.Acceleration g=9.81 "Gravitational acceleration (downwards)"
    annotation (Dialog(group="Ball"));
  parameter Units.TranslationalSpringConstant c(min=0)=1e5 "Contact stiffness"
    annotation (Dialog(group="Contact"));
  parameter Units.TranslationalDampingConstant d(min=0)=0
    "Contact damping (the closed form below needs d = 0)"
    annotation (Dialog(group="Contact"));
  parameter Units.Height h0=1 "Initial height, released at rest"
    annotation (Dialog(group="Initialization"));

  Units.Height h(start=h0, fixed=true) "Height of the ball above the ground (< 0: penetration)";
  Units.Velocity v(start=0, fixed=true) "Vertical velocity (= der(h))";
  Units.Force F "Contact force exerted by the ground on the ball, upwards";
equation
  der(h) = v;
  m*der(v) = -m*g + F;
  // Plain if (no noEvent): touch-down and lift-off must be located as state
  // events, otherwise a step can straddle the force discontinuity.
  F = if h < 0 then -c*h - d*v else 0;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,20},{100,4}}, textColor={64,64,64}, textString="no components: der(h) = v, m*der(v) = -m*g + F,"),
      Text(extent={{-100,0},{100,-16}}, textColor={64,64,64}, textString="F = if h < 0 then -c*h - d*v else 0 (equations)")}),
    experiment(StartTime=0, StopTime=2.5, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<h4>Setup</h4>
<p>
A ball of mass <code>m</code> = 1 kg is released at rest from
<code>h0</code> = 1 m and falls under gravity <code>g</code> = 9.81 m/s2 onto a
ground that acts as a linear spring (<code>c</code> = 1e5 N/m, damping
<code>d</code> = 0 by default) while <code>h &lt; 0</code>. The contact force is
discontinuous in its derivative at <code>h = 0</code>; it is written with a
plain <code>if</code> so that touch-down and lift-off are state events.
With <code>d &gt; 0</code> the law <code>-c*h - d*v</code> can pull briefly
before lift-off; that is accepted here because the closed form is for
<code>d = 0</code>.
</p>
<h4>Closed-form solution (d = 0)</h4>
<pre>
  v1   = sqrt(2*g*h0)                       impact speed      (4.42945 m/s)
  t1   = sqrt(2*h0/g)                       first touch-down  (0.451524 s)
  w    = sqrt(c/m),  delta = m*g/c          contact frequency, static sag
  tc   = 2/w*(pi - atan(v1/(w*delta)))      contact duration  (9.9789e-3 s)
  T    = 2*v1/g + tc                        bounce period     (0.913026 s)
  touch-down k (k = 1, 2, ...): t1 + (k-1)*T;  lift-off k: t1 + tc + (k-1)*T
  max. penetration: delta + sqrt(delta^2 + v1^2/w^2)  (14.106e-3 m)
</pre>
<p>
In contact the ball oscillates about the static sag <code>-delta</code>, not
about <code>h = 0</code>, so the contact lasts slightly longer than the half
period <code>pi*sqrt(m/c)</code> = 9.9346e-3 s; the formula for
<code>tc</code> is exact. The motion is conservative: the ball leaves with
speed <code>v1</code> and returns to <code>h0</code>. Between contacts
<code>h(t) = -g/2*(t - t_off)^2 + v1*(t - t_off)</code> after lift-off at
<code>t_off</code>. Three touch-downs fall in the 2.5 s of the experiment.
</p>
<h4>Signals to compare</h4>
<p><code>h</code>, <code>v</code>, <code>F</code>; the crossing times of
<code>h = 0</code>.</p>
</html>"));
end BouncingBall;
