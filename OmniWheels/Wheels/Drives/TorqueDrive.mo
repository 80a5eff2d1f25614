within OmniWheels.Wheels.Drives;
model TorqueDrive "Applies a commanded torque to the axle (or connect any motor model to the axle instead)"
  extends OmniWheels.Icons.Drive;

  OmniWheels.Interfaces.RealInput tauRef(final quantity="Torque", final unit="N.m")
    "Torque driving the flange (positive rolls a wheel forward)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.Flange_b flange "Driven flange (connect to the wheel's axle)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

equation
  flange.tau = -tauRef;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-80,25},{60,-25}}, textColor={0,0,0}, textString="tau")}),
    Documentation(info="<html>
<p>
Exerts <code>tauRef</code> on the flange (the MSL's
<code>Rotational.Sources.Torque</code> without support). A wheel's
<code>axle</code> is an ordinary rotational flange, so any motor model, e.g. an
MSL DC machine with a gearbox, can be connected to it directly instead.
</p>
</html>"));
end TorqueDrive;
