within OmniWheels.Tires.BaseClasses;
model CurveTableCheck "Asserts that one TMeasy load table is valid"
  parameter OmniWheels.Tires.Records.CurveTable table "Load table to check";
  parameter String name = "table"
    "Name of the table as the user sees it, used in the messages";
equation
  // Each rule is its own assert so that the message names one parameter.
  assert(table.dF0 > 0, name + ".dF0 = " + String(table.dF0)
    + " N is invalid: the initial slope dF0 must be > 0");
  assert(table.FM > 0, name + ".FM = " + String(table.FM)
    + " N is invalid: the maximum force FM must be > 0");
  assert(table.FS >= 0, name + ".FS = " + String(table.FS)
    + " N is invalid: the sliding force FS must be >= 0");
  assert(table.FS <= table.FM, name + ".FS = " + String(table.FS)
    + " N is invalid: the sliding force FS must be <= FM (" + String(table.FM) + " N)");
  assert(table.sM > 0, name + ".sM = " + String(table.sM)
    + " is invalid: the slip at maximum force sM must be > 0");
  assert(table.sS > table.sM, name + ".sS = " + String(table.sS)
    + " is invalid: the sliding slip sS must be > sM (" + String(table.sM) + ")");

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,255},
        fillPattern=FillPattern.Solid),
      Text(extent={{-90,40},{90,-40}}, textColor={0,0,0}, textString="check")}),
    Documentation(info="<html>
<p>
Stops the simulation with a message naming the parameter and its allowed
range when a load table
(<a href=\"modelica://OmniWheels.Tires.Records.CurveTable\">CurveTable</a>)
violates one of:
</p>
<pre>
  dF0 &gt; 0,   FM &gt; 0,   0 &lt;= FS &lt;= FM,   sM &gt; 0,   sS &gt; sM
</pre>
<p>
Without them the curve of
<a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a>
is not a tire characteristic: a negative <code>dF0</code> or <code>FM</code>
turns the force against the slip (the tire would feed energy into the vehicle),
<code>FS &gt; FM</code> puts the maximum in the sliding range, and
<code>sS &lt;= sM</code> makes the falling section empty or reversed.
<code>name</code> is the path of the table in the model
(e.g. <code>\"data.xNom\"</code>); the messages read e.g.
<code>data.xNom.dF0 = -1 N is invalid: the initial slope dF0 must be &gt; 0</code>.
</p>
</html>"));
end CurveTableCheck;
