within OmniWheels.Wheels.Sources;
model PrescribedCarrier
  "Moves a wheel carrier at a constant height and yaw, accelerating from rest to a constant ground velocity"

  parameter Units.Velocity velocity[2] = {1, 0}
    "Final horizontal velocity of the carrier origin {vx, vy}, world axes"
    annotation (Dialog(group="Motion"));
  parameter Units.Time rampTime = 0.5
    "Time in which the velocity rises linearly from 0 (>= 0; 0: start at full velocity)"
    annotation (Dialog(group="Motion"));
  parameter Units.Position position0[2] = {0, 0} "Horizontal position at the start, world axes"
    annotation (Dialog(group="Motion"));
  parameter Units.Height height = 0.1 "Height of the carrier origin (the wheel centre) above the ground"
    annotation (Dialog(group="Motion"));
  parameter Units.Angle yaw = 0 "Yaw angle of the carrier about world z"
    annotation (Dialog(group="Motion"));

  OmniWheels.Interfaces.Carrier carrier "Moved carrier"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-100})));
  Units.Velocity v[2] "Horizontal velocity of the carrier origin";

equation
  assert(rampTime >= 0, "rampTime = " + String(rampTime) + " s is invalid: it must be >= 0");
  // Written out rather than through a function, so that a tool reducing the
  // index (the wheel differentiates carrier.r_0) needs no derivative annotation.
  v = velocity*(if time < rampTime then time/rampTime else 1);
  carrier.r_0[1:2] = position0 + velocity*(if time < rampTime then time^2/(2*rampTime) else time - rampTime/2);
  carrier.r_0[3] = height;
  carrier.angles = {yaw, 0, 0};

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,60},{80,-60}}, lineColor={0,0,0}, fillColor={255,213,170},
        fillPattern=FillPattern.Solid),
      Line(points={{-60,0},{50,0}}, color={0,0,0}, thickness=0.5),
      Polygon(points={{50,10},{70,0},{50,-10},{50,10}}, lineColor={0,0,0}, fillColor={0,0,0},
        fillPattern=FillPattern.Solid),
      Text(extent={{-150,100},{150,70}}, textColor={0,0,255}, textString="%name"),
      Text(extent={{-80,-20},{80,-50}}, textColor={0,0,0}, textString="h=%height")}),
    Documentation(info="<html>
<p>
Prescribes the motion of a wheel carrier: constant height and yaw, and a
horizontal velocity that rises linearly from rest to <code>velocity</code>
within <code>rampTime</code> (a time event at its end), so that a rig starts
from rest rather than in rolling equilibrium. The carrier's cut-force and
cut-torque are what it takes to move the wheel so.
</p>
</html>"));
end PrescribedCarrier;
