within OmniWheels.Interfaces;
connector Frame_a "Coordinate system fixed to the component with one cut-force and cut-torque (filled icon)"
  extends OmniWheels.Interfaces.Frame;

  annotation (
    defaultComponentName="frame_a",
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-40,100},{40,-100}}, lineColor={95,95,95},
        fillColor={95,95,95}, fillPattern=FillPattern.Solid, lineThickness=0.5)}),
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-12,40},{12,-40}}, lineColor={95,95,95},
        fillColor={95,95,95}, fillPattern=FillPattern.Solid),
      Text(extent={{-140,-50},{140,-88}}, textColor={0,0,0}, textString="%name")}),
    Documentation(info="<html>
<p>
Planar frame connector (see <a href=\"modelica://OmniWheels.Interfaces.Frame\">Frame</a>),
drawn filled. Same variables as <code>PlanarMechanics.Interfaces.Frame_a</code>:
position <code>x</code>, <code>y</code> and angle <code>phi</code>; cut-force
<code>fx</code>, <code>fy</code> and cut-torque <code>t</code>, in world axes,
flows positive into the component.
</p>
</html>"));
end Frame_a;
