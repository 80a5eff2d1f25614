within OmniWheels.Icons;
partial block SignalSource "Icon for signal sources (commands as functions of time)"
  extends OmniWheels.Icons.Block;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,68},{-80,-80}}, color={192,192,192}),
      Line(points={{-90,-70},{82,-70}}, color={192,192,192})}),
    Documentation(info="<html>
<p>Icon for a signal source: outputs that are functions of time only (axes of a time plot).</p>
</html>"));
end SignalSource;
