within OmniWheels.UsersGuide;
class Overview "Overview of the library"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<h4>What the library models</h4>
<p>
Vehicles that drive on omnidirectional wheels on flat ground, following
V. K&aacute;lm&aacute;n's paper (see
<a href=\"modelica://OmniWheels.UsersGuide.References\">References</a>):
</p>
<ul>
<li><strong>Tires</strong>: a Rill/TMeasy tire. Steady-state force against
total slip with initial slope, maximum and sliding force, load dependency
interpolated from two load tables (at the nominal and twice the nominal
load), first-order force dynamics through a tire deflection state, and a
compliant vertical contact that releases when the wheel lifts off.</li>
<li><strong>Wheels</strong>: a regular wheel; a <em>single-roller</em>
omni/Mecanum wheel whose tire force acts only along the roller axis (at
angle &delta; to the wheel's forward axis: 45&deg; Mecanum, 0&deg; omni); and an
<em>individual-roller</em> wheel with <em>n</em> freely spinning rollers on
the hub, each with its own contact. Both omni-wheel models have the same
connectors and replace each other.</li>
<li><strong>Platforms</strong>: a rigid chassis with a movable point load, the
four-wheel Mecanum forklift and the three-wheel kiwi platform of the paper,
and inverse/forward kinematics blocks (eqs. 8 and 9).</li>
<li><strong>Examples</strong>: the paper's manoeuvres and others.</li>
</ul>
<h4>How it is organised</h4>
<p>
<a href=\"modelica://OmniWheels.Interfaces\">Interfaces</a> holds the
connectors (planar frames, rotational flanges, signals) and partial base
classes; <a href=\"modelica://OmniWheels.Units\">Units</a> the SI types;
<a href=\"modelica://OmniWheels.Icons\">Icons</a> the shared icons.
<a href=\"modelica://OmniWheels.Verification\">Verification</a> contains small
models with closed-form solutions that check a simulation tool chain before
the wheel models are trusted to it.
</p>
<h4>Requirements</h4>
<p>
Standard Modelica 3.4 or later. The library does not use the Modelica
Standard Library; its connectors have the MSL's and PlanarMechanics' variable
names and units, so that components of those libraries can be connected to it.
</p>
</html>"));
end Overview;
