within OmniWheels.Icons;
partial model SingleRollerWheel "Icon for a single-roller omni/Mecanum wheel: one roller across the wheel"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-80,80},{80,-80}}, lineColor={0,0,0}, fillColor={64,64,64},
        fillPattern=FillPattern.Solid),
      Rectangle(origin={0,0}, rotation=45, extent={{-22,-92},{22,92}}, radius=20, lineColor={0,0,0},
        fillColor={200,200,200}, fillPattern=FillPattern.HorizontalCylinder),
      Ellipse(extent={{-12,12},{12,-12}}, lineColor={95,95,95}, fillColor={160,160,164},
        fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>
Icon for the single-roller wheel: one continuous roller across the wheel at
the roller angle, the contact the model has (force along the roller axis only).
</p>
</html>"));
end SingleRollerWheel;
