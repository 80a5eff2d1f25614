within OmniWheels.Wheels.Examples;
model LiftedWheelSpinUp
  "A wheel held clear of the ground, spun up by a constant torque against its bearing friction"
  extends OmniWheels.Icons.Example;

  parameter Units.Torque torque = 0.5 "Torque on the axle";

  OmniWheels.Wheels.Sources.PrescribedCarrier carrier(velocity={0, 0}, rampTime=0, height=0.2)
    "Holds the wheel centre 0.1 m above the ground contact height"
    annotation (Placement(transformation(extent={{-10,40},{10,60}})));
  replaceable OmniWheels.Wheels.SingleRollerWheel wheel(
    J=0.02, dBearing=0.05, omega(start=0, fixed=true), phi(start=0, fixed=true))
    constrainedby OmniWheels.Wheels.Interfaces.PartialWheel "Wheel under test"
    annotation (choicesAllMatching=true, Placement(transformation(extent={{-10,-10},{10,10}})));
  OmniWheels.Wheels.Drives.TorqueDrive drive "Applies the torque"
    annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));

equation
  drive.tauRef = torque;
  connect(carrier.carrier, wheel.carrier);
  connect(drive.flange, wheel.axle);

  annotation (
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
Without ground contact the hub obeys <code>J*der(omega) = torque - dBearing*omega</code>:
<code>omega(t) = torque/dBearing*(1 - exp(-dBearing*t/J))</code>, 10 rad/s in
the limit with the defaults (time constant 0.4 s). Plot <code>wheel.omega</code>.
The ground forces <code>wheel.fGround</code> stay zero.
</p>
</html>"));
end LiftedWheelSpinUp;
