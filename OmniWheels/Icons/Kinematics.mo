within OmniWheels.Icons;
partial block Kinematics "Icon for kinematics blocks (body velocity and wheel speeds)"
  extends OmniWheels.Icons.Block;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-40,50},{40,-50}}, lineColor={0,0,127}, radius=10),
      Rectangle(extent={{-56,46},{-40,18}}, lineColor={0,0,127}, fillColor={0,0,127},
        fillPattern=FillPattern.Solid),
      Rectangle(extent={{40,46},{56,18}}, lineColor={0,0,127}, fillColor={0,0,127},
        fillPattern=FillPattern.Solid),
      Rectangle(extent={{-56,-18},{-40,-46}}, lineColor={0,0,127}, fillColor={0,0,127},
        fillPattern=FillPattern.Solid),
      Rectangle(extent={{40,-18},{56,-46}}, lineColor={0,0,127}, fillColor={0,0,127},
        fillPattern=FillPattern.Solid),
      Line(points={{0,-20},{0,30}}, color={0,0,127}, thickness=0.5, arrow={Arrow.None, Arrow.Filled})}),
    Documentation(info="<html>
<p>
Icon for a kinematics block of a platform (inverse kinematics: body velocity
command to wheel speed commands; forward kinematics: wheel speeds to body
velocity): a platform seen from above with its velocity arrow.
</p>
</html>"));
end Kinematics;
