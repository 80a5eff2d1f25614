within OmniWheels.Platforms.Sources;
block BodyVelocity
  "Constant body velocity command in platform axes, reached from rest by a linear ramp"
  extends OmniWheels.Icons.SignalSource;

  parameter Units.Velocity vx0 = 0.5 "Velocity of the platform centre along the platform x axis"
    annotation (Dialog(group="Command"));
  parameter Units.Velocity vy0 = 0 "Velocity of the platform centre along the platform y axis"
    annotation (Dialog(group="Command"));
  parameter Units.AngularVelocity Omega0 = 0 "Yaw rate" annotation (Dialog(group="Command"));
  parameter Units.Time rampTime = 0.5
    "Time in which the command rises linearly from zero (>= 0; 0: full command from the start)"
    annotation (Dialog(group="Command"));

  OmniWheels.Interfaces.RealOutput vx(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform x axis"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  OmniWheels.Interfaces.RealOutput vy(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform y axis"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  OmniWheels.Interfaces.RealOutput Omega(final quantity="AngularVelocity", final unit="rad/s")
    "Commanded yaw rate"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));

protected
  Real rampFactor(unit="1") "Share of the command reached: time/rampTime during the ramp, then 1";

equation
  assert(rampTime >= 0, "rampTime = " + String(rampTime) + " s is invalid: it must be >= 0");
  rampFactor = if time < rampTime then time/rampTime else 1;
  vx = vx0*rampFactor;
  vy = vy0*rampFactor;
  Omega = Omega0*rampFactor;

  annotation (
    Icon(graphics={
      Line(points={{-80,-70},{-30,40},{80,40}}, color={0,0,127}, thickness=0.5),
      Text(extent={{-90,-72},{90,-96}}, textColor={0,0,0}, textString="{%vx0, %vy0, %Omega0}")}),
    Documentation(info="<html>
<p>
A constant body velocity <code>{vx0, vy0, Omega0}</code> in platform axes (a
straight drive, a strafe, a diagonal or a spin in place), reached from rest
within <code>rampTime</code> by a linear ramp (a time event at its end), so
that the platform starts without a jump in its wheel speeds. Connect it to an
inverse kinematics block.
</p>
</html>"));
end BodyVelocity;
