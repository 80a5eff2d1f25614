within OmniWheels.Interfaces;
connector RealOutput = output Real "'output Real' as connector"
  annotation (
    defaultComponentName="y",
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Polygon(points={{-100,50},{0,0},{-100,-50},{-100,50}}, lineColor={0,0,127},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid),
      Text(extent={{30,110},{30,60}}, textColor={0,0,127}, textString="%name")}),
    Documentation(info="<html>
<p>
Connector with one output signal of type <code>Real</code>, like
<code>Modelica.Blocks.Interfaces.RealOutput</code>.
</p>
</html>"));
