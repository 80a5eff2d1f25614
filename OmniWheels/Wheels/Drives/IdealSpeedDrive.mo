within OmniWheels.Wheels.Drives;
model IdealSpeedDrive "Drives the axle at exactly the commanded speed, whatever torque that takes"
  extends OmniWheels.Wheels.Interfaces.PartialSpeedDrive;

  parameter Units.Angle phi0 = 0 "Angle of the flange at the start"
    annotation (Dialog(group="Initialization"));

  Units.Angle phi(start=phi0, fixed=true) "Angle of the flange";

equation
  der(phi) = wRef;
  flange.phi = phi;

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
<p>
Because the speed is imposed, a tool needs the time derivative of
<code>wRef</code> to compute <code>tau</code> (the hub's acceleration): the
command must be differentiable, e.g. a signal source written with continuous
functions of time, not a table without derivative.
</p>
</html>"));
end IdealSpeedDrive;
