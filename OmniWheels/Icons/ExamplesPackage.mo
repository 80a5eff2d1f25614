within OmniWheels.Icons;
partial package ExamplesPackage "Icon for packages containing runnable examples"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Polygon(origin={8,14}, lineColor={78,138,73}, fillColor={78,138,73},
        pattern=LinePattern.None, fillPattern=FillPattern.Solid,
        points={{-58,46},{42,-14},{-58,-74},{-58,46}})}),
    Documentation(info="<html>
<p>Icon for a package of runnable examples.</p>
</html>"));
end ExamplesPackage;
