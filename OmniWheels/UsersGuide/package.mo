within OmniWheels;
package UsersGuide "User's Guide"
  extends OmniWheels.Icons.UsersGuide;

  annotation (
    DocumentationClass=true,
    Documentation(info="<html>
<p>
The User's Guide of the OmniWheels library: what it models
(<a href=\"modelica://OmniWheels.UsersGuide.Overview\">Overview</a>), its frames
and sign conventions
(<a href=\"modelica://OmniWheels.UsersGuide.Conventions\">Conventions</a>), the
constructs it avoids because tools read them differently
(<a href=\"modelica://OmniWheels.UsersGuide.ToolNeutralModelica\">ToolNeutralModelica</a>), the
literature it is built on
(<a href=\"modelica://OmniWheels.UsersGuide.References\">References</a>), who
maintains it (<a href=\"modelica://OmniWheels.UsersGuide.Contact\">Contact</a>)
and what changed between versions
(<a href=\"modelica://OmniWheels.UsersGuide.ReleaseNotes\">ReleaseNotes</a>).
</p>
</html>"));
end UsersGuide;
