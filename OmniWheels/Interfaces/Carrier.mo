within OmniWheels.Interfaces;
connector Carrier
  "Wheel carrier in 3D: position and yaw-pitch-roll angles, cut-force and cut-torque in world axes"
  Units.Position r_0[3] "Position vector from the world origin to the carrier origin, resolved in world";
  Units.Angle angles[3]
    "Orientation of the carrier: {yaw psi about world z, pitch theta about the new y, roll phi about the new x}";
  flow Units.Force f[3] "Cut-force acting at the carrier origin, resolved in world, positive into the component";
  flow Units.Torque t[3] "Cut-torque acting about the carrier origin, resolved in world, positive into the component";

  annotation (
    defaultComponentName="carrier",
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-20,100},{20,-100}}, lineColor={95,95,95},
        fillColor={255,213,170}, fillPattern=FillPattern.Solid, lineThickness=0.5)}),
    Documentation(info="<html>
<p>
The connector by which a wheel is mounted on a vehicle body that moves in
heave, roll and pitch as well as in the plane. Its variables are in the
spirit of <code>Modelica.Mechanics.MultiBody.Interfaces.Frame</code>, with two
differences that keep it <strong>balanced</strong> (6 potential, 6 flow
variables) without the MSL's overdetermined connectors, which the tool chain
of this library does not support:
</p>
<ul>
<li>the orientation is given by three angles instead of a 3x3 matrix;</li>
<li>the cut-force and cut-torque are resolved in <em>world</em> axes, not in
the carrier axes.</li>
</ul>
<h4>Orientation</h4>
<p>
<code>angles = {psi, theta, phi}</code> are Tait-Bryan angles in the order
z-y-x (yaw, pitch, roll): the carrier axes C are obtained from the world axes
by rotating by <code>psi</code> about world z, then by <code>theta</code> about
the new y axis, then by <code>phi</code> about the new x axis. The matrix that
resolves a vector given in C axes in world axes is
<code>R = Rz(psi)*Ry(theta)*Rx(phi)</code>
(<a href=\"modelica://OmniWheels.Wheels.BaseClasses.carrierAxes\">carrierAxes</a>).
This description is singular only at <code>theta = &plusmn;90&deg;</code>, which
a ground vehicle never reaches.
</p>
<h4>Conventions (TYDEX C axes)</h4>
<p>
For a wheel, the carrier origin is the wheel centre, <code>Ce_x</code> points
forward in the wheel plane, <code>Ce_y</code> along the wheel axis to the
left, <code>Ce_z = Ce_x x Ce_y</code> up (for zero pitch and roll). World axes:
x forward, y left, z up; the ground is the plane z = 0.
</p>
<p>
Flows are positive into the component, as in the MSL: <code>f</code> is the
force the rest of the model exerts on the component at the carrier origin,
<code>t</code> the torque about that origin.
</p>
</html>"));
end Carrier;
