within OmniWheels.Tires.Interfaces;
partial model PartialTire
  "Interface of a tire model: contact kinematics in TYDEX W axes in, contact forces out"
  extends OmniWheels.Icons.Tire;

  parameter OmniWheels.Tires.Records.TireData data "Tire data"
    annotation (Dialog(group="Tire data"));

  OmniWheels.Interfaces.RealInput vx(final quantity="Velocity", final unit="m/s")
    "Velocity of the wheel centre along We_x (forward, in the wheel plane)"
    annotation (Placement(transformation(extent={{-140,60},{-100,100}})));
  OmniWheels.Interfaces.RealInput vy(final quantity="Velocity", final unit="m/s")
    "Velocity of the wheel centre along We_y (lateral, to the left)"
    annotation (Placement(transformation(extent={{-140,20},{-100,60}})));
  OmniWheels.Interfaces.RealInput vz(final quantity="Velocity", final unit="m/s")
    "Velocity of the wheel centre along We_z (up, normal to the ground)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  OmniWheels.Interfaces.RealInput h(final quantity="Length", final unit="m")
    "Height of the wheel centre above the ground, along We_z"
    annotation (Placement(transformation(extent={{-140,-60},{-100,-20}})));
  OmniWheels.Interfaces.RealInput omega(final quantity="AngularVelocity", final unit="rad/s")
    "Spin of the wheel about its axis (Ce_y), positive when rolling forward"
    annotation (Placement(transformation(extent={{-140,-100},{-100,-60}})));

  OmniWheels.Interfaces.RealOutput fx(final quantity="Force", final unit="N")
    "Force of the ground on the wheel along We_x, at the contact point"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  OmniWheels.Interfaces.RealOutput fy(final quantity="Force", final unit="N")
    "Force of the ground on the wheel along We_y, at the contact point"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  OmniWheels.Interfaces.RealOutput fz(final quantity="Force", final unit="N")
    "Normal force of the ground on the wheel along We_z (>= 0)"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));

  Units.Radius rD
    "Dynamic rolling radius: rolling speed = rD*|omega|, lever arm of fx about the wheel axis";

  annotation (Documentation(info="<html>
<h4>Frames and signs</h4>
<p>
All vectors are resolved in the TYDEX W axes at the road contact point
(paper, section 2.3.2): <code>We_x</code> forward along the intersection of
the wheel plane and the ground, <code>We_z</code> normal to the ground, up,
<code>We_y = We_z x We_x</code> to the left. The wheel spin
<code>omega</code> is about the wheel axis, positive when the wheel rolls
forward (along +We_x). For a wheel with zero camber on flat ground, the wheel
centre is straight above the contact point at height <code>h</code>.
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Connector</th><th>Meaning</th></tr>
<tr><td>vx, vy, vz</td><td>velocity of the wheel centre relative to the ground</td></tr>
<tr><td>h</td><td>height of the wheel centre above the ground</td></tr>
<tr><td>omega</td><td>wheel spin</td></tr>
<tr><td>fx, fy, fz</td><td>force of the ground <em>on the wheel</em>, acting at the
contact point; <code>fz &gt;= 0</code></td></tr>
</table>
<p>
<code>rD</code> is the dynamic rolling radius the model uses: a free-rolling
wheel has <code>vx = rD*omega</code>, and the longitudinal force exerts the
torque <code>-rD*fx</code> about the wheel axis on the wheel (the enclosing
wheel adds it to the hub).
</p>
<p>
An extending model computes <code>fx</code>, <code>fy</code>, <code>fz</code>
and <code>rD</code> from the inputs and <code>data</code>.
</p>
</html>"));
end PartialTire;
