within OmniWheels.Verification;
model InertiaConstantTorque "Inertia accelerated from rest by a constant torque"
  extends OmniWheels.Icons.VerificationModel;
  parameter Units.Inertia J(min=0)=2 "Moment of inertia"
    annotation (Dialog(group="Inertia"));
  parameter Units.Torque tau=3 "Torque exerted on the inertia"
    annotation (Dialog(group="Load"));

  OmniWheels.Verification.Components.Inertia inertia(
    J=J,
    phi(fixed=true, start=0),
    w(fixed=true, start=0))
    annotation (Placement(transformation(extent={{10,-10},{30,10}})));
  OmniWheels.Verification.Components.ConstantTorque constantTorque(tau_constant=tau)
    annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
equation
  connect(constantTorque.flange, inertia.flange_a)
    annotation (Line(points={{-10,0},{10,0}}, color={0,0,0}));

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}})),
    experiment(StartTime=0, StopTime=2, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<h4>Setup</h4>
<p>
An <code>inertia</code> (moment of inertia <code>J</code>, default 2 kg.m2),
at rest at <code>phi = 0</code>, is driven through a connected flange by a
<code>constantTorque</code> source exerting <code>tau</code> (default 3 N.m).
<code>inertia.flange_b</code> is free (zero torque).
</p>
<h4>Closed-form solution</h4>
<pre>
  inertia.w(t)   = tau/J * t
  inertia.phi(t) = tau/(2*J) * t^2
  inertia.flange_a.tau = tau,  constantTorque.flange.tau = -tau
</pre>
<p>
With the defaults, at <code>t = 2 s</code>: <code>w = 3 rad/s</code>,
<code>phi = 3 rad</code>.
A wrong flow sign in a connection shows as <code>w</code> running backwards;
a lost parameter binding as the default slope 1.5 rad/s2 after changing
<code>J</code> or <code>tau</code>.
</p>
<h4>Signals to compare</h4>
<p><code>inertia.phi</code>, <code>inertia.w</code>.</p>
</html>"));
end InertiaConstantTorque;
