within OmniWheels.Tires;
model TMeasyTire "Rill/TMeasy tire: combined slip, load tables, first-order dynamics, vertical contact"
  extends OmniWheels.Tires.BaseClasses.PartialRillTire;

  Units.SlipRatio sHatX "TMeasy normalisation factor of the longitudinal slip";
  Units.SlipRatio sHatY "TMeasy normalisation factor of the lateral slip";
  Units.SlipRatio s "Combined (generalised) slip, sqrt((sx/sHatX)^2 + (sy/sHatY)^2)";
  Real wX(unit="1") "cos^2 of the direction of the normalised slip";
  Real wY(unit="1") "sin^2 of the direction of the normalised slip";
  Units.Force dF0 "Initial slope of the combined curve";
  Units.SlipRatio sM "Slip of the maximum of the combined curve";
  Units.Force FM "Maximum of the combined curve (on the friction ellipse)";
  Units.SlipRatio sS "Sliding slip of the combined curve";
  Units.Force FS "Sliding force of the combined curve (on the sliding ellipse)";
  Units.Force gS "Secant F(s)/s of the combined curve";
  Units.Force F "Magnitude of the steady-state force, F(s) of the combined curve";

protected
  constant Units.SlipRatio sTiny = 1e-9
    "Added in quadrature to the combined slip: the direction of a zero slip is undefined; changes s by < 1e-15 relative for slips above 1e-2";
  constant Units.Force FTiny = 1e-6
    "Added in quadrature in the ellipse formulas: keeps them defined at zero load (FM = FS = 0 there)";
  Real sxN(unit="1") "Normalised longitudinal slip";
  Real syN(unit="1") "Normalised lateral slip";

equation
  // TMeasy normalisation: makes the combined curve of any direction a blend of
  // curves of similar shape (Hirschberg/Rill/Weinfurter 2007).
  sHatX = curveX.sM/(curveX.sM + curveY.sM) + curveX.sRef/(curveX.sRef + curveY.sRef);
  sHatY = curveY.sM/(curveX.sM + curveY.sM) + curveY.sRef/(curveX.sRef + curveY.sRef);
  sxN = sx/sHatX;
  syN = sy/sHatY;
  s = sqrt(sxN^2 + syN^2 + sTiny^2);
  wX = (sxN^2 + sTiny^2/2)/(s*s);
  wY = (syN^2 + sTiny^2/2)/(s*s);

  // Curve parameters in the direction of the slip.
  dF0 = sqrt((curveX.dF0*sHatX)^2*wX + (curveY.dF0*sHatY)^2*wY);
  sM = sqrt((curveX.sM/sHatX)^2*wX + (curveY.sM/sHatY)^2*wY);
  sS = sqrt((curveX.sS/sHatX)^2*wX + (curveY.sS/sHatY)^2*wY);
  // FM and FS: radius of the ellipse with semi-axes (FMx, FMy) resp. (FSx, FSy)
  // in the direction of the force, so the force never leaves the friction ellipse.
  FM = curveX.FM*curveY.FM/sqrt((curveY.FM)^2*wX + (curveX.FM)^2*wY + FTiny^2);
  FS = curveX.FS*curveY.FS/sqrt((curveY.FS)^2*wX + (curveX.FS)^2*wY + FTiny^2);

  gS = OmniWheels.Tires.Functions.steadyStateForceOverSlip(s, dF0, sM, FM, sS, FS);
  F = gS*s;
  // Steady state: Fx = F*cos = gS*sx/sHatX = -gS/(sHatX*vRef)*vSx, likewise y.
  deflectionX.k = gS/(sHatX*vRef);
  deflectionY.k = gS/(sHatY*vRef);

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Text(extent={{-150,-100},{150,-130}}, textColor={0,0,0}, textString="R0=%data.R0")}),
    Documentation(info="<html>
<p>
The Rill/TMeasy tire (Hirschberg, Rill, Weinfurter 2007; paper, section
2.2.1) for flat ground and zero camber: longitudinal and lateral forces from
combined slip, load dependency from two load tables, first-order dynamics with
the tire deflections as states, and a compliant vertical contact. Rolling
resistance, bore torque and the self-aligning torque are not modelled (the
paper does not use them).
</p>
<h4>Slip</h4>
<p>
With the slip velocities of the contact point <code>vSx = vx - rD*omega</code>,
<code>vSy = vy</code> and the rolling speed <code>rD*|omega|</code>, the slips of
eq. (5) are
</p>
<pre>
  sx = -vSx/(rD*|omega| + vNum),   sy = -vSy/(rD*|omega| + vNum)
</pre>
<p>
(positive <code>sx</code>: driving, the force pushes forward; positive
<code>sy</code>: the wheel slides to the right, the force pushes left).
TMeasy combines them into the generalised slip with the normalisation factors
</p>
<pre>
  sHatX = sMx/(sMx + sMy) + (FMx/dF0x)/(FMx/dF0x + FMy/dF0y)
  sHatY = sMy/(sMx + sMy) + (FMy/dF0y)/(FMx/dF0x + FMy/dF0y)
  s = sqrt((sx/sHatX)^2 + (sy/sHatY)^2),   cos(phi) = (sx/sHatX)/s,  sin(phi) = (sy/sHatY)/s
</pre>
<p>
all at the current load. For equal curves in both directions
(<code>sHatX = sHatY = 1</code>) <code>s</code> is the total slip of eq. (5).
</p>
<h4>Combined characteristic</h4>
<p>
The combined curve <code>F(s)</code> is
<a href=\"modelica://OmniWheels.Tires.Functions.steadyStateForce\">steadyStateForce</a>
with parameters blended over the direction <code>phi</code>:
</p>
<pre>
  dF0 = sqrt((dF0x*sHatX*cos(phi))^2 + (dF0y*sHatY*sin(phi))^2)
  sM  = sqrt((sMx/sHatX*cos(phi))^2 + (sMy/sHatY*sin(phi))^2),  sS likewise
  FM  = 1/sqrt((cos(phi)/FMx)^2 + (sin(phi)/FMy)^2),             FS likewise
  Fx = F(s)*cos(phi),   Fy = F(s)*sin(phi)
</pre>
<p>
For pure slip (<code>sy = 0</code>) this reduces <em>exactly</em> to the
longitudinal curve at <code>sx</code> (and likewise laterally): the factors
<code>sHatX</code> cancel. The blending of <code>dF0</code>, <code>sM</code>,
<code>sS</code> is TMeasy's. For <code>FM</code> and <code>FS</code> this
model uses the radius of the friction ellipse (semi-axes <code>FMx</code>,
<code>FMy</code>) in the direction <code>phi</code> instead of TMeasy's
<code>sqrt((FMx*cos)^2 + (FMy*sin)^2)</code>: the two agree on the axes and
differ by less than 0.4% with Table 1, but only the ellipse radius guarantees
that the combined force never leaves the friction ellipse
<code>(Fx/FMx)^2 + (Fy/FMy)^2 &lt;= 1</code> (TMeasy's form lies just
outside it between the axes). A zero sliding force in one direction makes the
combined sliding force zero.
</p>
<h4>Dynamics</h4>
<p>
Per direction, <a href=\"modelica://OmniWheels.Tires.BaseClasses.FirstOrderDeflection\">FirstOrderDeflection</a>
implements eq. (2) with the secant stiffnesses
<code>kx = (F/s)/(sHatX*vRef)</code>, <code>ky = (F/s)/(sHatY*vRef)</code>,
<code>vRef = rD*|omega| + vNum</code>. In steady state the forces equal the
combined curve; at a constant slip each deflection is a first-order lag with
<code>tau = (k + d)/c</code> (about 0.115 s longitudinally at small slip,
5 m/s and Table 1).
</p>
<h4>Contact</h4>
<p>
The normal force comes from the penetration of the unloaded radius into the
ground (<a href=\"modelica://OmniWheels.Tires.BaseClasses.VerticalContact\">VerticalContact</a>):
it never pulls and is zero at lift-off; then all curve parameters are zero
and so are the forces. The rolling radius is <code>rD = R0 - p/3</code>.
</p>
<h4>States</h4>
<p><code>deflectionX.e</code>, <code>deflectionY.e</code> (start 0).</p>
</html>"));
end TMeasyTire;
