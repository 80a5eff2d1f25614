within OmniWheels.Icons;
partial package Package "Icon for standard packages"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25)}),
    Documentation(info="<html>
<p>Icon for a package that groups classes.</p>
</html>"));
end Package;
