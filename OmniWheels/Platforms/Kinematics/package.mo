within OmniWheels.Platforms;
package Kinematics "Inverse and forward kinematics of the platforms, eqs. (8) and (9), as controller blocks"
  extends OmniWheels.Icons.Package;
  annotation (Documentation(info="<html>
<p>
Signal blocks for controllers and odometry: the inverse kinematics turn a body
velocity command <code>{vx, vy, Omega}</code> (platform axes) into wheel speed
commands (eq. 8 for the
<a href=\"modelica://OmniWheels.Platforms.MecanumPlatform\">MecanumPlatform</a>,
eq. 9 for the <a href=\"modelica://OmniWheels.Platforms.KiwiPlatform\">KiwiPlatform</a>);
the forward kinematics turn wheel speeds into the body velocity (for the
Mecanum platform the least-squares inverse and the residual of its compatibility
condition).
</p>
</html>"));
end Kinematics;
