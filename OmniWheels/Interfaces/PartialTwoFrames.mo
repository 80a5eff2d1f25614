within OmniWheels.Interfaces;
partial model PartialTwoFrames "Component with two planar frames"
  OmniWheels.Interfaces.Frame_a frame_a "Frame a of the component"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  OmniWheels.Interfaces.Frame_b frame_b "Frame b of the component"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

  annotation (Documentation(info="<html>
<p>
Base class of a component with two planar frames (joints, force elements),
as <code>PlanarMechanics.Interfaces.PartialTwoFrames</code>. Cut-forces and
cut-torques are positive into the component, in world axes.
</p>
</html>"));
end PartialTwoFrames;
