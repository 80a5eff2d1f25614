within OmniWheels.Examples;
model MecanumZigzag
  "The paper's turn-while-translate manoeuvre with zigzag (Figures 12, 13a) on the Mecanum forklift, single-roller wheels"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample(platform(velocity0={command.velocity, 0}, Omega0=command.yawRate));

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
The turn-while-translate manoeuvre with zigzag of the paper (Figure 12) on the
reference forklift (<a href=\"modelica://OmniWheels.Platforms.MecanumPlatform\">MecanumPlatform</a>,
single-roller wheels, ideal speed drives): for 10 s the platform centre moves at
0.5 m/s along world x with a zigzag of 0.3 m/s amplitude and 4 s period along
world y, while the platform turns at 0.3 rad/s; the wheel speeds come from eq. (8)
of that body velocity
(<a href=\"modelica://OmniWheels.Platforms.Sources.TurnWhileTranslate\">TurnWhileTranslate</a>).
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
within a fraction of a percent of the path: the wheels slip only as much as the
accelerations of the zigzag need, and they roll on Rill's dynamic radius, a
little below <code>R</code>. <code>platform.Fz[1..4]</code> shows the uneven wheel
loads of the off-centre load.
</p>
</html>"));
end MecanumZigzag;
