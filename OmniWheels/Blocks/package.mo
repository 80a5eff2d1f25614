within OmniWheels;
package Blocks "Signal blocks for the rigs and examples, shaped like Modelica.Blocks"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
The few signal blocks the examples and test rigs of the library need, with the
names, parameters and connectors of their <code>Modelica.Blocks</code>
namesakes, so that a rig reads as a diagram (a source connected to a drive's
input) and a user who has the MSL loaded can swap in the MSL block.
</p>
<p>
As in <code>Modelica.Blocks</code>, the signals are generic: a block's output
has the unit of the input it is connected to (a speed ramp into
<a href=\"modelica://OmniWheels.Wheels.Drives.IdealSpeedDrive\">IdealSpeedDrive</a>.wRef
is in rad/s), so their values are plain <code>Real</code>; times are
<code>Units.Time</code>.
</p>
</html>"));
end Blocks;
