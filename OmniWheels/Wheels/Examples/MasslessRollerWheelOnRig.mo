within OmniWheels.Wheels.Examples;
model MasslessRollerWheelOnRig "Individual-roller Mecanum wheel with massless rollers on the test rig"
  extends OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig;
  redeclare OmniWheels.Wheels.MasslessRollerWheel wheel(R=R, rollerAngle=rollerAngle,
    nRollers=nRollers, profileRadius=profileRadius) "Wheel under test: rollers without spin inertia"
    annotation (Placement(transformation(extent={{30,-10},{50,10}})));

  annotation (
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-9),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig\">IndividualRollerWheelOnRig</a>
with the wheel redeclared as a
<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>
(8 rollers, <code>rollerAngle</code> = 45&deg;): the same rig, motion and load.
</p>
<p>
Plot <code>wheel.fFw</code> against IndividualRollerWheelOnRig's: the load
ripple is the same, but at each hand-over the force keeps its value (the entering
roller takes the axial tire deflection over) instead of dropping and building up
again; the revolution average is closer to the SingleRollerWheel's.
<code>wheel.w[i]</code> of the roller in contact is the spin that
IndividualRollerWheelOnRig's roller settles on within a fraction of a
millisecond after touch-down.
</p>
</html>"));
end MasslessRollerWheelOnRig;
