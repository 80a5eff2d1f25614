within OmniWheels.Platforms.Interfaces;
partial model PartialPlatform
  "Rigid chassis on nWheels omnidirectional wheels with a speed drive each: wheel speed commands in, pose, velocities and wheel speeds out"
  extends OmniWheels.Icons.Platform;

  parameter Integer nWheels(min=1) "Number of wheels"
    annotation (Dialog(group="Layout"));
  parameter Units.Position wheelPositions[nWheels, 2]
    "Position {x, y} of each wheel centre from the platform centre, platform axes"
    annotation (Dialog(group="Layout"));
  parameter Units.Angle wheelYaws[nWheels]
    "Direction in which each wheel rolls forward (positive spin), from the platform x axis about z"
    annotation (Dialog(group="Layout"));
  parameter Units.Angle rollerAngles[nWheels] "Roller angle delta of each wheel (eq. 4)"
    annotation (Dialog(group="Layout"));

  parameter Units.Radius R "Wheel radius (> 0)" annotation (Dialog(group="Wheels"));
  parameter Units.Inertia J "Spin inertia of each wheel about its axle, hub and rollers (> 0)"
    annotation (Dialog(group="Wheels"));
  parameter Units.RotationalDampingConstant dBearing = 0 "Viscous friction of each axle bearing (>= 0)"
    annotation (Dialog(group="Wheels"));
  parameter Integer nRollers(min=3) = 6
    "Rollers per wheel, used when the wheels are redeclared as IndividualRollerWheel (>= 3)"
    annotation (Dialog(group="Wheels"));
  parameter Units.Mass mWheel "Mass of each wheel, hub and rollers (>= 0), carried by the chassis"
    annotation (Dialog(group="Wheels"));
  parameter Units.TranslationalSpringConstant contactStiffness = 1e6
    "Vertical stiffness of each wheel's contact with the ground (a stiff tread, unlike a car tire) (>= 0)"
    annotation (Dialog(group="Wheels"));
  parameter Units.TranslationalDampingConstant contactDamping = 3000
    "Vertical damping of each wheel's contact with the ground (>= 0)"
    annotation (Dialog(group="Wheels"));

  parameter Units.Mass mBody "Mass of the chassis itself, without wheels and load (> 0)"
    annotation (Dialog(group="Chassis"));
  parameter Units.Position rBody[3] "Centre of mass of the chassis itself from the platform centre, platform axes"
    annotation (Dialog(group="Chassis"));
  parameter Units.Inertia IBody[3, 3]
    "Inertia tensor of the chassis itself about its centre of mass, platform axes (symmetric, positive definite)"
    annotation (Dialog(group="Chassis"));
  parameter Units.Mass mLoad = 0 "Mass of the point load (>= 0)" annotation (Dialog(group="Load"));
  parameter Units.Position rLoad[3] = {0, 0, 0} "Position of the point load from the platform centre, platform axes"
    annotation (Dialog(group="Load"));

  parameter Units.Position rPort[3] = {0, 0, 0}
    "Position of the mechanical port from the platform centre, platform axes (on the chassis: within the farthest wheel's distance from the centre, above the ground)"
    annotation (Dialog(group="Port"));

  parameter Units.Position position0[2] = {0, 0} "Position {x, y} of the platform centre at the start, world axes"
    annotation (Dialog(group="Initialization"));
  parameter Units.Angle psi0 = 0 "Yaw of the platform at the start" annotation (Dialog(group="Initialization"));
  parameter Units.Velocity velocity0[2] = {0, 0}
    "Velocity {vx, vy} of the platform centre at the start, platform axes (at rest by default)"
    annotation (Dialog(group="Initialization"));
  parameter Units.AngularVelocity Omega0 = 0 "Yaw rate at the start" annotation (Dialog(group="Initialization"));
  final parameter Real slopeStart(unit="1") = OmniWheels.Grounds.Functions.gradient(
    position0[1], position0[2], world.ground.slope, world.ground.direction, world.ground.profile,
    world.ground.profileHeight, world.ground.profileLength, world.ground.profilePosition, world.ground.profilePeriod, world.ground.profileWidth,
    world.ground.profileOffset)
    "Slope dz/ds of the ground below the platform centre at the start, along the ground's heading";
  final parameter Real nStart[3](each final unit="1") = {-slopeStart*cos(world.ground.direction),
    -slopeStart*sin(world.ground.direction), 1}/sqrt(1 + slopeStart^2)
    "Normal of the ground below the platform centre at the start, world axes";
  parameter Units.Height zStart = OmniWheels.Grounds.Functions.height(position0[1], position0[2], world.ground.slope, world.ground.direction, world.ground.profile,
    world.ground.profileHeight, world.ground.profileLength, world.ground.profilePosition, world.ground.profilePeriod, world.ground.profileWidth,
    world.ground.profileOffset)
    + (R + (mBody + nWheels*mWheel + mLoad)*(world.gravity*nStart)/(nWheels*contactStiffness))/nStart[3]
    "Height of the platform centre (the wheel centres) at the start: on the ground below it, with the static deflection of equal wheel loads"
    annotation (Dialog(group="Initialization"));

  outer OmniWheels.World world "The world: gravity and the ground the platform starts on";

  OmniWheels.Interfaces.RealInput wRef[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Wheel speed commands, one per wheel (positive rolls the wheel forward)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.RealOutput omega[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Wheel speeds about their axles (positive rolls the wheel forward)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

  OmniWheels.Platforms.Components.RigidChassis chassis(
    nMounts=nWheels,
    rMount={{wheelPositions[i, 1], wheelPositions[i, 2], 0} for i in 1:nWheels},
    mountYaw=wheelYaws, rPort=rPort, mBody=mBody, rBody=rBody, IBody=IBody, mWheel=mWheel, mLoad=mLoad, rLoad=rLoad,
    position0={position0[1], position0[2], zStart}, psi0=psi0,
    theta0=atan2(cos(psi0)*nStart[1] + sin(psi0)*nStart[2], nStart[3]),
    phi0=asin(sin(psi0)*nStart[1] - cos(psi0)*nStart[2]), vCentre0={velocity0[1], velocity0[2], 0},
    w0={0, 0, Omega0}) "Chassis with the wheels' masses and the load"
    annotation (Placement(transformation(extent={{40,40},{80,80}})));
  OmniWheels.Interfaces.Carrier port
    "Mechanical port on the chassis at rPort, moving with it (platform axes): connect a payload, a fork or a push"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-60,100})));
  replaceable OmniWheels.Wheels.SingleRollerWheel wheel[nWheels](
    each R=R, each J=J, each dBearing=dBearing, rollerAngle=rollerAngles, each nRollers=nRollers,
    each cz=contactStiffness, each dz=contactDamping)
    constrainedby OmniWheels.Wheels.Interfaces.PartialOmniWheel(
      each R=R, each J=J, each dBearing=dBearing, rollerAngle=rollerAngles, each nRollers=nRollers,
      each cz=contactStiffness, each dz=contactDamping)
    "The wheels (replaceable: IndividualRollerWheel by one redeclare)"
    annotation (choicesAllMatching=true, Placement(transformation(extent={{40,-20},{80,20}})));
  replaceable OmniWheels.Wheels.Drives.IdealSpeedDrive drive[nWheels]
    constrainedby OmniWheels.Wheels.Interfaces.PartialSpeedDrive "A speed drive per wheel (replaceable)"
    annotation (choicesAllMatching=true, Placement(transformation(extent={{-40,-20},{0,20}})));

  OmniWheels.Interfaces.RealOutput x(final quantity="Length", final unit="m")
    "Position of the platform centre along world x"
    annotation (Placement(transformation(extent={{100,80},{120,100}})));
  OmniWheels.Interfaces.RealOutput y(final quantity="Length", final unit="m")
    "Position of the platform centre along world y"
    annotation (Placement(transformation(extent={{100,60},{120,80}})));
  OmniWheels.Interfaces.RealOutput psi(final quantity="Angle", final unit="rad")
    "Heading: yaw of the platform x axis from world x"
    annotation (Placement(transformation(extent={{100,40},{120,60}})));
  OmniWheels.Interfaces.RealOutput vx(final quantity="Velocity", final unit="m/s")
    "Velocity of the platform centre along the platform x axis (eqs. 8/9)"
    annotation (Placement(transformation(extent={{100,-60},{120,-40}})));
  OmniWheels.Interfaces.RealOutput vy(final quantity="Velocity", final unit="m/s")
    "Velocity of the platform centre along the platform y axis (eqs. 8/9)"
    annotation (Placement(transformation(extent={{100,-80},{120,-60}})));
  OmniWheels.Interfaces.RealOutput Omega(final quantity="AngularVelocity", final unit="rad/s")
    "Yaw rate der(psi) of the platform (eqs. 8/9)"
    annotation (Placement(transformation(extent={{100,-100},{120,-80}})));
  OmniWheels.Interfaces.RealOutput Fz[nWheels](each final quantity="Force", each final unit="N")
    "Normal load of each wheel (the ground's vertical force on it)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={60,-110})));

protected
  final parameter Units.Distance reach = max(sqrt(wheelPositions[i, 1]^2 + wheelPositions[i, 2]^2) for i in 1:nWheels)
    "Distance of the farthest wheel centre from the platform centre: the chassis' extent seen from above";

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");
  assert(J > 0, "J = " + String(J) + " kg.m2 is invalid: the wheel inertia must be > 0");
  assert(mWheel >= 0, "mWheel = " + String(mWheel) + " kg is invalid: the wheel mass must be >= 0");
  assert(sqrt(rPort[1]^2 + rPort[2]^2) <= reach and rPort[3] > -R, "rPort = {" + String(rPort[1]) + ", "
    + String(rPort[2]) + ", " + String(rPort[3]) + "} m is invalid: the port must be on the chassis, within "
    + String(reach) + " m of the platform centre (the farthest wheel) and above the ground (rPort[3] > -R)");

  for i in 1:nWheels loop
    connect(wRef[i], drive[i].wRef)
      annotation (Line(points={{-120,0},{-44,0}}, color={0,0,127}));
    connect(drive[i].flange, wheel[i].axle)
      annotation (Line(points={{0,0},{40,0}}, color={0,0,0}));
    connect(drive[i].support, wheel[i].support)
      annotation (Line(points={{-20,-20},{-20,-40},{30,-40},{30,-12},{40,-12}}, color={0,0,0}));
    connect(wheel[i].carrier, chassis.mount[i])
      annotation (Line(points={{60,20},{60,40}}, color={95,95,95}, thickness=0.5));
    omega[i] = wheel[i].omega;
    Fz[i] = wheel[i].fGround[3];
  end for;
  connect(chassis.port, port)
    annotation (Line(points={{60,80},{60,90},{-60,90},{-60,100}}, color={95,95,95}, thickness=0.5));
  x = chassis.rCentre[1];
  y = chassis.rCentre[2];
  psi = chassis.angles[1];
  vx = cos(psi)*chassis.vCentre[1] + sin(psi)*chassis.vCentre[2];
  vy = -sin(psi)*chassis.vCentre[1] + cos(psi)*chassis.vCentre[2];
  Omega = der(psi);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-40,-38},{0,-48}}, textColor={0,0,0}, textString="drive[nWheels]"),
      Text(extent={{40,-38},{80,-48}}, textColor={0,0,0}, textString="wheel[nWheels]")}),
    Documentation(info="<html>
<p>
What both platforms share: a
<a href=\"modelica://OmniWheels.Platforms.Components.RigidChassis\">RigidChassis</a>
that stands on <code>nWheels</code> omnidirectional wheels, each driven by a speed
drive from the signal <code>wRef[i]</code>. The layout tables say where the wheel
centres are (<code>wheelPositions</code>, platform axes), in which direction
each wheel rolls forward (<code>wheelYaws</code>) and the roller angle of each
(<code>rollerAngles</code>); an extending platform fills them in from its
geometry.
</p>
<h4>Swapping parts</h4>
<ul>
<li><code>wheel</code> is a <code>replaceable SingleRollerWheel</code> constrained by
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialOmniWheel\">PartialOmniWheel</a>:
<code>redeclare OmniWheels.Wheels.IndividualRollerWheel wheel</code> gives the
platform individual-roller wheels with <code>nRollers</code> rollers each. The
modifiers every wheel needs (<code>R</code>, <code>J</code>, <code>dBearing</code>,
<code>rollerAngle</code>, <code>nRollers</code>, the contact <code>cz</code>,
<code>dz</code>) stand both on the declaration and on its
<code>constrainedby</code> clause: the specification applies the clause's
modifiers to the default and to a redeclared wheel, but Rumoca only to a
redeclared one, and OpenModelica drops the declaration's own modifiers on a
redeclare. Written in both places they reach every wheel in every tool. Only
modifiers of the constraining class may stand there (Rumoca keeps a
declaration's modifiers on a redeclare and rejects those the new class lacks).</li>
<li><code>drive</code> is a <code>replaceable IdealSpeedDrive</code> (the paper's)
constrained by
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialSpeedDrive\">PartialSpeedDrive</a>:
<code>redeclare OmniWheels.Wheels.Drives.SpeedControlledMotor drive(each tauMax=...)</code>
gives torque-limited motors with a PI speed loop. Every drive's housing
(<code>drive[i].support</code>) is connected to its wheel's <code>support</code>: the
reaction of each drive torque acts on the chassis through the wheel carrier,
so that under acceleration the chassis feels the moment of the traction
forces about the axles and the wheel loads shift between the axles as the
momentum balance about the centre of mass says.</li>
</ul>
<h4>Outputs (the quantities of eqs. 8 and 9)</h4>
<ul>
<li><code>x</code>, <code>y</code>, <code>psi</code>: pose of the platform centre in
world axes;</li>
<li><code>vx</code>, <code>vy</code>: velocity of the platform centre in platform axes
(the horizontal axes turned by <code>psi</code>), <code>Omega = der(psi)</code>;</li>
<li><code>omega[i]</code>: the wheel speeds, <code>Fz[i]</code>: the wheel loads.</li>
</ul>
<h4>Wheel contact</h4>
<p>
The wheels' vertical contact (<code>contactStiffness</code>, <code>contactDamping</code>)
is that of a stiff robot tread, 1e6 N/m by default, not the 2e5 N/m of a car
tire: a wheel rolls on Rill's dynamic radius <code>R - p/3</code>
(<code>p</code> the static deflection), so a soft contact makes every wheel roll
short of the <code>R</code> of the kinematic equations (by 1.2% for the forklift
on 2e5 N/m, 0.25% on 1e6 N/m).
</p>
<h4>Start</h4>
<p>
The platform starts standing on the ground of the
<a href=\"modelica://OmniWheels.World\">World</a> where it is placed: its centre at
<code>position0</code>, its z axis along the ground's normal <code>nStart</code>
there (pitch and roll from the ground, yaw <code>psi0</code>), and the wheel centres
<code>R</code> minus the static deflection of equal wheel loads (the weight's
component along the normal) above the ground's tangent plane, which puts the
platform centre at the height <code>zStart</code> (on flat ground, as before, the
deflection below <code>R</code>), so that
it settles on its wheels within a few tenths of a second, at rest or, with
<code>velocity0</code> and <code>Omega0</code>, already moving (a manoeuvre
taken up in motion). The drives impose the wheel speeds from the start: a
command that starts at full speed on a platform at rest slips the wheels until
the body has caught up (for the forklift at 0.5 m/s and 0.3 rad/s: about 20 mm
and 0.9&deg; behind the command after 0.1 s).
</p>
</html>"));
end PartialPlatform;
