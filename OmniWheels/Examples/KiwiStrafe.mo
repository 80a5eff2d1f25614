within OmniWheels.Examples;
model KiwiStrafe
  "Kiwi robot moving sideways to the left at 0.5 m/s"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiExample;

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
The reference kiwi robot (<a href=\"modelica://OmniWheels.Platforms.KiwiPlatform\">KiwiPlatform</a>) from rest, with
<a href=\"modelica://OmniWheels.Platforms.Sources.BodyVelocity\">BodyVelocity</a>:
a pure strafe to the left: by eq. (9) wheel 1 turns at -8.66 rad/s, wheel 2 at 8.66 rad/s, wheel 3 stands still; plot <code>platform.y</code>, <code>platform.x</code>, <code>platform.psi</code>.
</p>
</html>"));
end KiwiStrafe;
