within OmniWheels.Icons;
partial block Block "Icon for signal blocks"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,127}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid),
      Text(extent={{-150,150},{150,110}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>Icon for a signal block (inputs and outputs are signals, drawn blue), as <code>Modelica.Blocks.Icons.Block</code>.</p>
</html>"));
end Block;
