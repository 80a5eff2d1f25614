within OmniWheels;
package Wheels "Regular, single-roller and individual-roller omnidirectional wheels"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>Wheel models (section 2.3 of the paper) in TYDEX C/W axes: a regular wheel; the single-roller omni/Mecanum wheel whose tire force acts only along the roller axis <code>We_fw = Rot(delta)*We_x</code> (eqs. 4, 6, 7); and the individual-roller wheel with <code>n</code> freely spinning rollers on a hub, each with its own contact. The two omni-wheel models share their connectors, so a platform can swap one for the other.</p>
<p><em>This package is still empty; the classes described above are being added.</em></p>
</html>"));
end Wheels;
