within OmniWheels.Verification;
model PlanarSpringDamper "Planar body released from an offset on a spring-damper to a fixed frame"
  extends OmniWheels.Icons.VerificationModel;
  parameter Units.Mass m=1 "Mass of the body" annotation (Dialog(group="Body"));
  parameter Units.Inertia I(min=0)=0.1 "Moment of inertia of the body about +z"
    annotation (Dialog(group="Body"));
  parameter Units.TranslationalSpringConstant c(min=0)=100
    "Spring constant in x and in y" annotation (Dialog(group="Spring-damper"));
  parameter Units.TranslationalDampingConstant d(min=0)=2
    "Damping constant in x and in y" annotation (Dialog(group="Spring-damper"));
  parameter Units.RotationalSpringConstant c_phi(min=0)=10
    "Rotational spring constant" annotation (Dialog(group="Spring-damper"));
  parameter Units.RotationalDampingConstant d_phi(min=0)=0.2
    "Rotational damping constant" annotation (Dialog(group="Spring-damper"));
  parameter Units.Position x0=0.1 "Initial x-offset of the body from the fixed frame"
    annotation (Dialog(group="Initialization"));
  parameter Units.Position y0=-0.05 "Initial y-offset of the body from the fixed frame"
    annotation (Dialog(group="Initialization"));
  parameter Units.Angle phi0=0.2 "Initial angle of the body"
    annotation (Dialog(group="Initialization"));

  OmniWheels.Verification.Components.Fixed fixed
    annotation (Placement(transformation(extent={{-60,-30},{-40,-10}})));
  OmniWheels.Verification.Components.SpringDamper springDamper(
    c=c, d=d, c_phi=c_phi, d_phi=d_phi)
    annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
  OmniWheels.Verification.Components.Body body(
    m=m,
    I=I,
    x(start=x0, fixed=true),
    y(start=y0, fixed=true),
    phi(start=phi0, fixed=true),
    vx(start=0, fixed=true),
    vy(start=0, fixed=true),
    w(start=0, fixed=true))
    annotation (Placement(transformation(extent={{20,-10},{40,10}})));
equation
  connect(fixed.frame, springDamper.frame_a)
    annotation (Line(points={{-50,-10},{-50,0},{-20,0}}, color={95,95,95}));
  connect(springDamper.frame_b, body.frame_a)
    annotation (Line(points={{0,0},{20,0}}, color={95,95,95}));

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
    experiment(StartTime=0, StopTime=3, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<h4>Setup</h4>
<p>
A planar <code>body</code> (mass <code>m</code> = 1 kg, inertia
<code>I</code> = 0.1 kg.m2) is tied by a <code>springDamper</code>
(<code>c</code> = 100 N/m and <code>d</code> = 2 N.s/m in world x and in
world y, <code>c_phi</code> = 10 N.m/rad and <code>d_phi</code> = 0.2 N.m.s/rad
about z) to a <code>fixed</code> frame at the origin, and released at rest
from <code>x0</code> = 0.1 m, <code>y0</code> = -0.05 m, <code>phi0</code> =
0.2 rad. The three directions are uncoupled oscillators.
</p>
<h4>Closed-form solution</h4>
<p>For each coordinate q with initial value q0 (q0 = x0, y0 with
<code>k = c</code>, <code>b = d</code>, <code>M = m</code>; q0 = phi0 with
<code>k = c_phi</code>, <code>b = d_phi</code>, <code>M = I</code>), underdamped
(&zeta; &lt; 1):</p>
<pre>
  w0 = sqrt(k/M),  zeta = b/(2*sqrt(k*M)),  wd = w0*sqrt(1 - zeta^2)
  q(t) = exp(-zeta*w0*t) * (q0*cos(wd*t) + zeta*w0*q0/wd*sin(wd*t))
  der(q)(t) = -q0*w0^2/wd * exp(-zeta*w0*t) * sin(wd*t)
</pre>
<p>
With the defaults all three have <code>w0</code> = 10 rad/s and
<code>zeta</code> = 0.1. The reaction at the fixed frame is
<code>fixed.frame.fx = c*x + d*vx</code> (the force the spring pulls the
ground with), and likewise in y.
</p>
<h4>Signals to compare</h4>
<p><code>body.x</code>, <code>body.y</code>, <code>body.phi</code>,
<code>body.vx</code>, <code>body.vy</code>, <code>body.w</code>.</p>
</html>"));
end PlanarSpringDamper;
