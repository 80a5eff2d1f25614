within OmniWheels.Examples;
model KiwiOffCentreLoad
  "Kiwi robot carrying a load off centre, driving straight: three supports share it by the moment balance alone"
  extends OmniWheels.Examples.BaseClasses.PartialKiwiExample(
    platform(mLoad=5, rLoad={0.1, 0.05, 0.15}));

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
The kiwi robot with a 5 kg load at (0.1, 0.05, 0.15) m from the platform
centre, driving straight ahead at 0.5 m/s. Three supports carry a rigid body
statically determinately: at rest (set <code>command.vx0 = 0</code>) the wheel
loads follow from the force and moment balance alone, whatever the contact
stiffness. Plot <code>platform.Fz[:]</code>, <code>platform.x</code>,
<code>platform.y</code>, <code>platform.psi</code>.
</p>
</html>"));
end KiwiOffCentreLoad;
