within OmniWheels.Platforms;
package Sources "Motion commands for the platforms: the paper's manoeuvre, constant body velocities, wheel speeds"
  extends OmniWheels.Icons.Package;
  annotation (Documentation(info="<html>
<p>
Signal sources that command a platform:
<a href=\"modelica://OmniWheels.Platforms.Sources.TurnWhileTranslate\">TurnWhileTranslate</a>
(the turn-while-translate manoeuvre with zigzag of Figures 12 and 13),
<a href=\"modelica://OmniWheels.Platforms.Sources.BodyVelocity\">BodyVelocity</a>
(a constant body velocity, ramped up from rest) and
<a href=\"modelica://OmniWheels.Platforms.Sources.WheelSpeeds\">WheelSpeeds</a>
(wheel speed commands given directly).
</p>
</html>"));
end Sources;
