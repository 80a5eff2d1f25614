within OmniWheels.Examples;
model MecanumStrafeRollers
  "Pure strafe of the Mecanum forklift on individual-roller wheels: the finite-roller shortfall 1 - 1/k(n) against eq. (8)"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumRollersExample;

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0, vy0=0.5) "Strafe to the left at 0.5 m/s, ramped up in 0.5 s"
    annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=2, Interval=0.005, Tolerance=1e-8),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Examples.MecanumStrafe\">MecanumStrafe</a> on
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>s of
<code>nRollers</code> rollers, commanded with eq. (8) as printed: wheels 1 and 3 turn
forward and wheels 2 and 4 backward at 5 rad/s.
</p>
<p>
Plot <code>platform.vy</code>: averaged over the roller hand-overs it settles at
<code>0.5/k(n)</code> m/s, not 0.5 m/s, with <code>k(n)</code> the finite-roller factor
(<a href=\"modelica://OmniWheels.Platforms.Functions.finiteRollerFactor\">finiteRollerFactor</a>):
a shortfall of 4.7%, 2.6%, 1.2% for n = 6, 8, 12. The roller axes tilt as the
wheel turns away from the contact position, and the wheel pushes sideways as if
its roller angle were steeper than 45&deg;. Around the mean, <code>platform.vy</code>
and <code>platform.Fz[:]</code> ripple at the roller-passing frequency
<code>n*5/(2*pi)</code> Hz. Set <code>inverse(useFiniteRollerFactor=true,
nRollers=nRollers)</code> to command the finite-roller kinematics: the strafe then
reaches 0.5 m/s.
</p>
</html>"));
end MecanumStrafeRollers;
