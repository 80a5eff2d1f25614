within OmniWheels.Wheels.Examples;
model SingleRollerWheelOnRig "Single-roller Mecanum wheel on the test rig"
  extends OmniWheels.Wheels.Examples.PartialWheelRig;

  parameter Units.Angle rollerAngle = 0.78539816339744830962 "Roller angle delta"
    annotation (Dialog(group="Wheel"));
  OmniWheels.Wheels.SingleRollerWheel wheel(R=R, rollerAngle=rollerAngle) "Wheel under test"
    annotation (Placement(transformation(extent={{30,-10},{50,10}})));

equation
  connect(carrier.carrier, wheel.carrier) annotation (Line(points={{40,40},{40,10}}, color={95,95,95}));
  connect(drive.flange, wheel.axle) annotation (Line(points={{10,0},{30,0}}, color={0,0,0}));
  connect(drive.support, wheel.support)
    annotation (Line(points={{0,-10},{0,-20},{24,-20},{24,-6},{30,-6}}, color={0,0,0}));

  annotation (
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-8),
    Documentation(info="<html>
<p>
A single-roller Mecanum wheel (<code>rollerAngle</code> = 45&deg;) on the rig of
<a href=\"modelica://OmniWheels.Wheels.Examples.PartialWheelRig\">PartialWheelRig</a>:
the carrier moves forward at 1 m/s while the axle turns at 10 rad/s
(1 m/s at the rim), so the contact slips along the roller axis at
<code>cos(45&deg;)*(1 - rD*10)</code> m/s.
</p>
<p>
Plot <code>wheel.fFw</code> (the force along the roller axis: it follows the
Rill curve at the slip of eq. (6)) and <code>wheel.fR</code> (zero: nothing acts
along the free-rolling direction), and <code>wheel.tire.fz</code> (the load).
Set <code>travelAngle</code> to <code>rollerAngle + 90&deg;</code> to move the
carrier along <code>We_r</code>, with <code>spin = 0</code>: the force then stays zero.
</p>
</html>"));
end SingleRollerWheelOnRig;
