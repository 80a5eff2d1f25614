within OmniWheels.Verification.Components;
model SpringDamper "Linear planar spring and damper in x, y and phi between two frames"
  extends OmniWheels.Interfaces.PartialTwoFrames;
  parameter Units.TranslationalSpringConstant c(min=0, start=1)
    "Spring constant, in world x and in world y" annotation (Dialog(group="Translational"));
  parameter Units.TranslationalDampingConstant d(min=0, start=0)
    "Damping constant, in world x and in world y" annotation (Dialog(group="Translational"));
  parameter Units.RotationalSpringConstant c_phi(min=0)=0 "Rotational spring constant"
    annotation (Dialog(group="Rotational"));
  parameter Units.RotationalDampingConstant d_phi(min=0)=0 "Rotational damping constant"
    annotation (Dialog(group="Rotational"));
  Units.Position dx "Relative displacement in world x (= frame_b.x - frame_a.x)";
  Units.Position dy "Relative displacement in world y (= frame_b.y - frame_a.y)";
  Units.Angle dphi "Relative angle (= frame_b.phi - frame_a.phi)";
  Units.Force fx "Force in world x exerted on the spring at frame_b (= frame_b.fx)";
  Units.Force fy "Force in world y exerted on the spring at frame_b (= frame_b.fy)";
  Units.Torque t "Torque exerted on the spring at frame_b (= frame_b.t)";
equation
  dx = frame_b.x - frame_a.x;
  dy = frame_b.y - frame_a.y;
  dphi = frame_b.phi - frame_a.phi;
  fx = c*dx + d*der(dx);
  fy = c*dy + d*der(dy);
  t = c_phi*dphi + d_phi*der(dphi);
  frame_b.fx = fx;
  frame_b.fy = fy;
  frame_b.t = t;
  // Massless element: forces and moments (taken about frame_a) balance.
  frame_a.fx = -fx;
  frame_a.fy = -fy;
  frame_a.t = -t - (dx*fy - dy*fx);

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-100,40},{-60,40},{-50,60},{-30,20},{-10,60},{10,20},{30,60},
        {50,20},{60,40},{100,40}}, color={0,0,0}),
      Line(points={{-100,-40},{-20,-40}}, color={0,0,0}),
      Rectangle(extent={{-20,-20},{40,-60}}, lineColor={0,0,0}),
      Line(points={{0,-40},{100,-40}}, color={0,0,0}),
      Line(points={{-100,40},{-100,-40}}), Line(points={{100,40},{100,-40}}),
      Text(extent={{-150,100},{150,70}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
Massless linear spring and damper acting separately in world x, world y
and about z, with zero unstretched length:
</p>
<pre>
  frame_b.fx = c*dx + d*der(dx),  dx = frame_b.x - frame_a.x
  frame_b.fy = c*dy + d*der(dy),  dy = frame_b.y - frame_a.y
  frame_b.t  = c_phi*dphi + d_phi*der(dphi)
</pre>
<p>
<code>frame_b.fx</code> is the force exerted on the spring at
<code>frame_b</code>, so the spring pulls the body at <code>frame_b</code> with
<code>-frame_b.fx</code> towards <code>frame_a</code>. The reaction at
<code>frame_a</code> closes the force and moment balance (moments about
<code>frame_a</code>). This is a test element, not PlanarMechanics' distance
spring: its stiffness is the same in every direction only because x and y
act independently.
</p>
</html>"));
end SpringDamper;
