within OmniWheels.Wheels;
model MasslessRollerWheel
  "Omni/Mecanum wheel of nRollers rollers without spin inertia on a driven hub, each with its own contact; one axial tire deflection passed on from roller to roller"
  extends OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel;

  OmniWheels.Tires.BaseClasses.DirectionalTireForce axial(
    FzNom=rollerData.FzNom,
    atNom(dF0=rollerData.xNom.dF0, sM=rollerData.xNom.sM, FM=rollerData.xNom.FM,
      sS=rollerData.xNom.sS, FS=rollerData.xNom.FS),
    atTwiceNom(dF0=rollerData.x2Nom.dF0, sM=rollerData.x2Nom.sM, FM=rollerData.x2Nom.FM,
      sS=rollerData.x2Nom.sS, FS=rollerData.x2Nom.FS),
    c=rollerData.cx, d=rollerData.dx, vNum=rollerData.vNum,
    eNominal=1e-3,
    name="rollerData.x", cName="rollerData.cx", dName="rollerData.dx")
    "Force along the axis of the roller in contact (tire friction; x tables): its deflection is the tread's at the contact"
    annotation (Placement(transformation(extent={{-70,10},{-30,50}})));

  Units.Velocity vRolling[nRollers] "Speed at which roller i rolls over the ground, vS*xr (its spin times rRoll)";

equation
  for i in 1:nRollers loop
    // No spin inertia: the roller rolls without slip, and its rolling-direction
    // force only balances the bearing friction and the rolling resistance.
    vRolling[i] = vS[i, :]*xr[i, :];
    w[i] = vRolling[i]/rRoll[i];
    fRolling[i] = -contact[i].share*(rollerFriction*w[i]/rRoll[i]
      + rollingResistance*fz[i]*vRolling[i]/(noEvent(abs(vRolling[i])) + rollerData.vNum));
    fAxial[i] = contact[i].share*axial.F;
  end for;
  // The axial tire acts at the contact: the roller that holds it gives its load and slip.
  axial.Fz = sum(fz);
  axial.vSlip = sum(contact[j].share*vSy[j] for j in 1:nRollers);
  axial.vRoll = sum(contact[j].share*vRoll[j] for j in 1:nRollers);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,-4},{90,-18}}, textColor={64,64,64}, textString="rollers: rolling without slip; axial tire at the contact")}),
    Documentation(info="<html>
<p>
The individual-roller wheel of
<a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>
with two simplifications that leave a platform's motion as it is and remove the
fastest dynamics of that wheel:
</p>
<ul>
<li><strong>No roller inertia.</strong> A roller rolls over the ground without slip:
its spin is the rolling speed of its contact over it, <code>w = vS*xr/rRoll</code>,
and its rolling-direction force only balances what resists the spin, the
bearing friction and the rolling resistance:
<pre>
  fRolling = -(rollerFriction*w/rRoll + rollingResistance*fz*sign(vS*xr))     (sign regularised with vNum)
</pre>
A roller of the default 1.5e-5 kg.m2 on its 25 mm radius acts like 0.024 kg at its
contact, against a vehicle of tens to hundreds of kilograms; its spin settles on the
rolling speed within about 0.1 ms
(eigenvalues -8e3 to -5e4 1/s on the forklift), so the roller's spin is a
singular perturbation, and this is its limit.</li>
<li><strong>One axial tire deflection per wheel.</strong> The tire force along
the roller axis (TMeasy curve at the load, slip of eq. 5, dynamics of eq. 2, the
x tables and <code>cx</code>, <code>dx</code> of <code>rollerData</code>) has the
deflection of the tread at the contact as its state: at a hand-over the entering
roller takes the load, the slip and the deflection over from the leaving one,
with <code>contact[i].share</code>, rather than starting undeflected. Its nominal
value, 1 mm (<code>axial.eNominal</code>), scales the solver's absolute tolerance:
the deflection of a hard tread is tens of micrometres, and with the default nominal
of 1 m a relative tolerance of 1e-6 would hold its force only to about
<code>1e-6*cx*1 m</code> = 10 N; with 1 mm, to 0.01 N (1e-4 N at the examples'
1e-8). The roller
axis seen from above is the same at both ends of a sector (its angle
<code>atan(tan(rollerAngle)/cos(beta))</code> is even in <code>beta</code>), so the
force keeps its direction across the hand-over; the load keeps its geometric
ripple.</li>
</ul>
<p>
Geometry, profile, contact (one state event per hand-over) and slip are those of
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel\">PartialIndividualRollerWheel</a>;
the y tables, <code>cy</code> and <code>dy</code> of <code>rollerData</code> are
not used. Out of contact a massless roller has no spin of its own: <code>w</code>
there is the rolling speed it would have on the ground.
</p>

<h4>What it keeps and what it drops</h4>
<p>
It keeps the load ripple of the hand-overs, the per-roller contact geometry and
the finite-roller effect on Mecanum kinematics (<code>k(n)</code>); on the forklift's
zigzag its trajectory is that of the IndividualRollerWheel to a few tenths of a
per cent of the path (tests/test_platforms.py). It drops the spin-up of each
roller at touch-down, rollers coasting in the air and the force drop of each
hand-over (about 3% of the revolution-averaged force in the IndividualRollerWheel,
an artefact of a contact that jumps to an undeflected roller). With two states per
wheel (hub angle and axial deflection) instead of <code>3*nRollers + 1</code>, and
without the stiff roller spins, whose resolution limits the IndividualRollerWheel's
steps, a platform on these wheels runs several times faster (README, Performance).
</p>

<h4>When to choose it</h4>
<p>
For platforms on individual rollers: the bumpiness of the roller hand-overs, the
per-roller loads and the finite-roller kinematics at a fraction of the cost of the
IndividualRollerWheel. Choose the IndividualRollerWheel when the rollers'
own dynamics matter, the
<a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a>
when the rollers do not.
</p>
</html>"));
end MasslessRollerWheel;
