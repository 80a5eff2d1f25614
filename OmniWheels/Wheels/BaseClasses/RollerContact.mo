within OmniWheels.Wheels.BaseClasses;
model RollerContact
  "Normal force of one roller: penetration of its profile, only inside its sector |beta| < pi/n"
  parameter Units.TranslationalSpringConstant cz "Vertical contact stiffness";
  parameter Units.TranslationalDampingConstant dz "Vertical contact damping";
  parameter Units.Radius R "Wheel radius (scales the penetration in the contact condition)";
  input Real cosBeta(unit="1") "cos of the angle between the roller's spoke and the downward direction";
  input Real cosBetaPrev(unit="1") "cosBeta of the previous roller";
  input Real cosBetaNext(unit="1") "cosBeta of the next roller";
  input Units.Length p "Penetration of the roller's profile into the ground";
  input Units.Velocity pDot "Penetration rate";
  output Units.Force fz "Normal force of the ground on the roller (>= 0)";
  output Real share(unit="1") "1 while the roller holds the wheel's contact (inside its sector and below the ground), else 0";
equation
  // One plain relation: the roller touches while it is the lowest one (inside
  // its sector |beta| < pi/n: its spoke is nearer the downward direction than
  // its neighbours') and below the ground. Its zero crossings (hand-over,
  // touch-down, lift-off) are state events; the noEvent inside only keeps min()
  // from adding more. At a hand-over the leaving and the entering roller test
  // the same difference with opposite signs, so both switch at one instant.
  share = if noEvent(min(min(cosBeta - cosBetaPrev, cosBeta - cosBetaNext), p/R)) > 0 then 1 else 0;
  fz = share*noEvent(max(cz*p + dz*pDot, 0));
  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-60},{80,-60}}, color={0,0,0}, thickness=0.5),
      Ellipse(extent={{-40,60},{40,-20}}, lineColor={0,0,0}, fillColor={200,200,200},
        fillPattern=FillPattern.Solid),
      Line(points={{0,-20},{0,-30},{-15,-38},{15,-46},{0,-52},{0,-60}}, color={0,0,0}),
      Text(extent={{-100,100},{100,70}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
The normal force of one roller of an
individual-roller wheel
(<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel\">PartialIndividualRollerWheel</a>):
a spring and damper on the penetration <code>p</code> of the roller's profile,
that never pull and act only while the roller is the lowest one, i.e. inside
its sector |beta| &lt; pi/n. The condition is one plain relation, so touch-down,
lift-off and the hand-over to the next roller are state events located by the
solver; at a hand-over the leaving and the entering roller test the same
difference with opposite signs and switch at one instant. <code>share</code>
is 1 while the roller holds the contact, else 0: a wheel that passes one
contact state on from roller to roller
(<a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a>)
selects the roller with it.
</p>
</html>"));
end RollerContact;
