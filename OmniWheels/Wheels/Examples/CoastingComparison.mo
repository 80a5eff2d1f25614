within OmniWheels.Wheels.Examples;
model CoastingComparison
  "The coasting rig three times: with the single-roller wheel, and with the individual-roller wheel with and without roller inertia swapped in"
  extends OmniWheels.Icons.Example;

  OmniWheels.Wheels.Examples.CoastingOmniWheel singleRoller "With the default SingleRollerWheel"
    annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  // Swapping the wheel takes one redeclare; the declaration's modifiers are
  // not inherited by a redeclared component, so they are restated.
  OmniWheels.Wheels.Examples.CoastingOmniWheel individualRollers(
    redeclare OmniWheels.Wheels.IndividualRollerWheel wheel(
      nRollers=8, dBearing=0.01, omega(start=10, fixed=true), phi(start=0, fixed=true)))
    "With an IndividualRollerWheel of 8 rollers"
    annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  OmniWheels.Wheels.Examples.CoastingOmniWheel masslessRollers(
    redeclare OmniWheels.Wheels.MasslessRollerWheel wheel(
      nRollers=8, dBearing=0.01, omega(start=10, fixed=true), phi(start=0, fixed=true)))
    "With a MasslessRollerWheel of 8 rollers"
    annotation (Placement(transformation(extent={{30,-70},{50,-50}})));

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-85,30},{-5,16}}, textColor={64,64,64}, textString="single-roller wheel"),
      Text(extent={{5,30},{85,16}}, textColor={64,64,64}, textString="individual-roller wheel"),
      Text(extent={{5,-30},{85,-44}}, textColor={64,64,64}, textString="massless rollers"),
      Text(extent={{-100,-80},{100,-94}}, textColor={64,64,64}, textString="the same rig three times; two have their wheel redeclared")}),
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-8),
    Documentation(info="<html>
<p>
Shows that the two omnidirectional wheels replace each other: the same rig
(<a href=\"modelica://OmniWheels.Wheels.Examples.CoastingOmniWheel\">CoastingOmniWheel</a>)
runs once as it is and once with
<code>redeclare IndividualRollerWheel wheel(...)</code>. Plot
<code>singleRoller.kineticEnergy</code> and
<code>individualRollers.kineticEnergy</code>: the individual-roller wheel also
loses energy to its rollers' bearing friction and rolling resistance, and its
hand-overs show as small steps; <code>*.body.v[2]</code> shows how fast each
wheel stops the mass's motion across its free-rolling direction.
<code>masslessRollers</code> runs the rig on a
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>,
whose rollers roll without spin inertia: it loses energy as the
individual-roller wheel does, without the rollers' spin-up at each touch-down.
</p>
</html>"));
end CoastingComparison;
