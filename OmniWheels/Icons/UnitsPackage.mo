within OmniWheels.Icons;
partial package UnitsPackage "Icon for packages containing type definitions"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Text(extent={{-90,-60},{90,60}}, textColor={128,128,128}, textString="SI")}),
    Documentation(info="<html>
<p>Icon for a package of type (unit) definitions.</p>
</html>"));
end UnitsPackage;
