within OmniWheels.Wheels.Examples;
model CoastingOmniWheel
  "A free (undriven) omnidirectional wheel carrying a mass, released rolling: it coasts down"
  extends OmniWheels.Icons.Example;

  parameter Units.Velocity v0 = 1 "Initial speed of the mass, along world x"
    annotation (Dialog(group="Initialization"));
  parameter Units.Angle travelAngle = 0.3 "Direction of the initial velocity, from world x about z"
    annotation (Dialog(group="Initialization"));

  OmniWheels.Wheels.Sources.FreeCarrier body(v0={v0*cos(travelAngle), v0*sin(travelAngle)})
    "Carried mass" annotation (Placement(transformation(extent={{-10,40},{10,60}})));
  replaceable OmniWheels.Wheels.SingleRollerWheel wheel(
    dBearing=0.01, omega(start=v0/0.1, fixed=true), phi(start=0, fixed=true))
    constrainedby OmniWheels.Wheels.Interfaces.PartialOmniWheel "Coasting wheel"
    annotation (choicesAllMatching=true, Placement(transformation(extent={{-10,-10},{10,10}})));
  Units.Energy kineticEnergy "Kinetic energy of the mass and the spinning hub";

equation
  connect(body.carrier, wheel.carrier) annotation (Line(points={{0,40},{0,10}}, color={95,95,95}));
  // No drive: the axle is left unconnected, so its torque is zero.
  kineticEnergy = body.m/2*(body.v*body.v) + wheel.J/2*wheel.omega^2;

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,96},{100,84}}, textColor={64,64,64}, textString="mass released at v0 in the direction travelAngle; axle not driven"),
      Text(extent={{20,-20},{100,-34}}, textColor={64,64,64}, textString="kineticEnergy: equation", horizontalAlignment=TextAlignment.Left)}),
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
A mass of 10 kg on one undriven wheel, released at 1 m/s in a direction 0.3 rad
off the wheel's forward axis, with the hub spinning at <code>v0/R</code>. The
wheel rolls freely across its roller axis and slips along it; with no rolling
resistance in the single-roller model, the kinetic energy
<code>kineticEnergy</code> is lost only through the slip at the contact and the
bearing friction <code>dBearing*omega^2</code>.
</p>
<p>
The wheel is <code>replaceable</code>: redeclare it as an
<a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>
to compare the two omnidirectional wheels (the rollers' own bearing friction
and rolling resistance then add to the losses).
</p>
</html>"));
end CoastingOmniWheel;
