within OmniWheels.Wheels;
package BaseClasses "Parts of the wheel models"
  extends OmniWheels.Icons.BaseClasses;

  annotation (Documentation(info="<html>
<p>Components the wheels are built from; not meant to be used on their own.</p>
</html>"));
end BaseClasses;
