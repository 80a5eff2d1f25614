within OmniWheels.Tires.Examples;
model CharacteristicCurve "Figure 4: the TMeasy steady-state force swept over slip"
  extends OmniWheels.Icons.Example;
  parameter OmniWheels.Tires.Records.CurveTable curve "Curve parameters (Table 1, longitudinal)"
    annotation (Dialog(group="Curve"));
  parameter Units.SlipRatio sStart = -1 "Slip at t = 0" annotation (Dialog(group="Sweep"));
  parameter Real sRate(unit="1/s") = 1 "Slip rate of the sweep" annotation (Dialog(group="Sweep"));
  parameter Units.SlipRatio ds = 1e-6 "Slip step of the central difference quotient"
    annotation (Dialog(group="Sweep"));
  Units.SlipRatio s "Slip";
  Units.Force F "Steady-state force F(s)";
  Units.Force F_plus "F(s + ds)";
  Units.Force F_minus "F(s - ds)";
  Units.Force slope "Central difference quotient dF/ds";
equation
  s = sStart + sRate*time;
  F = OmniWheels.Tires.Functions.steadyStateForce(s, curve.dF0, curve.sM, curve.FM, curve.sS, curve.FS);
  F_plus = OmniWheels.Tires.Functions.steadyStateForce(s + ds, curve.dF0, curve.sM, curve.FM, curve.sS, curve.FS);
  F_minus = OmniWheels.Tires.Functions.steadyStateForce(s - ds, curve.dF0, curve.sM, curve.FM, curve.sS, curve.FS);
  slope = (F_plus - F_minus)/(2*ds);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,20},{100,4}}, textColor={64,64,64}, textString="no components: F = steadyStateForce(s, curve) along the slip ramp"),
      Text(extent={{-100,0},{100,-16}}, textColor={64,64,64}, textString="s = sStart + sRate*time (equations)")}),
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
Evaluates <a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a>
along a slip ramp <code>s = sStart + sRate*time</code>, from -1 to 1 in 2 s
with the defaults (the longitudinal curve of Table 1). Plot <code>F</code>
over <code>s</code> to see Figure 4 of the paper: a rise with slope
<code>dF0</code> = 50000 N, the maximum <code>FM</code> = 3000 N at
<code>sM</code> = 0.15, the fall to <code>FS</code> = 2800 N at
<code>sS</code> = 0.4 and the constant sliding force beyond, odd in
<code>s</code>. <code>slope</code> is a central difference quotient: it starts
at <code>dF0</code>, is zero at <code>sM</code> and <code>sS</code>, negative in
between and zero beyond <code>sS</code>. The model has no states; it is a
plotting and checking device for the function.
</p>
</html>"));
end CharacteristicCurve;
