within OmniWheels.Interfaces;
partial model PartialCompliant "Compliant connection of two rotational flanges"
  extends OmniWheels.Interfaces.PartialTwoFlanges;
  Units.Angle phi_rel(start=0) "Relative rotation angle (= flange_b.phi - flange_a.phi)";
  Units.Torque tau "Torque between flanges (= flange_b.tau)";
equation
  phi_rel = flange_b.phi - flange_a.phi;
  flange_b.tau = tau;
  // No inertia in the compliant element: the torques balance.
  flange_a.tau = -tau;

  annotation (Documentation(info="<html>
<p>
Base class of a massless compliant element between two flanges (springs,
dampers), as <code>Modelica.Mechanics.Rotational.Interfaces.PartialCompliant</code>.
An extending class adds the constitutive equation for <code>tau</code> as a
function of <code>phi_rel</code> (and its derivative).
</p>
</html>"));
end PartialCompliant;
