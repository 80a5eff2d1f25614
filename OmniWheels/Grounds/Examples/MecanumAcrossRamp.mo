within OmniWheels.Grounds.Examples;
model MecanumAcrossRamp
  "Mecanum forklift driving straight across a 10 deg ramp at 0.5 m/s (uphill to its left)"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  inner OmniWheels.World world(redeclare OmniWheels.Grounds.Inclined ground(slope=0.17453292519943295, direction=1.5707963267948966)) "The world: its ground"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.5) "Body velocity command, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=4, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The ramp rises along world y, to the forklift's left, and the forklift drives
along world x across it at 0.5 m/s, the command of eq. (8) unchanged. The
weight's component down the ramp, <code>m*g*sin(10&deg;)</code> = 511 N, is
held by the rollers' axial forces only.
</p>
<p>
Plot <code>platform.y</code> (the drift downhill against the kinematic reference
<code>y = 0</code>), <code>platform.psi</code> (the heading), <code>platform.x</code>
and the normal loads <code>platform.wheel[i].fN</code> (the lower, right wheels
carry more).
</p>
</html>"));
end MecanumAcrossRamp;
