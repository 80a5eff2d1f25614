within OmniWheels.Wheels;
package Sources "Prescribed carrier motion for wheel test rigs"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Wheels.Sources.PrescribedCarrier\">PrescribedCarrier</a>
moves a wheel carrier along a prescribed path (used by the rigs in
<a href=\"modelica://OmniWheels.Wheels.Examples\">Examples</a>).
</p>
</html>"));
end Sources;
