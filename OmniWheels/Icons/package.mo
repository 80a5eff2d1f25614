within OmniWheels;
package Icons "Icon base classes shared by the library"
  extends OmniWheels.Icons.IconsPackage;

  annotation (Documentation(info="<html>
<p>
Partial classes that only carry an icon (and no equations). A class gets a
shared look by extending one of them, e.g. <code>extends
OmniWheels.Icons.Example;</code>. They mirror <code>Modelica.Icons</code>,
which this library cannot use because it does not depend on the MSL.
</p>
</html>"));
end Icons;
