within OmniWheels;
package Units "SI types with the names, quantities and units of Modelica.Units.SI"
  extends OmniWheels.Icons.UnitsPackage;

  type Time = Real (final quantity="Time", final unit="s") "Time";
  type Frequency = Real (final quantity="Frequency", final unit="Hz") "Frequency";
  type AngularFrequency = Real (final quantity="AngularFrequency", final unit="rad/s")
    "Angular frequency";

  type Length = Real (final quantity="Length", final unit="m") "Length";
  type Position = Length "Position (a coordinate, may be negative)";
  type Distance = Length (min=0) "Distance (non-negative)";
  type Radius = Length (min=0) "Radius";
  type Height = Length "Height";

  type Velocity = Real (final quantity="Velocity", final unit="m/s") "Velocity";
  type Acceleration = Real (final quantity="Acceleration", final unit="m/s2")
    "Acceleration";

  type Angle = Real (final quantity="Angle", final unit="rad", displayUnit="deg")
    "Angle";
  type AngularVelocity = Real (final quantity="AngularVelocity", final unit="rad/s")
    "Angular velocity";
  type AngularAcceleration = Real (final quantity="AngularAcceleration",
    final unit="rad/s2") "Angular acceleration";

  type Mass = Real (quantity="Mass", final unit="kg", min=0) "Mass";
  type Inertia = Real (final quantity="MomentOfInertia", final unit="kg.m2")
    "Moment of inertia";
  type MomentOfInertia = Inertia "Moment of inertia (MSL alias of Inertia)";

  type Force = Real (final quantity="Force", final unit="N") "Force";
  type Torque = Real (final quantity="Torque", final unit="N.m") "Torque";

  type TranslationalSpringConstant = Real (
    final quantity="TranslationalSpringConstant", final unit="N/m")
    "Translational spring constant";
  type TranslationalDampingConstant = Real (
    final quantity="TranslationalDampingConstant", final unit="N.s/m")
    "Translational damping constant";
  type RotationalSpringConstant = Real (
    final quantity="RotationalSpringConstant", final unit="N.m/rad")
    "Rotational spring constant";
  type RotationalDampingConstant = Real (
    final quantity="RotationalDampingConstant", final unit="N.m.s/rad")
    "Rotational damping constant";

  type Power = Real (final quantity="Power", final unit="W") "Power";
  type Energy = Real (final quantity="Energy", final unit="J") "Energy";
  type Pressure = Real (final quantity="Pressure", final unit="Pa",
    displayUnit="bar") "Pressure";

  type PerUnit = Real (unit="1") "Dimensionless quantity (per unit)";
  type Factor = Real (final unit="1") "Dimensionless factor";
  type SlipRatio = Real (final quantity="SlipRatio", final unit="1")
    "Tire slip (slip velocity divided by a reference speed)";
  type FrictionCoefficient = Real (final quantity="FrictionCoefficient",
    final unit="1", min=0) "Coefficient of friction";

  annotation (Documentation(info="<html>
<h4>SI types</h4>
<p>
The types of <code>Modelica.Units.SI</code> (MSL 4) that this library needs,
declared with the same names, <code>quantity</code>, <code>unit</code> and
<code>displayUnit</code>. The library cannot depend on the MSL, and keeping the
definitions identical means a parameter typed <code>OmniWheels.Units.Inertia</code>
and one typed <code>Modelica.Units.SI.Inertia</code> are unit-compatible in a tool
that checks units.
</p>
<p>
<code>Distance</code>, <code>Radius</code> and <code>Mass</code> carry
<code>min=0</code> as in the MSL; <code>Position</code> and <code>Height</code>
are signed coordinates.
</p>
<h4>Dimensionless types</h4>
<p>
<code>PerUnit</code>, <code>Factor</code>, <code>SlipRatio</code> and
<code>FrictionCoefficient</code> have <code>unit=\"1\"</code>, so that a unit
checker treats them as dimensionless rather than as unknown.
<code>SlipRatio</code> is the total slip of eq. (5) of the paper,
<code>s = v/(R*|&Omega;| + v_num)</code>.
</p>
</html>"));
end Units;
