within OmniWheels.Verification.Components;
model Body "Planar rigid body with mass and inertia"
  extends OmniWheels.Interfaces.PartialOneFrame;
  parameter Units.Mass m(start=1) "Mass of the body" annotation (Dialog(group="Inertia"));
  parameter Units.Inertia I(min=0, start=0.1) "Moment of inertia about the centre of mass, about +z"
    annotation (Dialog(group="Inertia"));
  parameter Units.Acceleration gx=0 "Gravity in world x (zero on level ground)"
    annotation (Dialog(group="Gravity"));
  parameter Units.Acceleration gy=0 "Gravity in world y (zero on level ground)"
    annotation (Dialog(group="Gravity"));
  Units.Position x(start=0) "x-position of the centre of mass, in world axes";
  Units.Position y(start=0) "y-position of the centre of mass, in world axes";
  Units.Angle phi(start=0) "Rotation angle about world +z";
  Units.Velocity vx(start=0) "Velocity in world x (= der(x))";
  Units.Velocity vy(start=0) "Velocity in world y (= der(y))";
  Units.AngularVelocity w(start=0) "Angular velocity about +z (= der(phi))";
  Units.Acceleration ax "Acceleration in world x";
  Units.Acceleration ay "Acceleration in world y";
  Units.AngularAcceleration z "Angular acceleration about +z";
equation
  // frame_a sits at the centre of mass, so the frame force exerts no moment.
  frame_a.x = x;
  frame_a.y = y;
  frame_a.phi = phi;
  vx = der(x);
  vy = der(y);
  w = der(phi);
  ax = der(vx);
  ay = der(vy);
  z = der(w);
  m*ax = frame_a.fx + m*gx;
  m*ay = frame_a.fy + m*gy;
  I*z = frame_a.t;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,20},{-20,-20}}, fillColor={175,175,175},
        fillPattern=FillPattern.HorizontalCylinder),
      Ellipse(extent={{-40,60},{80,-60}}, lineColor={0,0,0},
        fillColor={0,127,255}, fillPattern=FillPattern.Sphere),
      Text(extent={{-150,100},{150,70}}, textColor={0,0,255}, textString="%name"),
      Text(extent={{-150,-70},{150,-100}}, textColor={0,0,0}, textString="m=%m")}),
    Documentation(info="<html>
<p>
Rigid body in the plane with its centre of mass at <code>frame_a</code>, as
<code>PlanarMechanics.Parts.Body</code>: three degrees of freedom
(<code>x</code>, <code>y</code>, <code>phi</code>), resolved in world axes,
with Newton's and Euler's equations
</p>
<pre>
  m*der(vx) = frame_a.fx + m*gx
  m*der(vy) = frame_a.fy + m*gy
  I*der(w)  = frame_a.t
</pre>
<p>
(the frame force and torque are exerted on the body, positive into it).
Initial values are set by the user with <code>fixed=true</code> modifiers.
</p>
</html>"));
end Body;
