within OmniWheels.Tires.Examples;
model LoadInterpolation "Figure 5: eq. (3), a tire parameter over the vertical load"
  extends OmniWheels.Icons.Example;
  parameter Units.Force FzNom = 3000 "Nominal load" annotation (Dialog(group="Load tables"));
  parameter Units.Force atNom = 50000 "Value at FzNom of the load-dependent force parameter (default: dF0x of Table 1)"
    annotation (Dialog(group="Load tables"));
  parameter Units.Force atTwiceNom = 83000 "Value at 2*FzNom of the load-dependent force parameter (default: dF0x of TireData)"
    annotation (Dialog(group="Load tables"));
  parameter Real FzRate(unit="N/s") = 3000 "Load rate of the sweep" annotation (Dialog(group="Sweep"));
  Units.Force Fz "Vertical load";
  Units.Force value "Quadratic load interpolation, eq. (3)";
  Units.Force valueLinear "Linear load interpolation (used for the slips)";
equation
  Fz = FzRate*time;
  value = OmniWheels.Tires.Functions.loadDependency(Fz, FzNom, atNom, atTwiceNom);
  valueLinear = OmniWheels.Tires.Functions.linearLoadDependency(Fz, FzNom, atNom, atTwiceNom);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,20},{100,4}}, textColor={64,64,64}, textString="no components: loadDependency and linearLoadDependency"),
      Text(extent={{-100,0},{100,-16}}, textColor={64,64,64}, textString="along the load ramp Fz = FzRate*time (equations)")}),
    experiment(StartTime=0, StopTime=3, Interval=0.01, Tolerance=1e-6),
    Documentation(info="<html>
<p>
Sweeps the load from 0 to <code>3*FzNom</code> and evaluates
<a href=\"modelica://OmniWheels.Tires.Functions.loadDependency\">loadDependency</a>
(eq. 3) and
<a href=\"modelica://OmniWheels.Tires.Functions.linearLoadDependency\">linearLoadDependency</a>.
Plot <code>value</code> over <code>Fz</code> to see Figure 5 of the paper: a
degressive parabola through 0, through <code>atNom</code> = 50000 at
<code>FzNom</code> = 3000 N (at t = 1 s) and <code>atTwiceNom</code> = 83000 at
6000 N (t = 2 s); <code>valueLinear</code> is the straight line through the two
table values. No states.
</p>
</html>"));
end LoadInterpolation;
