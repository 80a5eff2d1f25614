within OmniWheels.Examples;
model MecanumSpin
  "Mecanum forklift spinning in place at 0.5 rad/s"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0, Omega0=0.5) "Constant body velocity, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=10, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference forklift (<a href=\"modelica://OmniWheels.Platforms.MecanumPlatform\">MecanumPlatform</a>) from rest, with
<a href=\"modelica://OmniWheels.Platforms.Sources.BodyVelocity\">BodyVelocity</a>:
a spin in place: <code>OmegaRef</code> = 0.5 rad/s. By eq. (8) the left wheels turn backward and the right wheels forward at <code>(L + W)*0.5/R</code> = 4.5 rad/s; plot <code>platform.psi</code> (rising at 0.5 rad/s) and <code>platform.x</code>, <code>platform.y</code>: the centre stays where it is (within millimetres; the off-centre load makes the wheels slip a little).
</p>
</html>"));
end MecanumSpin;
