within OmniWheels.Wheels.Examples;
model RegularWheelOnRig "Regular wheel on the test rig"
  extends OmniWheels.Wheels.Examples.PartialWheelRig;

  OmniWheels.Wheels.RegularWheel wheel(R=R) "Wheel under test"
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
A regular wheel with a TMeasy tire on the rig of
<a href=\"modelica://OmniWheels.Wheels.Examples.PartialWheelRig\">PartialWheelRig</a>.
Plot <code>wheel.tire.fx</code>, <code>wheel.tire.fy</code> and
<code>wheel.tire.fz</code>; with <code>travelAngle</code> &ne; 0 the wheel also
slips sideways and the lateral force appears.
</p>
</html>"));
end RegularWheelOnRig;
