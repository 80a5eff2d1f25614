within OmniWheels.Tires.Functions;
function steadyStateForce "TMeasy steady-state force as a function of slip (Figure 4)"
  extends OmniWheels.Icons.Function;
  input Units.SlipRatio s "Slip (either sign)";
  input Units.Force dF0 "Initial slope dF/ds at s = 0 (> 0)";
  input Units.SlipRatio sM "Slip at the maximum force (> 0)";
  input Units.Force FM "Maximum force (> 0)";
  input Units.SlipRatio sS "Slip from which the tire slides (> sM)";
  input Units.Force FS "Sliding force (0 <= FS <= FM)";
  output Units.Force F "Steady-state force, same sign as s";
algorithm
  // F = s*(F/s): one implementation of the curve for the force and the secant.
  F := s*OmniWheels.Tires.Functions.steadyStateForceOverSlip(s, dF0, sM, FM, sS, FS);

  annotation (Documentation(info="<html>
<p>
The steady-state characteristic of the TMeasy tire model (Hirschberg, Rill,
Weinfurter 2007; Figure 4 of the paper) for one direction, at a given load
and friction. With <code>sigma</code> the slip normalised on each section:
</p>
<pre>
  0  &lt;= |s| &lt;= sM:  F = dF0*s / (1 + sigma*(sigma + dF0*sM/FM - 2)),  sigma = |s|/sM
  sM &lt;  |s| &lt;  sS:  F = sign(s)*(FM - (FM - FS)*sigma^2*(3 - 2*sigma)),  sigma = (|s| - sM)/(sS - sM)
        |s| &gt;= sS:  F = sign(s)*FS
</pre>
<p>
Properties: <code>F(0) = 0</code> with slope <code>dF0</code>;
<code>F(sM) = FM</code> with zero slope (the derivative of the rational rise is
<code>dF0*(1 - sigma^2)/D^2</code>); a C<sup>1</sup> fall to <code>FS</code>
with zero slope at <code>sS</code>; constant <code>FS</code> beyond; odd in
<code>s</code>. The rise is monotone on [0, sM] for any positive shape factor
<code>a = dF0*sM/FM</code>; it is degressive (concave) from the start only
for <code>a &gt;= 2</code> (Table 1: <code>a</code> = 2.5 longitudinal, 3.05
lateral). For <code>a &lt; 2</code> the slope first grows above
<code>dF0</code>, which real tires do not show.
</p>
<p>
Inputs in this order, positional: <code>steadyStateForce(s, dF0, sM, FM, sS, FS)</code>.
Valid parameters: <code>dF0 &gt; 0</code>, <code>FM &gt; 0</code>,
<code>0 &lt; sM &lt; sS</code>, <code>0 &lt;= FS &lt;= FM</code>; the function
does not check them (the models do) and returns 0 when <code>FM &lt;= 0</code>
or <code>dF0 &lt;= 0</code>.
</p>
</html>"));
end steadyStateForce;
