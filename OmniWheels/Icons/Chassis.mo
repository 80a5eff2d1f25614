within OmniWheels.Icons;
partial model Chassis "Icon for a vehicle chassis (rigid body carrying wheels)"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-90,50},{90,-40}}, lineColor={0,0,0}, fillColor={255,170,85},
        fillPattern=FillPattern.Solid, radius=10),
      Ellipse(extent={{-8,12},{8,-4}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Line(points={{0,4},{40,4}}, color={0,0,0}),
      Line(points={{0,4},{0,40}}, color={0,0,0}),
      Text(extent={{-150,100},{150,60}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>Icon for a chassis: a rigid body that carries wheels at its mounts.</p>
</html>"));
end Chassis;
