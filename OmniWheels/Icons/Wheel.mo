within OmniWheels.Icons;
partial model Wheel "Icon for wheels"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0},
        fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-30,30},{30,-30}}, lineColor={0,0,0},
        fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Polygon(points={{-70,10},{-50,60},{-36,54},{-56,4},{-70,10}}, lineColor={0,0,0},
        fillColor={160,160,164}, fillPattern=FillPattern.Solid),
      Polygon(points={{50,-60},{70,-10},{56,-4},{36,-54},{50,-60}}, lineColor={0,0,0},
        fillColor={160,160,164}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Icon for a wheel model (hub and rollers).</p>
</html>"));
end Wheel;
