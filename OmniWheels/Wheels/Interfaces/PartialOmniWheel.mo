within OmniWheels.Wheels.Interfaces;
partial model PartialOmniWheel
  "Omni/Mecanum wheel: a wheel whose rollers let it roll freely across the roller axis"
  extends OmniWheels.Wheels.Interfaces.PartialWheel;

  parameter Units.Angle rollerAngle = 0.78539816339744830962
    "Angle delta of the roller axis at the contact from We_x, about We_z: 45 deg Mecanum, -45 deg mirrored, 0 omni (|delta| < 90 deg)"
    annotation (Dialog(group="Geometry"));
  parameter Integer nRollers(min=3) = 8
    "Number of rollers on the rim (>= 3); the IndividualRollerWheel builds this many, the SingleRollerWheel is the limit of many rollers and does not use it"
    annotation (Dialog(group="Geometry"));

  parameter Units.TranslationalSpringConstant cz = 2e5
    "Vertical stiffness of the contact with the ground (of each roller in contact) (>= 0)"
    annotation (Dialog(group="Contact"));
  parameter Units.TranslationalDampingConstant dz = 500
    "Vertical damping of the contact with the ground (of each roller in contact) (>= 0)"
    annotation (Dialog(group="Contact"));

  Real We_fw[3](each final unit="1")
    "Roller axis at the contact, We_fw = Rot(rollerAngle)*We_x (eq. 4): the only direction of force";
  Real We_r[3](each final unit="1")
    "Free-rolling direction in the ground plane, perpendicular to We_fw (We_z x We_fw)";
  Units.Force fFw "Ground force on the wheel along We_fw";
  Units.Force fR "Ground force on the wheel along We_r";

equation
  assert(rollerAngle > -1.5707963267948966 and rollerAngle < 1.5707963267948966,
    "rollerAngle = " + String(rollerAngle)
    + " rad is invalid: it must lie in (-90 deg, 90 deg), i.e. (-pi/2, pi/2) rad");
  assert(cz >= 0, "cz = " + String(cz) + " N/m is invalid: the vertical contact stiffness must be >= 0");
  assert(dz >= 0, "dz = " + String(dz) + " N.s/m is invalid: the vertical contact damping must be >= 0");
  We_fw = cos(rollerAngle)*We_x + sin(rollerAngle)*We_y;
  We_r = {-We_fw[2], We_fw[1], 0};
  fFw = fGround*We_fw;
  fR = fGround*We_r;

  annotation (Documentation(info="<html>
<p>
The interface the two omnidirectional wheels share, so that a platform can
swap one for the other with a single <code>redeclare</code>
(paper, section 2.3; eqs. 4 and 7):
</p>
<ul>
<li><code>We_fw = cos(rollerAngle)*We_x + sin(rollerAngle)*We_y</code> is the
direction of the roller axis at the contact, the direction in which a roller
transmits force;</li>
<li><code>We_r = We_z x We_fw</code> is the free-rolling direction.</li>
</ul>
<p>
<code>rollerAngle</code> is the angle delta of the paper, about the ground normal:
45&deg; for a Mecanum wheel, -45&deg; for its mirrored twin (eq. 7), 0 for an
omni-wheel. <code>fFw</code> and <code>fR</code> are the ground force
components along these two directions (diagnostics).
</p>
<p>
<code>nRollers</code> is here, in the interface both wheels share, so that a
platform can pass its roller count to whichever wheel it is given: the
<a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>
builds that many rollers; the
<a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a>
is the continuous limit of many rollers and ignores it. For the same reason
the vertical contact, <code>cz</code> and <code>dz</code>, is set here: both wheels
pass it to their tire data (the single tire's, or every roller's), so that a
platform gives its wheels the contact of, say, a stiff polyurethane tread
whatever wheel type it is given. The defaults are those of the tire data
(2e5 N/m, 500 N.s/m).
</p>
</html>"));
end PartialOmniWheel;
