within OmniWheels.Icons;
partial function Function "Icon for functions"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(lineColor={108,88,49}, fillColor={255,215,136},
        fillPattern=FillPattern.Solid, extent={{-100,-100},{100,100}}),
      Text(textColor={108,88,49}, extent={{-90,-90},{90,90}}, textString="f")}),
    Documentation(info="<html>
<p>Icon for a function.</p>
</html>"));
end Function;
