within OmniWheels.Wheels.Examples;
model IndividualRollerWheelOnRig "Individual-roller Mecanum wheel on the test rig"
  extends OmniWheels.Wheels.Examples.PartialWheelRig;

  parameter Units.Angle rollerAngle = 0.78539816339744830962 "Roller angle delta"
    annotation (Dialog(group="Wheel"));
  parameter Integer nRollers = 8 "Number of rollers" annotation (Dialog(group="Wheel"));
  parameter Units.Radius profileRadius = 0.09 "Radius of the roller profile arc"
    annotation (Dialog(group="Wheel"));
  OmniWheels.Wheels.IndividualRollerWheel wheel(R=R, rollerAngle=rollerAngle,
    nRollers=nRollers, profileRadius=profileRadius) "Wheel under test"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));

equation
  connect(carrier.carrier, wheel.carrier);
  connect(drive.flange, wheel.axle);

  annotation (
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>TODO</p>
</html>"));
end IndividualRollerWheelOnRig;
