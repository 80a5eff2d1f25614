within OmniWheels.Tires.BaseClasses;
model DirectionalTireForce
  "Tire force along one axis only: slip of eqs. (5)/(6), TMeasy curve at load, dynamics of eq. (2)"
  parameter Units.Force FzNom = 3000 "Nominal load of the first table (> 0)"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable atNom "Curve at FzNom"
    annotation (Dialog(group="Load tables"));
  // Defaults as field modifiers, never a record-constructor binding: OpenModelica
  // keeps a binding and drops a user's field modifiers, Rumoca does the opposite
  // (UsersGuide.ToolNeutralModelica). Change the table field by field.
  parameter OmniWheels.Tires.Records.CurveTable atTwiceNom(
    dF0=83000, sM=0.14, FM=5800, sS=0.6, FS=5000) "Curve at 2*FzNom"
    annotation (Dialog(group="Load tables"));
  parameter Units.TranslationalSpringConstant c = 1e5 "Tire stiffness along the axis (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.TranslationalDampingConstant d = 1500 "Tire damping along the axis (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.Velocity vNum = 0.01 "v_num of eq. (5) (> 0)"
    annotation (Dialog(group="Slip"));
  parameter Units.Length eNominal = 1
    "Nominal value of the deflection state (the solver's absolute tolerance scales with it; > 0)"
    annotation (Dialog(tab="Advanced"));
  parameter String name = "data.x" "Name of the tables in messages";
  parameter String cName = "c" "Name of c in messages";
  parameter String dName = "d" "Name of d in messages";

  input Units.Force Fz "Vertical load (set by the enclosing model)";
  input Units.Velocity vSlip
    "Slip velocity of the contact point along the force axis (set by the enclosing model)";
  input Units.Velocity vRoll "Rolling speed R*|Omega| (>= 0; set by the enclosing model)";
  Units.SlipRatio s "Slip along the axis, -vSlip/(vRoll + vNum) (eqs. 5 and 6)";
  Units.Force F "Dynamic force on the wheel along the axis (opposes vSlip)";

  // The tables are passed on field by field: Rumoca would pass a record declared
  // with field modifiers on as those modifiers, losing the user's changes.
  OmniWheels.Tires.BaseClasses.LoadDependentCurve curve(
    FzNom=FzNom,
    atNom(dF0=atNom.dF0, sM=atNom.sM, FM=atNom.FM, sS=atNom.sS, FS=atNom.FS),
    atTwiceNom(dF0=atTwiceNom.dF0, sM=atTwiceNom.sM, FM=atTwiceNom.FM, sS=atTwiceNom.sS,
      FS=atTwiceNom.FS),
    name=name) "Curve at the load"
    annotation (Placement(transformation(extent={{-60,-20},{-20,20}})));
  OmniWheels.Tires.BaseClasses.FirstOrderDeflection deflection(
    c=c, d=d, eNominal=eNominal, cName=cName, dName=dName) "First-order dynamics"
    annotation (Placement(transformation(extent={{20,-20},{60,20}})));

equation
  assert(vNum > 0, "vNum = " + String(vNum)
    + " m/s is invalid: the slip regularisation v_num must be > 0");
  curve.Fz = Fz;
  s = -vSlip/(vRoll + vNum);
  deflection.vSlip = vSlip;
  deflection.k = OmniWheels.Tires.Functions.steadyStateForceOverSlip(
    s, curve.dF0, curve.sM, curve.FM, curve.sS, curve.FS)/(vRoll + vNum);
  F = deflection.F;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,70},{90,50}}, textColor={64,64,64}, textString="s = -vSlip/(vRoll + vNum); curve at the load Fz; F = c*e + d*der(e)"),
      Text(extent={{-90,-50},{90,-70}}, textColor={64,64,64}, textString="curve.Fz, deflection.vSlip and deflection.k: equations")}),
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,0},{80,0}}, color={0,0,0}, thickness=0.5),
      Polygon(points={{80,0},{55,12},{55,-12},{80,0}}, lineColor={0,0,0},
        fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Text(extent={{-100,100},{100,60}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
The Rill/TMeasy force along a single axis, for wheels whose contact can
transmit force in one direction only: the single-roller omni/Mecanum wheel of
section 2.3.2, which generates force only along the roller axis
<code>We_fw</code> and none along the free-rolling direction. The enclosing
model projects the slip velocity of the contact point on the axis (eq. 6) and
passes the load and the rolling speed; this model computes
</p>
<pre>
  s = -vSlip/(vRoll + vNum)                         (eqs. 5 and 6, signed)
  curve parameters at Fz                            (eq. 3, LoadDependentCurve)
  k = steadyStateForceOverSlip(s, ...)/(vRoll + vNum)
  F = c*e + d*der(e),  der(e) = -(k*vSlip + c*e)/(k + d)   (eq. 2)
</pre>
<p>
In steady state <code>F = steadyStateForce(s, dF0, sM, FM, sS, FS)</code> at
the load-interpolated parameters. The defaults are the longitudinal tables of
<a href=\"modelica://OmniWheels.Tires.Records.TireData\">TireData</a> and the
dynamics of eq. (2). Parameter checks (tables, <code>FzNom</code>,
<code>c</code>, <code>d</code>, <code>vNum</code>) stop the simulation with
the parameter's name in the message.
</p>
</html>"));
end DirectionalTireForce;
