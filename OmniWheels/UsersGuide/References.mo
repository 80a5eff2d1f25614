within OmniWheels.UsersGuide;
class References "Literature"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<table border=\"0\" cellspacing=\"0\" cellpadding=\"2\">
<tr><td valign=\"top\">[K&aacute;lm&aacute;n]</td>
  <td>V. K&aacute;lm&aacute;n: <em>Omnidirectional Wheel Simulation &ndash; a
  Practical Approach</em>. Budapest University of Technology and Economics,
  Department of Control Engineering and Information Technology.
  The source of this library: the single-roller and individual-roller wheel
  models (section 2.3), the Mecanum forklift and kiwi platforms and their
  kinematics (section 3, eqs. 8 and 9). Equation numbers in this library are
  this paper's.</td></tr>
<tr><td valign=\"top\">[TMeasy]</td>
  <td>W. Hirschberg, G. Rill and H. Weinfurter: <em>Tire model TMeasy</em>.
  Vehicle System Dynamics, 45(S1):101&ndash;119, 2007.
  The tire characteristics (initial slope, maximum, sliding force), load
  dependency and first-order tire dynamics.</td></tr>
<tr><td valign=\"top\">[Rill]</td>
  <td>G. Rill: <em>Simulation von Kraftfahrzeugen</em>. Vieweg, 1994.
  The Rill tire model that TMeasy refines.</td></tr>
<tr><td valign=\"top\">[TYDEX]</td>
  <td>H.-J. Unrau and J. Zamow: <em>TYDEX-Format, Description and Reference
  Manual</em>, release 1.3. Initiated by the TYDEX Workshop, 1997.
  The C (carrier) and W (wheel/contact) axis systems.</td></tr>
<tr><td valign=\"top\">[MSL]</td>
  <td>Modelica Association: <em>Modelica Standard Library</em>, version 4.
  The SI types, connector shapes and sign conventions copied here.</td></tr>
<tr><td valign=\"top\">[PlanarMechanics]</td>
  <td>D. Zimmer et al.: <em>PlanarMechanics</em> library.
  The planar frame connector and its partial base classes.</td></tr>
</table>
</html>"));
end References;
