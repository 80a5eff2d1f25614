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
  parameter OmniWheels.Tires.Records.TireData rollerData(R0=R)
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

protected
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
  dDown = (Ce_y[3]*Ce_y - {0.0, 0.0, 1.0})/nPerp;

  for i in 1:nRollers loop
    // Geometry of roller i (eq. 3 with the hub angle; alpha = pi is the bottom).
    alpha[i] = phi + 2*pi*i/nRollers;
    u[i, :] = sin(alpha[i])*Ce_x + cos(alpha[i])*Ce_z;
    t[i, :] = -cos(alpha[i])*Ce_x + sin(alpha[i])*Ce_z;
    a[i, :] = cos(rollerAngle)*t[i, :] + sin(rollerAngle)*Ce_y;
    cosBeta[i] = -u[i, 3]/nPerp;

    // Contact: the lowest point of the profile arc (radius profileRadius, centre
    // eProfile*u_i), inside roller i's sector |beta_i| < pi/n only. The sector
    // boundary (hand-over) and touch-down are one plain relation: state events.
    p[i] = profileRadius*nPerp - (h + eProfile*u[i, 3]);
    pDot[i] = -vz + eProfile*omega*t[i, 3];
    fz[i] = if noEvent(min(cosBeta[i] - cosHalfPitch, p[i]/R)) > 0 then
      noEvent(max(rollerData.cz*p[i] + rollerData.dz*pDot[i], 0)) else 0;

    // Contact point, with Rill's dynamic radius (profileRadius - p/3) below the
    // profile centre, as the SingleRollerWheel's rD = R - p/3.
    q[i, :] = eProfile*u[i, :] + (profileRadius - noEvent(max(p[i], 0))/3)*dDown;
    rv[i, :] = q[i, :] - R0*u[i, :];
    yr[i, :] = {a[i, 1], a[i, 2], 0.0}/sqrt(a[i, 1]^2 + a[i, 2]^2 + aTiny^2);
    xr[i, :] = {yr[i, 2], -yr[i, 1], 0.0};
    rHub[i] = -(q[i, :]*dDown);
    rRoll[i] = sqrt(noEvent(max(rv[i, :]*rv[i, :] - (a[i, :]*rv[i, :])^2, 0)));

    // Slip: hub rotation about Ce_y plus the roller's spin about its axis.
    vS[i, :] = v + omega*cross(Ce_y, q[i, :]) + w[i]*cross(a[i, :], rv[i, :]);
    vSy[i] = vS[i, :]*yr[i, :];
    vSx[i] = vS[i, :]*xr[i, :];
    vRoll[i] = noEvent(max(rHub[i]*abs(omega), rRoll[i]*abs(w[i])));

    axial[i].Fz = fz[i];
    axial[i].vSlip = vSy[i];
    axial[i].vRoll = vRoll[i];
    rolling[i].Fz = fz[i];
    rolling[i].vSlip = vSx[i];
    rolling[i].vRoll = vRoll[i];
    fT[i, :] = axial[i].F*yr[i, :] + rolling[i].F*xr[i, :];
    f[i, :] = fT[i, :] + {0.0, 0.0, fz[i]};

    // Roller spin: a body of revolution, so only the friction force has a
    // moment about its axis; bearing friction and rolling resistance resist it.
    tauRoller[i] = a[i, :]*cross(rv[i, :], fT[i, :]);
    rollerInertia*der(w[i]) = tauRoller[i] - rollerFriction*w[i]
      - rollingResistance*fz[i]*rRoll[i]*(rRoll[i]*w[i])/(noEvent(abs(rRoll[i]*w[i])) + rollerData.vNum);
  end for;

  fGround = {sum(f[:, 1]), sum(f[:, 2]), sum(f[:, 3])};
  tGround = {sum(q[:, 2].*f[:, 3] - q[:, 3].*f[:, 2]),
             sum(q[:, 3].*f[:, 1] - q[:, 1].*f[:, 3]),
             sum(q[:, 1].*f[:, 2] - q[:, 2].*f[:, 1])};

  annotation (Documentation(info="<html>
<p>TODO</p>
</html>"));
end IndividualRollerWheel;
