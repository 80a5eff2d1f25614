within OmniWheels.Icons;
partial model RegularWheel "Icon for a regular wheel: a tire on a rim"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0}, fillColor={40,40,40},
        fillPattern=FillPattern.Solid),
      Ellipse(extent={{-50,50},{50,-50}}, lineColor={0,0,0}, fillColor={215,215,215},
        fillPattern=FillPattern.Solid),
      Ellipse(extent={{-12,12},{12,-12}}, lineColor={95,95,95}, fillColor={160,160,164},
        fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Icon for a regular wheel: a black tire on a light rim, no rollers.</p>
</html>"));
end RegularWheel;
