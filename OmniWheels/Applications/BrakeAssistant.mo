within OmniWheels.Applications;
block BrakeAssistant
  "Keeps a braking omnidirectional platform on its heading and path: the IMU's yaw-rate and lateral errors correct the wheel speed commands"
  extends OmniWheels.Icons.Block;

  parameter Integer nWheels(min=3) = 4 "Number of wheels" annotation (Dialog(group="Layout"));
  parameter Units.Position wheelPositions[nWheels, 2] = {{-0.5, 0.4}, {0.5, 0.4}, {0.5, -0.4}, {-0.5, -0.4}}
    "Position {x, y} of each wheel centre from the platform centre, platform axes (default: the forklift)"
    annotation (Dialog(group="Layout"));
  parameter Units.Angle wheelYaws[nWheels] = zeros(nWheels)
    "Direction in which each wheel rolls forward, from the platform x axis about z" annotation (Dialog(group="Layout"));
  parameter Units.Angle rollerAngles[nWheels] = {0.78539816339744830962, -0.78539816339744830962,
    0.78539816339744830962, -0.78539816339744830962} "Roller angle delta of each wheel (eq. 4)"
    annotation (Dialog(group="Layout"));
  parameter Units.Radius R = 0.1 "Wheel radius (> 0)" annotation (Dialog(group="Layout"));

  parameter Real kYawRate(unit="1", min=0) = 16
    "Yaw-rate gain: correction of the commanded yaw rate per yaw-rate error (>= 0)"
    annotation (Dialog(group="Gains"));
  parameter Units.Frequency kHeading(min=0) = 200
    "Heading gain: correction of the commanded yaw rate per heading error, rad/s per rad (>= 0, below the stability limit)"
    annotation (Dialog(group="Gains"));
  parameter Real kLateral(unit="1", min=0) = 16
    "Lateral gain: correction of the commanded lateral velocity per lateral-velocity error (>= 0)"
    annotation (Dialog(group="Gains"));
  parameter Units.Frequency kPath(min=0) = 200
    "Path gain: correction of the commanded lateral velocity per lateral deviation, m/s per m (>= 0, below the stability limit)"
    annotation (Dialog(group="Gains"));
  parameter Units.Time driveTimeConstant = 0.04
    "Time constant in which the platform's yaw rate follows a yaw-rate command through its speed drives (> 0)"
    annotation (Dialog(group="Loop"));
  parameter Units.Time gyroTimeConstant = 0.01
    "Time constant of the IMU's low-pass filter, gyro and accelerometer (> 0)" annotation (Dialog(group="Loop"));
  final parameter Units.Frequency kHeadingMax = (driveTimeConstant + gyroTimeConstant)*(1 + kYawRate)
    /(driveTimeConstant*gyroTimeConstant) "Largest heading gain of a stable loop (Routh-Hurwitz, see Documentation)";
  final parameter Units.Frequency kPathMax = (driveTimeConstant + gyroTimeConstant)*(1 + kLateral)
    /(driveTimeConstant*gyroTimeConstant) "Largest path gain of a stable loop (Routh-Hurwitz, see Documentation)";
  final parameter Real D[nWheels, 3](each unit="1") = OmniWheels.Platforms.Functions.wheelJacobian(
    wheelPositions, wheelYaws, rollerAngles, R) "Wheel Jacobian of the layout in rim speeds: R*w = D*{vx, vy, R*Omega} without slip";

  OmniWheels.Interfaces.RealInput vxRef(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform x axis"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  OmniWheels.Interfaces.RealInput vyRef(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform y axis"
    annotation (Placement(transformation(extent={{-140,0},{-100,40}})));
  OmniWheels.Interfaces.RealInput OmegaRef(final quantity="AngularVelocity", final unit="rad/s")
    "Commanded yaw rate" annotation (Placement(transformation(extent={{-140,-40},{-100,0}})));
  OmniWheels.Interfaces.RealInput OmegaMeasured(final quantity="AngularVelocity", final unit="rad/s")
    "Yaw rate measured by the IMU's gyro" annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  OmniWheels.Interfaces.RealInput aMeasured[2](each final quantity="Acceleration", each final unit="m/s2")
    "Horizontal acceleration measured by the IMU's accelerometer, platform axes {x, y}"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  OmniWheels.Interfaces.RealOutput wRef[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Corrected wheel speed commands, to the platform's drives"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

  Units.AngularVelocity OmegaFiltered(start=0, fixed=true) "Gyro reading after its low-pass filter";
  Units.Angle headingError(start=0, fixed=true) "Heading error: integral of the yaw-rate error since the start";
  Units.AngularVelocity OmegaCommand "Corrected yaw-rate command";
  Units.Acceleration aFiltered[2](each start=0, each fixed=true) "Accelerometer reading after its low-pass filter";
  Units.Velocity vyPath(start=0, fixed=true)
    "Velocity across the commanded path (the platform starts on it, moving along it), from the accelerometer";
  Units.Position lateralError(start=0, fixed=true) "Lateral deviation from the commanded path";
  Units.Velocity vyCommand "Corrected lateral-velocity command";

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");
  assert(OmniWheels.Platforms.Functions.rankMeasure(D) > 1e-9,
    "the layout (wheelPositions, wheelYaws, rollerAngles) is invalid: its wheel Jacobian has rank below 3 (Hadamard ratio "
    + String(OmniWheels.Platforms.Functions.rankMeasure(D)) + "), some body motion moves no wheel");
  assert(kYawRate >= 0, "kYawRate = " + String(kYawRate) + " is invalid: a negative yaw-rate gain makes the loop unstable; use kYawRate >= 0");
  assert(kHeading >= 0, "kHeading = " + String(kHeading) + " 1/s is invalid: a negative heading gain makes the loop unstable; use kHeading >= 0");
  assert(driveTimeConstant > 0, "driveTimeConstant = " + String(driveTimeConstant) + " s is invalid: it must be > 0");
  assert(gyroTimeConstant > 0, "gyroTimeConstant = " + String(gyroTimeConstant) + " s is invalid: it must be > 0");
  assert(kLateral >= 0, "kLateral = " + String(kLateral) + " is invalid: a negative lateral gain makes the loop unstable; use kLateral >= 0");
  assert(kPath >= 0, "kPath = " + String(kPath) + " 1/s is invalid: a negative path gain makes the loop unstable; use kPath >= 0");
  assert(kPath < kPathMax, "kPath = " + String(kPath) + " 1/s is invalid: the loop is unstable for kPath >= "
    + String(kPathMax) + " 1/s = (driveTimeConstant + gyroTimeConstant)*(1 + kLateral)/(driveTimeConstant*gyroTimeConstant)");
  assert(kHeading < kHeadingMax, "kHeading = " + String(kHeading) + " 1/s is invalid: the loop is unstable for kHeading >= "
    + String(kHeadingMax) + " 1/s = (driveTimeConstant + gyroTimeConstant)*(1 + kYawRate)/(driveTimeConstant*gyroTimeConstant)");
  gyroTimeConstant*der(OmegaFiltered) = OmegaMeasured - OmegaFiltered;
  der(headingError) = OmegaFiltered - OmegaRef;
  OmegaCommand = OmegaRef - kYawRate*(OmegaFiltered - OmegaRef) - kHeading*headingError;
  gyroTimeConstant*der(aFiltered) = aMeasured - aFiltered;
  // The acceleration across the path: the body's turned by the heading error; the path's own
  // turning (OmegaRef) adds the Coriolis term of the commanded motion.
  der(vyPath) = sin(headingError)*aFiltered[1] + cos(headingError)*aFiltered[2] - OmegaRef*vxRef;
  der(lateralError) = vyPath - vyRef;
  vyCommand = vyRef - kLateral*(vyPath - vyRef) - kPath*lateralError;
  R*wRef = D*{vxRef, vyCommand, R*OmegaCommand};

  annotation (
    Icon(graphics={
      Line(points={{-70,-60},{-20,-60},{-20,40},{70,40}}, color={0,0,127}),
      Text(extent={{-90,90},{90,60}}, textColor={0,0,0}, textString="brake"),
      Text(extent={{-90,-66},{90,-96}}, textColor={0,0,0}, textString="k=%kHeading")}),
    Documentation(info="<html>
<p>
A brake assistant for omnidirectional platforms. Omni- and Mecanum wheels transmit force only
along their roller axes; when a platform with uneven wheel loads brakes hard, the lightly
loaded wheels slide, their share of the braking force is missing, and the roller forces
of the others no longer cancel sideways: the platform yaws and leaves its path
(Kálmán, <em>Controlled Braking for Omnidirectional Wheels</em>, 2013). This block closes a
heading loop and a path loop around the platform's speed drives from what a real robot
measures (the IMU's gyro and accelerometer) and corrects the wheel
speed commands of the commanded body velocity:
</p>
<pre>
  Tf*der(OmegaFiltered) = OmegaMeasured - OmegaFiltered        (the IMU's filter)
  Tf*der(aFiltered)     = aMeasured - aFiltered
  der(headingError)     = OmegaFiltered - OmegaRef
  OmegaCommand = OmegaRef - kYawRate*(OmegaFiltered - OmegaRef) - kHeading*headingError
  der(vyPath)           = sin(headingError)*aFiltered[1] + cos(headingError)*aFiltered[2] - OmegaRef*vxRef
  der(lateralError)     = vyPath - vyRef
  vyCommand    = vyRef - kLateral*(vyPath - vyRef) - kPath*lateralError
  R*wRef       = D*{vxRef, vyCommand, R*OmegaCommand}          (D: wheel Jacobian of the layout)
</pre>
<p>
While the drives are at their torque limit, the corrections raise the speed commands of
some wheels until their drives leave the limit and brake less: the yaw correction acts on
the left against the right wheels, the lateral one on the wheels of one roller direction
against the mirrored ones, so that the braking forces that are left balance again in yaw and
sideways, at the cost of a slightly longer stop.
</p>
<h4>Which method, and why</h4>
<p>
Kálmán's corrective controller works, as far as its published abstract says, on the
measured motion of the platform while it brakes; the two measurable signs of a swerve are
the yaw rate (a gyro, cheap and drift-free over a stop of a second) and the residual of the
forward kinematics (the wheel encoders). The residual says that a wheel slides but not how
much the platform has turned, and during a hard stop all wheels are near their limit, so
the forward kinematics themselves are unreliable; the gyro measures the swerve directly.
This block therefore uses the yaw-rate error and its integral, and the lateral velocity
across the path that the accelerometer gives (turned by the heading error, so that no
wheel odometry enters: while the wheels slide it is wrong) and its integral, fed through the layout's own wheel Jacobian:
it serves any layout. (The stored sources give the paper's abstract, not its control law: this
is not a copy of it.)
</p>
<h4>Parameters, defaults and stability</h4>
<ul>
<li><code>kYawRate</code> = 16 (1), <code>kHeading</code> = 200 1/s: yaw-rate command per
yaw-rate error and per heading error;</li>
<li><code>kLateral</code> = 16 (1), <code>kPath</code> = 200 1/s: lateral-velocity command per
lateral-velocity error and per lateral deviation;</li>
<li><code>driveTimeConstant</code> = 0.04 s: how fast the platform's yaw rate and lateral
velocity follow their commands through the drives (for the forklift's PI drives, k = 5
N.m.s/rad on about 0.2 kg.m2 of wheel and chassis inertia per wheel);</li>
<li><code>gyroTimeConstant</code> = 0.01 s: the IMU's low-pass filter.</li>
</ul>
<p>
With the yaw rate following its command as a first-order lag <code>Td</code> and the IMU
filter <code>Tf</code>, the closed heading loop's characteristic polynomial is
<code>Td*Tf*s^3 + (Td + Tf)*s^2 + (1 + kYawRate)*s + kHeading</code>: by Routh-Hurwitz it is
stable for <code>kYawRate &gt;= 0</code> and
<code>0 &lt;= kHeading &lt; (Td + Tf)*(1 + kYawRate)/(Td*Tf)</code> (2125 1/s at the
defaults); the path loop has the same polynomial with <code>kLateral</code> and
<code>kPath</code>. Negative gains, or a heading or path gain at or above its limit, stop the
simulation with an assert naming the gain. The defaults keep a margin of 10 on the limits,
so that slower drives or a slower IMU than assumed stay stable. Tuned on the forklift: over
the loads, load positions and floors of the tests the heading change and the lateral
deviation of a stop fall at least fourteenfold, the stopping distance grows by less than 10 %;
over 24 sampled stops (the README's sweep: the whole load area, 0-150 kg, friction 0.5-1.0)
the heading change of the 18 that swerve fell 4.9-101x, their lateral deviation 5.1-34x, and
the stop grew by 0.1-12.3 % (above 10 % once, 121 kg at the front corner on the full floor):
the assistant leaves 0.03-0.23&deg; of heading change, so a stop that hardly swerves gains least.
(The gains were doubled from 8/100 after the first sweep, where a stop of 0.59&deg; kept 0.20&deg;,
a 2.9-fold cut: a higher heading gain leaves a smaller heading error while the drives are at
their limit, and the doubled yaw-rate gain keeps the margin on the stability limit.)
</p>
<h4>What a real robot needs</h4>
<p>
A gyro about the vertical axis (<code>OmegaMeasured</code>), a horizontal accelerometer
(<code>aMeasured</code>, best at the centre of gravity, else its reading holds centripetal terms;
its bias <code>b</code> gives a lateral velocity error <code>b*t</code>, 0.01 m/s after a 1 s stop for
0.01 m/s2), the commanded body velocity
(<code>vxRef</code>, <code>vyRef</code>, <code>OmegaRef</code>) and the layout; the speed drives
take <code>wRef</code> as they took the plain inverse kinematics' commands before.
</p>
</html>"));
end BrakeAssistant;
