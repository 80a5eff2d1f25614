within OmniWheels.Icons;
partial model IndividualRollerWheel "Icon for an individual-roller omni/Mecanum wheel: a ring of rollers"

  annotation (
    Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Ellipse(extent={{-56,56},{56,-56}}, lineColor={0,0,0}, fillColor={64,64,64},
        fillPattern=FillPattern.Solid),
      Rectangle(origin={0,64}, rotation=90, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={45,45}, rotation=45, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={64,0}, rotation=0, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={45,-45}, rotation=-45, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={0,-64}, rotation=-90, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={-45,-45}, rotation=-135, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={-64,0}, rotation=-180, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Rectangle(origin={-45,45}, rotation=-225, extent={{-9,-22},{9,22}}, radius=8,
        lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
      Ellipse(extent={{-12,12},{12,-12}}, lineColor={95,95,95}, fillColor={160,160,164},
        fillPattern=FillPattern.Solid)}),
    Documentation(info="<html>
<p>
Icon for the individual-roller wheel: eight separate rollers around the hub,
along the rim, the contacts the model has (one per roller).
</p>
</html>"));
end IndividualRollerWheel;
