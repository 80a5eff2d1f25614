within OmniWheels.Tires.Functions;
function linearLoadDependency
  "Linear load interpolation through the two load tables (slips sM, sS)"
  extends OmniWheels.Icons.Function;
  input Units.Force Fz "Vertical tire load";
  input Units.Force FzNom "Nominal load of the first table (> 0)";
  input Real atNom "Value of the parameter at Fz = FzNom";
  input Real atTwiceNom "Value of the parameter at Fz = 2*FzNom";
  output Real value "Value of the parameter at load Fz";
algorithm
  value := atNom + (atTwiceNom - atNom)*(Fz/FzNom - 1);

  annotation (Documentation(info="<html>
<p>
The slips <code>sM</code> and <code>sS</code> of the TMeasy curve are not
proportional to the load (they are ratios, not forces), so eq. (3) is not
used for them. TMeasy interpolates them linearly between the two load
tables, as this function does:
</p>
<pre>
  value = atNom + (atTwiceNom - atNom)*(Fz/FzNom - 1)
</pre>
<p>
At <code>Fz = 0</code> it gives <code>2*atNom - atTwiceNom</code>; the tire
models assert that this stays positive and that <code>sS &gt; sM</code> holds
there and at <code>2*FzNom</code>, so that the curve is valid on the whole
load range [0, 2*FzNom] (a straight line keeps an inequality that holds at
both ends).
</p>
</html>"));
end linearLoadDependency;
