within OmniWheels.Wheels;
model IndividualRollerWheel
  "Omni/Mecanum wheel of nRollers freely spinning rollers on a driven hub, each with its own contact, spin inertia and tire forces (paper, section 2.3.1)"
  extends OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel(
    w(each start=0, each fixed=true));

  parameter Units.Inertia rollerInertia = 1.5e-5
    "Moment of inertia of one roller about its own axis (> 0)"
    annotation (Dialog(group="Rollers"));

  OmniWheels.Tires.BaseClasses.DirectionalTireForce axial[nRollers](
    each FzNom=rollerData.FzNom,
    each atNom(dF0=rollerData.xNom.dF0, sM=rollerData.xNom.sM, FM=rollerData.xNom.FM,
      sS=rollerData.xNom.sS, FS=rollerData.xNom.FS),
    each atTwiceNom(dF0=rollerData.x2Nom.dF0, sM=rollerData.x2Nom.sM, FM=rollerData.x2Nom.FM,
      sS=rollerData.x2Nom.sS, FS=rollerData.x2Nom.FS),
    each c=rollerData.cx, each d=rollerData.dx, each vNum=rollerData.vNum,
    each name="rollerData.x", each cName="rollerData.cx", each dName="rollerData.dx")
    "Force of each roller along its axis (tire friction; x tables)"
    annotation (Placement(transformation(extent={{-70,10},{-30,50}})));
  OmniWheels.Tires.BaseClasses.DirectionalTireForce rolling[nRollers](
    each FzNom=rollerData.FzNom,
    each atNom(dF0=rollerData.yNom.dF0, sM=rollerData.yNom.sM, FM=rollerData.yNom.FM,
      sS=rollerData.yNom.sS, FS=rollerData.yNom.FS),
    each atTwiceNom(dF0=rollerData.y2Nom.dF0, sM=rollerData.y2Nom.sM, FM=rollerData.y2Nom.FM,
      sS=rollerData.y2Nom.sS, FS=rollerData.y2Nom.FS),
    each c=rollerData.cy, each d=rollerData.dy, each vNum=rollerData.vNum,
    each name="rollerData.y", each cName="rollerData.cy", each dName="rollerData.dy")
    "Force of each roller along its rolling direction (resisted by its spin dynamics only; y tables)"
    annotation (Placement(transformation(extent={{30,10},{70,50}})));

protected
  final parameter Units.Inertia rollerInertiaSafe = if rollerInertia > 0 then rollerInertia else 1
    "rollerInertia where it is valid: an invalid value is then reported by its assert, not by a singular system";

equation
  assert(rollerInertia > 0, "rollerInertia = " + String(rollerInertia)
    + " kg.m2 is invalid: the roller inertia must be > 0");

  for i in 1:nRollers loop
    axial[i].Fz = fz[i];
    axial[i].vSlip = vSy[i];
    axial[i].vRoll = vRoll[i];
    rolling[i].Fz = fz[i];
    rolling[i].vSlip = vSx[i];
    rolling[i].vRoll = vRoll[i];
    fAxial[i] = axial[i].F;
    fRolling[i] = rolling[i].F;

    // Roller spin: bearing friction and rolling resistance resist it.
    rollerInertiaSafe*der(w[i]) = tauRoller[i] - rollerFriction*w[i]
      - rollingResistance*fz[i]*rRoll[i]*(rRoll[i]*w[i])/(noEvent(abs(rRoll[i]*w[i])) + rollerData.vNum);
  end for;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,-4},{90,-18}}, textColor={64,64,64}, textString="per roller: tire forces along its axis and its rolling direction, spin dynamics")}),
    Documentation(info="<html>
<p>
The omnidirectional wheel built as the paper builds it in section 2.3.1:
<code>nRollers</code> rollers, each a small tire that spins freely about its own
axis, mounted on the spokes of eq. (3) around a hub that is driven through the
axle flange. Each roller has its own spin state, inertia, bearing friction and
rolling resistance, its own contact with the ground and its own tire forces.
It shows what the
<a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a>
smooths away: the load and force ripple (&quot;bumpiness&quot;) as the rollers hand
over the contact, the roller dynamics, and the finite-roller-count effect on the
kinematics of a Mecanum wheel. It has the same connectors and the same
parameters <code>R</code>, <code>J</code>, <code>dBearing</code>,
<code>rollerAngle</code> as the SingleRollerWheel, so a platform swaps the two
with one <code>redeclare</code>. Geometry, profile, contact and slip are those of
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel\">PartialIndividualRollerWheel</a>;
this class adds the rollers' friction forces and spins.
</p>

<h4>Forces</h4>
<p>
Per roller, two
<a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a>
components (TMeasy curve at the load, slip of eq. 5, dynamics of eq. 2) give
</p>
<ul>
<li><code>axial[i]</code>: the force along the roller axis <code>yr</code>, from
the slip velocity <code>vSy</code> &mdash; tire friction, with the x tables and
<code>cx</code>, <code>dx</code> of <code>rollerData</code>, the tables the
SingleRollerWheel uses along <code>We_fw</code>;</li>
<li><code>rolling[i]</code>: the force along the rolling direction
<code>xr</code>, from <code>vSx = vS*xr - rRoll*w</code>, with the y tables and
<code>cy</code>, <code>dy</code>. The roller turns freely, so this force is only
what its spin dynamics resist.</li>
</ul>
<p>
The two directions are not combined into one generalised slip (the rolling force
is small); a roller outside its sector has no load and no force.
</p>

<h4>Roller spin</h4>
<pre>
  rollerInertia*der(w) = -rRoll*rolling.F - rollerFriction*w
                         - rollingResistance*fz*rRoll*sign(w)      (sign regularised with vNum)
</pre>

<h4>Hand-over transient</h4>
<p>
The entering roller's tire starts undeflected (its deflection states relaxed
while it was out of contact), so at every hand-over the friction force drops and
builds up again with the first-order dynamics of eq. (2), within a fraction of a
millisecond for the default stiff roller tread (<code>rollerData.cx = cy =
1e7</code> N/m); its spin, which decayed freely while it was in the air, is
brought to the rolling speed within about 0.1 ms. This costs about 3% of the
revolution-averaged force against the
<a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a>.
A softer tread (the car-tire 1e5 N/m) makes the build-up longer than a roller
pitch (24% of the steady force measured with n = 8 at 10 rad/s).
</p>

<h4>When to choose it</h4>
<p>
Choose this wheel when the rollers' own dynamics matter: roller inertia, the
spin-up of a roller at touch-down, free rollers coasting in the air, the force
transient of each hand-over. For a platform, where the rollers' inertia is tiny
against the vehicle's (a roller of 1.5e-5 kg.m2 on a 25 mm radius acts like
0.024 kg at its contact), the
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>
gives the same trajectory several times faster; the
<a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a>
is the choice for control design, trajectory planning and real time. The cost:
three states per roller (spin and two tire deflections) instead of one tire,
stiff roller dynamics, and a state event at every hand-over
(<code>n*omega/(2*pi)</code> per second per wheel). The spin of the roller in
contact follows its rolling speed, which carries every vibration of the carrier
amplified by <code>R/rRoll</code>; resolving it limits the solver's steps
(README, Performance).
</p>

<h4>Parameters</h4>
<p>
Those of
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel\">PartialIndividualRollerWheel</a>,
and <code>rollerInertia</code>, the moment of inertia of one roller about its
axis (&gt; 0). With a car tire's 1e5 N/m in <code>rollerData</code> (relaxation
length about 0.2 m) the force of each roller would not build up during its
contact.
</p>
</html>"));
end IndividualRollerWheel;
