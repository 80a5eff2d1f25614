within OmniWheels.Platforms.Interfaces;
partial block PartialForwardKinematics
  "Forward kinematics (odometry) of a platform: wheel speeds in, body velocity out"
  extends OmniWheels.Icons.Kinematics;

  parameter Integer nWheels(min=1) "Number of wheels";
  parameter Units.Radius R "Wheel radius (> 0)" annotation (Dialog(group="Geometry"));

  OmniWheels.Interfaces.RealInput w[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Wheel speeds (positive rolls a wheel forward)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.RealOutput vx(final quantity="Velocity", final unit="m/s")
    "Velocity of the platform centre along the platform x axis"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  OmniWheels.Interfaces.RealOutput vy(final quantity="Velocity", final unit="m/s")
    "Velocity of the platform centre along the platform y axis"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  OmniWheels.Interfaces.RealOutput Omega(final quantity="AngularVelocity", final unit="rad/s")
    "Yaw rate of the platform"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");

  annotation (Documentation(info="<html>
<p>
The interface of a forward kinematics (odometry) block: measured wheel speeds
to the body velocity <code>{vx, vy, Omega}</code> of the platform centre in
platform axes that rolling without slip would give. Integrating it gives wheel
odometry.
</p>
</html>"));
end PartialForwardKinematics;
