within OmniWheels.Grounds.Examples;
model MecanumStepOneSide
  "Mecanum forklift whose left wheels climb a 1 cm step at 0.5 m/s"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  inner OmniWheels.World world(redeclare OmniWheels.Grounds.Step ground(height=0.01, length=0.04, position=1.0, width=0.4, offset=0.4)) "The world: its ground"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.5) "Body velocity command, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=4.5, Interval=0.005, Tolerance=1e-8),
    Documentation(info="<html>
<p>
A step of 1 cm, its edge across world x at x = 1 m, under the left wheels only
(the band 0.2 m &lt; y &lt; 0.6 m): a door sill or a dock plate taken on one side.
The forklift drives at 0.5 m/s along x; the front-left wheel (2) climbs it at
about 1.27 s, the rear-left wheel (1) at about 3.45 s, each loaded to about four
times its share while the diagonal wheel lifts off for a moment. The edge is a 4 cm rise,
about what a sharp 1 cm edge is to a 0.1 m wheel (<code>sqrt(2*R*H)</code> = 4.4 cm).
</p>
<p>
Plot the normal loads <code>platform.wheel[i].fN</code> (the load peaks of the
climbing wheel and the shift to its diagonal neighbour), the roll and pitch
<code>platform.chassis.angles[3]</code>, <code>platform.chassis.angles[2]</code>,
and <code>platform.y</code>, <code>platform.psi</code> (how far the step turns
the platform off its straight path).
</p>
</html>"));
end MecanumStepOneSide;
