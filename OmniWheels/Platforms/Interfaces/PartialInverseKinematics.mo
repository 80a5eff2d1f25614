within OmniWheels.Platforms.Interfaces;
partial block PartialInverseKinematics
  "Inverse kinematics of a platform: commanded body velocity in, wheel speed commands out"
  extends OmniWheels.Icons.Kinematics;

  parameter Integer nWheels(min=1) "Number of wheels";
  parameter Units.Radius R "Wheel radius (> 0)" annotation (Dialog(group="Geometry"));

  OmniWheels.Interfaces.RealInput vx(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform x axis"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  OmniWheels.Interfaces.RealInput vy(final quantity="Velocity", final unit="m/s")
    "Commanded velocity of the platform centre along the platform y axis"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.RealInput Omega(final quantity="AngularVelocity", final unit="rad/s")
    "Commanded yaw rate of the platform"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  OmniWheels.Interfaces.RealOutput w[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Wheel speed commands (positive rolls a wheel forward)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");

  annotation (Documentation(info="<html>
<p>
The interface of an inverse kinematics block: the body velocity
<code>{vx, vy, Omega}</code> of the platform centre, in platform axes, to the
wheel speeds that realise it without slip. Connect <code>w</code> to a
platform's <code>wRef</code>.
</p>
</html>"));
end PartialInverseKinematics;
