within OmniWheels;
package Platforms "Vehicle platforms and kinematics blocks"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>Vehicle platforms (section 3 of the paper): a rigid chassis with a movable point load, the four-wheel Mecanum forklift (eq. 8), the three-wheel kiwi platform (eq. 9), and inverse and forward kinematics (odometry) blocks usable in controllers.</p>
<p><em>This package is still empty; the classes described above are being added.</em></p>
</html>"));
end Platforms;
