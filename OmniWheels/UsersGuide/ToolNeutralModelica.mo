within OmniWheels.UsersGuide;
class ToolNeutralModelica "Tool-neutral Modelica: three constructs the library avoids, and why"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<p>
The library promises the same results in OpenModelica, Dymola and on the pip
route (Rumoca and the harness's FMU export). Three constructs that are legal
Modelica are read or solved differently by these tools, so the library does not
use them, and its check <code>python -m harness lint</code> (run by <code>make
test</code>) refuses them: rules <code>record-binding</code>,
<code>event-condition</code> and <code>matrix-derivative</code>.
</p>

<h4>1. A record parameter with a whole-record binding that is also modified field by field</h4>
<pre>
  // in a component class
  parameter CurveTable atTwiceNom = CurveTable(dF0=83000, sM=0.14, FM=5800, sS=0.6, FS=5000);
  // where it is used
  DirectionalTireForce rolling(atTwiceNom(dF0=58000, sM=0.23, FM=4900, sS=0.75, FS=4500));
</pre>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Tool</th><th>What it does</th></tr>
<tr><td>OpenModelica (1.28-dev)</td><td>keeps the binding and drops the field
modifiers: <code>rolling.atTwiceNom.dF0 = 83000</code></td></tr>
<tr><td>Rumoca 0.10.2</td><td>takes the field modifiers:
<code>rolling.atTwiceNom.dF0 = 58000</code></td></tr>
</table>
<p>
The reverse case is read differently too: a record declared with field
modifiers, <code>parameter CurveTable t(dF0=83000, ...)</code>, and bound whole
from outside, <code>comp(t=other)</code>: OpenModelica takes the binding,
while Rumoca passes the declaration's field modifiers on when <code>t</code> is
forwarded to a further component (<code>sub(table=t)</code>) and loses the
binding. Until December 2026 the first form made every roller of an
<a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>
use the longitudinal <code>2*FzNom</code> table along its rolling direction in
OpenModelica (its curve parameters differed by up to 13 times their range from
the pip route's). Where the declaration carries no field modifiers, Rumoca
keeps a whole binding but evaluates it once: a record bound whole,
<code>comp(t=other)</code>, keeps the value <code>other</code> had when the model
was compiled, and a later change of <code>other.FM</code> (an FMU's parameter)
does not reach <code>comp.t.FM</code>; handed on field by field it does
(checked with Rumoca 0.10.2 on both its own simulator and the compiled FMUs, December 2026).
</p>
<p>
<strong>What the library does instead.</strong> Record parameters carry their
defaults as field modifiers on the declaration
(<code>parameter CurveTable atTwiceNom(dF0=83000, ...)</code>) or on the record's
own fields, and a record is always handed on <em>field by field</em>, never
whole:
</p>
<pre>
  LoadDependentCurve curve(atTwiceNom(dF0=atTwiceNom.dF0, sM=atTwiceNom.sM,
    FM=atTwiceNom.FM, sS=atTwiceNom.sS, FS=atTwiceNom.FS));
</pre>
<p>
Every tool reads that the same way. Change tire data the same way, field by
field: <code>tire(data(xNom(FM=2500)))</code>, not
<code>tire(data=myData)</code>.
</p>

<h4>2. An event condition that combines relations with <code>and</code>/<code>or</code></h4>
<pre>
  F = if pen &gt; 0 and pen &lt; w then -c*pen else 0;
</pre>
<p>
The two relations make one Boolean condition. OpenModelica (dassl, tolerance
1e-8) did not locate the instant at which it becomes true in
<a href=\"modelica://OmniWheels.Verification.ShortContact\">ShortContact</a>: the
mass passed through the 5 mm fence and reached <code>x(10 s) = 10 m</code>,
where the closed form gives 0.0031 m. With the relations nested, each one is a
zero-crossing of its own and every tool locates it:
</p>
<pre>
  F = if pen &gt; 0 then (if pen &lt; w then -c*pen else 0) else 0;
</pre>
<p>
OpenModelica then gives <code>x(10 s) = 0.0031424 m</code>. The library
therefore writes every event condition (of an <code>if</code> expression or
equation, or a <code>when</code>) with one relation per <code>if</code>, or
combines the operands into one relation (as
<a href=\"modelica://OmniWheels.Wheels.BaseClasses.RollerContact\">RollerContact</a>
does with <code>min(...) &gt; 0</code>). Conditions on parameters only
(<code>assert(v0 &gt; 0 and x0 &lt; x_w, ...)</code>) and conditions inside
<code>noEvent(...)</code> or inside functions generate no events and may
combine relations.
</p>

<h4>3. A derivative multiplied by a matrix parameter that is not structured</h4>
<pre>
  I*der(w) + cross(w, I*w) = tBody;     // I: a parameter Inertia[3, 3]
</pre>
<p>
A tool solves this for <code>der(w)</code> by its own elimination, and it picks
its pivots among the entries of <code>I</code> by their symbols, not their
values. An entry that symmetry makes zero is not zero where <code>I</code> is
computed from a layout of sines and cosines: the kiwi platform's wheels at
<code>r*cos/sin(wheelAngles)</code> gave <code>I[3, 2] = -1.7e-18</code>, and
OpenModelica (1.28-dev, default settings) solved <code>der(w[2])</code> from
that row, dividing by it. The remaining 2x2 system was singular; the solver's
steps collapsed (96000 steps for 0.05 s): <code>KiwiStrafe</code> had reached
0.08 of 5 s after 49 minutes, and <code>KiwiStraight</code> drifted (a wheel
torque of -0.39 N m where it is 1e-13). Only
<code>--tearingStrictness=veryStrict</code> (no division by parameters) avoided it.
</p>
<p>
<strong>What the library does instead.</strong> The inverse is computed once,
as a parameter, and the equation is written for <code>der(w)</code>, so that no
tool has anything to divide by
(<a href=\"modelica://OmniWheels.Platforms.Components.RigidChassis\">RigidChassis</a>,
<a href=\"modelica://OmniWheels.Platforms.Functions.symmetricInverse\">symmetricInverse</a>):
</p>
<pre>
  final parameter Real IInv[3, 3] = Functions.symmetricInverse(I);
  der(w) = IInv*(tBody - cross(w, I*w));
</pre>
<p>
A matrix whose zeros are exact by construction, bound to
<code>diagonal(...)</code> or <code>identity(...)</code>, may multiply a
derivative; so may any scalar.
</p>
</html>"));
end ToolNeutralModelica;
