within OmniWheels;
package Wheels "Regular, single-roller and individual-roller omnidirectional wheels"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
Wheel models after section 2.3 of the paper. Every wheel has the same two
connectors: a <a href=\"modelica://OmniWheels.Interfaces.Carrier\">carrier</a>
(position and yaw-pitch-roll angles of the wheel centre, cut-force and
cut-torque in world axes), by which it is mounted on a body that may heave,
roll and pitch, and an <code>axle</code> flange (MSL-style rotational flange)
for the drive.
</p>
<h4>Frames (TYDEX)</h4>
<ul>
<li>C axes, fixed to the carrier, origin at the wheel centre: <code>Ce_x</code>
forward in the wheel plane, <code>Ce_y</code> along the axle to the left,
<code>Ce_z</code> up for a level carrier.</li>
<li>W axes at the road contact: <code>We_z</code> the ground normal,
<code>We_x</code> forward along the ground in the wheel plane,
<code>We_y = We_z x We_x</code>.</li>
<li>Omni-wheels: <code>We_fw = Rot(rollerAngle)*We_x</code> (eq. 4) is the roller
axis at the contact, the only direction of force;
<code>We_r = We_z x We_fw</code> the free-rolling direction. Mecanum:
<code>rollerAngle = 45&deg;</code>, its mirrored twin -45&deg; (eq. 7);
omni-wheel: 0.</li>
</ul>
<h4>Signs</h4>
<p>
A positive axle rotation rolls the wheel forward; a positive axle torque drives
it forward. All forces are those of the ground on the wheel.
</p>
<h4>Which wheel</h4>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Model</th><th>Choose it for</th><th>Cost</th></tr>
<tr><td><a href=\"modelica://OmniWheels.Wheels.SingleRollerWheel\">SingleRollerWheel</a></td>
<td>control design, trajectory planning, real time: continuous contact, force
only along the roller axis (section 2.3.2)</td>
<td>2 hub states + 1 tire state; no events while rolling</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a></td>
<td>roller hand-over, bumpiness, roller inertia, bearing friction and rolling
resistance (section 2.3.1)</td>
<td>three states per roller and a state event at every hand-over; the spins of
the rollers in contact limit the solver's steps</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Wheels.MasslessRollerWheel\">MasslessRollerWheel</a></td>
<td>platforms on individual rollers: hand-over, bumpiness, per-roller loads and the
finite-roller kinematics of section 2.3.1, with rollers that roll without spin
inertia (the vehicle's motion is the same)</td>
<td>2 hub states + 1 tire state and a state event at every hand-over</td></tr>
<tr><td><a href=\"modelica://OmniWheels.Wheels.RegularWheel\">RegularWheel</a></td>
<td>the baseline: an ordinary tire on the hub</td><td>2 hub + 2 tire states</td></tr>
</table>
<p>
The omnidirectional wheels extend
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialOmniWheel\">PartialOmniWheel</a>
(the two individual-roller wheels through
<a href=\"modelica://OmniWheels.Wheels.Interfaces.PartialIndividualRollerWheel\">PartialIndividualRollerWheel</a>)
and have the same parameters <code>R</code>, <code>J</code>,
<code>dBearing</code>, <code>rollerAngle</code>, so a model declares
<code>replaceable SingleRollerWheel wheel constrainedby PartialOmniWheel</code>
and swaps it with <code>redeclare IndividualRollerWheel wheel(...)</code>
(see <a href=\"modelica://OmniWheels.Wheels.Examples.CoastingOmniWheel\">CoastingOmniWheel</a>).
</p>
<p>
The wheels compute the velocity of the wheel centre as <code>der()</code> of
the carrier position; with a carrier moved by a body or prescribed in time,
that is a DAE of index above one, which OpenModelica, Dymola and this
library's FMU exporter reduce (Rumoca's own simulator does not).
</p>
</html>"));
end Wheels;
