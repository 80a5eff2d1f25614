within OmniWheels.Icons;
partial package VerificationPackage "Icon for packages containing verification models"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(lineColor={200,200,200}, fillColor={248,248,248},
        fillPattern=FillPattern.HorizontalCylinder, extent={{-100,-100},{100,100}}, radius=25),
      Rectangle(lineColor={128,128,128}, extent={{-100,-100},{100,100}}, radius=25),
      Polygon(lineColor={0,0,0}, fillColor={0,140,72}, fillPattern=FillPattern.Solid,
        points={{-60,0},{-40,20},{-10,-10},{50,50},{70,30},{-10,-50},{-60,0}})}),
    Documentation(info="<html>
<p>Icon for a package of verification models (models with closed-form or independently computed solutions).</p>
</html>"));
end VerificationPackage;
