within OmniWheels.Wheels.Sources;
model FreeCarrier
  "Point mass that carries a wheel at a fixed height and yaw, free to move in the ground plane"
  parameter Units.Mass m = 10 "Mass carried by the wheel (> 0)" annotation (Dialog(group="Body"));
  parameter Units.Height height = 0.095 "Height of the carrier origin (the wheel centre)"
    annotation (Dialog(group="Body"));
  parameter Units.Angle yaw = 0 "Yaw angle of the carrier about world z" annotation (Dialog(group="Body"));
  parameter Units.Velocity v0[2] = {1, 0} "Horizontal velocity at the start, world axes"
    annotation (Dialog(group="Initialization"));

  OmniWheels.Interfaces.Carrier carrier "Carrier of the wheel"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-100})));
  Units.Position r[2](each start=0, each fixed=true) "Horizontal position, world axes";
  Units.Velocity v[2](start=v0, each fixed=true) "Horizontal velocity, world axes";

equation
  assert(m > 0, "m = " + String(m) + " kg is invalid: the carried mass must be > 0");
  der(r) = v;
  // carrier.f is the force the wheel exerts on this mass (flow into it).
  m*der(v) = carrier.f[1:2];
  carrier.r_0 = {r[1], r[2], height};
  carrier.angles = {yaw, 0, 0};

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-80,60},{80,-60}}, lineColor={0,0,0}, fillColor={255,213,170},
        fillPattern=FillPattern.Solid),
      Text(extent={{-80,30},{80,-30}}, textColor={0,0,0}, textString="m=%m"),
      Text(extent={{-150,100},{150,70}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
A mass <code>m</code> that moves freely in the ground plane and carries a wheel
at a fixed height (the vertical reaction is taken by the prescription) and yaw.
Its kinetic energy <code>m/2*|v|^2</code> and the wheel's spin energy are the
energy of a coasting wheel.
</p>
</html>"));
end FreeCarrier;
