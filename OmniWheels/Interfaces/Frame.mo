within OmniWheels.Interfaces;
connector Frame "Coordinate system fixed to the component with one cut-force and cut-torque"
  Units.Position x "x-coordinate of the frame origin, in world axes";
  Units.Position y "y-coordinate of the frame origin, in world axes";
  Units.Angle phi "Rotation angle of the frame about world +z";
  flow Units.Force fx "Cut-force in world x direction, positive into the component";
  flow Units.Force fy "Cut-force in world y direction, positive into the component";
  flow Units.Torque t "Cut-torque about world +z, positive into the component";

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-40,100},{40,-100}}, lineColor={95,95,95},
        fillColor={203,237,255}, fillPattern=FillPattern.Solid, lineThickness=0.5)}),
    Documentation(info="<html>
<p>
Planar frame connector with the variables of
<code>PlanarMechanics.Interfaces.Frame</code>: the position
(<code>x</code>, <code>y</code>) and angle <code>phi</code> of a coordinate
system fixed to the component, and the cut-force (<code>fx</code>,
<code>fy</code>) and cut-torque <code>t</code> acting there. All are resolved in
world axes (x forward, y left, <code>phi</code> and <code>t</code> about +z).
Flows are positive into the component. Balanced: 3 potential, 3 flow variables.
</p>
</html>"));
end Frame;
