within OmniWheels.Verification.Components;
model Inertia "1D-rotational component with inertia"
  extends OmniWheels.Interfaces.PartialTwoFlanges;
  parameter Units.Inertia J(min=0, start=1) "Moment of inertia";
  Units.Angle phi(start=0) "Absolute rotation angle of the component";
  Units.AngularVelocity w(start=0) "Absolute angular velocity (= der(phi))";
  Units.AngularAcceleration a "Absolute angular acceleration (= der(w))";
equation
  phi = flange_a.phi;
  phi = flange_b.phi;
  w = der(phi);
  a = der(w);
  J*a = flange_a.tau + flange_b.tau;

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,10},{-50,-10}}, fillColor={192,192,192},
        fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{50,10},{100,-10}}, fillColor={192,192,192},
        fillPattern=FillPattern.HorizontalCylinder),
      Rectangle(extent={{-50,50},{50,-50}}, lineColor={0,0,0},
        fillColor={128,128,128}, fillPattern=FillPattern.HorizontalCylinder),
      Text(extent={{-150,100},{150,60}}, textColor={0,0,255}, textString="%name"),
      Text(extent={{-150,-60},{150,-90}}, textColor={0,0,0}, textString="J=%J")}),
    Documentation(info="<html>
<p>
Rigid rotating body with moment of inertia <code>J</code>, as
<code>Modelica.Mechanics.Rotational.Components.Inertia</code>:
<code>J*der(w) = flange_a.tau + flange_b.tau</code>, both torques positive into
the inertia.
</p>
</html>"));
end Inertia;
