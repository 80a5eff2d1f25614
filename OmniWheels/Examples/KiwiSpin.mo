within OmniWheels.Examples;
model KiwiSpin
  "Kiwi robot spinning in place at 1 rad/s"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0, Omega0=1) "Constant body velocity, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=10, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference kiwi robot (<a href=\"modelica://OmniWheels.Platforms.KiwiPlatform\">KiwiPlatform</a>) from rest, with
<a href=\"modelica://OmniWheels.Platforms.Sources.BodyVelocity\">BodyVelocity</a>:
a spin in place at 1 rad/s: by eq. (9) all three wheels turn at <code>-r*1/R</code> = -6 rad/s; plot <code>platform.psi</code> and <code>platform.x</code>, <code>platform.y</code> (the centre stays where it is).
</p>
</html>"));
end KiwiSpin;
