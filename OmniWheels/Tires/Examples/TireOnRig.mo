within OmniWheels.Tires.Examples;
model TireOnRig "Tire on a test rig with prescribed speed, spin and load: a longitudinal slip sweep"
  extends OmniWheels.Icons.Example;

  parameter Units.Velocity vRoll = 5
    "Rolling speed rD*omega of the wheel (the spin follows from it)"
    annotation (Dialog(group="Kinematics"));
  parameter Units.SlipRatio sx0 = -0.6 "Longitudinal slip at t = 0"
    annotation (Dialog(group="Longitudinal slip"));
  parameter Real sxRate(unit="1/s") = 0.1 "Rate of the longitudinal slip sweep"
    annotation (Dialog(group="Longitudinal slip"));
  parameter Units.SlipRatio sxStep = 0 "Step of the longitudinal slip at tStep"
    annotation (Dialog(group="Longitudinal slip"));
  parameter Units.SlipRatio sy0 = 0 "Lateral slip at t = 0"
    annotation (Dialog(group="Lateral slip"));
  parameter Real syRate(unit="1/s") = 0 "Rate of the lateral slip sweep"
    annotation (Dialog(group="Lateral slip"));
  parameter Units.SlipRatio syStep = 0 "Step of the lateral slip at tStep"
    annotation (Dialog(group="Lateral slip"));
  parameter Units.Time tStep = 0.1 "Time of the slip steps" annotation (Dialog(group="Steps"));
  parameter Units.Force Fz0 = 3000 "Static load, prescribed through the wheel-centre height"
    annotation (Dialog(group="Load"));
  parameter Units.Time tLift = 1e10 "Time from which the wheel centre rises"
    annotation (Dialog(group="Load"));
  parameter Units.Velocity vLift = 0.05 "Rising speed of the wheel centre after tLift"
    annotation (Dialog(group="Load"));

  // The tire data are modified on the tire (tire(data(...))), not passed in as a
  // rig-level record: Rumoca 0.10.2 drops the field modifications of a record
  // bound as a whole (tire(data=data)) in the nested tables. For the same tool,
  // the roller's tables are bound field by field: it cannot flatten a whole
  // record taken from inside the replaceable tire (atNom=tire.data.xNom).
  replaceable OmniWheels.Tires.TMeasyTire tire constrainedby
    OmniWheels.Tires.Interfaces.PartialTire "Tire under test"
    annotation (choicesAllMatching=true, Placement(transformation(extent={{-20,-20},{20,20}})));
  OmniWheels.Tires.BaseClasses.DirectionalTireForce roller(
    FzNom=tire.data.FzNom,
    atNom(dF0=tire.data.xNom.dF0, sM=tire.data.xNom.sM, FM=tire.data.xNom.FM,
      sS=tire.data.xNom.sS, FS=tire.data.xNom.FS),
    atTwiceNom(dF0=tire.data.x2Nom.dF0, sM=tire.data.x2Nom.sM, FM=tire.data.x2Nom.FM,
      sS=tire.data.x2Nom.sS, FS=tire.data.x2Nom.FS),
    c=tire.data.cx, d=tire.data.dx, vNum=tire.data.vNum, name="tire.data.x",
    cName="tire.data.cx", dName="tire.data.dx")
    "Force along We_x alone, as a single-roller wheel computes it, fed with the same kinematics and load"
    annotation (Placement(transformation(extent={{40,-20},{80,20}})));

  Units.SlipRatio sxSet "Prescribed longitudinal slip";
  Units.SlipRatio sySet "Prescribed lateral slip";
  Units.Height hSet "Prescribed height of the wheel centre";

equation
  // The slips are imposed exactly: with the rolling speed vRoll = rD*omega,
  // sx = (vRoll - vx)/(|vRoll| + vNum) and sy = -vy/(|vRoll| + vNum) (eq. 5).
  sxSet = sx0 + sxRate*time + (if time >= tStep then sxStep else 0);
  sySet = sy0 + syRate*time + (if time >= tStep then syStep else 0);
  tire.omega = vRoll/tire.rD;
  tire.vx = vRoll - sxSet*(abs(vRoll) + tire.data.vNum);
  tire.vy = -sySet*(abs(vRoll) + tire.data.vNum);
  // The static penetration Fz0/cz gives the load Fz0 while vz = 0.
  hSet = tire.data.R0 - Fz0/tire.data.cz + (if time >= tLift then vLift*(time - tLift) else 0);
  tire.h = hSet;
  tire.vz = if time >= tLift then vLift else 0;

  roller.Fz = tire.fz;
  roller.vSlip = tire.vx - tire.rD*tire.omega;
  roller.vRoll = tire.rD*abs(tire.omega);

  annotation (
    Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-100,96},{100,84}}, textColor={64,64,64}, textString="slips sx, sy and load Fz0 prescribed through the tire's inputs vx, vy, vz, h, omega:"),
      Text(extent={{-100,82},{100,70}}, textColor={64,64,64}, textString="equations, since the spin follows from the tire's rolling radius rD (no connector carries it)"),
      Text(extent={{30,-30},{90,-44}}, textColor={64,64,64}, textString="roller inputs: equations")}),
    experiment(StartTime=0, StopTime=12, Interval=0.001, Tolerance=1e-6),
    Documentation(info="<html>
<p>
A tire on a test rig: the wheel centre moves at a prescribed speed and height,
the wheel spins at a prescribed rate, and the slips are imposed exactly through
these kinematics (with the rolling speed <code>vRoll = rD*omega</code>):
</p>
<pre>
  sx = sx0 + sxRate*time (+ sxStep from tStep on),   vx = vRoll - sx*(|vRoll| + vNum)
  sy = sy0 + syRate*time (+ syStep from tStep on),   vy = -sy*(|vRoll| + vNum)
  h  = R0 - Fz0/cz (+ vLift*(time - tLift) from tLift on)
</pre>
<p>
The default sweeps the longitudinal slip from -0.6 to 0.6 in 12 s at
3000 N and 5 m/s. Plot <code>tire.fx</code> over <code>sxSet</code>: it follows
the longitudinal curve of Table 1 (maximum 3000 N at 0.15, sliding 2800 N
beyond 0.4), lagging slightly behind it because of the first-order dynamics:
the force follows a ramp with a delay of about <code>k/c</code> = 0.1 s
(<code>k</code> the secant stiffness of FirstOrderDeflection), i.e. 0.01 in
slip at 0.1/s, and reads about -440 N instead of 0 at zero slip (t = 6 s);
for steady-state values hold the slip
(<code>sxRate = 0</code>). <code>roller.F</code> is the force of
<a href=\"modelica://OmniWheels.Tires.BaseClasses.DirectionalTireForce\">DirectionalTireForce</a>
with the same data and kinematics: equal to <code>tire.fx</code> as long as
<code>sy = 0</code>.
</p>
<p>
The tire is <code>replaceable</code> (constrained by
<a href=\"modelica://OmniWheels.Tires.Interfaces.PartialTire\">PartialTire</a>).
<a href=\"modelica://OmniWheels.Tires.Examples.TireLateralSlip\">TireLateralSlip</a>,
<a href=\"modelica://OmniWheels.Tires.Examples.TireSlipStep\">TireSlipStep</a> and
<a href=\"modelica://OmniWheels.Tires.Examples.TireLiftOff\">TireLiftOff</a> are this
rig with other parameters. Change the tire data on the tire, e.g.
<code>TireOnRig(tire(data(xNom(FM=2500))))</code>. States: <code>tire.deflectionX.e</code>,
<code>tire.deflectionY.e</code>, <code>roller.deflection.e</code>.
</p>
</html>"));
end TireOnRig;
