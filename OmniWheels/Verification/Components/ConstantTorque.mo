within OmniWheels.Verification.Components;
model ConstantTorque "Constant torque, not dependent on speed"
  extends OmniWheels.Interfaces.PartialOneFlange;
  parameter Units.Torque tau_constant
    "Constant torque exerted on the connected flange (positive accelerates it in +phi)";
  Units.Torque tau "Torque exerted on the connected flange";
equation
  tau = tau_constant;
  // The source exerts tau on its neighbour, so the flow into the source is -tau.
  flange.tau = -tau;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,0},{90,0}}, color={0,0,0}),
      Polygon(points={{90,0},{60,12},{60,-12},{90,0}}, lineColor={0,0,0},
        fillColor={0,0,0}, fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,60}}, textColor={0,0,255}, textString="%name"),
      Text(extent={{-150,-30},{150,-60}}, textColor={0,0,0}, textString="%tau_constant")}),
    Documentation(info="<html>
<p>
Torque source without support, as
<code>Modelica.Mechanics.Rotational.Sources.ConstantTorque</code> with
<code>useSupport=false</code>: it exerts the torque <code>tau_constant</code> on
the flange it is connected to, hence <code>flange.tau = -tau_constant</code>
(flows are positive into the component).
</p>
</html>"));
end ConstantTorque;
