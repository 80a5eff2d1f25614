within OmniWheels.Tires.Examples;
model TireSlipStep "Tire on the rig: a step in longitudinal slip shows the first-order dynamics"
  extends OmniWheels.Tires.Examples.TireOnRig(sx0=0, sxRate=0, sxStep=0.02, tStep=0.1);

  annotation (
    experiment(StartTime=0, StopTime=1.2, Interval=0.0005, Tolerance=1e-8),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Tires.Examples.TireOnRig\">TireOnRig</a> rolling
freely at 5 m/s and 3000 N; at <code>t = 0.1</code> s the longitudinal slip
steps from 0 to 0.02. Plot <code>tire.fx</code> and
<code>tire.deflectionX.e</code>. With <code>k = F(0.02)/(0.02*(rD*omega + vNum))</code>
(about 9200 N s/m) the deflection rises as
<code>e_end*(1 - exp(-(t - 0.1)/tau))</code> with <code>tau = (k + dx)/cx</code>
(about 0.107 s), and the force jumps to <code>dx/(k + dx)</code> (14%) of its
final value <code>F(0.02)</code> (about 922 N) and then rises with the same time constant.
</p>
</html>"));
end TireSlipStep;
