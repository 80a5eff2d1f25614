within OmniWheels.Interfaces;
partial model PartialTwoFlanges "Component with two rotational flanges"
  OmniWheels.Interfaces.Flange_a flange_a "Flange of left shaft"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  OmniWheels.Interfaces.Flange_b flange_b "Flange of right shaft"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

  annotation (Documentation(info="<html>
<p>
Base class of a component with two rotational flanges, as
<code>Modelica.Mechanics.Rotational.Interfaces.PartialTwoFlanges</code>.
Torques <code>flange_a.tau</code> and <code>flange_b.tau</code> are positive
into the component.
</p>
</html>"));
end PartialTwoFlanges;
