within OmniWheels.Grounds.Examples;
model KiwiOnSlope
  "Kiwi robot driving straight up a 10 deg slope at 0.3 m/s"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiExample;

  inner OmniWheels.World world(redeclare OmniWheels.Grounds.Inclined ground(slope=0.17453292519943295)) "The world: its ground"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.3) "Body velocity command, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=4, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference kiwi robot (15 kg, three omni-wheels) on a 10&deg; slope rising
along world x: it starts standing where it is placed and drives straight up at
<code>vxRef</code> = 0.3 m/s after a 0.5 s ramp (eq. (9)).
</p>
<p>
Plot <code>platform.x</code>, <code>platform.vx</code> (0.3 m/s up to the tire
slip), <code>platform.y</code> and <code>platform.psi</code>, and the normal loads
<code>platform.wheel[i].fN</code> (their sum <code>m*g*cos(10&deg;)</code> = 145 N,
wheel 2, at 150&deg;, behind and lower, carrying more).
</p>
</html>"));
end KiwiOnSlope;
