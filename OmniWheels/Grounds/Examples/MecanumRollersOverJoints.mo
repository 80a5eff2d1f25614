within OmniWheels.Grounds.Examples;
model MecanumRollersOverJoints
  "Mecanum forklift on individual-roller wheels over floor joints (3 mm grooves every 0.3 m) at 0.5 m/s"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumRollersExample;

  inner OmniWheels.World world(redeclare OmniWheels.Grounds.Periodic ground(height=-0.003, length=0.02, period=0.3, position=0.2)) "The world: its ground"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.5) "Body velocity command, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=1.5, Interval=0.005, Tolerance=1e-9),
    Documentation(info="<html>
<p>
The forklift on <a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>s
(6 rollers each) drives at 0.5 m/s along x over floor joints: grooves 3 mm deep
and 2 cm wide every 0.3 m. Each roller meets the ground where it touches it, so
a groove takes a roller's support before the hub is over it.
</p>
<p>
Plot the normal loads <code>platform.wheel[i].fN</code> (the roller ripple, and
the dips as a wheel drops into a joint), <code>platform.chassis.r[3]</code> (the
heave) and <code>platform.vx</code>.
</p>
<p>
On flat ground (<code>world.ground.height = 0</code>) the rollers alone make the
loads ripple between 566 and 996 N (mean 735 N) and the heave 0.75 mm, with
<code>platform.vx</code> within 0.495..0.499 m/s; over the joints the loads
range over 0..1639 N, the heave 0.96 mm and <code>platform.vx</code>
0.475..0.533 m/s (after the ramp, t &gt; 0.6 s).
</p>
<p>
<strong>Known limitation:</strong> a groove 2 cm wide has a radius of curvature
of about 7 mm, far below the rollers' profile radius (95 mm). Each roller asks
the ground at one point, so it sinks to the groove's bottom (3 mm) where a real
roller would bridge it (about 0.5 mm) and meets its far edge with a load peak:
the momentary unloading and the 1.6 kN peaks are the contact model's, not the
floor's. The single-point contact holds where the ground's curvature times the
profile radius stays well below 1 (below about 0.3); treat the result over
narrower joints as qualitative.
</p>
</html>"));
end MecanumRollersOverJoints;
