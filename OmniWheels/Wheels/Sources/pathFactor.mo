within OmniWheels.Wheels.Sources;
function pathFactor "Distance covered per unit final velocity when accelerating linearly from rest"
  extends OmniWheels.Icons.Function;
  input Units.Time t "Time since the start";
  input Units.Time rampTime "Duration of the linear rise (>= 0)";
  output Units.Time s "Distance divided by the final velocity";
algorithm
  if rampTime > 0 and t < rampTime then
    s := t*t/(2*rampTime);
  else
    s := t - rampTime/2;
  end if;
  annotation (Documentation(info="<html>
<p>
<code>s = t^2/(2*rampTime)</code> during the ramp, <code>t - rampTime/2</code>
after it: the integral of the ramp <code>min(t/rampTime, 1)</code>.
</p>
</html>"));
end pathFactor;
