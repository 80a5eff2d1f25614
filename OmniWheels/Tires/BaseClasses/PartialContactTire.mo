within OmniWheels.Tires.BaseClasses;
partial model PartialContactTire
  "Tire with vertical contact, rolling radius and contact-point slip velocities; no force law yet"
  extends OmniWheels.Tires.Interfaces.PartialTire;

  Units.Length p "Penetration of the unloaded tire into the ground (= data.R0 - h)";
  Units.Velocity vRoll "Rolling speed rD*|omega|";
  Units.Velocity vRef "Reference speed of the slip, vRoll + data.vNum (eq. 5)";
  Units.Velocity vSx "Longitudinal slip velocity of the contact point (= vx - rD*omega)";
  Units.Velocity vSy "Lateral slip velocity of the contact point (= vy)";

  OmniWheels.Tires.BaseClasses.VerticalContact contact(
    c=data.cz, d=data.dz, cName="data.cz", dName="data.dz") "Normal force from penetration"
    annotation (Placement(transformation(extent={{-20,-90},{20,-50}})));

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

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,-92},{90,-100}}, textColor={64,64,64}, textString="contact: p = R0 - h, rD = R0 - p/3, slip velocities (equations)")}),
    Documentation(info="<html>
<p>
What every Rill-type tire of this library shares, before a force law is
chosen. From the inputs of
<a href=\"modelica://OmniWheels.Tires.Interfaces.PartialTire\">PartialTire</a>:
</p>
<ul>
<li>the normal force <code>fz</code> from the penetration <code>p = R0 - h</code>
(<a href=\"modelica://OmniWheels.Tires.BaseClasses.VerticalContact\">VerticalContact</a>,
rate <code>-vz</code>): it never pulls and is zero at lift-off;</li>
<li>the dynamic rolling radius <code>rD = R0 - max(p, 0)/3</code>
(Rill: 2/3 unloaded plus 1/3 static loaded radius);</li>
<li>the rolling speed <code>vRoll = rD*|omega|</code>, the reference speed of
eq. (5) <code>vRef = vRoll + vNum</code>, and the slip velocities of the contact
point <code>vSx = vx - rD*omega</code>, <code>vSy = vy</code>.</li>
</ul>
<p>
An extending class computes <code>fx</code> and <code>fy</code>:
<a href=\"modelica://OmniWheels.Tires.BaseClasses.PartialRillTire\">PartialRillTire</a>
with curves and dynamics in both directions, or a tire whose force acts only
along one axis in the ground plane (the single-roller omni/Mecanum wheel of
section 2.3.2): it projects <code>(vSx, vSy)</code> on the roller axis
(eq. 6), feeds
<a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a>
with that slip velocity, <code>vRoll</code> and <code>fz</code>, and returns its
force along the axis. It asserts <code>R0 &gt; 0</code> and
<code>vNum &gt; 0</code>.
</p>
</html>"));
end PartialContactTire;
