within OmniWheels.Tires.Examples;
model TireLiftOff "Tire on the rig, driven and side-slipping, lifted off the ground"
  extends OmniWheels.Tires.Examples.TireOnRig(sx0=0.1, sxRate=0, sy0=0.05, tLift=0.5);

  annotation (
    experiment(StartTime=0, StopTime=1.5, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Tires.Examples.TireOnRig\">TireOnRig</a> with a
driving slip of 0.1 and a lateral slip of 0.05 at 3000 N; from
<code>t = 0.5</code> s the wheel centre rises at 0.05 m/s. The static
penetration of 15 mm is gone at <code>t = 0.8</code> s, but the contact damper
unloads the tire a little earlier: the normal force <code>tire.fz</code> drops
with the spring and the damper until it reaches zero, and never pulls. Plot
<code>tire.fz</code>, <code>tire.fx</code>, <code>tire.fy</code> and
<code>tire.p</code> (the penetration): all forces are zero from the moment the
normal force is zero.
</p>
</html>"));
end TireLiftOff;
