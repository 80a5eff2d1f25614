within OmniWheels.Icons;
partial block Kinematics "Icon for kinematics blocks (signals in, signals out)"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid),
      Line(points={{-60,-40},{-60,40},{0,40},{0,-40},{60,-40},{60,40}}, color={0,0,127}),
      Text(extent={{-150,150},{150,110}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>Icon for a kinematics block: body velocity and wheel speeds as signals.</p>
</html>"));
end Kinematics;
