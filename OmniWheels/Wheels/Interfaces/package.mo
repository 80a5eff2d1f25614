within OmniWheels.Wheels;
package Interfaces "Partial wheel models: the connectors and kinematics every wheel shares"
  extends OmniWheels.Icons.Interfaces;

  annotation (Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialWheel\">PartialWheel</a>
has the carrier and axle connectors, the TYDEX axes and the hub dynamics;
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialOmniWheel\">PartialOmniWheel</a>
adds the roller angle. Use them as <code>constrainedby</code> classes of
replaceable wheels.
</p>
</html>"));
end Interfaces;
