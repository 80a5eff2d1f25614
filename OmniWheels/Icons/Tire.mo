within OmniWheels.Icons;
partial model Tire "Icon for tire models"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0},
        fillColor={40,40,40}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,0},
        fillColor={215,215,215}, fillPattern=FillPattern.Solid),
      Line(points={{-100,-80},{100,-80}}, color={0,0,0}, thickness=0.5),
      Text(extent={{-150,130},{150,95}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>Icon for a tire (contact force) model.</p>
</html>"));
end Tire;
