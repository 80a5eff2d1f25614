within OmniWheels.Platforms.Functions;
function pointMassInertia
  "Inertia tensor of point masses about a reference point, from their offsets d: sum of m*(|d|^2*E - d*d')"
  extends OmniWheels.Icons.Function;
  input Units.Mass m[:] "Masses of the points";
  input Units.Position d[size(m, 1), 3] "Position of each point relative to the reference point";
  output Units.Inertia I[3, 3] "Inertia tensor of the point masses about the reference point";
algorithm
  I := zeros(3, 3);
  for q in 1:size(m, 1) loop
    I := I + m[q]*{{d[q, 2]^2 + d[q, 3]^2, -d[q, 1]*d[q, 2], -d[q, 1]*d[q, 3]},
                   {-d[q, 2]*d[q, 1], d[q, 1]^2 + d[q, 3]^2, -d[q, 2]*d[q, 3]},
                   {-d[q, 3]*d[q, 1], -d[q, 3]*d[q, 2], d[q, 1]^2 + d[q, 2]^2}};
  end for;
  annotation (Documentation(info="<html>
<p>
The inertia tensor of point masses <code>m[q]</code> at the positions
<code>d[q, :]</code> relative to a reference point, in the axes in which the
positions are resolved: <code>I = sum of m[q]*(|d[q]|^2*identity(3) -
d[q]*transpose(d[q]))</code>. For one point it is the parallel-axis (Steiner)
term by which a body's inertia about its own centre of mass moves to another
point.
</p>
</html>"));
end pointMassInertia;
