within OmniWheels.Tires.Functions;
function loadDependency
  "Quadratic load interpolation of eq. (3) through 0 and the two load tables"
  extends OmniWheels.Icons.Function;
  input Units.Force Fz "Vertical tire load";
  input Units.Force FzNom "Nominal load of the first table (> 0)";
  input Real atNom "Value of the parameter at Fz = FzNom";
  input Real atTwiceNom "Value of the parameter at Fz = 2*FzNom";
  output Real value "Value of the parameter at load Fz";
protected
  Real xi(unit="1") "Load relative to the nominal load";
algorithm
  xi := Fz/FzNom;
  // Quadratic through (0, 0), (1, atNom), (2, atTwiceNom) in xi.
  value := xi*((2*atNom - atTwiceNom/2) + (atTwiceNom/2 - atNom)*xi);

  annotation (Documentation(info="<html>
<p>
Eq. (3) of the paper, TMeasy's load dependency of the initial slope
<code>dF0</code>, the maximum force <code>FM</code> and the sliding force
<code>FS</code>: the quadratic in <code>Fz</code> through zero, through
<code>atNom</code> at <code>FzNom</code> and through <code>atTwiceNom</code>
at <code>2*FzNom</code>. With <code>xi = Fz/FzNom</code>:
</p>
<pre>
  value = xi*( (2*atNom - atTwiceNom/2) - (atNom - atTwiceNom/2)*xi )
</pre>
<p>
which is eq. (3) with <code>F_znom2 = 2*F_znom1</code> written out
(<code>[(y2/2 - 2*y1)*(1 - xi)/(-1) + y1*xi]*xi</code>). For a degressive
table (<code>atTwiceNom &lt; 2*atNom</code>) the parabola is concave and has
its maximum at <code>xi = (2*atNom - atTwiceNom/2)/(2*atNom - atTwiceNom)</code>,
well above 2 for realistic tables; the quadratic is used as it is in the
load range the tables cover (0 to about 2*FzNom) and extrapolated beyond.
</p>
<p>
<code>FzNom &gt; 0</code> is checked by the calling model.
</p>
</html>"));
end loadDependency;
