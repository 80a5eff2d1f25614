within OmniWheels.Interfaces;
partial model PartialOneFrame "Component with one planar frame"
  OmniWheels.Interfaces.Frame_a frame_a "Frame of the component"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));

  annotation (Documentation(info="<html>
<p>
Base class of a component with a single planar frame (e.g. a body), as
<code>PlanarMechanics.Interfaces.PartialOneFrame_a</code>.
<code>frame_a.fx</code>, <code>frame_a.fy</code> and <code>frame_a.t</code>
are exerted on the component (positive into it), in world axes.
</p>
</html>"));
end PartialOneFrame;
