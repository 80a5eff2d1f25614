within OmniWheels.Verification.Components;
model Fixed "Planar frame fixed in the world"
  parameter Units.Position x=0 "Fixed x-position, in world axes"
    annotation (Dialog(group="Position"));
  parameter Units.Position y=0 "Fixed y-position, in world axes"
    annotation (Dialog(group="Position"));
  parameter Units.Angle phi=0 "Fixed angle about world +z"
    annotation (Dialog(group="Position"));
  OmniWheels.Interfaces.Frame_a frame "Frame fixed in the world"
    annotation (Placement(transformation(extent={{-10,90},{10,110}})));
equation
  frame.x = x;
  frame.y = y;
  frame.phi = phi;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Line(points={{-80,-40},{80,-40}}, color={0,0,0}),
      Line(points={{0,90},{0,-40}}, color={0,0,0}),
      Line(points={{-80,-80},{-40,-40}}), Line(points={{-40,-80},{0,-40}}),
      Line(points={{0,-80},{40,-40}}), Line(points={{40,-80},{80,-40}}),
      Text(extent={{-150,-90},{150,-120}}, textColor={0,0,255}, textString="%name")}),
    Documentation(info="<html>
<p>
Planar frame fixed at (<code>x</code>, <code>y</code>) with angle
<code>phi</code>, as <code>PlanarMechanics.Parts.Fixed</code>. The reaction
force and torque appear as <code>frame.fx</code>, <code>frame.fy</code>,
<code>frame.t</code>.
</p>
</html>"));
end Fixed;
