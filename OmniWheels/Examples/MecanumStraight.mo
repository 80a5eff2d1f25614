within OmniWheels.Examples;
model MecanumStraight
  "Mecanum forklift driving straight ahead at 0.5 m/s"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.5) "Constant body velocity, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=5, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference forklift (<a href=\"modelica://OmniWheels.Platforms.MecanumPlatform\">MecanumPlatform</a>) from rest, with
<a href=\"modelica://OmniWheels.Platforms.Sources.BodyVelocity\">BodyVelocity</a>:
a straight drive: <code>vxRef</code> = 0.5 m/s after a 0.5 s ramp. All four wheels turn forward at 5 rad/s (eq. 8); plot <code>platform.x</code> (0.5 m/s after the ramp) and <code>platform.y</code>, <code>platform.psi</code> (zero up to the slip of the uneven wheel loads).
</p>
</html>"));
end MecanumStraight;
