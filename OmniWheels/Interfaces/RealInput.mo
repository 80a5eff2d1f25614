within OmniWheels.Interfaces;
connector RealInput = input Real "'input Real' as connector"
  annotation (
    defaultComponentName="u",
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}, initialScale=0.2), graphics={
      Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127},
        fillColor={0,0,127}, fillPattern=FillPattern.Solid)}),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}, initialScale=0.2), graphics={
      Polygon(points={{0,50},{100,0},{0,-50},{0,50}}, lineColor={0,0,127},
        fillColor={0,0,127}, fillPattern=FillPattern.Solid),
      Text(extent={{-10,85},{-10,60}}, textColor={0,0,127}, textString="%name")}),
    Documentation(info="<html>
<p>
Connector with one input signal of type <code>Real</code>, like
<code>Modelica.Blocks.Interfaces.RealInput</code>. A signal connector carries no
flow variable and is not subject to the balance rule of physical connectors.
</p>
</html>"));
