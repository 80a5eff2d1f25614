within OmniWheels.Blocks;
package Interfaces "Partial signal blocks"
  extends OmniWheels.Icons.Interfaces;

  annotation (Documentation(info="<html>
<p>Partial blocks the signal sources are built on, as <code>Modelica.Blocks.Interfaces</code>.</p>
</html>"));
end Interfaces;
