within OmniWheels.Icons;
partial model Wheel "Icon for wheels: the name below; each kind of wheel adds its own look"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-80,80},{80,-80}}, lineColor={160,160,164}, pattern=LinePattern.Dash),
      Rectangle(extent={{-90,6},{-30,-6}}, lineColor={95,95,95}, fillColor={160,160,164},
        fillPattern=FillPattern.Solid),
      Text(extent={{-150,-100},{150,-130}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
Icon shared by all wheels: the axle stub towards the <code>axle</code> flange on
the left and the instance name below (the <code>carrier</code> connector is on
top). The kinds of wheel are told apart by
<a href=\"modelica://OmniWheels.Icons.RegularWheel\">RegularWheel</a> (a tire),
<a href=\"modelica://OmniWheels.Icons.SingleRollerWheel\">SingleRollerWheel</a>
(one continuous roller across the wheel) and
<a href=\"modelica://OmniWheels.Icons.IndividualRollerWheel\">IndividualRollerWheel</a>
(a ring of small rollers).
</p>
</html>"));
end Wheel;
