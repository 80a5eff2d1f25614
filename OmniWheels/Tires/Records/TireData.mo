within OmniWheels.Tires.Records;
record TireData "Rill/TMeasy tire data: two load tables per direction, dynamics, contact"
  extends OmniWheels.Icons.Record;

  parameter Units.Force FzNom = 3000 "Nominal vertical load of the first tables (> 0)"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable xNom(
    dF0=50000, sM=0.15, FM=3000, sS=0.4, FS=2800)
    "Longitudinal curve at FzNom (Table 1)"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable x2Nom(
    dF0=83000, sM=0.14, FM=5800, sS=0.6, FS=5000)
    "Longitudinal curve at 2*FzNom"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable yNom(
    dF0=40000, sM=0.21, FM=2750, sS=0.6, FS=2500)
    "Lateral curve at FzNom (Table 1)"
    annotation (Dialog(group="Load tables"));
  parameter OmniWheels.Tires.Records.CurveTable y2Nom(
    dF0=58000, sM=0.23, FM=4900, sS=0.75, FS=4500)
    "Lateral curve at 2*FzNom"
    annotation (Dialog(group="Load tables"));

  parameter Units.TranslationalSpringConstant cx = 1e5
    "Longitudinal tire stiffness c_x of eq. (2) (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.TranslationalDampingConstant dx = 1500
    "Longitudinal tire damping d_x of eq. (2) (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.TranslationalSpringConstant cy = 1e5
    "Lateral tire stiffness c_y of eq. (2) (>= 0)"
    annotation (Dialog(group="First-order dynamics"));
  parameter Units.TranslationalDampingConstant dy = 1500
    "Lateral tire damping d_y of eq. (2) (>= 0)"
    annotation (Dialog(group="First-order dynamics"));

  parameter Units.TranslationalSpringConstant cz = 2e5
    "Vertical stiffness of the contact (>= 0)"
    annotation (Dialog(group="Vertical contact"));
  parameter Units.TranslationalDampingConstant dz = 500
    "Vertical damping of the contact (>= 0)"
    annotation (Dialog(group="Vertical contact"));
  parameter Units.Radius R0 = 0.3 "Unloaded tire radius (> 0)"
    annotation (Dialog(group="Geometry"));

  parameter Units.Velocity vNum = 0.01
    "v_num of eq. (5): regularises the slip at standstill (> 0)"
    annotation (Dialog(group="Slip"));

  annotation (Documentation(info="<html>
<h4>Load tables</h4>
<p>
The TMeasy characteristic curve of each direction (x longitudinal, y lateral)
is given at two loads, <code>FzNom</code> and <code>2*FzNom</code>; the tire
interpolates between them (eq. 3 for <code>dF0</code>, <code>FM</code>,
<code>FS</code>; linearly for <code>sM</code>, <code>sS</code>).
</p>
<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\">
<tr><th>Parameter</th><th>xNom</th><th>x2Nom</th><th>yNom</th><th>y2Nom</th></tr>
<tr><td>load</td><td>3000 N</td><td>6000 N</td><td>3000 N</td><td>6000 N</td></tr>
<tr><td>dF0</td><td>50000 N</td><td>83000 N</td><td>40000 N</td><td>58000 N</td></tr>
<tr><td>sM</td><td>0.15</td><td>0.14</td><td>0.21</td><td>0.23</td></tr>
<tr><td>FM</td><td>3000 N</td><td>5800 N</td><td>2750 N</td><td>4900 N</td></tr>
<tr><td>sS</td><td>0.4</td><td>0.6</td><td>0.6</td><td>0.75</td></tr>
<tr><td>FS</td><td>2800 N</td><td>5000 N</td><td>2500 N</td><td>4500 N</td></tr>
</table>
<p>
<strong>Sources.</strong> The nominal tables (<code>xNom</code>, <code>yNom</code>)
are Table 1 of the paper (the values of the Modelica VehicleDynamics library and
Rill 1994). The paper gives no second table. The <code>2*FzNom</code> tables
were made for this library from Table 1 after the typical degressive load
behaviour of TMeasy data (Hirschberg, Rill, Weinfurter 2007; Rill, <em>Road
Vehicle Dynamics</em>, 2011): doubling the load multiplies the initial slope by
about 1.45&ndash;1.7 and the maximum and sliding forces by about 1.8&ndash;1.95 (all
less than 2: the friction coefficient falls with load), keeps
<code>sM</code> nearly constant (slightly down longitudinally, up laterally)
and moves the sliding slip <code>sS</code> out. The factors used are
dF0 &times;1.66/1.45, FM &times;1.93/1.78, FS &times;1.79/1.80 (x/y). They are
typical values, not a measured tire; replace all four tables by measured ones
for a real tire.
</p>
<p>
Consistency checks made by the tire models (with the parameter name in the
message): every table has <code>dF0 &gt; 0</code>, <code>FM &gt; 0</code>,
<code>sM &gt; 0</code>, <code>sS &gt; sM</code>, <code>0 &lt;= FS &lt;= FM</code>;
<code>FzNom &gt; 0</code>; stiffnesses and dampings not negative; the slips
extrapolated to zero load stay valid. With the default tables every
quadratic of eq. (3) keeps rising up to at least 2.3*FzNom (the lateral
<code>dF0</code>; the maximum forces up to 5*FzNom and beyond).
</p>
<h4>Dynamics and contact</h4>
<p>
<code>cx</code>, <code>dx</code>, <code>cy</code>, <code>dy</code>: the
first-order tire dynamics of eq. (2), typical values 1e5 N/m and 1500 N s/m
(paper, section 2.2.1). <code>cz</code>, <code>dz</code>: the vertical contact;
the default 2e5 N/m gives a deflection of 15 mm at 3000 N. <code>R0</code>:
the unloaded radius. <code>vNum</code>: the small speed of eq. (5) that keeps
the slip finite at standstill (0.01 m/s: the slip is accurate to 0.2% at
rolling speeds above 5 m/s and still well defined at rest).
</p>
</html>"));
end TireData;
