within OmniWheels.Wheels.Interfaces;
partial model PartialSpeedDrive
  "Drive that makes an axle follow a commanded angular velocity: speed command in, rotational flange out"
  extends OmniWheels.Icons.Drive;

  OmniWheels.Interfaces.RealInput wRef(final quantity="AngularVelocity", final unit="rad/s")
    "Commanded angular velocity of the flange"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.Flange_b flange "Driven flange (connect to the wheel's axle)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  Units.Torque tau "Torque the drive exerts on the flange";

equation
  tau = -flange.tau;

  annotation (Documentation(info="<html>
<p>
The interface of every speed drive: the commanded angular velocity
<code>wRef</code> (a signal, e.g. from the inverse kinematics of a platform) and
the driven flange, connected to a wheel's <code>axle</code>. <code>tau</code> is
the torque the drive exerts on the flange (positive rolls a wheel forward).
A platform declares its drives as <code>replaceable ... constrainedby
PartialSpeedDrive</code>, so that the ideal drive of the paper and a motor with a
speed controller replace each other with one <code>redeclare</code>.
</p>
</html>"));
end PartialSpeedDrive;
