within OmniWheels.Verification;
package Components "Minimal mechanical components used by the verification models"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
Minimal rotational and planar components, written as their MSL and
PlanarMechanics namesakes are, so that the verification models are built
from <code>connect()</code>ed components rather than from hand-written
equations. They are deliberately simple (no support flanges, no
animation).
</p>
</html>"));
end Components;
