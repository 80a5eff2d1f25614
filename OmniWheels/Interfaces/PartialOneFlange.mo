within OmniWheels.Interfaces;
partial model PartialOneFlange "Component with one rotational flange (e.g. a torque source)"
  OmniWheels.Interfaces.Flange_b flange "Flange of the component"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

  annotation (Documentation(info="<html>
<p>
Base class of a component with a single rotational flange, like the MSL's
<code>PartialTorque</code> without a support. <code>flange.tau</code> is the
torque exerted on the component through the flange (positive into it).
</p>
</html>"));
end PartialOneFlange;
