within OmniWheels.Wheels;
package Drives "Speed and torque drives for a wheel's axle"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Wheels.Drives.IdealSpeedDrive\">IdealSpeedDrive</a>
imposes the axle speed (as in the paper's experiments);
<a href=\"modelica://OmniWheels.Wheels.Drives.TorqueDrive\">TorqueDrive</a>
imposes a torque. Both connect to a wheel's <code>axle</code> flange.
</p>
</html>"));
end Drives;
