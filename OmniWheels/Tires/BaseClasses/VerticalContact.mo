within OmniWheels.Tires.BaseClasses;
model VerticalContact "Normal force from penetration: spring and damper that never pull"
  parameter Units.TranslationalSpringConstant c "Vertical stiffness (>= 0)"
    annotation (Dialog(group="Vertical contact"));
  parameter Units.TranslationalDampingConstant d "Vertical damping (>= 0)"
    annotation (Dialog(group="Vertical contact"));
  parameter String cName = "c" "Name of c in messages, e.g. \"data.cz\"";
  parameter String dName = "d" "Name of d in messages, e.g. \"data.dz\"";

  input Units.Length p "Penetration of the tire into the ground (> 0 in contact; set by the enclosing model)";
  input Units.Velocity pDot "Penetration rate (= der(p); set by the enclosing model)";
  Units.Force Fz "Normal force of the ground on the tire (>= 0, upwards)";

equation
  assert(c >= 0, cName + " = " + String(c)
    + " N/m is invalid: the vertical contact stiffness must be >= 0");
  assert(d >= 0, dName + " = " + String(d)
    + " N.s/m is invalid: the vertical contact damping must be >= 0");
  // Touch-down and lift-off are physical events: plain if, no noEvent, so that
  // the solver locates them. The max() keeps the damper from pulling the tire
  // down while it springs back out of the ground.
  Fz = if p > 0 then max(c*p + d*pDot, 0) else 0;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-60},{80,-60}}, color={0,0,0}, thickness=0.5),
      Line(points={{0,-60},{0,-40},{-20,-30},{20,-10},{-20,10},{0,20},{0,60}}, color={0,0,0}),
      Text(extent={{-100,100},{100,70}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
Compliant contact of the tire with flat ground (the \"collision\" of the
paper's tire model): with the penetration <code>p</code> (positive when the
unloaded tire would reach below the ground) and its rate <code>pDot</code>,
</p>
<pre>
  Fz = max(c*p + d*pDot, 0)   if p &gt; 0
  Fz = 0                      otherwise (lifted off)
</pre>
<p>
The normal force never pulls: when the tire springs back faster than the
spring pushes, the damper would pull, and <code>max</code> cuts that off.
Touch-down and lift-off are state events (<code>p = 0</code>, plain
<code>if</code>), as they are physical events; so is the moment the damper would
start pulling. Both are located by a solver with event detection.
</p>
</html>"));
end VerticalContact;
