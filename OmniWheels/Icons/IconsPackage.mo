within OmniWheels.Icons;
partial package IconsPackage "Icon for packages containing icons"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Ellipse(extent={{-40,40},{40,-40}}, lineColor={128,128,128},
        fillColor={215,215,215}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Icon for the package of icons.</p>
</html>"));
end IconsPackage;
