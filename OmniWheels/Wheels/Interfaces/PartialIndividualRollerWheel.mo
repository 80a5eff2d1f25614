within OmniWheels.Wheels.Interfaces;
partial model PartialIndividualRollerWheel
  "Omni/Mecanum wheel of nRollers rollers on a driven hub, each with its own contact: geometry, normal forces and slip; an extending class adds the rollers' friction forces"
  extends OmniWheels.Wheels.Interfaces.PartialOmniWheel;
  extends OmniWheels.Icons.IndividualRollerWheel;

  parameter Units.Length R0 = 0.75*R
    "Spoke length: distance from the wheel centre to each roller axis (0 < R0 < R); roller radius at its middle R - R0"
    annotation (Dialog(group="Geometry"));
  parameter Units.Radius profileRadius = 0.95*R
    "Radius of each roller's outer profile in the wheel plane, an arc centred on its spoke (R - R0 <= profileRadius <= R; R: perfectly round rim)"
    annotation (Dialog(group="Geometry"));
  parameter Units.RotationalDampingConstant rollerFriction = 1e-5
    "Viscous friction of one roller's bearing, about its axis (>= 0)"
    annotation (Dialog(group="Rollers"));
  parameter Units.FrictionCoefficient rollingResistance = 0.005
    "Rolling resistance coefficient of a roller: resisting torque = rollingResistance*load*roller radius (>= 0)"
    annotation (Dialog(group="Rollers"));
  parameter OmniWheels.Tires.Records.TireData rollerData(R0=R, cx=1e7, cy=1e7, cz=cz, dz=dz)
    "Tire data of the rollers' contact: x tables, cx, dx along the roller axis (as in SingleRollerWheel), y tables, cy, dy along the roller's rolling direction; cz, dz from the wheel's cz, dz (R0 unused)"
    annotation (Dialog(group="Roller contact"));

  final parameter Units.Radius rRoller = R - R0 "Radius of a roller at its middle (R - R0)";
  final parameter Units.Length eProfile = R - profileRadius
    "Distance from the wheel centre to the centre of each roller's profile arc";
  final parameter Real cosHalfPitch(unit="1") = cos(OmniWheels.Constants.pi/nRollers)
    "cos(pi/nRollers): the value of cos(beta) at the ends of a roller's sector";
  final parameter Units.Length rippleHeight = (R - profileRadius)*(1 - cos(OmniWheels.Constants.pi/nRollers))
    "Drop of the rolling radius from the middle to the end of a roller, DeltaR = (R - profileRadius)*(1 - cos(pi/n))";
  final parameter Units.Radius rollerEndRadius = rRoller - profileRadius*(1 - cos(OmniWheels.Constants.pi/nRollers))
    "Radius of a roller at its ends (beta = +-pi/n), must be > 0";

  Units.AngularVelocity w[nRollers] "Spin of each roller about its own axis a_i, relative to the hub";
  final parameter Units.Angle spokeOffset[nRollers] = {2*OmniWheels.Constants.pi*i/nRollers for i in 1:nRollers}
    "Angle of spoke i from the hub angle, 2*pi*i/n";
  Units.Angle alpha[nRollers] "Angle of spoke i, alpha_i = phi + 2*pi*i/n (pi: pointing down)";
  Real sinAlpha[nRollers](each final unit="1") "sin(alpha_i)";
  Real cosAlpha[nRollers](each final unit="1") "cos(alpha_i)";
  Real u[nRollers, 3](each final unit="1") "Unit vector of spoke i, sin(alpha_i)*Ce_x + cos(alpha_i)*Ce_z (eq. 3)";
  Real t[nRollers, 3](each final unit="1") "Rim tangent at spoke i, -cos(alpha_i)*Ce_x + sin(alpha_i)*Ce_z (= Ce_x at the bottom)";
  Real a[nRollers, 3](each final unit="1") "Axis of roller i, cos(rollerAngle)*t_i + sin(rollerAngle)*Ce_y";
  Real cosBeta[nRollers](each final unit="1")
    "cos of the angle beta_i between spoke i and the downward direction in the wheel plane";
  Units.Length p[nRollers] "Penetration of roller i's profile into the ground (> 0 when it reaches below)";
  Units.Velocity pDot[nRollers] "Penetration rate of roller i";
  Units.Force fz[nRollers] "Normal force of the ground on roller i (>= 0; 0 outside its sector)";
  Real q[nRollers, 3](each final unit="m") "Contact point of roller i relative to the wheel centre, world axes";
  Real yr[nRollers, 3](each final unit="1")
    "Roller axis projected on the ground, normalised: the direction of the roller's axial force";
  Real xr[nRollers, 3](each final unit="1") "Rolling direction of roller i on the ground, yr_i x nG_i";
  Units.Position zG[nRollers] "Height (world z) of the ground below roller i's contact";
  Real nG[nRollers, 3](each final unit="1") "Unit normal of the ground at roller i's contact, world axes";
  Real gG[nRollers](each unit="1") "Slope dz/ds of the ground at roller i's contact, along the ground's heading";
  Real vS[nRollers, 3](each final unit="m/s")
    "Velocity of the hub's material point at roller i's contact (the roller's spin not included)";
  Units.Velocity vSy[nRollers] "Slip velocity along the roller axis (yr_i)";
  Units.Velocity vSx[nRollers] "Slip velocity along the roller's rolling direction (xr_i), its spin included";
  Units.Radius rHub[nRollers] "Lever of the contact below the wheel centre (hub rolling radius at roller i)";
  Units.Radius rRoll[nRollers]
    "Dynamic radius of roller i at its contact, rRoller - profileRadius*(1 - cos(beta_i)) - p_i/3 (beta_i clipped to the sector)";
  Units.Velocity vRoll[nRollers] "Rolling speed of the contact over roller i: max(rHub*|omega|, rRoll*|w|)";
  Units.Force fAxial[nRollers] "Friction force of the ground on roller i along its axis yr_i (set by an extending class)";
  Units.Force fRolling[nRollers]
    "Friction force of the ground on roller i along its rolling direction xr_i (set by an extending class)";
  Real fT[nRollers, 3](each final unit="N") "Friction force of the ground on roller i (in the ground plane)";
  Real f[nRollers, 3](each final unit="N") "Ground force on roller i, fT + fz*nG_i";
  Units.Torque tauRoller[nRollers] "Torque of the friction force about roller i's axis";

  OmniWheels.Wheels.BaseClasses.RollerContact contact[nRollers](each cz=cz, each dz=dz, each R=R)
    "Normal force of each roller"
    annotation (Placement(transformation(extent={{-20,-70},{20,-30}})));

protected
  constant Real aTiny(unit="1") = 1e-9
    "Added in quadrature when normalising the ground projection of a roller axis: it vanishes for a roller at the top of an omni-wheel, where the roller has no contact anyway";
  Real nPerp(unit="1") "Length of the ground normal We_z projected on the wheel plane (1 for a level carrier)";
  Real dDown[3](each final unit="1") "Downward direction in the wheel plane, from We_z (unit vector)";
  Real nPerpG[nRollers](each unit="1") "Length of roller i's ground normal nG_i projected on the wheel plane";
  Real dDownG[nRollers, 3](each final unit="1")
    "Direction towards roller i's ground in the wheel plane, from its normal nG_i (unit vector)";
  Real rG[nRollers, 3](each final unit="m")
    "Where roller i asks the ground: its profile's lowest point for the normal We_z, relative to the wheel centre";
  Units.Length dG[nRollers] "Height of roller i's profile centre above the ground's tangent plane at its contact";

equation
  assert(nRollers >= 3, "nRollers = " + String(nRollers)
    + " is invalid: an individual-roller wheel needs nRollers >= 3");
  assert(R0 > 0, "R0 = " + String(R0) + " m is invalid: the roller radius R - R0 = " + String(R - R0)
    + " m must be < the wheel radius R = " + String(R) + " m, i.e. R0 > 0");
  assert(R0 < R, "R0 = " + String(R0) + " m is invalid: the roller radius R - R0 must be > 0, i.e. R0 < R = "
    + String(R) + " m");
  assert(profileRadius >= R - R0 and profileRadius <= R, "profileRadius = " + String(profileRadius)
    + " m is invalid: it must lie in [R - R0, R] = [" + String(R - R0) + ", " + String(R) + "] m");
  assert(rRoller - profileRadius*(1 - cos(OmniWheels.Constants.pi/nRollers)) > 0, "R0 = " + String(R0)
    + " m is invalid with nRollers = " + String(nRollers) + " and profileRadius = " + String(profileRadius)
    + " m: the rollers would have no radius left at their ends; R - R0 must be > profileRadius*(1 - cos(pi/nRollers)) = "
    + String(profileRadius*(1 - cos(OmniWheels.Constants.pi/nRollers))) + " m");
  assert(rollerFriction >= 0, "rollerFriction = " + String(rollerFriction)
    + " N.m.s/rad is invalid: the roller bearing friction must be >= 0");
  assert(rollingResistance >= 0, "rollingResistance = " + String(rollingResistance)
    + " is invalid: the rolling resistance coefficient must be >= 0");

  nPerp = sqrt(1 - (Ce_y*We_z)^2);
  dDown = ((Ce_y*We_z)*Ce_y - We_z)/nPerp;

  for i in 1:nRollers loop
    // Geometry of roller i (eq. 3 with the hub angle; alpha = pi is the bottom).
    alpha[i] = phi + spokeOffset[i];
    // By angle addition from the hub angle: one sin/cos of phi per wheel, those
    // of the spokes' offsets are parameters (half the transcendental calls of a
    // right-hand side of the 4x6-roller forklift).
    sinAlpha[i] = sin(phi)*cos(spokeOffset[i]) + cos(phi)*sin(spokeOffset[i]);
    cosAlpha[i] = cos(phi)*cos(spokeOffset[i]) - sin(phi)*sin(spokeOffset[i]);
    for k in 1:3 loop
      u[i, k] = sinAlpha[i]*Ce_x[k] + cosAlpha[i]*Ce_z[k];
      t[i, k] = -cosAlpha[i]*Ce_x[k] + sinAlpha[i]*Ce_z[k];
      a[i, k] = cos(rollerAngle)*t[i, k] + sin(rollerAngle)*Ce_y[k];
    end for;
    cosBeta[i] = -(u[i, :]*We_z)/nPerp;

    // Roller i's own ground: asked where its profile would touch the ground
    // below the wheel centre, so that it meets a step or a bump before the hub does.
    for k in 1:3 loop
      rG[i, k] = eProfile*u[i, k] + profileRadius*dDown[k];
    end for;
    zG[i] = OmniWheels.Grounds.Functions.height(carrier.r_0[1] + rG[i, 1], carrier.r_0[2] + rG[i, 2], groundIncline, groundDirection,
      groundProfile, groundProfileHeight, groundProfileLength, groundProfilePosition,
      groundProfilePeriod, groundProfileWidth,
    groundProfileOffset);
    gG[i] = OmniWheels.Grounds.Functions.gradient(carrier.r_0[1] + rG[i, 1], carrier.r_0[2] + rG[i, 2], groundIncline, groundDirection,
      groundProfile, groundProfileHeight, groundProfileLength, groundProfilePosition,
      groundProfilePeriod, groundProfileWidth,
    groundProfileOffset);
    nG[i, :] = {-gG[i]*cos(groundDirection), -gG[i]*sin(groundDirection), 1}/sqrt(1 + gG[i]^2);
    nPerpG[i] = sqrt(1 - (Ce_y*nG[i, :])^2);
    for k in 1:3 loop
      dDownG[i, k] = ((Ce_y*nG[i, :])*Ce_y[k] - nG[i, k])/nPerpG[i];
    end for;
    dG[i] = (carrier.r_0[3] + rG[i, 3] - zG[i])*nG[i, 3] - profileRadius*(dDown*nG[i, :]);

    // Contact: the lowest point of the profile arc (radius profileRadius, centre
    // eProfile*u_i), inside roller i's sector |beta_i| < pi/n only. The sector
    // boundary (hand-over) and touch-down are one plain relation: state events.
    p[i] = profileRadius*nPerpG[i] - dG[i];
    pDot[i] = -(v*nG[i, :]) + eProfile*omega*(t[i, :]*nG[i, :]);
    contact[i].cosBeta = cosBeta[i];
    contact[i].cosBetaNext = cosBeta[if i < nRollers then i + 1 else 1];
    contact[i].cosBetaPrev = cosBeta[if i > 1 then i - 1 else nRollers];
    contact[i].p = p[i];
    contact[i].pDot = pDot[i];
    fz[i] = contact[i].fz;

    // Contact point, with Rill's dynamic radius (profileRadius - p/3) below the
    // profile centre, as the SingleRollerWheel's rD = R - p/3.
    for k in 1:3 loop
      q[i, k] = eProfile*u[i, k] + (profileRadius - noEvent(max(p[i], 0))/3)*dDownG[i, k];
    end for;
    yr[i, :] = (a[i, :] - (a[i, :]*nG[i, :])*nG[i, :])
      /sqrt((a[i, :] - (a[i, :]*nG[i, :])*nG[i, :])*(a[i, :] - (a[i, :]*nG[i, :])*nG[i, :]) + aTiny^2);
    xr[i, :] = cross(yr[i, :], nG[i, :]);
    rHub[i] = q[i, :]*dDownG[i, :];
    rRoll[i] = rRoller - profileRadius*(1 - noEvent(max(cosBeta[i], cosHalfPitch))) - noEvent(max(p[i], 0))/3;

    // Slip: the hub's material point at the contact (rotation about Ce_y),
    // plus the roller's spin about its axis, which moves the roller's lowest
    // point by -rRoll*w along its rolling direction xr only.
    vS[i, 1] = v[1] + omega*(Ce_y[2]*q[i, 3] - Ce_y[3]*q[i, 2]);
    vS[i, 2] = v[2] + omega*(Ce_y[3]*q[i, 1] - Ce_y[1]*q[i, 3]);
    vS[i, 3] = v[3] + omega*(Ce_y[1]*q[i, 2] - Ce_y[2]*q[i, 1]);
    vSy[i] = vS[i, :]*yr[i, :];
    vSx[i] = vS[i, :]*xr[i, :] - rRoll[i]*w[i];
    vRoll[i] = noEvent(max(rHub[i]*abs(omega), rRoll[i]*abs(w[i])));

    for k in 1:3 loop
      fT[i, k] = fAxial[i]*yr[i, k] + fRolling[i]*xr[i, k];
    end for;
    for k in 1:3 loop
      f[i, k] = fT[i, k] + fz[i]*nG[i, k];
    end for;
    // A roller is a body of revolution: only the friction force has a moment about its axis.
    tauRoller[i] = -rRoll[i]*fRolling[i];
  end for;

  fGround[1] = sum(f[j, 1] for j in 1:nRollers);
  fGround[2] = sum(f[j, 2] for j in 1:nRollers);
  fGround[3] = sum(f[j, 3] for j in 1:nRollers);
  tGround[1] = sum(q[j, 2]*f[j, 3] - q[j, 3]*f[j, 2] for j in 1:nRollers);
  tGround[2] = sum(q[j, 3]*f[j, 1] - q[j, 1]*f[j, 3] for j in 1:nRollers);
  tGround[3] = sum(q[j, 1]*f[j, 2] - q[j, 2]*f[j, 1] for j in 1:nRollers);

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-150,-130},{150,-160}}, textColor={0,0,0}, textString="n=%nRollers")}),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-90,96},{90,80}}, textColor={64,64,64}, textString="hub, W axes, carrier reactions: equations of PartialWheel"),
      Text(extent={{-90,72},{90,58}}, textColor={64,64,64}, textString="each an array of nRollers; geometry and slip: equations"),
      Text(extent={{-90,-76},{90,-90}}, textColor={64,64,64}, textString="ground force and moment: sums over the rollers")}),
    Documentation(info="<html>
<p>
What the two individual-roller wheels share, built as the paper builds its wheel in
section 2.3.1: <code>nRollers</code> rollers mounted on the spokes of eq. (3)
around a hub that is driven through the axle flange, each with its own contact
with the ground. This class has the geometry of every roller, its normal force,
its contact point and the slip velocities there, and sums the roller forces into
the wheel's ground force and moment. An extending class sets the friction forces
of each roller, <code>fAxial[i]</code> along its axis and <code>fRolling[i]</code>
along its rolling direction, and the roller spins <code>w[i]</code>:
</p>
<ul>
<li><a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>:
rollers with spin inertia (a state each) and a tire force of their own in both
directions;</li>
<li><a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>:
rollers without spin inertia, which roll without slip on the ground and pass one
axial tire deflection on from roller to roller.</li>
</ul>

<h4>Frames and signs</h4>
<p>
C axes (<code>Ce_x</code> forward, <code>Ce_y</code> the wheel axis, to the left,
<code>Ce_z</code> up) and the hub angle <code>phi</code> are those of
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialWheel\">PartialWheel</a>;
a positive <code>omega = der(phi)</code> rolls the wheel forward. Roller
<code>i</code> (i = 1..n) sits on spoke <code>i</code>, turned with the hub
(eq. 3 with the hub angle added):
</p>
<pre>
  alpha_i = phi + 2*pi*i/n                                  (alpha = pi: spoke points down)
  u_i = sin(alpha_i)*Ce_x + cos(alpha_i)*Ce_z               spoke direction, roller centre at R0*u_i
  t_i = -cos(alpha_i)*Ce_x + sin(alpha_i)*Ce_z              rim tangent (= Ce_x at the bottom)
  a_i = cos(rollerAngle)*t_i + sin(rollerAngle)*Ce_y        roller axis
</pre>
<p>
<code>beta_i</code> is the angle between spoke <code>i</code> and the downward
direction in the wheel plane (<code>cosBeta[i]</code>). At the bottom
(<code>beta = 0</code>) the roller axis is <code>We_fw</code> of eq. (4); away from
it the axis tilts in the rim's tangent plane, and seen from above its angle
from <code>We_x</code> is <code>atan(tan(rollerAngle)/cos(beta))</code>
(averaged over a roller pitch, <code>tan(rollerAngle)</code> grows by
<code>k(n) = (n/pi)*ln(tan(pi/4 + pi/(2*n)))</code>, 1.049, 1.027, 1.012 for
n = 6, 8, 12, so a pure strafe of an individual-roller Mecanum platform falls short
of eq. (8) by <code>1 - 1/k(n)</code>: 4.7%, 2.6%, 1.2%; an omni-wheel,
<code>rollerAngle = 0</code>, has no such effect).
On the ground, <code>yr[i]</code> is the roller axis projected on the ground
(normalised) and <code>xr[i] = yr[i] x We_z</code> the roller's rolling direction;
a positive roller spin <code>w[i]</code> (about <code>a_i</code>, relative to the
hub) rolls the roller along <code>+xr[i]</code>.
</p>

<h4>Roller profile and the ripple it leaves</h4>
<p>
In the wheel plane, each roller's outer profile is an arc of radius
<code>profileRadius</code> centred on its spoke at the distance
<code>R - profileRadius</code> from the wheel centre, so that it reaches the
nominal radius <code>R</code> in its middle. Roller <code>i</code> owns the
sector <code>|beta_i| &lt; pi/n</code> of the rim; there the distance from the
wheel centre to the lowest point of its profile, the effective rolling radius, is
</p>
<pre>
  R_eff(beta) = (R - profileRadius)*cos(beta) + profileRadius,      |beta| &lt;= pi/n
</pre>
<p>
<code>profileRadius = R</code> is a perfectly round rim; a smaller radius leaves
a ripple of the rolling radius, from <code>R</code> in the middle of a roller to
<code>R - DeltaR</code> at the hand-over, with
</p>
<pre>
  DeltaR = (R - profileRadius)*(1 - cos(pi/n))              (rippleHeight)
</pre>
<p>
(0.38 mm for R = 0.1 m, the default profileRadius = 0.095 m and n = 8; 0.76 mm with
profileRadius = 0.09 m). With the wheel centre held
at a height <code>h</code>, the load of the roller in contact is
</p>
<pre>
  fz(beta) = cz*(R_eff(beta) - h) - dz*(R - profileRadius)*omega*sin(beta)
</pre>
<p>
a periodic ripple at the roller-passing frequency <code>n*omega/(2*pi)</code>
with peak-to-peak <code>cz*DeltaR</code> from the spring (plus a jump of
<code>2*dz*(R - profileRadius)*omega*sin(pi/n)</code> from the damper at each
hand-over); the friction forces follow the load and, through
<code>R_eff</code>, the slip. On a platform the load ripple becomes a heave and
pitch excitation at that frequency. The roller's own radius at its contact is
<code>rRoller - profileRadius*(1 - cos(beta))</code>, smallest at its ends
(<code>rollerEndRadius</code>, which must be &gt; 0).
</p>

<h4>Contact</h4>
<p>
The penetration of roller <code>i</code> is the depth of the lowest point of its
profile below the ground, <code>p = profileRadius*nPerp - (h + (R -
profileRadius)*u_i[3])</code> (<code>nPerp = 1</code> for a level carrier), its
rate <code>pDot = -vz + (R - profileRadius)*omega*t_i[3]</code>. The normal force is
the spring-damper of the wheel's contact (<code>cz</code>,
<code>dz</code>, also in <code>rollerData</code>) that never pulls, and only while the roller is
inside its sector <code>|beta_i| &lt; pi/n</code>, i.e. while its spoke is nearer
the downward direction than both neighbours' spokes
(<a href=\"modelica://OmniWheels.Wheels.BaseClasses.RollerContact\">BaseClasses.RollerContact</a>, one per roller):
</p>
<pre>
  fz = if min(cosBeta[i] - cosBeta[i-1], cosBeta[i] - cosBeta[i+1], p/R) &gt; 0
       then max(cz*p + dz*pDot, 0) else 0
</pre>
<p>
The condition is one plain relation on the states per roller, so each hand-over
(<code>|beta| = pi/n</code>), touch-down and lift-off is a <strong>state
event</strong> that the solver locates, not a smoothed transition
(variable-step solvers step over the short hand-over bumps otherwise). At a
hand-over the leaving and the entering roller test the same difference with
opposite signs, so both switch at one instant: one event per roller pitch, with
no gap and no overlap of the two contacts. (A test against <code>cos(pi/n)</code>
per roller would switch the two rollers at instants that differ by the
root-finding tolerance, leaving microseconds without contact.)
<code>contact[i].share</code> is 1 while roller <code>i</code> holds the contact,
else 0.
</p>

<h4>Slip and forces</h4>
<p>
The contact point lies Rill's dynamic radius <code>profileRadius - p/3</code>
below the profile centre (as the SingleRollerWheel's <code>rD = R - p/3</code>);
<code>q[i]</code> is its position relative to the wheel centre and
<code>rHub[i]</code> its depth below it. The hub's material point there moves with
<code>vS = v + omega*Ce_y x q</code> (the carrier's own angular velocity is
neglected, as in PartialWheel); the slip velocities are <code>vSy = vS*yr</code>
along the roller axis and <code>vSx = vS*xr - rRoll*w</code> along the rolling
direction, where the roller's spin moves its lowest point by <code>-rRoll*w</code>.
<code>vRoll = max(rHub*|omega|, rRoll*|w|)</code>, the faster of the speeds at
which the contact moves over the roller, is the reference speed of the slip
(eq. 5): with the hub turning it is the wheel's rolling speed, as in the
SingleRollerWheel, so the wheels agree on average; with the hub locked it is the
roller's rolling speed. A roller is a body of revolution: its normal force passes
through its axis, and only the rolling-direction friction has a moment about it,
<code>tauRoller = -rRoll*fRolling</code>. The ground force on the wheel and its
moment about the wheel centre are the sums <code>fGround = sum(f[i])</code>,
<code>tGround = sum(q[i] x f[i])</code>; the reaction of the roller spins on the
hub and the rollers' gyroscopic moments are neglected, and the rollers' mass
belongs to the carried body, as the hub's does in PartialWheel.
</p>

<h4>Parameters</h4>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Name</th><th>Meaning</th><th>Range</th></tr>
<tr><td>R, J, dBearing, rollerAngle</td><td>as in PartialWheel / PartialOmniWheel</td><td></td></tr>
<tr><td>nRollers</td><td>number of rollers n</td><td>&gt;= 3</td></tr>
<tr><td>R0</td><td>spoke length: wheel centre to roller axis; the roller radius at its middle is <code>rRoller = R - R0</code></td><td>0 &lt; R0 &lt; R</td></tr>
<tr><td>profileRadius</td><td>radius of the roller profile arc in the wheel plane; R = round</td><td>R - R0 &lt;= profileRadius &lt;= R</td></tr>
<tr><td>rollerFriction</td><td>viscous friction of a roller's bearing</td><td>&gt;= 0</td></tr>
<tr><td>rollingResistance</td><td>rolling resistance coefficient of a roller (resisting torque / (load*radius))</td><td>&gt;= 0</td></tr>
<tr><td>rollerData</td><td>tire data of the rollers' contact (change with <code>rollerData(cx=..., xNom(dF0=...))</code>; the contact with the wheel's <code>cz</code>, <code>dz</code>)</td><td>as TireData</td></tr>
</table>
<p>
The geometry must also leave the rollers a radius at their ends:
<code>R - R0 &gt; profileRadius*(1 - cos(pi/n))</code>. Every violated range stops
the simulation with the parameter's name in the message.
The default <code>rollerData</code> are the TireData defaults (the tables of
Table 1, cz = 2e5 N/m) with the carcass stiffnesses raised to <code>cx = cy =
1e7</code> N/m: a hard roller has a relaxation length <code>dF0/c</code> of a few
millimetres, far below the length of rim a roller covers, <code>2*pi*R/n</code>.
</p>
</html>"));
end PartialIndividualRollerWheel;
