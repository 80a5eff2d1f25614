within OmniWheels.Blocks;
package Sources "Signal sources: constant and ramp"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
Signal sources as <code>Modelica.Blocks.Sources</code>:
<a href=\"modelica://OmniWheels.Blocks.Sources.Constant\">Constant</a> and
<a href=\"modelica://OmniWheels.Blocks.Sources.Ramp\">Ramp</a>. The wheel rigs
command their drives with them.
</p>
</html>"));
end Sources;
