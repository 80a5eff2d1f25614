within OmniWheels.Examples;
model KiwiZigzagRollers
  "The paper's turn-while-translate manoeuvre with zigzag on the kiwi robot with individual-roller omni-wheels (6 rollers)"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiRollersExample(platform(velocity0={command.velocity, 0}, Omega0=command.yawRate));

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
<a href=\"modelica://OmniWheels.Examples.KiwiZigzag\">KiwiZigzag</a> with the
omni-wheels swapped by one <code>redeclare</code> for
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>s
of 6 rollers each (roller angle 0).
</p><p>
Plot <code>platform.y</code> against <code>platform.x</code> (the trajectory of
Figure 12: a zigzag about a line along world x), <code>platform.psi</code> (rising
at 0.3 rad/s) and <code>platform.wRef[:]</code> (the wheel speed commands of
Figure 13). The platform takes the manoeuvre up in motion (its start velocity is
the command's), so what the trajectory shows is how well the wheels track it,
not a start from rest.
</p>
<p>
An omni-wheel's rollers keep their axes along the wheel's forward direction, so
the platform follows plain eq. (9); the hand-overs show as bumps in
<code>platform.Fz[1..3]</code> and a small ripple about the trajectory.
</p>
</html>"));
end KiwiZigzagRollers;
