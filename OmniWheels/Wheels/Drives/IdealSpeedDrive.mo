within OmniWheels.Wheels.Drives;
model IdealSpeedDrive "Drives the axle at exactly the commanded speed, whatever torque that takes"
  extends OmniWheels.Icons.Drive;

  parameter Units.Angle phi0 = 0 "Angle of the flange at the start"
    annotation (Dialog(group="Initialization"));

  OmniWheels.Interfaces.RealInput wRef(final quantity="AngularVelocity", final unit="rad/s")
    "Commanded angular velocity of the flange"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.Flange_b flange "Driven flange (connect to the wheel's axle)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  Units.Angle phi(start=phi0, fixed=true) "Angle of the flange";
  Units.Torque tau "Torque the drive exerts on the flange";

equation
  der(phi) = wRef;
  flange.phi = phi;
  tau = -flange.tau;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-80,25},{60,-25}}, textColor={0,0,0}, textString="w")}),
    Documentation(info="<html>
<p>
The ideal speed drive of the paper's experiments: the flange turns at exactly
<code>wRef</code>; the torque <code>tau</code> needed for that is an output of
the simulation. Like the MSL's <code>Rotational.Sources.Speed</code> with
<code>exact=true</code>, it makes the hub's speed follow the command without
delay, so the hub inertia only shows in <code>tau</code>. The reaction torque
is not applied to anything (a drive fixed to the world).
</p>
</html>"));
end IdealSpeedDrive;
