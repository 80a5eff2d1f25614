"""The graphical annotations of Modelica (specification, chapter 18) as Python objects.

:func:`layer` turns an ``Icon(...)`` or ``Diagram(...)`` annotation into a :class:`Layer`
(coordinate system and graphic items, with the specification's defaults filled in);
:func:`placement` reads a component's ``Placement``; :class:`Affine` maps points between
coordinate systems: :func:`component_transform` is the specification's mapping of a
component's icon into the diagram of the class that contains it (extent with flipping,
rotation about the origin, then the origin).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from harness.modelica.annotations import AnnotationError, Call, Name

__all__ = [
    "Affine", "Bitmap", "Ellipse", "GraphicItem", "Layer", "Line", "Polygon", "Rectangle", "Style", "Text",
    "Transformation", "component_transform", "layer", "line_of_connect", "placement",
]

Point = tuple[float, float]
Color = tuple[int, int, int]
DEFAULT_EXTENT: tuple[Point, Point] = ((-100.0, -100.0), (100.0, 100.0))


@dataclass(frozen=True)
class Affine:
    """x' = a*x + c*y + e, y' = b*x + d*y + f (the SVG matrix(a b c d e f) convention)."""

    a: float = 1.0
    b: float = 0.0
    c: float = 0.0
    d: float = 1.0
    e: float = 0.0
    f: float = 0.0

    def __matmul__(self, o: Affine) -> Affine:
        """self after o: (self @ o)(p) = self(o(p))."""
        return Affine(
            self.a * o.a + self.c * o.b, self.b * o.a + self.d * o.b,
            self.a * o.c + self.c * o.d, self.b * o.c + self.d * o.d,
            self.a * o.e + self.c * o.f + self.e, self.b * o.e + self.d * o.f + self.f,
        )

    def __call__(self, p: Point) -> Point:
        """The image of point *p*."""
        x, y = p
        return (self.a * x + self.c * y + self.e, self.b * x + self.d * y + self.f)

    @staticmethod
    def translate(x: float, y: float) -> Affine:
        return Affine(e=x, f=y)

    @staticmethod
    def rotate(degrees: float) -> Affine:
        """Counter-clockwise rotation about the origin (exact for multiples of 90 degrees)."""
        r = math.radians(degrees)
        c, s = math.cos(r), math.sin(r)
        if float(degrees).is_integer() and int(degrees) % 90 == 0:
            c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][(int(degrees) // 90) % 4]
        return Affine(c, s, -s, c)

    @staticmethod
    def scale(sx: float, sy: float) -> Affine:
        return Affine(a=sx, d=sy)

    @property
    def determinant(self) -> float:
        return self.a * self.d - self.b * self.c

    @property
    def rotation(self) -> float:
        """Angle in degrees of the image of the x axis."""
        return math.degrees(math.atan2(self.b, self.a))

    @property
    def axis_aligned(self) -> bool:
        """True when axis-parallel boxes map to axis-parallel boxes."""
        return (abs(self.b) < 1e-12 and abs(self.c) < 1e-12) or (abs(self.a) < 1e-12 and abs(self.d) < 1e-12)


@dataclass(frozen=True)
class Style:
    """FilledShape attributes; for lines only ``line_color``, ``pattern`` and ``thickness`` apply."""

    line_color: Color = (0, 0, 0)
    fill_color: Color = (0, 0, 0)
    pattern: str = "Solid"
    fill_pattern: str = "None"
    thickness: float = 0.25


@dataclass(frozen=True)
class GraphicItem:
    """What every graphic item has: visibility, origin and rotation (degrees, counter-clockwise)."""

    visible: bool = True
    origin: Point = (0.0, 0.0)
    rotation: float = 0.0

    @property
    def transform(self) -> Affine:
        """Item coordinates to layer coordinates."""
        return Affine.translate(*self.origin) @ Affine.rotate(self.rotation)


@dataclass(frozen=True)
class Rectangle(GraphicItem):
    extent: tuple[Point, Point] = DEFAULT_EXTENT
    radius: float = 0.0
    style: Style = Style()


@dataclass(frozen=True)
class Ellipse(GraphicItem):
    extent: tuple[Point, Point] = DEFAULT_EXTENT
    start_angle: float = 0.0
    end_angle: float = 360.0
    closure: str = "Chord"
    style: Style = Style()


@dataclass(frozen=True)
class Line(GraphicItem):
    points: tuple[Point, ...] = ()
    color: Color = (0, 0, 0)
    pattern: str = "Solid"
    thickness: float = 0.25
    arrow: tuple[str, str] = ("None", "None")
    arrow_size: float = 3.0
    smooth: bool = False


@dataclass(frozen=True)
class Polygon(GraphicItem):
    points: tuple[Point, ...] = ()
    smooth: bool = False
    style: Style = Style()


@dataclass(frozen=True)
class Text(GraphicItem):
    extent: tuple[Point, Point] = DEFAULT_EXTENT
    text: str = ""
    font_size: float = 0.0
    color: Color = (0, 0, 0)
    bold: bool = False
    italic: bool = False
    align: str = "Center"


@dataclass(frozen=True)
class Bitmap(GraphicItem):
    extent: tuple[Point, Point] = DEFAULT_EXTENT
    file_name: str = ""
    image_source: str = ""


Item = Rectangle | Ellipse | Line | Polygon | Text | Bitmap


@dataclass(frozen=True)
class Layer:
    """A coordinate system and the graphic items drawn in it."""

    extent: tuple[Point, Point] = DEFAULT_EXTENT
    preserve_aspect_ratio: bool = True
    items: tuple[Item, ...] = field(default_factory=tuple)


@dataclass(frozen=True)
class Transformation:
    """A component's placement in one layer."""

    extent: tuple[Point, Point]
    origin: Point = (0.0, 0.0)
    rotation: float = 0.0


# --- reading the annotation values -------------------------------------------------------------


def _num(v: Any, what: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise AnnotationError(f"{what} must be a number, not {v!r}")
    return float(v)


def _point(v: Any, what: str) -> Point:
    if not isinstance(v, list) or len(v) != 2:
        raise AnnotationError(f"{what} must be a point {{x, y}}, not {v!r}")
    return (_num(v[0], what), _num(v[1], what))


def _extent(v: Any, what: str) -> tuple[Point, Point]:
    if not isinstance(v, list) or len(v) != 2:
        raise AnnotationError(f"{what} must be an extent {{{{x1, y1}}, {{x2, y2}}}}, not {v!r}")
    return (_point(v[0], what), _point(v[1], what))


def _points(v: Any, what: str) -> tuple[Point, ...]:
    if not isinstance(v, list):
        raise AnnotationError(f"{what} must be a list of points, not {v!r}")
    return tuple(_point(p, what) for p in v)


def _color(v: Any, what: str) -> Color:
    if not isinstance(v, list) or len(v) != 3:
        raise AnnotationError(f"{what} must be a color {{r, g, b}}, not {v!r}")
    return tuple(max(0, min(255, int(round(_num(c, what))))) for c in v)  # type: ignore[return-value]


def _enum(v: Any, default: str) -> str:
    return v.last if isinstance(v, Name) else default


def _base(call: Call, what: str) -> dict[str, Any]:
    visible = call.get("visible", True)
    return {
        "visible": visible if isinstance(visible, bool) else True,
        "origin": _point(call.get("origin", [0.0, 0.0]), f"{what} origin"),
        "rotation": _num(call.get("rotation", 0.0), f"{what} rotation"),
    }


def _style(call: Call, what: str) -> Style:
    return Style(
        line_color=_color(call.get("lineColor", [0, 0, 0]), f"{what} lineColor"),
        fill_color=_color(call.get("fillColor", [0, 0, 0]), f"{what} fillColor"),
        pattern=_enum(call.get("pattern"), "Solid"),
        fill_pattern=_enum(call.get("fillPattern"), "None"),
        thickness=_num(call.get("lineThickness", 0.25), f"{what} lineThickness"),
    )


def item(call: Call) -> Item | None:
    """One graphic item from its record constructor; None for an unknown primitive."""
    what = call.name
    base = _base(call, what)
    if call.name == "Rectangle":
        return Rectangle(**base, extent=_extent(call.get("extent"), "Rectangle extent"),
                         radius=_num(call.get("radius", 0.0), "Rectangle radius"), style=_style(call, what))
    if call.name == "Ellipse":
        return Ellipse(**base, extent=_extent(call.get("extent"), "Ellipse extent"),
                       start_angle=_num(call.get("startAngle", 0.0), "startAngle"),
                       end_angle=_num(call.get("endAngle", 360.0), "endAngle"),
                       closure=_enum(call.get("closure"), "Chord"), style=_style(call, what))
    if call.name == "Line":
        arrow = call.get("arrow", [Name("Arrow.None"), Name("Arrow.None")])
        arrows = tuple(_enum(a, "None") for a in arrow) if isinstance(arrow, list) and len(arrow) == 2 \
            else ("None", "None")
        return Line(**base, points=_points(call.get("points", []), "Line points"),
                    color=_color(call.get("color", [0, 0, 0]), "Line color"),
                    pattern=_enum(call.get("pattern"), "Solid"),
                    thickness=_num(call.get("thickness", 0.25), "Line thickness"),
                    arrow=arrows, arrow_size=_num(call.get("arrowSize", 3.0), "arrowSize"),  # type: ignore[arg-type]
                    smooth=_enum(call.get("smooth"), "None") == "Bezier")
    if call.name == "Polygon":
        return Polygon(**base, points=_points(call.get("points", []), "Polygon points"),
                       smooth=_enum(call.get("smooth"), "None") == "Bezier", style=_style(call, what))
    if call.name == "Text":
        style = call.get("textStyle", [])
        styles = {s.last for s in style if isinstance(s, Name)} if isinstance(style, list) else set()
        line_color = call.get("lineColor", [0, 0, 0])
        text = call.get("textString", call.get("string", ""))
        return Text(**base, extent=_extent(call.get("extent"), "Text extent"),
                    text=text if isinstance(text, str) else str(text),
                    font_size=_num(call.get("fontSize", 0.0), "fontSize"),
                    color=_color(call.get("textColor", line_color), "Text textColor"),
                    bold="Bold" in styles, italic="Italic" in styles,
                    align=_enum(call.get("horizontalAlignment"), "Center"))
    if call.name == "Bitmap":
        file_name = call.get("fileName", "")
        source = call.get("imageSource", "")
        return Bitmap(**base, extent=_extent(call.get("extent"), "Bitmap extent"),
                      file_name=file_name if isinstance(file_name, str) else "",
                      image_source=source if isinstance(source, str) else "")
    return None


def layer(call: Call | None) -> Layer | None:
    """The :class:`Layer` of an ``Icon(...)``/``Diagram(...)`` annotation (None when absent)."""
    if call is None:
        return None
    if not isinstance(call, Call):
        raise AnnotationError(f"{call!r} is not a layer annotation")
    cs = call.get("coordinateSystem")
    extent, keep = DEFAULT_EXTENT, True
    if isinstance(cs, Call):
        if cs.get("extent") is not None:
            extent = _extent(cs.get("extent"), "coordinateSystem extent")
        keep = cs.get("preserveAspectRatio", True) is not False
    graphics = call.get("graphics", [])
    if not isinstance(graphics, list):
        raise AnnotationError(f"graphics must be a list of graphic items, not {graphics!r}")
    items = tuple(i for g in graphics if isinstance(g, Call) and (i := item(g)) is not None)
    return Layer(extent, keep, items)


def placement(call: Call | None, icon: bool) -> Transformation | None:
    """The transformation of a ``Placement`` in the diagram (or, with *icon*, the icon) layer."""
    if not isinstance(call, Call):
        return None
    t = call.get("iconTransformation") if icon else None
    if not isinstance(t, Call):
        t = call.get("transformation")
    if not isinstance(t, Call):
        return None
    visible = call.get("visible", True)
    if visible is False:
        return None
    return Transformation(_extent(t.get("extent"), "Placement extent"),
                          _point(t.get("origin", [0.0, 0.0]), "Placement origin"),
                          _num(t.get("rotation", 0.0), "Placement rotation"))


def line_of_connect(call: Call | None) -> Line | None:
    """The ``Line`` of a connect equation's annotation."""
    if not isinstance(call, Call):
        return None
    ln = call.get("Line")
    if not isinstance(ln, Call):
        return None
    result = item(ln)
    return result if isinstance(result, Line) else None


def component_transform(t: Transformation, icon_extent: tuple[Point, Point]) -> Affine:
    """Map a component's icon coordinates into its parent's layer (specification 18.6.3).

    The icon's coordinate-system extent is mapped onto the placement extent
    (an extent with x2 < x1 or y2 < y1 flips), the result rotated about the
    placement origin by *rotation* degrees (counter-clockwise) and moved to it.
    """
    (ix1, iy1), (ix2, iy2) = icon_extent
    (x1, y1), (x2, y2) = t.extent
    if ix2 == ix1 or iy2 == iy1:
        raise AnnotationError(f"empty coordinate-system extent {icon_extent}")
    sx, sy = (x2 - x1) / (ix2 - ix1), (y2 - y1) / (iy2 - iy1)
    fit = Affine(a=sx, d=sy, e=x1 - sx * ix1, f=y1 - sy * iy1)
    return Affine.translate(*t.origin) @ Affine.rotate(t.rotation) @ fit
