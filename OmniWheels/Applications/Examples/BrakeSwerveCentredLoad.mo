within OmniWheels.Applications.Examples;
model BrakeSwerveCentredLoad
  "The stop of BrakeSwerve with the load centred over the platform centre: equal wheel loads, no swerve"
  extends OmniWheels.Applications.Examples.BrakeSwerve(rLoad={0, 0, 0.4});

  annotation (
    experiment(StartTime=0, StopTime=1.2, Interval=0.002, Tolerance=1e-8),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Applications.Examples.BrakeSwerve\">BrakeSwerve</a> with the
150 kg load over the platform centre (0, 0, 0.4) m. The braking moves load from the rear to
the front wheels, but left and right stay equal and mirrored wheel pairs brake alike, so the
lateral forces of the rollers cancel: the platform stops straight. Plot the same signals as
in BrakeSwerve; <code>headingChange</code> and <code>lateralDeviation</code> stay near zero.
</p>
</html>"));
end BrakeSwerveCentredLoad;
