within OmniWheels.Icons;
partial model Example "Icon for runnable examples"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(lineColor={75,138,73}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid, extent={{-100,-100},{100,100}}),
      Polygon(lineColor={0,0,255}, fillColor={75,138,73}, pattern=LinePattern.None,
        fillPattern=FillPattern.Solid, points={{-36,60},{64,0},{-36,-60},{-36,60}})}),
    Documentation(info="<html>
<p>Icon for a runnable example model; it has an <code>experiment</code> annotation.</p>
</html>"));
end Example;
