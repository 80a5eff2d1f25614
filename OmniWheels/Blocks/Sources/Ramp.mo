within OmniWheels.Blocks.Sources;
block Ramp "Ramp from offset to offset + height within duration, from startTime on"
  extends OmniWheels.Blocks.Interfaces.SO;

  parameter Real height = 1 "Height of the ramp (in the unit of the connected input)";
  parameter Units.Time duration(min=0) = 2 "Duration of the ramp (>= 0; 0: a step)";
  parameter Real offset = 0 "Output before startTime (in the unit of the connected input)";
  parameter Units.Time startTime = 0 "Time at which the ramp starts";

protected
  constant Units.Time durationMin = 1e-60
    "Lower bound of the duration in the slope: a zero duration is a step, not a division by zero";

equation
  assert(duration >= 0, "duration = " + String(duration) + " s is invalid: it must be >= 0");
  // Nested ifs: each relation is an event on its own (UsersGuide.ToolNeutralModelica).
  y = offset + (if time < startTime then 0 else if time < startTime + duration then
    (time - startTime)*height/max(duration, durationMin) else height);

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-80},{-80,80}}, color={192,192,192}),
      Line(points={{-90,-70},{90,-70}}, color={192,192,192}),
      Line(points={{-80,-70},{-40,-70},{40,50},{80,50}}, color={0,0,127}, thickness=0.5),
      Text(extent={{-150,-110},{150,-140}}, textColor={0,0,0}, textString="duration=%duration")}),
    Documentation(info="<html>
<p>
The output rises linearly from <code>offset</code> to <code>offset + height</code>
within <code>duration</code>, starting at <code>startTime</code>, as
<code>Modelica.Blocks.Sources.Ramp</code>:
</p>
<pre>
  y = offset                                              time &lt; startTime
  y = offset + (time - startTime)*height/duration         startTime &lt;= time &lt; startTime + duration
  y = offset + height                                     time &gt;= startTime + duration
</pre>
<p>
The start and the end of the ramp are time events. The wheel rigs use it to
bring the axle from rest to its speed
(<a href=\"modelica://OmniWheels.Wheels.Examples.PartialWheelRig\">PartialWheelRig</a>).
</p>
</html>"));
end Ramp;
