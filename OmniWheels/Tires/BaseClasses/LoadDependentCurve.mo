within OmniWheels.Tires.BaseClasses;
model LoadDependentCurve
  "TMeasy curve parameters of one direction at the current vertical load"
  parameter Units.Force FzNom "Nominal load of the first table (> 0)"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable atNom "Curve at FzNom"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable atTwiceNom "Curve at 2*FzNom"
    annotation (Dialog(group="Load tables"));
  parameter String name = "data.x"
    "Name of the direction's tables in messages (\"Nom\" and \"2Nom\" are appended)";

  input Units.Force Fz "Vertical load (set by the enclosing model; negative is treated as 0)";
  Units.Force dF0 "Initial slope at the load";
  Units.SlipRatio sM "Slip of the maximum force at the load";
  Units.Force FM "Maximum force at the load";
  Units.SlipRatio sS "Sliding slip at the load";
  Units.Force FS "Sliding force at the load";
  Units.SlipRatio sRef
    "FM/dF0 at the load: the slip at which the initial slope would reach FM (shape only)";

protected
  constant Real xiShapeMin(unit="1") = 1e-6
    "Relative load below which sRef is evaluated at this load: FM/dF0 is 0/0 at Fz = 0, the force is zero anyway";
  final parameter Units.Force FzNomSafe = if FzNom > 0 then FzNom else 1
    "FzNom where it is valid: an invalid FzNom is then reported by its assert, not by a division by zero";
  Units.Force FzPos "Load, not negative";
  Units.Force FzShape "Load at which the shape ratio sRef is evaluated";

  // Field by field, as every record of the library is passed on (UsersGuide.ToolNeutralModelica).
  OmniWheels.Tires.BaseClasses.CurveTableCheck checkNom(
    table(dF0=atNom.dF0, sM=atNom.sM, FM=atNom.FM, sS=atNom.sS, FS=atNom.FS),
    name=name + "Nom") "Checks the table at FzNom"
    annotation (Placement(transformation(extent={{-60,-80},{-20,-40}})));
  OmniWheels.Tires.BaseClasses.CurveTableCheck checkTwiceNom(
    table(dF0=atTwiceNom.dF0, sM=atTwiceNom.sM, FM=atTwiceNom.FM, sS=atTwiceNom.sS, FS=atTwiceNom.FS),
    name=name + "2Nom") "Checks the table at 2*FzNom"
    annotation (Placement(transformation(extent={{20,-80},{60,-40}})));

equation
  assert(FzNom > 0, "FzNom = " + String(FzNom)
    + " N is invalid: the nominal load FzNom must be > 0");
  // The slips are linear in the load; they must stay valid down to Fz = 0.
  assert(2*atNom.sM - atTwiceNom.sM > 0, name + "2Nom.sM = " + String(atTwiceNom.sM)
    + " is invalid: it must be < 2*" + name + "Nom.sM (" + String(2*atNom.sM)
    + ") so that sM stays > 0 at zero load");
  assert(2*atNom.sS - atTwiceNom.sS > 2*atNom.sM - atTwiceNom.sM, name + "2Nom.sS = "
    + String(atTwiceNom.sS) + " is invalid: sS must stay > sM at zero load, i.e. "
    + name + "2Nom.sS - " + name + "2Nom.sM < 2*(" + name + "Nom.sS - " + name + "Nom.sM)");

  FzPos = noEvent(max(Fz, 0));
  FzShape = noEvent(max(Fz, xiShapeMin*FzNomSafe));
  dF0 = OmniWheels.Tires.Functions.loadDependency(FzPos, FzNomSafe, atNom.dF0, atTwiceNom.dF0);
  FM = OmniWheels.Tires.Functions.loadDependency(FzPos, FzNomSafe, atNom.FM, atTwiceNom.FM);
  FS = OmniWheels.Tires.Functions.loadDependency(FzPos, FzNomSafe, atNom.FS, atTwiceNom.FS);
  sM = OmniWheels.Tires.Functions.linearLoadDependency(FzPos, FzNomSafe, atNom.sM, atTwiceNom.sM);
  sS = OmniWheels.Tires.Functions.linearLoadDependency(FzPos, FzNomSafe, atNom.sS, atTwiceNom.sS);
  sRef = OmniWheels.Tires.Functions.loadDependency(FzShape, FzNomSafe, atNom.FM, atTwiceNom.FM)
    /OmniWheels.Tires.Functions.loadDependency(FzShape, FzNomSafe, atNom.dF0, atTwiceNom.dF0);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,70},{90,50}}, textColor={64,64,64}, textString="dF0, FM, FS: quadratic in Fz (eq. 3); sM, sS: linear in Fz"),
      Text(extent={{-90,-10},{90,-30}}, textColor={64,64,64}, textString="table checks (asserts):")}),
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-60},{-40,20},{0,40},{40,30},{80,30}}, color={0,0,0}, thickness=0.5),
      Line(points={{-80,-60},{80,-60}}, color={128,128,128}),
      Text(extent={{-100,100},{100,60}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
The five TMeasy curve parameters of one direction at the vertical load
<code>Fz</code>, from the two load tables <code>atNom</code> (at
<code>FzNom</code>) and <code>atTwiceNom</code> (at <code>2*FzNom</code>):
</p>
<ul>
<li><code>dF0</code>, <code>FM</code>, <code>FS</code> with the quadratic of
eq. (3), <a href=\"modelica://OmniWheels.Tires.Functions.loadDependency\">loadDependency</a>
(all three vanish at zero load);</li>
<li><code>sM</code>, <code>sS</code> linearly,
<a href=\"modelica://OmniWheels.Tires.Functions.linearLoadDependency\">linearLoadDependency</a>,
as TMeasy does (a slip is a ratio of speeds and does not vanish with the load).</li>
</ul>
<p>
<code>sRef = FM/dF0</code> is used by the combined-slip normalisation of
<a href=\"modelica://OmniWheels.Tires.TMeasyTire\">TMeasyTire</a>. Both are
proportional to the load near zero, so their ratio has a finite limit; it is
evaluated at a load of at least <code>1e-6*FzNom</code> to avoid 0/0 at
lift-off.
</p>
<p>
The model asserts (naming the parameter and its allowed range) that both
tables are valid (<a href=\"modelica://OmniWheels.Tires.BaseClasses.CurveTableCheck\">CurveTableCheck</a>),
that <code>FzNom &gt; 0</code>, and that the linearly interpolated slips stay
valid (<code>sM &gt; 0</code>, <code>sS &gt; sM</code>) down to zero load; a
straight line that satisfies an inequality at 0 and at 2*FzNom satisfies it in
between.
</p>
</html>"));
end LoadDependentCurve;
