within OmniWheels.Blocks.Sources;
block Constant "Constant output signal"
  extends OmniWheels.Blocks.Interfaces.SO;

  parameter Real k = 1 "Constant output value (in the unit of the connected input)";

equation
  y = k;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}),
      Line(points={{-90,-70},{90,-70}}, color={192,192,192}),
      Line(points={{-80,20},{80,20}}, color={0,0,127}, thickness=0.5),
      Text(extent={{-150,-110},{150,-140}}, textColor={0,0,0}, textString="k=%k")}),
    Documentation(info="<html>
<p>
The output is <code>y = k</code> at all times, as
<code>Modelica.Blocks.Sources.Constant</code>.
</p>
</html>"));
end Constant;
