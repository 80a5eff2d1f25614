within OmniWheels.Examples;
model KiwiZigzag
  "The paper's turn-while-translate manoeuvre with zigzag (Figures 12, 13b) on the kiwi robot, single-roller omni-wheels"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiExample(platform(velocity0={command.velocity, 0}, Omega0=command.yawRate));

  OmniWheels.Platforms.Sources.TurnWhileTranslate command "Body velocity of the paper's manoeuvre, platform axes"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=10, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The manoeuvre of <a href=\"modelica://OmniWheels.Examples.MecanumZigzag\">MecanumZigzag</a>
on the reference kiwi robot (<a href=\"modelica://OmniWheels.Platforms.KiwiPlatform\">KiwiPlatform</a>:
three omni-wheels, single-roller model, ideal speed drives), the wheel speeds from
eq. (9).
</p><p>
Plot <code>platform.y</code> against <code>platform.x</code> (the trajectory of
Figure 12: a zigzag about a line along world x), <code>platform.psi</code> (rising
at 0.3 rad/s) and <code>platform.wRef[:]</code> (the wheel speed commands of
Figure 13). The platform takes the manoeuvre up in motion (its start velocity is
the command's), so what the trajectory shows is how well the wheels track it,
not a start from rest.
</p>
<p>
Expect the trajectory to follow the integral of the commanded body velocity
within a fraction of a percent of the path.
</p>
</html>"));
end KiwiZigzag;
