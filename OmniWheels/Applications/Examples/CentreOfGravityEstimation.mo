within OmniWheels.Applications.Examples;
model CentreOfGravityEstimation
  "The forklift's centre of gravity estimated from the slip of its wheels during a 2 s excitation along x and y"
  extends OmniWheels.Icons.Example;

  parameter Units.Mass mLoad = 150 "Mass of the load (>= 0)" annotation (Dialog(group="Load"));
  parameter Units.Position rLoad[3] = {0.2, 0.15, 0.4}
    "Position of the load from the platform centre, platform axes (hidden from the estimator)"
    annotation (Dialog(group="Load"));

  parameter Units.Length loadArea[2] = {0.6, 0.45}
    "Half length and half width of the chassis' top, on which the load stands (the forklift: 1.2 m x 0.9 m)"
    annotation (Dialog(group="Load"));
  replaceable model Wheel = OmniWheels.Wheels.SingleRollerWheel
    constrainedby OmniWheels.Wheels.Interfaces.PartialOmniWheel
    "The wheel model of the forklift (single-roller by default)"
    annotation (choicesAllMatching=true, Documentation(info="<html>
<p>The forklift's wheels: any subclass of PartialOmniWheel.</p>
</html>"));

  OmniWheels.Applications.ExcitationCommand command "Cruise at 0.5 m/s, a velocity swing of 0.25 m/s along x, then along y"
    annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
  OmniWheels.Platforms.Kinematics.MecanumInverse inverse(geometry=platform.geometry) "Eq. (8): wheel speed commands"
    annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  OmniWheels.Platforms.MecanumPlatform platform(redeclare Wheel wheel(omega(each start=command.vx0/0.1)), mLoad=mLoad, rLoad=rLoad, velocity0={command.vx0, 0})
    "The forklift (single-roller wheels, ideal speed drives) with its load, cruising"
    annotation (Placement(transformation(extent={{-10,-20},{30,20}})));
  OmniWheels.Applications.CentreOfGravityEstimator estimator(wheelPositions=platform.wheelPositions,
    wheelYaws=platform.wheelYaws, rollerAngles=platform.rollerAngles, R=platform.R, J=platform.J,
    startTime=command.startTime, stopTime=command.stopTime)
    "From the encoders, the drive torques and the IMU"
    annotation (Placement(transformation(extent={{60,-10},{80,10}})));

  Units.Position rCGTrue[2] = platform.chassis.rCM[1:2] "The true combined centre of gravity, for comparison";
  Units.Length error = sqrt((estimator.rCG[1] - rCGTrue[1])^2 + (estimator.rCG[2] - rCGTrue[2])^2)
    "Distance of the estimate from the true centre of gravity";

equation
  assert(abs(rLoad[1]) <= loadArea[1] and abs(rLoad[2]) <= loadArea[2], "rLoad = {" + String(rLoad[1]) + ", "
    + String(rLoad[2]) + ", " + String(rLoad[3]) + "} m is invalid: the load must stand on the chassis, |x| <= "
    + String(loadArea[1]) + " m and |y| <= " + String(loadArea[2]) + " m");
  connect(command.vx, inverse.vx) annotation (Line(points={{-69,6},{-52,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-69,0},{-52,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-69,-6},{-52,-6}}, color={0,0,127}));
  connect(inverse.w, platform.wRef) annotation (Line(points={{-29,0},{-14,0}}, color={0,0,127}));
  connect(platform.omega, estimator.w) annotation (Line(points={{32,0},{40,0},{40,7},{58,7}}, color={0,0,127}));
  connect(platform.Omega, estimator.OmegaMeasured) annotation (Line(points={{32,-18},{44,-18},{44,-7},{58,-7}},
    color={0,0,127}));
  // The motor currents (the drives' torques) and the accelerometer at the centre of gravity
  // (the chassis' acceleration turned into platform axes) are no outputs of the platform.
  estimator.tau = platform.drive.tau;
  estimator.a = {cos(platform.psi)*der(platform.chassis.v[1]) + sin(platform.psi)*der(platform.chassis.v[2]),
    -sin(platform.psi)*der(platform.chassis.v[1]) + cos(platform.psi)*der(platform.chassis.v[2])};

  annotation (
    experiment(StartTime=0, StopTime=2.4, Interval=0.005, Tolerance=1e-8),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-10,-24},{30,-34}}, textColor={0,0,0}, textString="forklift")}),
    Documentation(info="<html>
<p>
The forklift carries 150 kg at <code>rLoad</code>; the estimator knows the layout and the tire
data but not the load. Cruising at 0.5 m/s, the platform is excited with accelerations of up
to 0.79 m/s2 forwards and backwards, then to the left and back (<a href=\"modelica://OmniWheels.Applications.ExcitationCommand\">ExcitationCommand</a>,
0.3 to 2.3 s); the
<a href=\"modelica://OmniWheels.Applications.CentreOfGravityEstimator\">CentreOfGravityEstimator</a>
estimates the wheel loads from the slip each wheel shows for its force, and the centre of
gravity from them.
</p>
<p>
Plot <code>estimator.rCG[:]</code> against <code>rCGTrue[:]</code> and <code>error</code> (final
from 2.3 s on), <code>estimator.FzEstimate[:]</code> against <code>platform.Fz[:]</code>,
<code>estimator.slip[:]</code> and <code>estimator.excitationRatio</code> (at least 1). Change
<code>rLoad</code> to move the load; set <code>command.deltaV</code> to 0.01 to see the estimator
refuse a too weak excitation.
</p>
</html>"));
end CentreOfGravityEstimation;
