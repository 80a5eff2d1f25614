within OmniWheels.Examples;
model MecanumZigzagRollers
  "The paper's turn-while-translate manoeuvre with zigzag on the Mecanum forklift with individual-roller wheels (6 rollers)"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumRollersExample(platform(velocity0={command.velocity, 0}, Omega0=command.yawRate));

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
<a href=\"modelica://OmniWheels.Examples.MecanumZigzag\">MecanumZigzag</a> with the
wheels swapped by one <code>redeclare</code> for
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>s
of <code>nRollers</code> = 6 rollers each, commanded with eq. (8) as printed.
</p><p>
Plot <code>platform.y</code> against <code>platform.x</code> (the trajectory of
Figure 12: a zigzag about a line along world x), <code>platform.psi</code> (rising
at 0.3 rad/s) and <code>platform.wRef[:]</code> (the wheel speed commands of
Figure 13). The platform takes the manoeuvre up in motion (its start velocity is
the command's), so what the trajectory shows is how well the wheels track it,
not a start from rest.
</p>
<p>
The finite roller count makes each wheel act as if <code>tan(45&deg;)</code> were
<code>k(6)</code> = 1.049
(<a href=\"modelica://OmniWheels.Platforms.Functions.finiteRollerFactor\">finiteRollerFactor</a>):
the platform moves with the body velocity that eq. (8) with
<code>k*tan(delta)</code> gives for the commanded wheel speeds, so its lateral
motion falls about 4.7% short of the command, and its yaw rate by
<code>1 - (L + W)/(W + k*L)</code> = 2.6%. <code>platform.Fz[1..4]</code> and
<code>platform.chassis.r[3]</code> show the bumps of the roller hand-overs, at
<code>nRollers*omega/(2*pi)</code> per wheel.
</p>
</html>"));
end MecanumZigzagRollers;
