within OmniWheels.UsersGuide;
class Contact "Contact"
  extends OmniWheels.Icons.Information;

  annotation (Documentation(info="<html>
<h4>Maintainers</h4>
<p>
The OmniWheels developers. Please report problems and proposals through the
issue tracker of the project's repository, giving the tool and version, the
model name and, for numerical problems, the simulation settings.
</p>
<h4>Acknowledgements</h4>
<p>
The wheel models follow the paper of Viktor K&aacute;lm&aacute;n (Budapest
University of Technology and Economics); the library is an independent
implementation of it.
</p>
</html>"));
end Contact;
