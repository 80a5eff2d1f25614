within OmniWheels.Icons;
partial package BaseClasses "Icon for packages containing base classes"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Ellipse(extent={{-30,-30},{30,30}}, lineColor={128,128,128},
        fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>Icon for a package of partial or internal base classes that users do not normally instantiate.</p>
</html>"));
end BaseClasses;
