within OmniWheels.Tires;
package Interfaces "Partial tire interface"
  extends OmniWheels.Icons.Interfaces;

  annotation (Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Tires.Interfaces.PartialTire\">PartialTire</a>
is the interface every tire model of the library has: the contact kinematics
in, the forces out. Wheels and rigs declare their tire as
<code>replaceable ... constrainedby OmniWheels.Tires.Interfaces.PartialTire</code>.
</p>
</html>"));
end Interfaces;
