within OmniWheels.Applications;
block CentreOfGravityEstimator
  "Planar centre of gravity of a platform from the load-dependent slip stiffness of its wheels during a short excitation"
  extends OmniWheels.Icons.Block;

  parameter Integer nWheels(min=3) = 4 "Number of wheels" annotation (Dialog(group="Layout"));
  parameter Units.Position wheelPositions[nWheels, 2] = {{-0.5, 0.4}, {0.5, 0.4}, {0.5, -0.4}, {-0.5, -0.4}}
    "Position {x, y} of each wheel centre from the platform centre, platform axes (default: the forklift)"
    annotation (Dialog(group="Layout"));
  parameter Units.Angle wheelYaws[nWheels] = zeros(nWheels)
    "Direction in which each wheel rolls forward, from the platform x axis about z" annotation (Dialog(group="Layout"));
  parameter Units.Angle rollerAngles[nWheels] = {0.78539816339744830962, -0.78539816339744830962,
    0.78539816339744830962, -0.78539816339744830962} "Roller angle delta of each wheel (eq. 4)"
    annotation (Dialog(group="Layout"));
  parameter Units.Radius R = 0.1 "Wheel radius (> 0)" annotation (Dialog(group="Layout"));
  parameter Units.Inertia J = 0.026 "Spin inertia of each wheel with its motor, about the axle (>= 0)"
    annotation (Dialog(group="Layout"));

  parameter Units.Force FzNom = 3000 "Nominal load of the tire's first load table (TireData.FzNom) (> 0)"
    annotation (Dialog(group="Tire (from TireData)"));
  parameter Units.Force dF0Nom = 50000
    "Initial slope of the roller-axis force over slip at FzNom (TireData.xNom.dF0) (> 0)"
    annotation (Dialog(group="Tire (from TireData)"));
  parameter Units.Force dF0TwiceNom = 83000
    "Initial slope of the roller-axis force over slip at 2*FzNom (TireData.x2Nom.dF0) (> 0)"
    annotation (Dialog(group="Tire (from TireData)"));
  parameter Units.TranslationalSpringConstant cTire = 1e5
    "Stiffness of the tire's first-order dynamics, eq. (2) (TireData.cx) (> 0)"
    annotation (Dialog(group="Tire (from TireData)"));
  parameter Units.TranslationalDampingConstant dTire = 1500
    "Damping of the tire's first-order dynamics, eq. (2) (TireData.dx) (> 0)"
    annotation (Dialog(group="Tire (from TireData)"));
  parameter Units.Velocity vNum = 0.01 "Regularisation of the slip at standstill (TireData.vNum) (>= 0)"
    annotation (Dialog(group="Tire (from TireData)"));

  parameter Units.Time startTime = 0.3 "Start of the excitation window (>= 0)" annotation (Dialog(group="Excitation"));
  parameter Units.Time stopTime = 2.3 "End of the excitation window: the estimate is final from then on (> startTime)"
    annotation (Dialog(group="Excitation"));
  parameter Units.Velocity slipResolution = 5e-4
    "Smallest RMS slip speed the excitation must cause at every wheel (what the velocity measurement resolves) (> 0)"
    annotation (Dialog(group="Excitation"));
  parameter Boolean stopIfWeak = true
    "= true: an excitation too weak to estimate from stops the simulation at stopTime with an error"
    annotation (Dialog(group="Excitation"), choices(checkBox=true));
  parameter Units.Time minimumWindow = 0.25
    "Excitation time before the first estimate: earlier the least-squares sums hold too little to solve, and the outputs hold the prior (> 0, < stopTime - startTime)"
    annotation (Dialog(group="Excitation"));
  parameter Units.Time filterTimeConstant = 0.01
    "Time constant of the filters that differentiate the wheel speeds and start the velocity (> 0)"
    annotation (Dialog(tab="Advanced"));
  parameter Units.Acceleration g = 9.81 "Gravitational acceleration (> 0)" annotation (Dialog(tab="Advanced"));

  final parameter Real D[nWheels, 3](each unit="1") = OmniWheels.Platforms.Functions.wheelJacobian(
    wheelPositions, wheelYaws, rollerAngles, R) "Wheel Jacobian of the layout in rim speeds: R*w = D*{vx, vy, R*Omega} without slip";
  final parameter Real P[3, nWheels](each unit="1") = OmniWheels.Platforms.Functions.leastSquaresInverse(D)
    "Least-squares inverse of the Jacobian (odometry): {vx, vy, R*Omega} = P*(R*w)";

  OmniWheels.Interfaces.RealInput w[nWheels](each final quantity="AngularVelocity", each final unit="rad/s")
    "Measured wheel speeds (encoders)" annotation (Placement(transformation(extent={{-140,50},{-100,90}})));
  OmniWheels.Interfaces.RealInput tau[nWheels](each final quantity="Torque", each final unit="N.m")
    "Drive torques on the wheels (from the motor currents)"
    annotation (Placement(transformation(extent={{-140,10},{-100,50}})));
  OmniWheels.Interfaces.RealInput a[2](each final quantity="Acceleration", each final unit="m/s2")
    "Horizontal acceleration measured by the IMU's accelerometer at the centre of gravity, platform axes"
    annotation (Placement(transformation(extent={{-140,-50},{-100,-10}})));
  OmniWheels.Interfaces.RealInput OmegaMeasured(final quantity="AngularVelocity", final unit="rad/s")
    "Yaw rate measured by the gyro" annotation (Placement(transformation(extent={{-140,-90},{-100,-50}})));
  OmniWheels.Interfaces.RealOutput rCG[2](each final quantity="Length", each final unit="m")
    "Estimated planar position {x, y} of the combined centre of gravity from the platform centre, platform axes"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  OmniWheels.Interfaces.RealOutput FzEstimate[nWheels](each final quantity="Force", each final unit="N")
    "Estimated static load of each wheel" annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  OmniWheels.Interfaces.RealOutput excitationRatio(final unit="1")
    "Slip the excitation caused at the least excited wheel over slipResolution: the estimate needs >= 1"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  Boolean valid "= true from stopTime on if the excitation was strong enough at every wheel; rCG means nothing otherwise";

  Units.AngularVelocity wFiltered[nWheels](each start=0, each fixed=true) "Low-passed wheel speeds (settled before the window)";
  Units.AngularAcceleration wDot[nWheels] "Wheel accelerations (filtered derivative of the wheel speeds)";
  Units.Force F[nWheels] "Ground force on each roller along its axis, from the drive torque and the wheel's acceleration";
  Units.Length deflection[nWheels](each start=0, each fixed=true)
    "Tire deflection along the roller axis, reconstructed from the force through eq. (2): F = cTire*e + dTire*der(e)";
  Units.Velocity v[2](each start=0, each fixed=true)
    "Velocity of the platform centre, platform axes: the odometry before the window, the integrated accelerometer in it";
  Units.Velocity slip[nWheels]
    "Rim speed minus the ground's speed under each wheel along its rolling direction, less the tire's deflection rate";
  Real regressor[nWheels, 3](unit={{"m/s", "rad/s", "N.m/s"} for i in 1:nWheels})
    "Per wheel: a constant velocity error, the wheel speed (rolling-radius error), the force times rim speed over the slip stiffness";
  Real S[nWheels, 3, 3](unit={{{"m2/s", "m.rad/s", "N.m2/s"}, {"m.rad/s", "rad2/s", "N.m.rad/s"},
    {"N.m2/s", "N.m.rad/s", "N2.m2/s"}} for i in 1:nWheels}, each start=0, each fixed=true)
    "Integrals over the window of the regressors' products (normal matrices)";
  Real b[nWheels, 3](unit={{"m2/s", "m.rad/s", "N.m2/s"} for i in 1:nWheels}, each start=0, each fixed=true)
    "Integrals over the window of the regressors times the slip";
  Real coefficients[nWheels, 3](unit={{"1", "m/rad", "1/N"} for i in 1:nWheels})
    "Least-squares coefficients of each wheel: velocity offset, rolling-radius error, compliance";
  Real compliance[nWheels](each unit="1/N") "Estimated inverse slip stiffness 1/dF0 of each wheel";
  Real forcedSlip[nWheels](each unit="m/s") "RMS slip speed caused by the excitation at each wheel (its part no other regressor explains)";
  Units.Time window "Time spent in the excitation window so far";

protected
  Real gate(unit="1") "1 inside the excitation window, 0 outside";
  Real rollerDirection[nWheels, 2](each unit="1") = {{cos(wheelYaws[i] + rollerAngles[i]), sin(wheelYaws[i] + rollerAngles[i])}
    for i in 1:nWheels} "Roller axis of each wheel at the contact, platform axes";

equation
  assert(R > 0, "R = " + String(R) + " m is invalid: the wheel radius must be > 0");
  assert(OmniWheels.Platforms.Functions.rankMeasure(D) > 1e-9,
    "the layout (wheelPositions, wheelYaws, rollerAngles) is invalid: its wheel Jacobian has rank below 3 (Hadamard ratio "
    + String(OmniWheels.Platforms.Functions.rankMeasure(D)) + "), some body motion moves no wheel");
  assert(J >= 0, "J = " + String(J) + " kg.m2 is invalid: the wheel inertia must be >= 0");
  assert(FzNom > 0 and dF0Nom > 0 and dF0TwiceNom > 0, "FzNom, dF0Nom, dF0TwiceNom are invalid: the tire data must be > 0");
  assert(stopTime > startTime, "stopTime = " + String(stopTime) + " s is invalid: it must be > startTime = "
    + String(startTime) + " s");
  assert(cTire > 0 and dTire > 0, "cTire, dTire are invalid: the tire's first-order dynamics need cTire > 0 and dTire > 0");
  assert(minimumWindow > 0 and minimumWindow < stopTime - startTime, "minimumWindow = " + String(minimumWindow)
    + " s is invalid: it must be > 0 and shorter than the excitation window stopTime - startTime = "
    + String(stopTime - startTime) + " s");
  assert(slipResolution > 0, "slipResolution = " + String(slipResolution) + " m/s is invalid: it must be > 0");
  gate = if time < startTime then 0 else if time < stopTime then 1 else 0;
  // The time in the window in closed form, not integrated: at an output instant every tool then
  // reads the same value, and the switch to the estimate at window = minimumWindow falls on the
  // same side of it in all of them.
  window = noEvent(min(max(time - startTime, 0), stopTime - startTime));
  for i in 1:nWheels loop
    filterTimeConstant*der(wFiltered[i]) = w[i] - wFiltered[i];
    wDot[i] = (w[i] - wFiltered[i])/filterTimeConstant;
    // The wheel's spin balance: J*der(w) = tau - R*cos(delta)*F.
    F[i] = (tau[i] - J*wDot[i])/(R*cos(rollerAngles[i]));
    // The tread slips over the ground at the rim's slip speed less the carcass's deflection rate.
    dTire*der(deflection[i]) = F[i] - cTire*deflection[i];
    slip[i] = R*w[i] - D[i, :]*{v[1], v[2], R*OmegaMeasured} - der(deflection[i])/cos(rollerAngles[i]);
    // Rill's total slip, eq. (5), in the linear range: the roller-axis slip speed is
    // F*(R*|w| + vNum)/dF0(Fz); over cos(delta) it is the slip along the rolling direction.
    regressor[i, :] = {1, w[i], F[i]*(R*noEvent(abs(w[i])) + vNum)/cos(rollerAngles[i])};
    for j in 1:3 loop
      for k in 1:3 loop
        der(S[i, j, k]) = gate*regressor[i, j]*regressor[i, k];
      end for;
      der(b[i, j]) = gate*regressor[i, j]*slip[i];
    end for;
    coefficients[i, :] = noEvent(if window > minimumWindow then OmniWheels.Applications.Functions.solveLinear3(S[i, :, :], b[i, :])
      else {0, 0, 1/dF0Nom});
    compliance[i] = coefficients[i, 3];
    forcedSlip[i] = noEvent(if window > minimumWindow then abs(compliance[i])*sqrt(max(OmniWheels.Applications.Functions.determinant3(
      S[i, :, :])/max(S[i, 1, 1]*S[i, 2, 2] - S[i, 1, 2]^2, 1e-300), 0)/window) else 0);
    FzEstimate[i] = OmniWheels.Applications.Functions.inverseLoadDependency(1/noEvent(max(compliance[i], 1e-9)), FzNom,
      dF0Nom, dF0TwiceNom);
  end for;
  // Before the window the velocity follows the odometry; in it, the accelerometer: der(v) = a - Omega x v.
  der(v) = if time < startTime then (R*P[1:2, :]*w - v)/filterTimeConstant
    else {a[1] + OmegaMeasured*v[2], a[2] - OmegaMeasured*v[1]};
  // Static moment balance: the loads' centre is the centre of gravity.
  rCG = transpose(wheelPositions)*FzEstimate/sum(FzEstimate);
  excitationRatio = min(forcedSlip)/slipResolution;
  // Relations on the estimate in noEvent: they decide nothing the solver must locate.
  valid = time >= stopTime and noEvent(excitationRatio >= 1);
  assert(not stopIfWeak or time < stopTime or noEvent(excitationRatio >= 1),
    "the excitation is too weak to estimate the centre of gravity from: the RMS slip speed it causes is "
    + String(min(forcedSlip)) + " m/s at the least excited wheel, below slipResolution = " + String(slipResolution)
    + " m/s; accelerate harder or longer along x and y between startTime and stopTime");

  annotation (
    Icon(graphics={
      Ellipse(extent={{-20,20},{20,-20}}, lineColor={0,0,0}),
      Line(points={{-30,0},{30,0}}, color={0,0,0}),
      Line(points={{0,-30},{0,30}}, color={0,0,0}),
      Text(extent={{-90,-50},{90,-90}}, textColor={0,0,0}, textString="CG from slip")}),
    Documentation(info="<html>
<p>
Slip-based estimation of the centre of gravity (the paper's ref. [11], Kálmán and Vajta 2012):
a tire slips in inverse proportion to its slip stiffness, and the slip stiffness grows with
the wheel's load (eq. 3). A short excitation (accelerations forwards and backwards, to the left
and to the right) makes every wheel transmit force; how much each slips for its force tells
its load, and the static moment balance of the loads gives the centre of gravity:
</p>
<pre>
  F[i]    = (tau[i] - J*der(w[i]))/(R*cos(delta[i]))            wheel spin balance
  F[i]    = cTire*e[i] + dTire*der(e[i])                         the carcass's deflection, eq. (2)
  slip[i] = R*w[i] - D[i, :]*{vx, vy, R*Omega} - der(e[i])/cos(delta[i])   tread over ground
  slip[i] = e0[i] + dR[i]*w[i] + F[i]*(R*|w[i]| + vNum)/(cos(delta[i])*dF0(Fz[i]))
  Fz[i]   = dF0^-1(1/compliance[i])                              eq. (3) inverted
  rCG     = sum(Fz[i]*r[i])/sum(Fz[i])                            static moment balance
</pre>
<p>
The fourth line is Rill's slip (eq. 5) in its linear range with the rolling-radius error
<code>dR</code> (a loaded wheel rolls on less than <code>R</code>) and a velocity offset
<code>e0</code> as further unknowns; over the window <code>[startTime, stopTime]</code> the
block accumulates its least-squares normal equations per wheel and solves them (3x3, in
closed form). The velocity comes from the wheel odometry before the window and from the
accelerometer in it. The acceleration's load transfer (<code>m*a*h</code>, with the unknown
height <code>h</code> of the centre of gravity) shifts load between the wheels in proportion
to the acceleration: an excitation whose accelerations are symmetric (as much forwards as
backwards, as much left as right) cancels it to first order, so the estimate holds whatever
the height. What is left is the linear-range assumption: the TMeasy curve bends below its
initial slope as the slip grows, more on a lightly loaded wheel, so the estimate overshoots
the true offset of the centre of gravity by a few per cent (on the forklift with 150 kg at the
corners of its load area, up to about 1 cm; 1-2 mm with 50 kg).
</p>
<h4>When the excitation is too weak</h4>
<p>
<code>forcedSlip[i]</code> is the RMS slip speed that the excitation causes at wheel
<code>i</code>, beyond what a velocity offset and a rolling-radius error explain; if at any
wheel it stays below <code>slipResolution</code> (what the velocity measurement resolves,
0.5 mm/s by default) the estimate is refused: <code>valid</code> stays false and, with
<code>stopIfWeak</code>, an assert stops the simulation at <code>stopTime</code>. Drive the
excitation of <a href=\"modelica://OmniWheels.Applications.ExcitationCommand\">ExcitationCommand</a>
(about 1 m/s2 along x and y for the forklift).
</p>
<h4>What a real robot needs</h4>
<ul>
<li>wheel encoders (<code>w</code>) and the drive torques (<code>tau</code>, motor current times
torque constant, minus the gearbox losses);</li>
<li>an IMU near the centre of gravity: accelerometer (<code>a</code>, platform axes; its bias
<code>b</code> drifts the velocity by <code>b*t</code>, so the window must be short and the bias
well below <code>slipResolution/(stopTime - startTime)</code>, or a ground-speed sensor
replaces the integration) and gyro (<code>OmegaMeasured</code>);</li>
<li>the layout, the wheel inertia <code>J</code>, the tire's load dependency of its slip
stiffness (<code>FzNom</code>, <code>dF0Nom</code>, <code>dF0TwiceNom</code>, <code>vNum</code>) and its
carcass stiffness and damping (<code>cTire</code>, <code>dTire</code>
of <a href=\"modelica://OmniWheels.Tires.Records.TireData\">TireData</a>: measure it on one wheel at
two loads).</li>
</ul>
</html>"));
end CentreOfGravityEstimator;
