within OmniWheels.Examples;
model MecanumDiagonal
  "Mecanum forklift moving diagonally, forward and to the left"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.4, vy0=0.4) "Constant body velocity, ramped up from rest in 0.5 s"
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
a diagonal drive at 45&deg;: <code>vxRef = vyRef</code> = 0.4 m/s. By eq. (8) only wheels 1 and 3 turn (at 8 rad/s), wheels 2 and 4 stand still; plot <code>platform.x</code>, <code>platform.y</code> (equal) and <code>platform.omega[:]</code>.
</p>
</html>"));
end MecanumDiagonal;
