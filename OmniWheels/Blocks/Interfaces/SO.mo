within OmniWheels.Blocks.Interfaces;
partial block SO "Single output continuous block"
  extends OmniWheels.Icons.Block;

  OmniWheels.Interfaces.RealOutput y "Output signal"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

  annotation (Documentation(info="<html>
<p>
A block with one <code>Real</code> output <code>y</code> on its right side, as
<code>Modelica.Blocks.Interfaces.SO</code>. The output has the unit of the
input it is connected to.
</p>
</html>"));
end SO;
