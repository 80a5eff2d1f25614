within OmniWheels.Tires.BaseClasses;
model FirstOrderDeflection "First-order tire dynamics of eq. (2) in one direction"
  parameter Units.TranslationalSpringConstant c "Tire stiffness in this direction (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.TranslationalDampingConstant d "Tire damping in this direction (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.Length eNominal = 1
    "Size of the deflection a solver scales its absolute tolerance with (its nominal value, > 0); about the deflection at the nominal load"
    annotation (Dialog(tab="Advanced"));
  parameter String cName = "c" "Name of c in messages, e.g. \"data.cx\"";
  parameter String dName = "d" "Name of d in messages, e.g. \"data.dx\"";

  input Units.Velocity vSlip
    "Slip velocity of the contact point in this direction (set by the enclosing model)";
  input Units.TranslationalDampingConstant k
    "Secant of the steady-state force against the slip velocity, -F_steady/vSlip (>= 0; set by the enclosing model)";
  Units.Length e(start=0, fixed=true, nominal=eNominal)
    "Tire deflection (state); the force on the wheel is c*e + d*der(e)"
    annotation (Dialog(group="Initialization", showStartAttribute=true));
  Units.Velocity de "Deflection rate (= der(e))";
  Units.Force F "Dynamic tire force on the wheel in this direction, eq. (2)";

protected
  constant Units.TranslationalDampingConstant dMin = 1
    "Lower bound of k + d in the deflection rate: keeps it finite for d = 0 at lift-off (k = 0); below any real tire damping (about 1e3 N.s/m), so it is inactive for d >= 1 N.s/m";

equation
  assert(c >= 0, cName + " = " + String(c) + " N/m is invalid: the tire stiffness must be >= 0");
  assert(d >= 0, dName + " = " + String(d) + " N.s/m is invalid: the tire damping must be >= 0");
  de = der(e);
  // The massless tread moves with vSlip + de over the ground; the ground force on
  // it, -k*(vSlip + de), balances the carcass force c*e + d*de (Rill).
  de = -(k*vSlip + c*e)/noEvent(max(k + d, dMin));
  F = c*e + d*de;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-90,0},{-60,0},{-50,30},{-30,-30},{-10,30},{10,-30},{20,0},{90,0}},
        color={0,0,0}),
      Text(extent={{-100,100},{100,60}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
The first-order tire dynamics of eq. (2), after Rill: the tire force on the
wheel is the force of the carcass (stiffness <code>c</code>, damping
<code>d</code>) deflected by <code>e</code>,
</p>
<pre>
  F = c*e + d*der(e)                                     (eq. 2)
</pre>
<p>
The contact patch (the tread) is taken as massless. It slides over the ground
with the slip velocity of the contact point plus the deflection rate,
<code>vSlip + der(e)</code>, and the ground exerts the steady-state force at that
speed on it, written with the secant <code>k = -F_steady/vSlip</code> (from
<a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForceOverSlip\">steadyStateForceOverSlip</a>
divided by the reference speed of eq. 5). The force balance on the tread gives
</p>
<pre>
  c*e + d*der(e) = -k*(vSlip + der(e))
  der(e) = -(k*vSlip + c*e)/(k + d)
</pre>
<p>
In steady state <code>der(e) = 0</code> and <code>F = -k*vSlip</code>, the
steady-state force of the curve: eq. (2) changes the transient only. At a
constant slip <code>k</code> is constant and the deflection is a first-order
lag with the <strong>time constant</strong>
</p>
<pre>
  tau = (k + d)/c          (k = dF0/(R*|Omega| + v_num) for small slip)
</pre>
<p>
i.e. a relaxation length <code>tau*R*|Omega|</code> = <code>dF0/c + R*|Omega|*d/c</code>.
After a step in slip from rest the force jumps to <code>d/(k + d)</code> of its
final value and rises with <code>tau</code>:
<code>F(t) = F_end*(1 - k/(k + d)*exp(-t/tau))</code>.
With Table 1's <code>dF0</code> = 50000 N, c = 1e5 N/m, d = 1500 N s/m at
5 m/s: k = 10000 N s/m, tau = 0.115 s.
</p>
<p>
Without load (<code>k = 0</code>) the deflection relaxes with <code>d/c</code>
and the force is exactly zero (<code>c*e + d*der(e) = 0</code>). The
denominator <code>k + d</code> is bounded below by a constant
<code>dMin</code> = 1 N s/m so that <code>d = 0</code> stays solvable at
lift-off; with any real damping (<code>d &gt;= 1</code> N s/m) the bound is
inactive and eq. (2) holds exactly.
</p>
<p>
Sign convention: <code>vSlip</code> is the velocity of the wheel's contact
point relative to the ground in the direction of the force; <code>F</code> is
the force exerted on the wheel in the same direction (it opposes the slip).
</p>
</html>"));
end FirstOrderDeflection;
