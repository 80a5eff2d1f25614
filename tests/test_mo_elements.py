"""The element reader (harness.modelica.elements) on one class that uses the constructs the library writes."""

from __future__ import annotations

from harness.modelica.elements import elements_of
from harness.modelica.index import LibraryIndex
from harness.modelica.scan import scan_source

SOURCE = '''within P;
model M "A model"
  extends P.Base(k=2, data(a=1));
  parameter Real g(unit="1/s", min=0) = if k > 0 then 1 else 2 "Gain; \\"quoted\\"" annotation (Dialog(group="G"));
  replaceable P.Part part(each n=3) constrainedby P.PartialPart(n=3) "The part" annotation (
    choicesAllMatching=true, Placement(transformation(extent={{-10,-10},{10,10}})));
  P.Rig rig(redeclare P.Part wheel(x(start=1)), speed=2.5) "A rig";
  Real x[2, 3](each final unit="m"), y "Two at once";
protected
  P.Part hidden;
equation
  connect(part.a, rig.b) annotation (Line(points={{0,0},{10,0}}, color={0,0,255}));
  for i in 1:2 loop
    connect(rig.c[i], part.d[i]);
  end for;
  annotation (Documentation(info="<html>x</html>"));
end M;
'''


def test_reads_declarations_modifiers_and_connects(tmp_path) -> None:
    path = tmp_path / "M.mo"
    path.write_text(SOURCE, encoding="utf-8")
    (cls,) = scan_source(SOURCE, path)
    el = elements_of(cls)
    comps = {c.name: c for c in el.components}
    assert list(comps) == ["g", "part", "rig", "x", "y", "hidden"]
    g = comps["g"]
    assert g.type_name == "Real" and "parameter" in g.prefixes
    assert g.modifier("unit").binding == '"1/s"' and g.binding == "if k > 0 then 1 else 2"
    assert g.description == 'Gain; "quoted"' and g.annotation == 'Dialog(group="G")'
    part = comps["part"]
    assert part.constrainedby == "P.PartialPart" and part.description == "The part"
    assert "Placement" in part.annotation and part.modifier("n").each
    wheel = comps["rig"].modifier("wheel")
    assert wheel.redeclare and wheel.type_name == "P.Part" and wheel.args[0].name == "x"
    assert comps["rig"].modifier("speed").binding == "2.5"
    assert comps["x"].dims == ("2", "3") and comps["x"].modifier("unit").final
    assert comps["y"].description == "Two at once" and comps["hidden"].protected
    assert [(e.type_name, [m.name for m in e.modifiers]) for e in el.extends] == [("P.Base", ["k", "data"])]
    assert [(c.a, c.b) for c in el.connects] == [("part.a", "rig.b"), ("rig.c[i]", "part.d[i]")]
    assert "Line" in el.connects[0].annotation and el.connects[1].annotation is None
    assert [el.line(c.offset) for c in el.connects] == [12, 14]
    assert el.line(comps["hidden"].offset) == 10 and "Documentation" in el.annotation


def test_index_follows_bases_in_drawing_order(write_mo) -> None:
    path = write_mo("Q", '''package Q
  model A "a" end A;
  model B "b" extends Q.A; end B;
  model C "c" extends Q.B; extends Q.A; Real z(unit="1"); end C;
end Q;
''')
    index = LibraryIndex(scan_source(path.read_text(encoding="utf-8"), path))
    assert index.drawing_order("Q.C") == ["Q.A", "Q.B", "Q.C"]
    assert index.ancestry("Q.C") == ["Q.C", "Q.B", "Q.A"]
    assert index.find_component("Q.C", "z")[0] == "Q.C"
