within OmniWheels.Tires.Functions;
function steadyStateForceOverSlip
  "Secant F(s)/s of the TMeasy steady-state characteristic (finite at s = 0)"
  extends OmniWheels.Icons.Function;
  input Units.SlipRatio s "Slip (either sign)";
  input Units.Force dF0 "Initial slope dF/ds at s = 0 (> 0)";
  input Units.SlipRatio sM "Slip at the maximum force (> 0)";
  input Units.Force FM "Maximum force (> 0)";
  input Units.SlipRatio sS "Slip from which the tire slides (> sM)";
  input Units.Force FS "Sliding force (0 <= FS <= FM)";
  output Units.Force g "F(s)/s; dF0 at s = 0";
protected
  Units.SlipRatio sa "Magnitude of the slip";
  Real sigma(unit="1") "Slip normalised on the current section of the curve";
  Real a(unit="1") "Shape factor dF0*sM/FM of the rational rise";
algorithm
  sa := abs(s);
  if FM <= 0 or dF0 <= 0 then
    // No load (lift-off, or load tables scaled to zero): no force.
    g := 0;
  elseif sa <= sM then
    // Rational rise: F = dF0*s/(1 + sigma*(sigma + a - 2)), divided by s.
    // The denominator (sigma - 1)^2 + a*sigma is positive for a > 0.
    sigma := sa/sM;
    a := dF0*sM/FM;
    g := dF0/(1 + sigma*(sigma + a - 2));
  elseif sa < sS then
    // Cubic (smoothstep) fall from FM to FS, zero slope at both ends.
    sigma := (sa - sM)/(sS - sM);
    g := (FM - (FM - FS)*sigma*sigma*(3 - 2*sigma))/sa;
  else
    g := FS/sa;
  end if;

  annotation (Documentation(info="<html>
<p>
Returns <code>g(s) = F(s)/s</code>, the secant of the TMeasy steady-state
characteristic <code>F(s)</code> computed by
<a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a>.
It is even in <code>s</code> and finite everywhere: at <code>s = 0</code> it
equals the initial slope <code>dF0</code>, since on the rising section
</p>
<pre>
  g = dF0/(1 + sigma*(sigma + dF0*sM/FM - 2)),   sigma = |s|/sM
</pre>
<p>
needs no division by <code>s</code>. The tire dynamics use it as the
(secant) stiffness of the force against the slip velocity
(<a href=\"modelica://OmniWheels.Tires.BaseClasses.FirstOrderDeflection\">FirstOrderDeflection</a>),
which is why it exists apart from <code>steadyStateForce</code>.
</p>
<p>
With <code>FM &lt;= 0</code> or <code>dF0 &lt;= 0</code> (a tire without load)
it returns 0. The remaining inputs are not checked here; see
<a href=\"modelica://OmniWheels.Tires.BaseClasses.CurveTableCheck\">CurveTableCheck</a>.
</p>
</html>"));
end steadyStateForceOverSlip;
