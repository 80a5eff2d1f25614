within OmniWheels.Wheels.Examples;
model IndividualRollerWheelOnRig "Individual-roller Mecanum wheel on the test rig"
  extends OmniWheels.Wheels.Examples.PartialWheelRig;

  parameter Units.Angle rollerAngle = 0.78539816339744830962 "Roller angle delta"
    annotation (Dialog(group="Wheel"));
  parameter Integer nRollers = 8 "Number of rollers (>= 3)" annotation (Dialog(group="Wheel"));
  parameter Units.Radius profileRadius = 0.095
    "Radius of the rollers' profile arc, 0.95*R (R: round rim; smaller: more ripple)"
    annotation (Dialog(group="Wheel"));
  replaceable OmniWheels.Wheels.IndividualRollerWheel wheel(R=R, rollerAngle=rollerAngle,
    nRollers=nRollers, profileRadius=profileRadius)
    constrainedby OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel(R=R, rollerAngle=rollerAngle,
      nRollers=nRollers, profileRadius=profileRadius)
    "Wheel under test (replaceable: MasslessRollerWheelOnRig redeclares it)"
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
An individual-roller Mecanum wheel (8 rollers, <code>rollerAngle</code> = 45&deg;)
on the rig of
<a href=\"modelica://OmniWheels.Wheels.Examples.PartialWheelRig\">PartialWheelRig</a>,
the same rig as
<a href=\"modelica://OmniWheels.Wheels.Examples.SingleRollerWheelOnRig\">SingleRollerWheelOnRig</a>:
from rest, the carrier reaches 1 m/s and the axle 10 rad/s within 0.5 s; the wheel
centre is held 5 mm below the unloaded radius.
</p>
<p>
Plot
</p>
<ul>
<li><code>wheel.fGround[3]</code>, the load: it ripples at the roller-passing
frequency <code>nRollers*spin/(2*pi)</code> (12.7 Hz here), between
<code>cz*(R - height)</code> in the middle of a roller and about
<code>cz*(R - height - DeltaR)</code> at the hand-over, with
<code>DeltaR = wheel.rippleHeight</code> = (R - profileRadius)*(1 - cos(pi/n))
(0.38 mm, about 76 N of 1000 N); set <code>profileRadius = R</code> for a round
rim without ripple;</li>
<li><code>wheel.fFw</code> against the single-roller wheel's on its rig (the
revolution average agrees within a few percent at moderate slip; set
<code>spin = 11</code> for a 5% driving slip) and <code>wheel.fR</code> (small:
the rollers roll freely);</li>
<li><code>wheel.fz[i]</code> and <code>wheel.cosBeta[i]</code>: roller
<code>i</code> carries the load while its spoke is within <code>pi/n</code> of the
downward direction; each hand-over is a state event;</li>
<li><code>wheel.w[i]</code>, the roller spins, and <code>wheel.axial[i].F</code>,
<code>wheel.rolling[i].F</code>, the forces of one roller along its axis and its
rolling direction.</li>
</ul>
<p>
Run it on the FMU route (its prescribed carrier motion is differentiated, which
Rumoca's own simulator does not do); keep the maximum step at the output
interval or below, so that no hand-over goes unseen.
</p>
</html>"));
end IndividualRollerWheelOnRig;
