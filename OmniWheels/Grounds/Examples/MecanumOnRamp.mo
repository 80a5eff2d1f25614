within OmniWheels.Grounds.Examples;
model MecanumOnRamp
  "Mecanum forklift standing on a 10 deg ramp, facing uphill, its wheels held by their drives"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample;

  inner OmniWheels.World world(redeclare OmniWheels.Grounds.Inclined ground(slope=0.17453292519943295)) "The world: its ground"
    annotation (Placement(transformation(extent={{-80,40},{-60,60}})));
  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0) "Body velocity command, ramped up from rest in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=2.5, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The reference forklift (300 kg with its load) stands on a 10&deg; ramp that rises
along world x, facing uphill; its drives hold every wheel at zero speed
(eq. (8) of a zero command). It starts on the ramp where it is placed (pitch
from the ground, <code>platform.chassis.angles[2]</code> = -10&deg;) and settles on
its contacts within a few tenths of a second.
</p>
<p>
Plot <code>platform.x</code> (the drift down the ramp: below 1 mm over 2 s),
the normal loads <code>platform.wheel[i].fN</code> (their sum
<code>m*g*cos(10&deg;)</code> = 2898 N; by the statics of the whole body the
rear, lower axle carries 72 N more than the front one, once the drives' reactions
reach the chassis, issue 15), and the holding torques <code>platform.wheel[i].axle.tau</code>
(their sum <code>m*g*sin(10&deg;)*R</code> = 51.1 N.m, less the tires' deflection:
the wheels push uphill).
</p>
</html>"));
end MecanumOnRamp;
