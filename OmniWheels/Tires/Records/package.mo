within OmniWheels.Tires;
package Records "Tire data: TMeasy load tables, dynamics, contact"
  extends OmniWheels.Icons.Package;

  annotation (Documentation(info="<html>
<p>
Parameter records of the tire models.
<a href=\"modelica://OmniWheels.Tires.Records.CurveTable\">CurveTable</a> is one
load table of one direction (the five TMeasy curve parameters at one load);
<a href=\"modelica://OmniWheels.Tires.Records.TireData\">TireData</a> holds the
four tables (longitudinal and lateral, at <code>FzNom</code> and
<code>2*FzNom</code>), the first-order dynamics of eq. (2), the vertical
contact, the unloaded radius and <code>v_num</code> of eq. (5).
</p>
</html>"));
end Records;
