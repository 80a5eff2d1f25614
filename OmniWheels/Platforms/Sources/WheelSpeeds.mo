within OmniWheels.Platforms.Sources;
block WheelSpeeds "Constant wheel speed commands, one per wheel, reached from rest by a linear ramp"
  extends OmniWheels.Icons.SignalSource;

  parameter Integer nWheels(min=1) = 4 "Number of wheels";
  parameter Units.AngularVelocity w0[nWheels] = fill(5, nWheels) "Wheel speed commands after the ramp"
    annotation (Dialog(group="Command"));
  parameter Units.Time rampTime = 0.5
    "Time in which the commands rise linearly from zero (>= 0; 0: full command from the start)"
    annotation (Dialog(group="Command"));

  OmniWheels.Interfaces.RealOutput w[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Wheel speed commands" annotation (Placement(transformation(extent={{100,-10},{120,10}})));

protected
  Real rampFactor(unit="1") "Share of the command reached: time/rampTime during the ramp, then 1";

equation
  assert(rampTime >= 0, "rampTime = " + String(rampTime) + " s is invalid: it must be >= 0");
  rampFactor = if time < rampTime then time/rampTime else 1;
  w = w0*rampFactor;

  annotation (
    Icon(graphics={
      Line(points={{-80,-70},{-30,40},{80,40}}, color={0,0,127}, thickness=0.5),
      Text(extent={{-90,-72},{90,-96}}, textColor={0,0,0}, textString="w0")}),
    Documentation(info="<html>
<p>
Wheel speed commands given directly, not through a kinematics block: for
commands that no rigid-body motion fits (a Mecanum platform whose wheels
violate the compatibility condition of eq. 8), a locked wheel
(<code>w0[i] = 0</code>) or any other open-loop test.
</p>
</html>"));
end WheelSpeeds;
