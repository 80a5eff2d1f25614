within OmniWheels.Examples;
model MecanumOffCentreLoad
  "Mecanum forklift with a heavy load far off centre, driving straight: uneven wheel loads and the slip they cause"
  extends OmniWheels.Examples.BaseClasses.PartialMecanumExample(
    platform(mLoad=150, rLoad={0.35, 0.25, 0.4}));

  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.5, rampTime=1)
    "Straight ahead at 0.5 m/s, ramped up in 1 s" annotation (Placement(transformation(extent={{-80,-10},{-60,10}})));

equation
  connect(command.vx, inverse.vx) annotation (Line(points={{-59,6},{-32,6}}, color={0,0,127}));
  connect(command.vy, inverse.vy) annotation (Line(points={{-59,0},{-32,0}}, color={0,0,127}));
  connect(command.Omega, inverse.Omega) annotation (Line(points={{-59,-6},{-32,-6}}, color={0,0,127}));

  annotation (
    experiment(StartTime=0, StopTime=5, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
The forklift with a load of 150 kg at (0.35, 0.25, 0.4) m from the platform
centre, towards the front left wheel, driving straight ahead at 0.5 m/s.
Nothing holds the wheel loads equal: the chassis rests on the wheels'
compliant contacts, so <code>platform.Fz[2]</code> (front left) carries most and
<code>platform.Fz[4]</code> (rear right) least. At rest (set
<code>command.vx0 = 0</code>) the loads are those of a rigid body on four
equal springs: with the centre of mass at <code>(xc, yc)</code> (platform axes),
wheel <code>i</code> at <code>(x_i, y_i)</code> carries
<code>m*g*(1/4 + xc*x_i/(4*L^2) + yc*y_i/(4*W^2))</code> (the contact stiffness
decides the otherwise indeterminate share of four supports).
</p>
<p>
Plot <code>platform.Fz[:]</code>, <code>platform.x</code>, <code>platform.y</code> and
<code>platform.psi</code>: the unevenly loaded wheels slip differently during the
ramp, so the platform ends up slightly off the straight line and turned.
</p>
</html>"));
end MecanumOffCentreLoad;
