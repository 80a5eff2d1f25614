within OmniWheels.Tires.Examples;
model TireLateralSlip "Tire on the rig, free rolling, with a lateral slip sweep"
  extends OmniWheels.Tires.Examples.TireOnRig(sx0=0, sxRate=0, sy0=-0.8, syRate=0.1);

  annotation (
    experiment(StartTime=0, StopTime=16, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Tires.Examples.TireOnRig\">TireOnRig</a> with the
wheel rolling freely (<code>sx = 0</code>) and the lateral slip swept from
-0.8 to 0.8 in 16 s at 3000 N. Plot <code>tire.fy</code> over
<code>sySet</code>: the lateral curve of Table 1 (maximum 2750 N at 0.21,
sliding 2500 N beyond 0.6), with a small lag from the first-order dynamics;
<code>tire.fx</code> stays zero.
</p>
</html>"));
end TireLateralSlip;
