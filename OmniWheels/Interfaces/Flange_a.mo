within OmniWheels.Interfaces;
connector Flange_a "One-dimensional rotational flange of a shaft (filled icon)"
  Units.Angle phi "Absolute rotation angle of the flange";
  flow Units.Torque tau "Cut-torque in the flange, positive into the component";

  annotation (
    defaultComponentName="flange_a",
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0},
        fillColor={128,128,128}, fillPattern=FillPattern.Solid)}),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0},
        fillColor={128,128,128}, fillPattern=FillPattern.Solid),
      Text(extent={{-160,90},{40,50}}, textColor={0,0,0}, textString="%name")}),
    Documentation(info="<html>
<p>
Rotational flange with the variables of
<code>Modelica.Mechanics.Rotational.Interfaces.Flange_a</code>: the absolute
angle <code>phi</code> and the cut-torque <code>tau</code>, positive when it
flows into the component (i.e. <code>tau</code> is the torque the rest of the
model exerts on the component through this flange). Drawn filled.
Balanced: 1 potential, 1 flow variable.
</p>
</html>"));
end Flange_a;
