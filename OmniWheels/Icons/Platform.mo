within OmniWheels.Icons;
partial model Platform "Icon for vehicle platforms"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-60,70},{60,-70}}, lineColor={0,0,0},
        fillColor={255,170,85}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-90,70},{-60,20}}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{60,70},{90,20}}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{-90,-20},{-60,-70}}, fillColor={64,64,64}, fillPattern=FillPattern.Solid),
      Rectangle(extent={{60,-20},{90,-70}}, fillColor={64,64,64}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Icon for a vehicle platform (chassis with wheels).</p>
</html>"));
end Platform;
