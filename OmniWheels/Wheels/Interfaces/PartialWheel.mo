within OmniWheels.Wheels.Interfaces;
partial model PartialWheel
  "Wheel on a 3D carrier, driven through its axle: TYDEX C and W axes, hub dynamics, carrier reactions"
  extends OmniWheels.Icons.Wheel;

  parameter Units.Radius R = 0.1 "Nominal (unloaded) outer radius of the wheel (> 0)"
    annotation (Dialog(group="Geometry"));
  parameter Units.Inertia J = 0.01
    "Moment of inertia about the axle of the hub and all that spins rigidly with it (> 0)"
    annotation (Dialog(group="Hub"));
  parameter Units.RotationalDampingConstant dBearing = 0
    "Viscous friction of the axle bearing (>= 0)"
    annotation (Dialog(group="Hub"));

  outer OmniWheels.World world "The world: the ground under the wheel";
  OmniWheels.Interfaces.Carrier carrier "Wheel carrier; its origin is the wheel centre"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={0,100})));
  OmniWheels.Interfaces.Flange_a axle
    "Hub; positive rotation (about Ce_y) rolls the wheel forward"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  OmniWheels.Interfaces.Flange_b support
    "Housing of the axle, fixed to the carrier: the torque of a drive's housing connected here acts on the carrier about the axle"
    annotation (Placement(transformation(extent={{-110,-70},{-90,-50}})));

  Real Ce_x[3](each final unit="1") "Carrier x axis (forward, in the wheel plane), resolved in world";
  Real Ce_y[3](each final unit="1") "Carrier y axis = wheel axis (to the left), resolved in world";
  Real Ce_z[3](each final unit="1") "Carrier z axis (Ce_x x Ce_y), resolved in world";
  Real We_x[3](each final unit="1") "W axes: forward, along the ground and the wheel plane";
  Real We_y[3](each final unit="1") "W axes: to the left, along the ground (We_z x We_x)";
  Real We_z[3](each final unit="1") "W axes: the ground's unit normal below the wheel centre (up)";
  Real eN[3](each final unit="1")
    "Gradient of the height h (world axes), along which the normal load acts: We_z on a plane, tilted by the ground's curvature";
  Units.Position zGround "Height (world z) of the ground below the wheel centre";
  Real groundSlope(unit="1") "Slope dz/ds of the ground below the wheel centre, along the ground's heading";
  Real groundCurvature(unit="1/m") "Curvature d2z/ds2 of the ground below the wheel centre, along its heading";
  Units.Velocity v[3] "Velocity of the wheel centre, resolved in world";
  Units.Velocity vx "Velocity of the wheel centre along We_x";
  Units.Velocity vy "Velocity of the wheel centre along We_y";
  Units.Velocity vz "Rate of the height h (= v*eN, the velocity of the wheel centre along We_z on a plane)";
  Units.Height h
    "Height of the wheel centre above the ground, along the ground's normal (the tangent plane below the centre)";
  Units.Angle phi "Rotation angle of the hub relative to the carrier (= axle.phi)";
  Units.AngularVelocity omega "Spin of the hub relative to the carrier (= der(phi))";
  Units.Force fGround[3]
    "Resultant force of the ground on the wheel, resolved in world (set by an extending class)";
  Units.Force fN "Normal load: the ground force along the ground's normal We_z below the wheel centre (fGround*We_z)";
  Units.Torque tGround[3]
    "Resultant moment of the ground forces about the wheel centre, resolved in world (set by an extending class)";

protected
  final parameter Units.Inertia JSafe = if J > 0 then J else 1
    "J where it is valid: an invalid J is then reported by its assert, not by a singular system";
  // The ground's parameters as the wheel's own: Rumoca 0.10.2 evaluates a reference
  // through the outer world inside an array constructor or a for-equation of an
  // equation with the default class's values, whatever the redeclared ground's
  // modifiers say (a ramp across the path tilted every wheel along x; the rollers
  // found floor joints where the class default, not the example, puts them).
  final parameter Units.Angle groundDirection = world.ground.direction
    "Heading of the ground's uphill direction and profile (world.ground.direction)";
  final parameter Units.Angle groundIncline = world.ground.slope
    "Inclination of the ground's plane (world.ground.slope)";
  final parameter Integer groundProfile = world.ground.profile
    "Profile of the ground: 0 none, 1 step, 2 bump, 3 periodic (world.ground.profile)";
  final parameter Units.Height groundProfileHeight = world.ground.profileHeight
    "Rise of the ground's step, height of a bump (world.ground.profileHeight)";
  final parameter Units.Length groundProfileLength = world.ground.profileLength
    "Length of the ground's step rise or bump (world.ground.profileLength)";
  final parameter Units.Position groundProfilePosition = world.ground.profilePosition
    "Where the ground's profile starts along its heading (world.ground.profilePosition)";
  final parameter Units.Length groundProfilePeriod = world.ground.profilePeriod
    "Distance between the ground's periodic bumps (world.ground.profilePeriod)";
  final parameter Units.Length groundProfileWidth = world.ground.profileWidth
    "Extent of the ground's profile across its heading (world.ground.profileWidth)";
  final parameter Units.Position groundProfileOffset = world.ground.profileOffset
    "Centre of the ground's profile across its heading (world.ground.profileOffset)";
  final parameter Units.Height stepRise = abs(OmniWheels.Grounds.Functions.profile(
    groundProfilePosition + groundProfileLength, groundProfileOffset, 0, groundProfile,
    groundProfileHeight, groundProfileLength, groundProfilePosition, groundProfilePeriod,
    groundProfileWidth, groundProfileOffset))
    "Rise of the ground's step, its profile at the end of the rise (0 for any other profile)";
  Real cPsi(unit="1") = cos(carrier.angles[1]);
  Real sPsi(unit="1") = sin(carrier.angles[1]);
  Real cTheta(unit="1") = cos(carrier.angles[2]);
  Real sTheta(unit="1") = sin(carrier.angles[2]);
  Real cPhi(unit="1") = cos(carrier.angles[3]);
  Real sPhi(unit="1") = sin(carrier.angles[3]);

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");
  assert(J > 0, "J = " + String(J) + " kg.m2 is invalid: the hub inertia must be > 0");
  assert(stepRise < R, "world.ground: a step of height " + String(stepRise)
    + " m is invalid under a wheel of radius R = " + String(R) + " m: a wheel climbs only a step lower than its radius");
  assert(dBearing >= 0, "dBearing = " + String(dBearing)
    + " N.m.s/rad is invalid: the bearing friction must be >= 0");

  // Columns 1 and 2 of R = Rz(psi)*Ry(theta)*Rx(phi), see Interfaces.Carrier.
  Ce_x = {cPsi*cTheta, sPsi*cTheta, -sTheta};
  Ce_y = {cPsi*sTheta*sPhi - sPsi*cPhi, sPsi*sTheta*sPhi + cPsi*cPhi, cTheta*sPhi};
  Ce_z = cross(Ce_x, Ce_y);
  // W axes on the ground below the wheel centre: We_z its normal, We_x along
  // the ground and in the wheel plane.
  zGround = OmniWheels.Grounds.Functions.height(carrier.r_0[1], carrier.r_0[2], groundIncline, groundDirection,
    groundProfile, groundProfileHeight, groundProfileLength, groundProfilePosition,
    groundProfilePeriod, groundProfileWidth, groundProfileOffset);
  groundSlope = OmniWheels.Grounds.Functions.gradient(carrier.r_0[1], carrier.r_0[2], groundIncline, groundDirection,
    groundProfile, groundProfileHeight, groundProfileLength, groundProfilePosition,
    groundProfilePeriod, groundProfileWidth, groundProfileOffset);
  groundCurvature = OmniWheels.Grounds.Functions.curvature(carrier.r_0[1], carrier.r_0[2], groundIncline, groundDirection,
    groundProfile, groundProfileHeight, groundProfileLength, groundProfilePosition,
    groundProfilePeriod, groundProfileWidth, groundProfileOffset);
  We_z = {-groundSlope*cos(groundDirection), -groundSlope*sin(groundDirection), 1}
    /sqrt(1 + groundSlope^2);
  We_x = cross(Ce_y, We_z)/sqrt(cross(Ce_y, We_z)*cross(Ce_y, We_z));
  We_y = cross(We_z, We_x);

  v = der(carrier.r_0);
  vx = v*We_x;
  vy = v*We_y;
  // The gradient of h: We_z, plus the turn of the tangent plane below the centre
  // as the wheel moves along a curved profile (0 on a plane). The normal load
  // acts along it and the contact's rate is v*eN = der(h), so the contact's
  // spring stores and returns energy exactly over any ground.
  eN = We_z - h*We_z[3]^2*groundSlope*groundCurvature*{cos(groundDirection), sin(groundDirection), 0};
  vz = v*eN;
  h = (carrier.r_0[3] - zGround)*We_z[3];

  fN = fGround*We_z;

  support.phi = 0;
  phi = axle.phi;
  omega = der(phi);
  // Spin of the hub; the gyroscopic moment of the spinning hub is neglected.
  JSafe*der(omega) = axle.tau + Ce_y*tGround - dBearing*omega;
  // The wheel has no mass of its own in translation (it belongs to the body
  // that carries it): the carrier takes the ground force, and every moment
  // but the spin about the axle, and through the support the reaction of a
  // drive mounted on it.
  zeros(3) = carrier.f + fGround;
  zeros(3) = carrier.t + tGround + (axle.tau + support.tau - JSafe*der(omega))*Ce_y;

  annotation (Documentation(info="<html>
<p>
What every wheel of this library shares: a carrier
(<a href=\"modelica://OmniWheels.Interfaces.Carrier\">Interfaces.Carrier</a>),
whose origin is the wheel centre, and an axle flange driving the hub. From the
carrier's motion it computes the TYDEX axes and the velocity of the wheel
centre; an extending class adds the contact with the ground and sets the
resultant ground force <code>fGround</code> and its moment
<code>tGround</code> about the wheel centre.
</p>
<h4>Frames (TYDEX, paper section 2.3.2)</h4>
<ul>
<li><strong>C axes</strong> (carrier): <code>Ce_x</code> forward in the wheel plane,
<code>Ce_y</code> the wheel axis to the left, <code>Ce_z</code> up for a level
carrier.</li>
<li><strong>W axes</strong> at the road contact: <code>We_z</code> is the unit
normal of the ground below the wheel centre, <code>We_x</code> the direction
along the ground in the wheel plane (<code>Ce_y x We_z</code>, normalised),
<code>We_y = We_z x We_x</code>.</li>
</ul>
<p>
The ground is <code>world.ground</code> of the
<a href=\"modelica://OmniWheels.World\">World</a> (flat, z = 0, without one):
at the point below the wheel centre it has the height <code>zGround</code> and
the normal <code>We_z</code>
(<a href=\"modelica://OmniWheels.Grounds.Functions\">Grounds.Functions</a>), and
the height of the wheel centre above its tangent plane there is
<code>h = (carrier.r_0[3] - zGround)*We_z[3]</code>; <code>vx</code>, <code>vy</code>
are the velocities of the wheel centre along <code>We_x</code>, <code>We_y</code>,
and <code>vz = v*eN = der(h)</code>, with <code>eN</code> the gradient of
<code>h</code>: <code>We_z</code> on a plane; over a curved profile the tangent
plane turns as the wheel moves, and <code>eN = We_z - h*We_z[3]^2*(dz/ds)*(d2z/ds2)*e_s</code>
(<code>e_s</code> the ground's heading,
<a href=\"modelica://OmniWheels.Grounds.Functions.curvature\">curvature</a>).
An extending class applies the normal load along <code>eN</code>: the contact is
then the gradient of its penetration, its damper sees the true rate, and its
spring returns the energy it stored (the check of a wheel over a step). The
ground is asked at the point below the wheel centre, which describes a profile
whose radius of curvature is not much smaller than <code>R</code>; a sharper edge
acts as a steeper, shorter rise.
</p>
<h4>Signs</h4>
<ul>
<li><code>axle.phi</code> is the hub angle relative to the carrier;
positive rotation about <code>Ce_y</code> rolls the wheel forward
(the contact point moves backwards relative to the centre).</li>
<li><code>axle.tau</code> is the torque driving the hub (flow into the wheel).</li>
<li><code>support</code> is the axle's housing, fixed to the carrier
(<code>support.phi = 0</code>: the angles of the axle are relative to the
carrier). Connect a drive's <code>support</code> here: the reaction of its
torque, <code>support.tau</code>, then acts on the carrier about the axle
and reaches the chassis. Left unconnected, it takes no torque (a drive whose
housing is fixed to the world).</li>
<li><code>carrier.f</code>, <code>carrier.t</code> are the force and the moment
about the wheel centre that the carrier exerts on the wheel (world axes).</li>
</ul>
<h4>Equations</h4>
<pre>
  J*der(omega) = axle.tau + Ce_y*tGround - dBearing*omega
  carrier.f = -fGround
  carrier.t = -tGround - (axle.tau + support.tau - J*der(omega))*Ce_y
</pre>
<p>
With a drive whose housing is on the support (<code>support.tau = -axle.tau</code>)
the carrier carries <code>-tGround + J*der(omega)*Ce_y</code>: the whole moment
of the ground forces about the wheel centre, less what spins the hub up, as
the momentum balance of wheel and chassis requires.
The wheel's mass is not modelled here: it belongs to the body that carries
the wheel. The gyroscopic moment of the spinning hub is neglected.
</p>
</html>"));
end PartialWheel;
