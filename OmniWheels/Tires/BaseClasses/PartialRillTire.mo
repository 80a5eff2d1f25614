within OmniWheels.Tires.BaseClasses;
partial model PartialRillTire
  "Rill tire without the combination of the directions: contact, rolling radius, slip, curves, dynamics"
  extends OmniWheels.Tires.Interfaces.PartialTire;

  Units.Length p "Penetration of the unloaded tire into the ground (= data.R0 - h)";
  Units.Velocity vRoll "Rolling speed rD*|omega|";
  Units.Velocity vRef "Reference speed of the slip, vRoll + data.vNum (eq. 5)";
  Units.Velocity vSx "Longitudinal slip velocity of the contact point (= vx - rD*omega)";
  Units.Velocity vSy "Lateral slip velocity of the contact point (= vy)";
  Units.SlipRatio sx "Longitudinal slip, -vSx/vRef (> 0 when driving)";
  Units.SlipRatio sy "Lateral slip, -vSy/vRef";

  OmniWheels.Tires.BaseClasses.VerticalContact contact(
    c=data.cz, d=data.dz, name="data.cz/data.dz") "Normal force from penetration";
  OmniWheels.Tires.BaseClasses.LoadDependentCurve curveX(
    FzNom=data.FzNom, atNom=data.xNom, atTwiceNom=data.x2Nom, name="data.x")
    "Longitudinal curve at the load";
  OmniWheels.Tires.BaseClasses.LoadDependentCurve curveY(
    FzNom=data.FzNom, atNom=data.yNom, atTwiceNom=data.y2Nom, name="data.y")
    "Lateral curve at the load";
  OmniWheels.Tires.BaseClasses.FirstOrderDeflection deflectionX(
    c=data.cx, d=data.dx, name="data.cx/data.dx") "Longitudinal dynamics, eq. (2)";
  OmniWheels.Tires.BaseClasses.FirstOrderDeflection deflectionY(
    c=data.cy, d=data.dy, name="data.cy/data.dy") "Lateral dynamics, eq. (2)";

equation
  assert(data.R0 > 0, "data.R0 = " + String(data.R0)
    + " m is invalid: the unloaded radius R0 must be > 0");
  assert(data.vNum > 0, "data.vNum = " + String(data.vNum)
    + " m/s is invalid: the slip regularisation v_num must be > 0");

  // Vertical contact with flat ground; the ground is at height 0 of the W axes.
  p = data.R0 - h;
  contact.p = p;
  contact.pDot = -vz;
  fz = contact.Fz;

  // Rill's dynamic rolling radius: 2/3 of the unloaded plus 1/3 of the static
  // loaded radius, rD = R0 - p/3 (the tread is not compressed by lifting off).
  rD = data.R0 - noEvent(max(p, 0))/3;
  vRoll = rD*noEvent(abs(omega));
  vRef = vRoll + data.vNum;
  vSx = vx - rD*omega;
  vSy = vy;
  sx = -vSx/vRef;
  sy = -vSy/vRef;

  curveX.Fz = fz;
  curveY.Fz = fz;
  deflectionX.vSlip = vSx;
  deflectionY.vSlip = vSy;
  fx = deflectionX.F;
  fy = deflectionY.F;

  annotation (Documentation(info="<html>
<p>
The parts of a Rill tire that do not depend on how the two directions are
combined. From the inputs of
<a href=\"modelica://OmniWheels.Tires.Interfaces.PartialTire\">PartialTire</a>
it computes:
</p>
<ul>
<li>the normal force from the penetration <code>p = R0 - h</code>
(<a href=\"modelica://OmniWheels.Tires.BaseClasses.VerticalContact\">VerticalContact</a>,
rate <code>-vz</code>);</li>
<li>the dynamic rolling radius <code>rD = R0 - max(p, 0)/3</code>
(Rill: 2/3 unloaded plus 1/3 static loaded radius);</li>
<li>the slip velocities of the contact point, <code>vSx = vx - rD*omega</code>,
<code>vSy = vy</code>, and the slips of eq. (5),
<code>sx = -vSx/(rD*|omega| + vNum)</code>, <code>sy = -vSy/(rD*|omega| + vNum)</code>;</li>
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
TMeasy way). It also asserts <code>R0 &gt; 0</code> and <code>vNum &gt; 0</code>.
</p>
</html>"));
end PartialRillTire;
