within OmniWheels.Wheels;
model IndividualRollerWheel
  "Omni/Mecanum wheel of nRollers freely spinning rollers on a driven hub, each with its own contact and tire forces (paper, section 2.3.1)"
  extends OmniWheels.Wheels.Interfaces.PartialOmniWheel;

  parameter Integer nRollers(min=3) = 8 "Number of rollers n (>= 3)"
    annotation (Dialog(group="Geometry"));
  parameter Units.Length R0 = 0.75*R
    "Spoke length: distance from the wheel centre to each roller axis (0 < R0 < R); roller radius at its middle R - R0"
    annotation (Dialog(group="Geometry"));
  parameter Units.Radius profileRadius = 0.9*R
    "Radius of each roller's outer profile in the wheel plane, an arc centred on its spoke (R - R0 <= profileRadius <= R; R: perfectly round rim)"
    annotation (Dialog(group="Geometry"));
  parameter Units.Inertia rollerInertia = 1.5e-5
    "Moment of inertia of one roller about its own axis (> 0)"
    annotation (Dialog(group="Rollers"));
  parameter Units.RotationalDampingConstant rollerFriction = 1e-5
    "Viscous friction of one roller's bearing, about its axis (>= 0)"
    annotation (Dialog(group="Rollers"));
  parameter Units.FrictionCoefficient rollingResistance = 0.005
    "Rolling resistance coefficient of a roller: resisting torque = rollingResistance*load*roller radius (>= 0)"
    annotation (Dialog(group="Rollers"));
  parameter OmniWheels.Tires.Records.TireData rollerData(R0=R, cx=1e7, cy=1e7)
    "Tire data of every roller's contact: x tables, cx, dx along the roller axis (as in SingleRollerWheel), y tables, cy, dy along the roller's rolling direction, cz, dz the contact (R0 unused)"
    annotation (Dialog(group="Roller contact"));

  final parameter Units.Radius rRoller = R - R0 "Radius of a roller at its middle (R - R0)";
  final parameter Units.Length eProfile = R - profileRadius
    "Distance from the wheel centre to the centre of each roller's profile arc";
  final parameter Real cosHalfPitch(unit="1") = cos(pi/nRollers)
    "cos(pi/nRollers): a roller touches while cos(beta) exceeds it";
  final parameter Units.Length rippleHeight = (R - profileRadius)*(1 - cos(pi/nRollers))
    "Drop of the rolling radius from the middle to the end of a roller, DeltaR = (R - profileRadius)*(1 - cos(pi/n))";
  final parameter Units.Radius rollerEndRadius = rRoller - profileRadius*(1 - cos(pi/nRollers))
    "Radius of a roller at its ends (beta = +-pi/n), must be > 0";

  Units.AngularVelocity w[nRollers](each start=0, each fixed=true)
    "Spin of each roller about its own axis a_i, relative to the hub (state)"
    annotation (Dialog(group="Initialization", showStartAttribute=true));
  Units.Angle alpha[nRollers] "Angle of spoke i, alpha_i = phi + 2*pi*i/n (pi: pointing down)";
  Real u[nRollers, 3](each final unit="1") "Unit vector of spoke i, sin(alpha_i)*Ce_x + cos(alpha_i)*Ce_z (eq. 3)";
  Real t[nRollers, 3](each final unit="1") "Rim tangent at spoke i, -cos(alpha_i)*Ce_x + sin(alpha_i)*Ce_z (= Ce_x at the bottom)";
  Real a[nRollers, 3](each final unit="1") "Axis of roller i, cos(rollerAngle)*t_i + sin(rollerAngle)*Ce_y";
  Real cosBeta[nRollers](each final unit="1")
    "cos of the angle beta_i between spoke i and the downward direction in the wheel plane";
  Units.Length p[nRollers] "Penetration of roller i's profile into the ground (> 0 when it reaches below)";
  Units.Velocity pDot[nRollers] "Penetration rate of roller i";
  Units.Force fz[nRollers] "Normal force of the ground on roller i (>= 0; 0 outside its sector)";
  Real q[nRollers, 3](each final unit="m") "Contact point of roller i relative to the wheel centre, world axes";
  Real rv[nRollers, 3](each final unit="m") "Contact point of roller i relative to the roller centre R0*u_i";
  Real yr[nRollers, 3](each final unit="1")
    "Roller axis projected on the ground, normalised: the direction of the roller's axial force";
  Real xr[nRollers, 3](each final unit="1") "Rolling direction of roller i on the ground, yr_i x We_z";
  Real vS[nRollers, 3](each final unit="m/s") "Velocity of roller i's material point at the contact";
  Units.Velocity vSy[nRollers] "Slip velocity along the roller axis (yr_i)";
  Units.Velocity vSx[nRollers] "Slip velocity along the roller's rolling direction (xr_i)";
  Units.Radius rHub[nRollers] "Lever of the contact below the wheel centre (hub rolling radius at roller i)";
  Units.Radius rRoll[nRollers] "Radius of roller i at its contact (distance from its axis)";
  Units.Velocity vRoll[nRollers] "Rolling speed of the contact over roller i: max(rHub*|omega|, rRoll*|w|)";
  Real fT[nRollers, 3](each final unit="N") "Friction force of the ground on roller i (in the ground plane)";
  Real f[nRollers, 3](each final unit="N") "Ground force on roller i, fT + fz*We_z";
  Units.Torque tauRoller[nRollers] "Torque of the friction force about roller i's axis";

  OmniWheels.Tires.BaseClasses.DirectionalTireForce axial[nRollers](
    each FzNom=rollerData.FzNom, each atNom=rollerData.xNom, each atTwiceNom=rollerData.x2Nom,
    each c=rollerData.cx, each d=rollerData.dx, each vNum=rollerData.vNum,
    each name="rollerData.x", each cName="rollerData.cx", each dName="rollerData.dx")
    "Force of each roller along its axis (tire friction; x tables)";
  OmniWheels.Tires.BaseClasses.DirectionalTireForce rolling[nRollers](
    each FzNom=rollerData.FzNom, each atNom=rollerData.yNom, each atTwiceNom=rollerData.y2Nom,
    each c=rollerData.cy, each d=rollerData.dy, each vNum=rollerData.vNum,
    each name="rollerData.y", each cName="rollerData.cy", each dName="rollerData.dy")
    "Force of each roller along its rolling direction (resisted by its spin dynamics only; y tables)";

  RollerContact contact[nRollers](each cz=rollerData.cz, each dz=rollerData.dz,
    each cosHalfPitch=cosHalfPitch, each R=R) "Normal force of each roller";

protected
  model RollerContact
    "Normal force of one roller: penetration of its profile, only inside its sector |beta| < pi/n"
    parameter Units.TranslationalSpringConstant cz "Vertical contact stiffness";
    parameter Units.TranslationalDampingConstant dz "Vertical contact damping";
    parameter Real cosHalfPitch(unit="1") "cos(pi/n)";
    parameter Units.Radius R "Wheel radius (scales the penetration in the contact condition)";
    input Real cosBeta(unit="1") "cos of the angle between the roller's spoke and the downward direction";
    input Units.Length p "Penetration of the roller's profile into the ground";
    input Units.Velocity pDot "Penetration rate";
    output Units.Force fz "Normal force of the ground on the roller (>= 0)";
  equation
    // One plain relation: the roller touches while inside its sector and below
    // the ground. Its zero crossings (hand-over, touch-down, lift-off) are
    // state events; the noEvent inside only keeps min() from adding a second one.
    fz = if noEvent(min(cosBeta - cosHalfPitch, p/R)) > 0 then noEvent(max(cz*p + dz*pDot, 0)) else 0;
  end RollerContact;

  constant Real pi = 3.14159265358979323846;
  constant Real aTiny(unit="1") = 1e-9
    "Added in quadrature when normalising the ground projection of a roller axis: it vanishes for a roller at the top of an omni-wheel, where the roller has no contact anyway";
  Real nPerp(unit="1") "Length of the ground normal projected on the wheel plane (1 for a level carrier)";
  Real dDown[3](each final unit="1") "Downward direction in the wheel plane (unit vector)";

equation
  assert(nRollers >= 3, "nRollers = " + String(nRollers)
    + " is invalid: an individual-roller wheel needs nRollers >= 3");
  assert(R0 > 0, "R0 = " + String(R0) + " m is invalid: the roller radius R - R0 = " + String(R - R0)
    + " m must be < the wheel radius R = " + String(R) + " m, i.e. R0 > 0");
  assert(R0 < R, "R0 = " + String(R0) + " m is invalid: the roller radius R - R0 must be > 0, i.e. R0 < R = "
    + String(R) + " m");
  assert(profileRadius >= R - R0 and profileRadius <= R, "profileRadius = " + String(profileRadius)
    + " m is invalid: it must lie in [R - R0, R] = [" + String(R - R0) + ", " + String(R) + "] m");
  assert(rRoller - profileRadius*(1 - cos(pi/nRollers)) > 0, "R0 = " + String(R0)
    + " m is invalid with nRollers = " + String(nRollers) + " and profileRadius = " + String(profileRadius)
    + " m: the rollers would have no radius left at their ends; R - R0 must be > profileRadius*(1 - cos(pi/nRollers)) = "
    + String(profileRadius*(1 - cos(pi/nRollers))) + " m");
  assert(rollerInertia > 0, "rollerInertia = " + String(rollerInertia)
    + " kg.m2 is invalid: the roller inertia must be > 0");
  assert(rollerFriction >= 0, "rollerFriction = " + String(rollerFriction)
    + " N.m.s/rad is invalid: the roller bearing friction must be >= 0");
  assert(rollingResistance >= 0, "rollingResistance = " + String(rollingResistance)
    + " is invalid: the rolling resistance coefficient must be >= 0");

  nPerp = sqrt(1 - Ce_y[3]^2);
  dDown[1] = Ce_y[3]*Ce_y[1]/nPerp;
  dDown[2] = Ce_y[3]*Ce_y[2]/nPerp;
  dDown[3] = (Ce_y[3]*Ce_y[3] - 1)/nPerp;

  for i in 1:nRollers loop
    // Geometry of roller i (eq. 3 with the hub angle; alpha = pi is the bottom).
    alpha[i] = phi + 2*pi*i/nRollers;
    for k in 1:3 loop
      u[i, k] = sin(alpha[i])*Ce_x[k] + cos(alpha[i])*Ce_z[k];
      t[i, k] = -cos(alpha[i])*Ce_x[k] + sin(alpha[i])*Ce_z[k];
      a[i, k] = cos(rollerAngle)*t[i, k] + sin(rollerAngle)*Ce_y[k];
    end for;
    cosBeta[i] = -u[i, 3]/nPerp;

    // Contact: the lowest point of the profile arc (radius profileRadius, centre
    // eProfile*u_i), inside roller i's sector |beta_i| < pi/n only. The sector
    // boundary (hand-over) and touch-down are one plain relation: state events.
    p[i] = profileRadius*nPerp - (h + eProfile*u[i, 3]);
    pDot[i] = -vz + eProfile*omega*t[i, 3];
    contact[i].cosBeta = cosBeta[i];
    contact[i].p = p[i];
    contact[i].pDot = pDot[i];
    fz[i] = contact[i].fz;

    // Contact point, with Rill's dynamic radius (profileRadius - p/3) below the
    // profile centre, as the SingleRollerWheel's rD = R - p/3.
    for k in 1:3 loop
      q[i, k] = eProfile*u[i, k] + (profileRadius - noEvent(max(p[i], 0))/3)*dDown[k];
      rv[i, k] = q[i, k] - R0*u[i, k];
    end for;
    yr[i, 1] = a[i, 1]/sqrt(a[i, 1]^2 + a[i, 2]^2 + aTiny^2);
    yr[i, 2] = a[i, 2]/sqrt(a[i, 1]^2 + a[i, 2]^2 + aTiny^2);
    yr[i, 3] = 0;
    xr[i, 1] = yr[i, 2];
    xr[i, 2] = -yr[i, 1];
    xr[i, 3] = 0;
    rHub[i] = -(q[i, 1]*dDown[1] + q[i, 2]*dDown[2] + q[i, 3]*dDown[3]);
    rRoll[i] = sqrt(noEvent(max(rv[i, 1]^2 + rv[i, 2]^2 + rv[i, 3]^2
      - (a[i, 1]*rv[i, 1] + a[i, 2]*rv[i, 2] + a[i, 3]*rv[i, 3])^2, 0)));

    // Slip: hub rotation about Ce_y plus the roller's spin about its axis.
    vS[i, 1] = v[1] + omega*(Ce_y[2]*q[i, 3] - Ce_y[3]*q[i, 2]) + w[i]*(a[i, 2]*rv[i, 3] - a[i, 3]*rv[i, 2]);
    vS[i, 2] = v[2] + omega*(Ce_y[3]*q[i, 1] - Ce_y[1]*q[i, 3]) + w[i]*(a[i, 3]*rv[i, 1] - a[i, 1]*rv[i, 3]);
    vS[i, 3] = v[3] + omega*(Ce_y[1]*q[i, 2] - Ce_y[2]*q[i, 1]) + w[i]*(a[i, 1]*rv[i, 2] - a[i, 2]*rv[i, 1]);
    vSy[i] = vS[i, 1]*yr[i, 1] + vS[i, 2]*yr[i, 2];
    vSx[i] = vS[i, 1]*xr[i, 1] + vS[i, 2]*xr[i, 2];
    vRoll[i] = noEvent(max(rHub[i]*abs(omega), rRoll[i]*abs(w[i])));

    axial[i].Fz = fz[i];
    axial[i].vSlip = vSy[i];
    axial[i].vRoll = vRoll[i];
    rolling[i].Fz = fz[i];
    rolling[i].vSlip = vSx[i];
    rolling[i].vRoll = vRoll[i];
    for k in 1:3 loop
      fT[i, k] = axial[i].F*yr[i, k] + rolling[i].F*xr[i, k];
    end for;
    f[i, 1] = fT[i, 1];
    f[i, 2] = fT[i, 2];
    f[i, 3] = fT[i, 3] + fz[i];

    // Roller spin: a body of revolution, so only the friction force has a
    // moment about its axis; bearing friction and rolling resistance resist it.
    tauRoller[i] = a[i, 1]*(rv[i, 2]*fT[i, 3] - rv[i, 3]*fT[i, 2])
      + a[i, 2]*(rv[i, 3]*fT[i, 1] - rv[i, 1]*fT[i, 3])
      + a[i, 3]*(rv[i, 1]*fT[i, 2] - rv[i, 2]*fT[i, 1]);
    rollerInertia*der(w[i]) = tauRoller[i] - rollerFriction*w[i]
      - rollingResistance*fz[i]*rRoll[i]*(rRoll[i]*w[i])/(noEvent(abs(rRoll[i]*w[i])) + rollerData.vNum);
  end for;

  fGround[1] = sum(f[j, 1] for j in 1:nRollers);
  fGround[2] = sum(f[j, 2] for j in 1:nRollers);
  fGround[3] = sum(f[j, 3] for j in 1:nRollers);
  tGround[1] = sum(q[j, 2]*f[j, 3] - q[j, 3]*f[j, 2] for j in 1:nRollers);
  tGround[2] = sum(q[j, 3]*f[j, 1] - q[j, 1]*f[j, 3] for j in 1:nRollers);
  tGround[3] = sum(q[j, 1]*f[j, 2] - q[j, 2]*f[j, 1] for j in 1:nRollers);

  annotation (Documentation(info="<html>
<p>TODO</p>
</html>"));
end IndividualRollerWheel;
