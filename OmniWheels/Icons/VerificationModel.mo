within OmniWheels.Icons;
partial model VerificationModel "Icon for verification models with a known solution"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(lineColor={0,140,72}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid, extent={{-100,-100},{100,100}}),
      Polygon(lineColor={0,0,0}, fillColor={0,140,72}, fillPattern=FillPattern.Solid,
        points={{-60,0},{-40,20},{-10,-10},{50,50},{70,30},{-10,-50},{-60,0}})}),
    Documentation(info="<html>
<p>Icon for a model with a closed-form (or independently computed) solution, used to check a simulation tool chain.</p>
</html>"));
end VerificationModel;
