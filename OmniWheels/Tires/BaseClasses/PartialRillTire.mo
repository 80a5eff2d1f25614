within OmniWheels.Tires.BaseClasses;
partial model PartialRillTire
  "Rill tire without the combination of the directions: slips, both curves, dynamics"
  extends OmniWheels.Tires.BaseClasses.PartialContactTire;

  Units.SlipRatio sx "Longitudinal slip, -vSx/vRef (> 0 when driving)";
  Units.SlipRatio sy "Lateral slip, -vSy/vRef";

  // The tables are passed on field by field (UsersGuide.ToolNeutralModelica).
  OmniWheels.Tires.BaseClasses.LoadDependentCurve curveX(
    FzNom=data.FzNom,
    atNom(dF0=data.xNom.dF0, sM=data.xNom.sM, FM=data.xNom.FM, sS=data.xNom.sS, FS=data.xNom.FS),
    atTwiceNom(dF0=data.x2Nom.dF0, sM=data.x2Nom.sM, FM=data.x2Nom.FM, sS=data.x2Nom.sS,
      FS=data.x2Nom.FS),
    name="data.x") "Longitudinal curve at the load"
    annotation (Placement(transformation(extent={{-60,30},{-20,70}})));
  OmniWheels.Tires.BaseClasses.LoadDependentCurve curveY(
    FzNom=data.FzNom,
    atNom(dF0=data.yNom.dF0, sM=data.yNom.sM, FM=data.yNom.FM, sS=data.yNom.sS, FS=data.yNom.FS),
    atTwiceNom(dF0=data.y2Nom.dF0, sM=data.y2Nom.sM, FM=data.y2Nom.FM, sS=data.y2Nom.sS,
      FS=data.y2Nom.FS),
    name="data.y") "Lateral curve at the load"
    annotation (Placement(transformation(extent={{-60,-30},{-20,10}})));
  OmniWheels.Tires.BaseClasses.FirstOrderDeflection deflectionX(
    c=data.cx, d=data.dx, cName="data.cx", dName="data.dx") "Longitudinal dynamics, eq. (2)"
    annotation (Placement(transformation(extent={{20,30},{60,70}})));
  OmniWheels.Tires.BaseClasses.FirstOrderDeflection deflectionY(
    c=data.cy, d=data.dy, cName="data.cy", dName="data.dy") "Lateral dynamics, eq. (2)"
    annotation (Placement(transformation(extent={{20,-30},{60,10}})));

equation
  sx = -vSx/vRef;
  sy = -vSy/vRef;
  curveX.Fz = fz;
  curveY.Fz = fz;
  deflectionX.vSlip = vSx;
  deflectionY.vSlip = vSy;
  fx = deflectionX.F;
  fy = deflectionY.F;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,92},{90,78}}, textColor={64,64,64}, textString="slips sx, sy; curves at the load fz; dynamics of eq. (2) (equations)")}),
    Documentation(info="<html>
<p>
A Rill tire up to the combination of its two directions. On top of
<a href=\"modelica://OmniWheels.Tires.BaseClasses.PartialContactTire\">PartialContactTire</a>
(contact, rolling radius, slip velocities) it computes:
</p>
<ul>
<li>the slips of eq. (5), <code>sx = -vSx/(rD*|omega| + vNum)</code>,
<code>sy = -vSy/(rD*|omega| + vNum)</code>;</li>
<li>the curve parameters of both directions at the load
(<a href=\"modelica://OmniWheels.Tires.BaseClasses.LoadDependentCurve\">LoadDependentCurve</a>);</li>
<li>the first-order dynamics of eq. (2) per direction
(<a href=\"modelica://OmniWheels.Tires.BaseClasses.FirstOrderDeflection\">FirstOrderDeflection</a>),
whose forces are <code>fx</code>, <code>fy</code>.</li>
</ul>
<p>
An extending class sets <code>deflectionX.k</code> and <code>deflectionY.k</code>,
the secants of the steady-state forces against the slip velocities, i.e. it
decides how the two curves are combined
(<a href=\"modelica://OmniWheels.Tires.TMeasyTire\">TMeasyTire</a> does it the
TMeasy way).
</p>
</html>"));
end PartialRillTire;
