within OmniWheels.Tires.Records;
record CurveTable "TMeasy curve parameters of one direction at one load"
  extends OmniWheels.Icons.Record;
  parameter Units.Force dF0 = 50000 "Initial slope dF/ds at s = 0 (> 0)"
    annotation (Dialog(group="Characteristic curve"));
  parameter Units.SlipRatio sM = 0.15 "Slip at the maximum force (> 0)"
    annotation (Dialog(group="Characteristic curve"));
  parameter Units.Force FM = 3000 "Maximum force (> 0)"
    annotation (Dialog(group="Characteristic curve"));
  parameter Units.SlipRatio sS = 0.4 "Slip from which the tire slides (> sM)"
    annotation (Dialog(group="Characteristic curve"));
  parameter Units.Force FS = 2800 "Sliding force (0 <= FS <= FM)"
    annotation (Dialog(group="Characteristic curve"));

  annotation (Documentation(info="<html>
<p>
One load table of one direction: the parameters of
<a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a>
(Figure 4 of the paper) at one vertical load. The defaults are the
longitudinal values of Table 1 (at 3000 N): <code>dF0</code> = 50000 N,
<code>sM</code> = 0.15, <code>FM</code> = 3000 N, <code>sS</code> = 0.4,
<code>FS</code> = 2800 N. Valid values: <code>dF0 &gt; 0</code>,
<code>FM &gt; 0</code>, <code>0 &lt; sM &lt; sS</code>,
<code>0 &lt;= FS &lt;= FM</code>
(checked by <a href=\"modelica://OmniWheels.Tires.BaseClasses.CurveTableCheck\">CurveTableCheck</a>
in every model that uses a table).
</p>
</html>"));
end CurveTable;
