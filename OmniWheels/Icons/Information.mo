within OmniWheels.Icons;
partial class Information "Icon for documentation-only classes"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(lineColor={75,138,73}, fillColor={75,138,73},
        fillPattern=FillPattern.Solid, extent={{-100,-100},{100,100}}),
      Polygon(origin={-4,6}, fillColor={255,255,255}, pattern=LinePattern.None,
        fillPattern=FillPattern.Solid, points={{-15,-50},{15,-50},{15,20},{-15,20},{-15,-50}}),
      Ellipse(origin={-4,6}, fillColor={255,255,255}, pattern=LinePattern.None,
        fillPattern=FillPattern.Solid, extent={{-15,35},{15,65}})}),
    Documentation(info="<html>
<p>Icon for a class that only holds documentation.</p>
</html>"));
end Information;
