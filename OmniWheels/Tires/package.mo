within OmniWheels;
package Tires "Rill/TMeasy tire models"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>Tire models after Rill/TMeasy (section 2.2.1 of the paper): the steady-state characteristic curve (initial slope <code>dF0</code>, maximum <code>FM</code> at slip <code>sM</code>, sliding force <code>FS</code> from slip <code>sS</code> on), the load dependency from two load tables at <code>Fz_nom</code> and <code>2*Fz_nom</code> (eq. 3), total slip (eq. 5), first-order tire dynamics (eq. 2) and the compliant vertical contact with the ground.</p>
<p><em>This package is still empty; the classes described above are being added.</em></p>
</html>"));
end Tires;
