within OmniWheels.Icons;
partial model Drive "Icon for axle drives: a motor with its shaft on the right"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,40},{60,-40}}, lineColor={0,0,0}, fillColor={175,175,175},
        fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{60,10},{100,-10}}, lineColor={0,0,0}, fillColor={95,95,95},
        fillPattern=FillPattern.Solid),
      Rectangle(extent={{-60,-40},{40,-60}}, lineColor={0,0,0}, fillColor={95,95,95},
        fillPattern=FillPattern.Solid),
      Text(extent={{-150,90},{150,50}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>Icon for a drive of a wheel's axle: a motor body on its foot, the driven shaft on the right.</p>
</html>"));
end Drive;
