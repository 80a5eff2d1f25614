within OmniWheels.Icons;
partial package Interfaces "Icon for packages containing interfaces"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Polygon(origin={20,0}, lineColor={64,64,64}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid, points={{-10,70},{10,70},{40,20},{80,20},{80,-20},{40,-20},{10,-70},{-10,-70}}),
      Polygon(fillColor={102,102,102}, pattern=LinePattern.None, fillPattern=FillPattern.Solid,
        points={{-100,20},{-60,20},{-30,70},{-10,70},{-10,-70},{-30,-70},{-60,-20},{-100,-20}})}),
    Documentation(info="<html>
<p>Icon for a package of connectors and partial base classes.</p>
</html>"));
end Interfaces;
