within OmniWheels.Wheels.BaseClasses;
model RollerAxisTire
  "Tire of the single-roller wheel: Rill force only along the roller axis, from the slip along it (eqs. 5, 6)"
  extends OmniWheels.Tires.BaseClasses.PartialContactTire;

  parameter Units.Angle rollerAngle = 0.78539816339744830962
    "Angle delta of the roller axis from We_x, about We_z"
    annotation (Dialog(group="Geometry"));

  Units.Velocity vSfw "Slip velocity of the contact point along the roller axis We_fw (eq. 6)";

  // The tables are passed field by field: Rumoca loses changes to a record
  // passed on whole (UsersGuide.ToolNeutralModelica).
  OmniWheels.Tires.BaseClasses.DirectionalTireForce force(
    FzNom=data.FzNom,
    atNom(dF0=data.xNom.dF0, sM=data.xNom.sM, FM=data.xNom.FM, sS=data.xNom.sS, FS=data.xNom.FS),
    atTwiceNom(dF0=data.x2Nom.dF0, sM=data.x2Nom.sM, FM=data.x2Nom.FM, sS=data.x2Nom.sS, FS=data.x2Nom.FS),
    c=data.cx, d=data.dx, vNum=data.vNum, name="data.x", cName="data.cx", dName="data.dx")
    "Force along the roller axis"
    annotation (Placement(transformation(extent={{-20,-10},{20,30}})));

equation
  vSfw = cos(rollerAngle)*vSx + sin(rollerAngle)*vSy;
  force.Fz = fz;
  force.vSlip = vSfw;
  force.vRoll = vRoll;
  fx = force.F*cos(rollerAngle);
  fy = force.F*sin(rollerAngle);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,60},{90,44}}, textColor={64,64,64}, textString="slip along We_fw (eq. 6); force along We_fw only (equations)")}),
    Documentation(info="<html>
<p>
The tire of the single-roller wheel (paper, section 2.3.2). On top of
<a href=\"modelica://OmniWheels.Tires.BaseClasses.PartialContactTire\">PartialContactTire</a>
(vertical contact, rolling radius <code>rD</code>, slip velocities of the
contact point <code>vSx = vx - rD*omega</code>, <code>vSy = vy</code>):
</p>
<ul>
<li>the slip velocity is projected on the roller axis,
<code>vSfw = cos(delta)*vSx + sin(delta)*vSy</code> (eq. 6);</li>
<li><a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a>
turns it into the force along the axis with the slip of eq. (5),
<code>s = -vSfw/(rD*|omega| + vNum)</code>, the longitudinal load tables and the
first-order dynamics of eq. (2) (<code>data.cx</code>, <code>data.dx</code>);</li>
<li>the force acts along <code>We_fw</code> only:
<code>fx = F*cos(delta)</code>, <code>fy = F*sin(delta)</code>; nothing acts along
the free-rolling direction.</li>
</ul>
</html>"));
end RollerAxisTire;
