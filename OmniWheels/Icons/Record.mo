within OmniWheels.Icons;
partial record Record "Icon for records"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={0,0,0}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid, extent={{-100,-100},{100,50}}),
      Rectangle(lineColor={0,0,0}, fillColor={175,175,255},
        fillPattern=FillPattern.Solid, extent={{-100,50},{100,100}}),
      Line(points={{-100,0},{100,0}}), Line(points={{-100,-50},{100,-50}}),
      Line(points={{0,50},{0,-100}})}),
    Documentation(info="<html>
<p>Icon for a record (a set of parameters).</p>
</html>"));
end Record;
