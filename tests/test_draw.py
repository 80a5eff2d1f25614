"""The renderer (``python -m harness draw``) on small classes whose picture is known, and on the library.

The expected coordinates are worked out by hand from the specification's rules (an icon's
coordinate extent mapped onto the placement extent, flipping when it is reversed, rotation
about the origin, then the origin; SVG's y axis points down) and compared with the geometry
of the SVG, parsed with xml.etree.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.modelica import library
from harness.modelica.annotations import AnnotationError, Name, parse_arguments, parse_value
from harness.modelica.draw import Drawer, Placed
from harness.modelica.graphics import Ellipse, Line, Polygon, Rectangle, Text
from harness.modelica.svg import to_svg

NS = "{http://www.w3.org/2000/svg}"

SMALL = '''package D "Drawing tests"
  connector Pin "A pin"
    Real x(unit="m");
    flow Real f(unit="N");
    annotation (Icon(graphics={Rectangle(extent={{-100,-100},{100,100}}, fillColor={0,0,255},
      fillPattern=FillPattern.Solid)}));
  end Pin;
  model Box "A box with two pins"
    parameter Real k(unit="1") = 2 "Gain";
    Pin a annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
    Pin b annotation (Placement(transformation(extent={{90,-10},{110,10}})));
    annotation (Icon(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={
      Rectangle(extent={{-100,-50},{100,50}}, lineColor={0,0,0}),
      Line(points={{0,0},{100,0}}, color={255,0,0}),
      Text(extent={{-100,90},{100,60}}, textString="%name k=%k")}));
  end Box;
  model Round "A box with a round look on top"
    extends D.Box;
    annotation (Icon(graphics={Ellipse(extent={{-40,-30},{40,30}}, fillColor={0,255,0},
      fillPattern=FillPattern.Solid)}));
  end Round;
  model Rotated "A box turned by 90 degrees"
    D.Box r annotation (Placement(transformation(extent={{-20,-10},{20,10}}, rotation=90, origin={30,40})));
  end Rotated;
  model Flipped "A box mirrored left to right"
    D.Box f annotation (Placement(transformation(extent={{20,-10},{-20,10}})));
  end Flipped;
  model Pair "Two boxes connected"
    D.Box b1(k=3) annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
    D.Box b2 annotation (Placement(transformation(extent={{40,-10},{60,10}})));
  equation
    connect(b1.b, b2.a) annotation (Line(points={{-39,0},{39,0}}, color={0,0,255}));
    annotation (Diagram(coordinateSystem(extent={{-100,-50},{100,50}}), graphics={
      Text(extent={{-50,40},{50,30}}, textString="label")}));
  end Pair;
  model Picture "A bitmap"
    annotation (Icon(graphics={Bitmap(extent={{-50,-50},{50,50}}, imageSource="iVBORw0KGgo=")}));
  end Picture;
end D;
'''


@pytest.fixture
def drawer(write_mo) -> Drawer:
    return Drawer(write_mo("D", SMALL).parent)


def svg_of(drawer: Drawer, model: str, layer: str) -> ET.Element:
    scene = drawer.icon(model) if layer == "icon" else drawer.diagram(model)
    return ET.fromstring(to_svg(scene, drawer.root))


def elements(root: ET.Element, tag: str, **attrs: str) -> list[ET.Element]:
    return [e for e in root.iter(NS + tag) if all(e.get(k.replace("_", "-")) == v for k, v in attrs.items())]


def box(e: ET.Element) -> tuple[float, float, float, float]:
    return tuple(float(e.get(k)) for k in ("x", "y", "width", "height"))  # type: ignore[return-value]


def points(e: ET.Element) -> list[tuple[float, float]]:
    return [tuple(map(float, p.split(","))) for p in e.get("points").split()]  # type: ignore[misc]


def test_rectangle_of_an_icon(drawer: Drawer) -> None:
    root = svg_of(drawer, "D.Box", "icon")
    rects = elements(root, "rect", data_kind="graphic")
    assert [box(r) for r in rects] == [(-100.0, -50.0, 200.0, 100.0)]  # y flipped: top edge at -50
    # the two pins are drawn with their icons at their placements
    pins = {e.get("data-owner"): box(e) for e in elements(root, "rect", data_kind="connector")}
    assert pins == {"a": (-110.0, -10.0, 20.0, 20.0), "b": (90.0, -10.0, 20.0, 20.0)}
    assert [e.text for e in root.iter(NS + "text")] == ["Box k=2"]


def test_rotated_component(drawer: Drawer) -> None:
    root = svg_of(drawer, "D.Rotated", "diagram")
    # {{-100,-50},{100,50}} -> x*0.2, y*0.1 -> [-20,20]x[-5,5] -> rotated by 90: [-5,5]x[-20,20] -> + (30,40)
    body = [box(e) for e in elements(root, "rect", data_kind="component")]
    assert body == [(25.0, -60.0, 10.0, 40.0)]
    (line,) = elements(root, "polyline", data_owner="r")
    assert points(line) == [(30.0, -40.0), (30.0, -60.0)]  # (0,0)-(100,0) now points up
    pins = {e.get("data-owner"): box(e) for e in elements(root, "rect", data_kind="connector")}
    assert pins == {"r.a": (29.0, -22.0, 2.0, 4.0), "r.b": (29.0, -62.0, 2.0, 4.0)}
    (label,) = root.iter(NS + "text")
    assert label.text == "r k=2" and (label.get("transform") or "").startswith("rotate(-90 22.5 -40")  # reads upwards


def test_flipped_component(drawer: Drawer) -> None:
    root = svg_of(drawer, "D.Flipped", "diagram")
    (line,) = elements(root, "polyline", data_owner="f")
    assert points(line) == [(0.0, 0.0), (-20.0, 0.0)]  # mirrored: points left
    pins = {e.get("data-owner"): box(e) for e in elements(root, "rect", data_kind="connector")}
    assert pins == {"f.a": (18.0, -1.0, 4.0, 2.0), "f.b": (-22.0, -1.0, 4.0, 2.0)}
    (label,) = root.iter(NS + "text")
    assert label.get("transform") is None  # text is never mirrored


def test_connected_pair(drawer: Drawer) -> None:
    root = svg_of(drawer, "D.Pair", "diagram")
    (conn,) = elements(root, "polyline", data_kind="connection")
    assert conn.get("data-connect") == "b1.b b2.a"
    assert points(conn) == [(-39.0, 0.0), (39.0, 0.0)]
    assert conn.get("stroke") == "rgb(0,0,255)"
    pins = {e.get("data-owner"): box(e) for e in elements(root, "rect", data_kind="connector")}
    assert pins["b1.b"] == (-41.0, -1.0, 2.0, 2.0) and pins["b2.a"] == (39.0, -1.0, 2.0, 2.0)
    texts = sorted(e.text for e in root.iter(NS + "text"))
    assert texts == ["b1 k=3", "b2 k=2", "label"]  # the modifier, else the declaration's default
    x0, y0, w, h = map(float, root.get("viewBox").split())
    assert x0 <= -61 and x0 + w >= 61 and y0 <= -40 and y0 + h >= 10


def test_inherited_graphics_come_first(drawer: Drawer) -> None:
    root = svg_of(drawer, "D.Round", "icon")
    kinds = [e.tag.replace(NS, "") for e in root if e.get("data-kind") == "graphic"]
    assert kinds == ["rect", "polyline", "text", "ellipse"]
    (ell,) = elements(root, "ellipse")
    assert tuple(float(ell.get(k)) for k in ("cx", "cy", "rx", "ry")) == (0.0, 0.0, 40.0, 30.0)


def test_bitmap_is_embedded(drawer: Drawer) -> None:
    (img,) = svg_of(drawer, "D.Picture", "icon").iter(NS + "image")
    assert box(img) == (-50.0, -50.0, 100.0, 100.0)
    assert img.get("href") == "data:image/png;base64,iVBORw0KGgo="


@pytest.mark.parametrize("text, value", [
    ("1 < 2", True), ("2 >= 3", False), ("1 + 2 == 3", True), ("1 <> 1", False),
    ("not 1 > 2 and true", True), ("false or 2*3 > 5", True), ("-2^2", -4.0), ("-2*3 + 1", -5.0), ("2*-3", -6.0),
])
def test_annotation_expressions_follow_modelica_precedence(text: str, value: object) -> None:
    assert parse_value(text) == value


def test_dialog_enable_with_a_parameter_is_kept_as_its_text() -> None:
    """``Dialog(enable=not exact)`` (as the MSL writes it): the reader keeps the condition, the drawer ignores it."""
    dialog = parse_arguments('Dialog(group="Command", enable=not exact and n > 2)').kwargs["Dialog"]
    assert dialog.kwargs == {"group": "Command", "enable": Name("(not exact and (n > 2.0))")}


def test_bad_annotation_names_file_and_line(write_mo) -> None:
    bad = SMALL.replace("extent={{-20,-10},{20,10}}, rotation=90", "extent={{-20,-10}}, rotation=90")
    d = Drawer(write_mo("D", bad).parent)
    with pytest.raises(AnnotationError) as info:
        d.diagram("D.Rotated")
    line = bad.splitlines().index(next(x for x in bad.splitlines() if "D.Box r annotation" in x)) + 1
    assert f"package.mo:{line}" in str(info.value) and "extent" in str(info.value)


def test_cli_writes_both_layers_and_reports_unknown_models(tmp_path: Path) -> None:
    run = [sys.executable, "-m", "harness", "draw"]
    ok = subprocess.run(run + ["OmniWheels.Verification.InertiaConstantTorque", "--out", str(tmp_path)],
                        capture_output=True, text=True, cwd=library.REPO_ROOT)
    assert ok.returncode == 0, ok.stderr
    for layer in ("icon", "diagram"):
        ET.parse(tmp_path / f"OmniWheels.Verification.InertiaConstantTorque.{layer}.svg")
    bad = subprocess.run(run + ["InertiaConstantTorque", "--out", str(tmp_path)], capture_output=True, text=True,
                         cwd=library.REPO_ROOT)
    assert bad.returncode == 1 and "did you mean" in bad.stderr and "Traceback" not in bad.stderr


# --- the library's diagrams --------------------------------------------------------------------


def _points_of(p: Placed) -> list[tuple[float, float]]:
    it = p.item
    if isinstance(it, (Rectangle, Ellipse, Text)):
        (x1, y1), (x2, y2) = it.extent
        local = [(x1, y1), (x2, y1), (x2, y2), (x1, y2)]
    elif isinstance(it, (Line, Polygon)):
        local = list(it.points)
    else:
        local = []
    return [p.transform(q) for q in local]


WITH_CONNECTS = [c.name for c in library.find_classes() if not c.short and "connect(" in c.body]


@pytest.mark.parametrize("model", WITH_CONNECTS, ids=WITH_CONNECTS)
def test_connection_lines_end_on_their_connectors(model: str) -> None:
    """Every connect Line of the library starts and ends on (the drawn icon of) its two connectors."""
    scene = Drawer().diagram(model)
    lines = [p for p in scene.items if p.kind == "connection"]
    assert lines, f"{model} draws no connection"
    for p in lines:
        assert p.connect is not None
        ends = [p.transform(p.item.points[0]), p.transform(p.item.points[-1])]
        for end, connector in zip(ends, p.connect, strict=False):
            drawn = [q for pl in scene.items if pl.owner == connector and pl.kind == "connector"
                     for q in _points_of(pl)]
            assert drawn, f"{model}: connector {connector} is not drawn"
            xs, ys = [q[0] for q in drawn], [q[1] for q in drawn]
            assert min(xs) - 0.5 <= end[0] <= max(xs) + 0.5 and min(ys) - 0.5 <= end[1] <= max(ys) + 0.5, (
                f"{model}: the line of connect{p.connect} ends at {end}, off {connector} "
                f"([{min(xs)}, {max(xs)}] x [{min(ys)}, {max(ys)}])")


ALL_CLASSES = [c.name for c in library.find_classes()]


@pytest.fixture(scope="module")
def library_drawer() -> Drawer:
    return Drawer()


@pytest.mark.parametrize("layer", ["icon", "diagram"])
def test_every_class_of_the_library_renders(library_drawer: Drawer, layer: str) -> None:
    """Icon and diagram of every class read as SVG, with a picture inside the view box."""
    for name in ALL_CLASSES:
        scene = library_drawer.icon(name) if layer == "icon" else library_drawer.diagram(name)
        root = ET.fromstring(to_svg(scene))
        x0, y0, w, h = map(float, root.get("viewBox").split())
        assert w > 0 and h > 0, name
        assert root.get("data-model") == name
