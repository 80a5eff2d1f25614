within OmniWheels.Examples;
model MecanumStrafe
  "Mecanum forklift moving sideways to the left at 0.5 m/s (pure strafe)"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0, vy0=0.5) "Constant body velocity, ramped up from rest in 0.5 s"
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
a pure strafe: <code>vyRef</code> = 0.5 m/s to the left. By eq. (8) wheels 1 and 3 turn forward and wheels 2 and 4 backward at 5 rad/s; plot <code>platform.y</code> (rising at 0.5 m/s), <code>platform.x</code> and <code>platform.psi</code> (near zero) and <code>platform.omega[:]</code>.
</p>
</html>"));
end MecanumStrafe;
