within OmniWheels.Examples;
model MecanumIncompatible
  "Mecanum forklift with wheel speeds that no rigid-body motion fits (compatibility condition of eq. 8 violated): the wheels slip"
  extends OmniWheels.Icons.Example;

  OmniWheels.Platforms.Sources.WheelSpeeds commandedSpeeds(nWheels=4, w0={5, 5, 5, -5})
    "Wheel speed commands: w1 - w2 - w3 + w4 = -10 rad/s, not 0"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
  OmniWheels.Platforms.MecanumPlatform platform "The forklift"
    annotation (Placement(transformation(extent={{20,-20},{60,20}})));
  OmniWheels.Platforms.Kinematics.MecanumForward commanded(geometry=platform.geometry) "Least-squares body velocity of the commanded wheel speeds"
    annotation (Placement(transformation(extent={{-30,30},{-10,50}})));
  OmniWheels.Platforms.Kinematics.MecanumForward odometry(geometry=platform.geometry) "Odometry: body velocity of the measured wheel speeds"
    annotation (Placement(transformation(extent={{70,-10},{90,10}})));

  Units.Velocity vxRef = commanded.vx
    "Commanded velocity of the platform centre along the platform x axis (least squares of eq. 8)";
  Units.Velocity vyRef = commanded.vy
    "Commanded velocity of the platform centre along the platform y axis (least squares of eq. 8)";
  Units.AngularVelocity OmegaRef = commanded.Omega "Commanded yaw rate (least squares of eq. 8)";

equation
  connect(commandedSpeeds.w, platform.wRef) annotation (Line(points={{-59,0},{16,0}}, color={0,0,127}));
  connect(commandedSpeeds.w, commanded.w) annotation (Line(points={{-59,0},{-40,0},{-40,40},{-32,40}},
    color={0,0,127}));
  connect(platform.omega, odometry.w) annotation (Line(points={{62,0},{68,0}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=5, Interval=0.01, Tolerance=1e-8),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-86,-14},{-54,-24}}, textColor={0,0,0}, textString="w0 = {5, 5, 5, -5}"),
      Text(extent={{-40,66},{0,58}}, textColor={0,0,0}, textString="least squares of the command"),
      Text(extent={{72,-14},{100,-24}}, textColor={0,0,0}, textString="odometry")}),
    Documentation(info="<html>
<p>
Four wheel speeds over-determine the three components of a Mecanum platform's
velocity: only speeds with <code>w1 - w2 - w3 + w4 = 0</code> can be rolled without
slip (see <a href=\"modelica://OmniWheels.Platforms.Kinematics.MecanumForward\">MecanumForward</a>).
Here the wheels are commanded to <code>{5, 5, 5, -5}</code> rad/s (ramped up in
0.5 s): <code>commanded.residual</code> is -0.25 m/s. The wheels fight each other;
the platform moves roughly with the least-squares velocity of the command,
<code>vxRef</code> = <code>vyRef</code> = 0.25 m/s and <code>OmegaRef</code> = -0.28 rad/s, while
every wheel slips. The simulation goes on: the tires slide.
</p>
<p>
Plot <code>platform.vx</code>, <code>platform.vy</code>, <code>platform.Omega</code> against
<code>vxRef</code>, <code>vyRef</code>, <code>OmegaRef</code>, the slip forces
<code>platform.wheel[:].fFw</code>, and <code>odometry.residual</code> (zero:
the drives impose the wheel speeds, so the odometry sees the command's residual
as it is).
</p>
</html>"));
end MecanumIncompatible;
