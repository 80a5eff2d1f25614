within OmniWheels.Examples;
model MecanumZigzagRollerInertia
  "MecanumZigzagRollers with rollers that have spin inertia and tire dynamics of their own (IndividualRollerWheel)"
  extends OmniWheels.Examples.MecanumZigzagRollers;
  redeclare model RollerWheel = OmniWheels.Wheels.IndividualRollerWheel
    "Rollers with spin inertia, a spin state and a tire force in both directions each"
    annotation (Documentation(info="<html>
<p>
The IndividualRollerWheel for all four wheels.
</p>
</html>"));

  annotation (
    experiment(StartTime=0, StopTime=4, Interval=0.01, Tolerance=1e-8),
    Documentation(info="<html>
<p>
<a href=\"modelica://OmniWheels.Examples.MecanumZigzagRollers\">MecanumZigzagRollers</a>
on <a href=\"modelica://OmniWheels.Wheels.IndividualRollerWheel\">IndividualRollerWheel</a>s:
the paper's individual-roller wheel, whose 6 rollers per wheel each have a spin
state with inertia, bearing friction and rolling resistance, and tire forces
along their axis and their rolling direction with the dynamics of eq. (2).
</p>
<p>
The trajectory is that of MecanumZigzagRollers, whose rollers have no spin inertia,
to a few tenths of a per cent of the path: on a 300 kg forklift a roller of
1.5e-5 kg.m2 on a 25 mm radius weighs like 0.024 kg at its contact. What it adds are
the rollers' own dynamics: <code>platform.wheel[i].w[j]</code> spin up at each
touch-down and coast in the air, and <code>platform.wheel[i].axial[j].F</code>
drops and builds up again at each hand-over. It costs about eight times the
computing time: the spin of the roller in contact follows the carrier's vibrations
amplified by the wheel-to-roller radius ratio, and the solver resolves it (README,
Performance). The run is 4 s long, the first of the manoeuvre's zigzags.
</p>
</html>"));
end MecanumZigzagRollerInertia;
