within OmniWheels.Examples;
model MecanumPush "The forklift told to stand still, pushed forward at its centre of mass through the chassis port"
  extends OmniWheels.Icons.Example;

  parameter Units.Force push = 100 "Push on the port, forward along the platform x axis"
    annotation (Dialog(group="Push"));
  parameter Units.Torque tauMax = 100 "Torque limit of each wheel's motor (> 0; tiny: wheels that turn freely)"
    annotation (Dialog(group="Drives"));

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0, rampTime=0) "Stand still"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));
  OmniWheels.Platforms.Kinematics.MecanumInverse inverse(geometry=platform.geometry) "Eq. (8): wheel speed commands"
    annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
  OmniWheels.Platforms.MecanumPlatform platform(
    rPort={platform.chassis.rCM[1], platform.chassis.rCM[2], platform.chassis.rCM[3]},
    redeclare OmniWheels.Wheels.Drives.SpeedControlledMotor drive(each tauMax=tauMax))
    "The forklift, its drives torque-limited motors with a PI speed loop, its port at the centre of mass"
    annotation (Placement(transformation(extent={{20,-20},{60,20}})));
  OmniWheels.Platforms.Sources.PortForce pushSource(force={push, 0, 0}, startTime=0.5) "The push"
    annotation (Placement(transformation(extent={{18,50},{38,70}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));
  connect(inverse.w, platform.wRef) annotation (Line(points={{-9,0},{16,0}}, color={0,0,127}));
  connect(pushSource.frame, platform.port)
    annotation (Line(points={{28,50},{28,20}}, color={95,95,95}, thickness=0.5));

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-36,-24},{-4,-34}}, textColor={0,0,0}, textString="eq. (8)"),
      Text(extent={{46,76},{100,66}}, textColor={0,0,0}, textString="push at the centre of mass")}),
    experiment(StartTime=0, StopTime=4, Interval=0.005, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference forklift (<a href=\"modelica://OmniWheels.Platforms.MecanumPlatform\">MecanumPlatform</a>)
with <a href=\"modelica://OmniWheels.Wheels.Drives.SpeedControlledMotor\">SpeedControlledMotor</a>
drives commanded to stand still, pushed forward from t = 0.5 s by a constant
force <code>push</code> on its chassis <code>port</code>, which sits at the
platform's centre of mass
(<a href=\"modelica://OmniWheels.Platforms.Sources.PortForce\">PortForce</a>).
</p>
<ul>
<li>Motors strong enough (<code>tauMax</code> = 100 N.m) and a push the rollers'
grip can take (100 N): the platform stands, the drives hold it with
<code>sum(platform.drive[i].tau) = -push*R</code>.</li>
<li>A push beyond the grip (3000 N: about 1870 N turn the rollers' force to its
maximum): the wheels stand, the tires slide and the platform accelerates.</li>
<li>Motors that give no torque (<code>tauMax</code> = 1e-6 N.m): the wheels roll
freely and the push accelerates the platform at
<code>push/(m + 4*J/R^2)</code>, the wheels' spin included (0.322 m/s2 for 100 N).</li>
</ul>
<p>
Plot <code>platform.x</code>, <code>platform.vx</code>, <code>platform.drive[1].tau</code>
and <code>platform.Fz[1..4]</code>.
</p>
</html>"));
end MecanumPush;
