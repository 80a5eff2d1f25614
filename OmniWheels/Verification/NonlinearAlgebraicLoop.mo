within OmniWheels.Verification;
model NonlinearAlgebraicLoop "Mass braked by a nonlinear damper whose force is implicit in the velocity"
  extends OmniWheels.Icons.VerificationModel;
  parameter Units.Mass m=1 "Mass" annotation (Dialog(group="Mass"));
  parameter Units.TranslationalDampingConstant d(min=0)=2
    "Damping constant of the linear dashpot" annotation (Dialog(group="Damper"));
  parameter Units.Velocity v_ref(min=0)=0.1
    "Velocity scale of the nonlinear dashpot" annotation (Dialog(group="Damper"));
  parameter Units.Force F_ref(min=0)=1
    "Force scale of the nonlinear dashpot" annotation (Dialog(group="Damper"));
  parameter Units.Velocity v0=2 "Initial velocity"
    annotation (Dialog(group="Initialization"));

  Units.Position s(start=0, fixed=true) "Position of the mass";
  Units.Velocity v(start=v0, fixed=true) "Velocity of the mass (= der(s))";
  // The start value is only the first guess of the nonlinear solver.
  Units.Force F(start=1) "Force exerted by the mass on the damper (brakes the mass)";
  Units.Velocity v_lin(start=0.5) "Velocity across the linear dashpot (first guess only)";
equation
  assert(d > 0 and v_ref > 0 and F_ref > 0,
    "NonlinearAlgebraicLoop: d, v_ref and F_ref must be > 0 (got d = " + String(d)
    + ", v_ref = " + String(v_ref) + ", F_ref = " + String(F_ref) + ")");
  der(s) = v;
  m*der(v) = -F;
  // Linear dashpot in series with an Eyring (sinh) dashpot: both carry F and
  // their velocities add. Both equations contain both unknowns (F, v_lin) and
  // v(F) cannot be inverted in closed form: a 2x2 nonlinear block that the
  // tool has to solve iteratively at every evaluation.
  F = d*v_lin;
  v - v_lin = v_ref*sinh(F/F_ref);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,20},{100,4}}, textColor={64,64,64}, textString="no components: m*der(v) = -F, F = d*v_lin,"),
      Text(extent={{-100,0},{100,-16}}, textColor={64,64,64}, textString="v - v_lin = v_ref*sinh(F/F_ref) (a nonlinear block; equations)")}),
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<h4>Setup</h4>
<p>
A mass <code>m</code> = 1 kg moving at <code>v0</code> = 2 m/s is braked by a
damper made of a linear dashpot (<code>d</code> = 2 N.s/m) in series with a
nonlinear (Eyring, sinh-law) dashpot. Both carry the same force
<code>F</code> and their velocities add:
</p>
<pre>
  m*der(v) = -F
  F = d*v_lin                          (linear dashpot)
  v - v_lin = v_ref*sinh(F/F_ref)      (sinh dashpot, v_ref = 0.1 m/s, F_ref = 1 N)
</pre>
<p>
Given the state <code>v</code>, the last two equations form a 2x2 nonlinear
algebraic block in (<code>F</code>, <code>v_lin</code>): each contains both
unknowns, and eliminating <code>v_lin</code> leaves
<code>v = F/d + v_ref*sinh(F/F_ref)</code>, which cannot be solved for
<code>F</code> in closed form. The tool must solve it iteratively (Newton,
possibly after tearing) at each evaluation. The right-hand side is strictly
increasing in <code>F</code>, so the root is unique.
</p>
<h4>Independent solution</h4>
<p>
Because <code>v(F)</code> is explicit and increasing, <code>F</code> can be used
as the independent variable. With <code>dv/dF = 1/d + (v_ref/F_ref)*cosh(F/F_ref)</code>
and <code>dt = -m*dv/F</code>, the time at which the force has fallen to
<code>F</code> is, in closed form,
</p>
<pre>
  t(F) = m/d*ln(F0/F) + m*v_ref/F_ref*(Chi(F0/F_ref) - Chi(F/F_ref))
</pre>
<p>
where <code>Chi</code> is the hyperbolic cosine integral
(<code>scipy.special.shichi(x)[1]</code>) and <code>F0</code> solves
<code>v0 = F0/d + v_ref*sinh(F0/F_ref)</code> (e.g. <code>scipy.optimize.brentq</code>;
F0 = 2.6257 N with the defaults). For a given time <em>t</em>, solve
<code>t(F) = t</code> for <code>F</code> with <code>brentq</code> on
(0, F0], then <code>v = F/d + v_ref*sinh(F/F_ref)</code>. Alternatively integrate
the explicit ODE <code>dF/dt = -(F/m)/(1/d + (v_ref/F_ref)*cosh(F/F_ref))</code>
with <code>scipy.integrate.solve_ivp</code>. Neither route solves the
implicit equation during integration, so they do not share the model's
structure. The position follows from <code>s(t) = integral of v</code>, or from
momentum: <code>m*(v0 - v(t)) = integral of F</code>.
</p>
<h4>Signals to compare</h4>
<p><code>v</code>, <code>F</code>, <code>v_lin</code> (= F/d), <code>s</code>.</p>
</html>"));
end NonlinearAlgebraicLoop;
