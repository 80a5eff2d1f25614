within OmniWheels;
package Examples "Runnable examples"
  extends OmniWheels.Icons.ExamplesPackage;

  annotation (Documentation(info="<html>
<p>Runnable example models with <code>experiment</code> annotations: single wheels, the paper's forklift and kiwi manoeuvres (Figures 12 and 13) and more. Each example's documentation says what to plot.</p>
<p><em>This package is still empty; the classes described above are being added.</em></p>
</html>"));
end Examples;
