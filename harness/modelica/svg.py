"""Write a :class:`harness.modelica.draw.Scene` as an SVG document.

Coordinates are computed here: every point is mapped through its item's transform into the
drawn layer and then into SVG's axes (y down), so the SVG holds final coordinates (a
rectangle that stays axis-parallel is a ``<rect>``, otherwise a ``<polygon>``; lines are
``<polyline>`` or, smoothed, ``<path>``). Line widths are not scaled with a component's
size, as in tools: a thickness of t mm is drawn ``STROKE_PER_MM*t`` units wide. Text is fitted
into its extent (``fontSize = 0``) and kept readable (never mirrored, never upside down).
Every element carries ``data-owner`` (the component it belongs to) and ``data-kind``.
"""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path

from harness.modelica import library
from harness.modelica.draw import Drawer, Placed, Scene
from harness.modelica.graphics import Affine, Bitmap, Ellipse, Line, Point, Polygon, Rectangle, Style, Text

__all__ = ["STROKE_PER_MM", "to_svg", "write"]

STROKE_PER_MM = 2.0
MARGIN = 10.0
PIXELS_PER_UNIT = 3.0
_FLIP = Affine(d=-1.0)
_DASH = {"Dash": "8,4", "Dot": "2,3", "DashDot": "8,3,2,3", "DashDotDot": "8,3,2,3,2,3"}


def _rgb(c: tuple[int, int, int]) -> str:
    return f"rgb({c[0]},{c[1]},{c[2]})"


def _num(x: float) -> str:
    v = round(x, 4)
    return "0" if v == 0 else f"{v:g}"


def _pts(points: list[Point]) -> str:
    return " ".join(f"{_num(x)},{_num(y)}" for x, y in points)


class _Writer:
    def __init__(self, scene: Scene, root: Path | None) -> None:
        self.scene = scene
        self.root = root
        self.defs: dict[str, str] = {}
        self.body: list[str] = []
        self.xs: list[float] = []
        self.ys: list[float] = []

    # --- helpers -----------------------------------------------------------------------------
    def seen(self, pts: list[Point]) -> None:
        for x, y in pts:
            self.xs.append(x)
            self.ys.append(y)

    def attrs(self, p: Placed) -> str:
        a = f' data-kind="{p.kind}"'
        if p.owner:
            a += f' data-owner="{html.escape(p.owner)}"'
        if p.connect:
            a += f' data-connect="{html.escape(p.connect[0])} {html.escape(p.connect[1])}"'
        return a

    def stroke(self, color: tuple[int, int, int], pattern: str, thickness: float) -> str:
        if pattern == "None":
            return ' stroke="none"'
        s = f' stroke="{_rgb(color)}" stroke-width="{_num(max(thickness, 0.25) * STROKE_PER_MM)}"'
        if pattern in _DASH:
            s += f' stroke-dasharray="{_DASH[pattern]}"'
        return s

    def fill(self, style: Style) -> str:
        fp, c, lc = style.fill_pattern, style.fill_color, style.line_color
        if fp == "None":
            return ' fill="none"'
        if fp == "Solid":
            return f' fill="{_rgb(c)}"'
        light = tuple(int(255 - (255 - v) * 0.35) for v in c)
        key = f"{fp}-{c[0]}-{c[1]}-{c[2]}-{lc[0]}-{lc[1]}-{lc[2]}".lower()
        if key not in self.defs:
            if fp in ("HorizontalCylinder", "VerticalCylinder"):
                x2, y2 = ("0", "1") if fp == "HorizontalCylinder" else ("1", "0")
                self.defs[key] = (f'<linearGradient id="{key}" x1="0" y1="0" x2="{x2}" y2="{y2}">'
                                  f'<stop offset="0" stop-color="{_rgb(c)}"/>'
                                  f'<stop offset="0.5" stop-color="{_rgb(light)}"/>'  # type: ignore[arg-type]
                                  f'<stop offset="1" stop-color="{_rgb(c)}"/></linearGradient>')
            elif fp == "Sphere":
                self.defs[key] = (f'<radialGradient id="{key}" cx="0.4" cy="0.4" r="0.6">'
                                  f'<stop offset="0" stop-color="{_rgb(light)}"/>'  # type: ignore[arg-type]
                                  f'<stop offset="1" stop-color="{_rgb(c)}"/></radialGradient>')
            else:  # hatches
                lines = {"Horizontal": "M0,2 H4", "Vertical": "M2,0 V4", "Cross": "M0,2 H4 M2,0 V4",
                         "Forward": "M0,4 L4,0", "Backward": "M0,0 L4,4", "CrossDiag": "M0,4 L4,0 M0,0 L4,4"}
                self.defs[key] = (f'<pattern id="{key}" width="4" height="4" patternUnits="userSpaceOnUse">'
                                  f'<rect width="4" height="4" fill="white"/>'
                                  f'<path d="{lines.get(fp, "")}" stroke="{_rgb(c)}" stroke-width="0.5"/></pattern>')
        return f' fill="url(#{key})"'

    # --- primitives ----------------------------------------------------------------------------
    def add(self, p: Placed) -> None:
        m = _FLIP @ p.transform
        it = p.item
        if isinstance(it, Rectangle):
            self.rectangle(p, m, it)
        elif isinstance(it, Ellipse):
            self.ellipse(p, m, it)
        elif isinstance(it, Line):
            self.line(p, m, it)
        elif isinstance(it, Polygon):
            pts = [m(q) for q in it.points]
            self.seen(pts)
            shape = self.smooth(pts, closed=True) if it.smooth else None
            st = it.style
            paint = self.fill(st) + self.stroke(st.line_color, st.pattern, st.thickness)
            if shape:
                self.body.append(f'<path d="{shape}"{paint}{self.attrs(p)}/>')
            else:
                self.body.append(f'<polygon points="{_pts(pts)}"{paint}{self.attrs(p)}/>')
        elif isinstance(it, Text):
            self.text(p, m, it)
        elif isinstance(it, Bitmap):
            self.bitmap(p, m, it)

    def rectangle(self, p: Placed, m: Affine, it: Rectangle) -> None:
        (x1, y1), (x2, y2) = it.extent
        corners = [m((x1, y1)), m((x2, y1)), m((x2, y2)), m((x1, y2))]
        self.seen(corners)
        st = it.style
        paint = self.fill(st) + self.stroke(st.line_color, st.pattern, st.thickness)
        if m.axis_aligned:
            xs, ys = [c[0] for c in corners], [c[1] for c in corners]
            hs, vs = (abs(m.a), abs(m.d)) if abs(m.b) < 1e-12 else (abs(m.c), abs(m.b))
            r = ""
            if it.radius > 0:
                r = f' rx="{_num(it.radius * hs)}" ry="{_num(it.radius * vs)}"'
            self.body.append(f'<rect x="{_num(min(xs))}" y="{_num(min(ys))}" width="{_num(max(xs) - min(xs))}" '
                             f'height="{_num(max(ys) - min(ys))}"{r}{paint}{self.attrs(p)}/>')
        else:
            outline = corners if it.radius <= 0 else [m(q) for q in self.rounded(it)]
            self.body.append(f'<polygon points="{_pts(outline)}"{paint}{self.attrs(p)}/>')

    @staticmethod
    def rounded(it: Rectangle) -> list[Point]:
        """The outline of a rounded rectangle, its corner arcs sampled, in item coordinates."""
        (x1, y1), (x2, y2) = it.extent
        xa, xb, ya, yb = min(x1, x2), max(x1, x2), min(y1, y2), max(y1, y2)
        r = min(it.radius, (xb - xa) / 2, (yb - ya) / 2)
        out = []
        for cx, cy, a0 in ((xb - r, yb - r, 0), (xa + r, yb - r, 90), (xa + r, ya + r, 180), (xb - r, ya + r, 270)):
            for k in range(7):
                a = math.radians(a0 + 15 * k)
                out.append((cx + r * math.cos(a), cy + r * math.sin(a)))
        return out

    def ellipse(self, p: Placed, m: Affine, it: Ellipse) -> None:
        (x1, y1), (x2, y2) = it.extent
        cx, cy, rx, ry = (x1 + x2) / 2, (y1 + y2) / 2, abs(x2 - x1) / 2, abs(y2 - y1) / 2
        st = it.style
        paint = self.fill(st) + self.stroke(st.line_color, st.pattern, st.thickness)
        full = (it.end_angle - it.start_angle) % 360 == 0 and it.end_angle != it.start_angle
        if full and m.axis_aligned:
            c = m((cx, cy))
            hs, vs = (abs(m.a), abs(m.d)) if abs(m.b) < 1e-12 else (abs(m.c), abs(m.b))
            rxs, rys = (rx * hs, ry * vs) if abs(m.b) < 1e-12 else (ry * hs, rx * vs)
            self.seen([(c[0] - rxs, c[1] - rys), (c[0] + rxs, c[1] + rys)])
            self.body.append(f'<ellipse cx="{_num(c[0])}" cy="{_num(c[1])}" rx="{_num(rxs)}" ry="{_num(rys)}"'
                             f'{paint}{self.attrs(p)}/>')
            return
        a0, a1 = math.radians(it.start_angle), math.radians(it.end_angle)
        n = max(8, int(abs(a1 - a0) / (2 * math.pi) * 72))
        pts = [m((cx + rx * math.cos(a0 + (a1 - a0) * k / n), cy + ry * math.sin(a0 + (a1 - a0) * k / n)))
               for k in range(n + 1)]
        if not full and it.closure == "Radial":
            pts.append(m((cx, cy)))
        self.seen(pts)
        close = " Z" if full or it.closure in ("Chord", "Radial") else ""
        fill = paint if close else ' fill="none"' + self.stroke(st.line_color, st.pattern, st.thickness)
        self.body.append(f'<path d="M{_pts(pts[:1])} L{_pts(pts[1:])}{close}"{fill}{self.attrs(p)}/>')

    @staticmethod
    def smooth(pts: list[Point], closed: bool) -> str:
        """Smooth.Bezier: quadratic pieces through the midpoints, the points as control points."""
        if len(pts) < 3:
            return ""
        mid = [((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a, b in zip(pts, pts[1:], strict=False)]
        d = f"M{_pts([pts[0]])} L{_pts([mid[0]])}"
        for ctrl, end in zip(pts[1:-1], mid[1:], strict=False):
            d += f" Q{_pts([ctrl])} {_pts([end])}"
        d += f" L{_pts([pts[-1]])}"
        return d + (" Z" if closed else "")

    def line(self, p: Placed, m: Affine, it: Line) -> None:
        pts = [m(q) for q in it.points]
        if len(pts) < 2:
            return
        self.seen(pts)
        stroke = self.stroke(it.color, it.pattern, it.thickness)
        if it.smooth and len(pts) > 2:
            self.body.append(f'<path d="{self.smooth(pts, closed=False)}" fill="none"{stroke}{self.attrs(p)}/>')
        else:
            self.body.append(f'<polyline points="{_pts(pts)}" fill="none"{stroke}{self.attrs(p)}/>')
        size = it.arrow_size * STROKE_PER_MM
        for kind, tip, back in ((it.arrow[0], pts[0], pts[1]), (it.arrow[1], pts[-1], pts[-2])):
            if kind == "None":
                continue
            dx, dy = tip[0] - back[0], tip[1] - back[1]
            length = math.hypot(dx, dy) or 1.0
            ux, uy = dx / length, dy / length
            base = (tip[0] - ux * size * 1.5, tip[1] - uy * size * 1.5)
            left = (base[0] - uy * size / 2, base[1] + ux * size / 2)
            right = (base[0] + uy * size / 2, base[1] - ux * size / 2)
            tri = [tip, left, right] if kind != "Half" else [tip, left, base]
            fill = _rgb(it.color) if kind in ("Filled", "Half") else "white"
            self.body.append(f'<polygon points="{_pts(tri)}" fill="{fill}" stroke="{_rgb(it.color)}" '
                             f'stroke-width="{_num(STROKE_PER_MM * 0.25)}"{self.attrs(p)}/>')

    def text(self, p: Placed, m: Affine, it: Text) -> None:
        s = p.text if p.text is not None else it.text
        if not s.strip():
            return
        (x1, y1), (x2, y2) = it.extent
        xm, ym = (x1 + x2) / 2, (y1 + y2) / 2
        left, right = m((min(x1, x2), ym)), m((max(x1, x2), ym))
        bottom, top = m((xm, min(y1, y2))), m((xm, max(y1, y2)))
        width = math.dist(left, right)
        height = math.dist(bottom, top)
        self.seen([m((x1, y1)), m((x2, y2))])
        angle = math.degrees(math.atan2(right[1] - left[1], right[0] - left[0]))
        if angle > 90.0 + 1e-9 or angle <= -90.0 - 1e-9:  # keep it readable: turn it the right way up
            angle -= 180.0 if angle > 0 else -180.0
            left, right = right, left
        lines = s.split("\n")
        fit = height / len(lines) * 0.8
        if width > 1e-9:  # a zero-width extent (a label anchored at a point) is sized by its height
            fit = min(fit, width / (0.6 * max(len(line) for line in lines)))
        size = fit if it.font_size <= 0 else min(it.font_size * 0.7, height)
        anchor, at = {"Left": ("start", left), "Right": ("end", right)}.get(it.align, ("middle", m((xm, ym))))
        if it.align in ("Left", "Right"):
            at = (at[0] + (m((xm, ym))[0] - (left[0] + right[0]) / 2),
                  at[1] + (m((xm, ym))[1] - (left[1] + right[1]) / 2))
        style = (' font-weight="bold"' if it.bold else "") + (' font-style="italic"' if it.italic else "")
        rot = f' transform="rotate({_num(angle)} {_num(at[0])} {_num(at[1])})"' if abs(angle) > 1e-9 else ""
        spans = "".join(f'<tspan x="{_num(at[0])}" dy="{_num(size if k else -(len(lines) - 1) * size / 2)}">'
                        f"{html.escape(line)}</tspan>" for k, line in enumerate(lines))
        content = html.escape(s) if len(lines) == 1 else spans
        self.body.append(f'<text x="{_num(at[0])}" y="{_num(at[1])}" font-size="{_num(size)}" '
                         f'font-family="Arial, Helvetica, sans-serif" text-anchor="{anchor}" '
                         f'dominant-baseline="central" fill="{_rgb(it.color)}"{style}{rot}{self.attrs(p)}>'
                         f"{content}</text>")

    def bitmap(self, p: Placed, m: Affine, it: Bitmap) -> None:
        (x1, y1), (x2, y2) = it.extent
        corners = [m((x1, y1)), m((x2, y2))]
        self.seen(corners)
        href = ""
        if it.image_source:
            href = "data:image/png;base64," + it.image_source.strip()
        elif it.file_name:
            path = self.resolve(it.file_name)
            if path is not None and path.is_file():
                kind = "svg+xml" if path.suffix == ".svg" else path.suffix.lstrip(".").replace("jpg", "jpeg")
                href = f"data:image/{kind};base64," + base64.b64encode(path.read_bytes()).decode()
        xs, ys = [c[0] for c in corners], [c[1] for c in corners]
        x, y, w, h = min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys)
        if not href:
            self.body.append(f'<rect x="{_num(x)}" y="{_num(y)}" width="{_num(w)}" height="{_num(h)}" fill="none" '
                             f'stroke="rgb(160,160,160)" stroke-dasharray="4,2"{self.attrs(p)}/>')
            return
        self.body.append(f'<image x="{_num(x)}" y="{_num(y)}" width="{_num(w)}" height="{_num(h)}" '
                         f'preserveAspectRatio="none" href="{href}"{self.attrs(p)}/>')

    def resolve(self, uri: str) -> Path | None:
        """A ``modelica://Package/path`` or relative file name, as a file of the library."""
        if self.root is None:
            return None
        if uri.startswith("modelica://"):
            rest = uri[len("modelica://"):]
            top, _, rel = rest.partition("/")
            parts = top.split(".")
            if parts[0] != self.root.name:
                return None
            return self.root.joinpath(*parts[1:], rel)
        return self.root / uri

    # --- document ----------------------------------------------------------------------------
    def document(self) -> str:
        for p in self.scene.items:
            self.add(p)
        (x1, y1), (x2, y2) = self.scene.extent
        frame = [_FLIP((x1, y1)), _FLIP((x2, y2))]
        # The picture is cropped to what is drawn (the sheet's extent when nothing is).
        xs, ys = (self.xs, self.ys) if self.xs else ([f[0] for f in frame], [f[1] for f in frame])
        x0, y0 = min(xs) - MARGIN, min(ys) - MARGIN
        w, h = max(xs) - min(xs) + 2 * MARGIN, max(ys) - min(ys) + 2 * MARGIN
        defs = f"<defs>{''.join(self.defs.values())}</defs>" if self.defs else ""
        title = html.escape(f"{self.scene.model} ({self.scene.layer})")
        return (f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{_num(x0)} {_num(y0)} {_num(w)} {_num(h)}" '
                f'width="{_num(w * PIXELS_PER_UNIT)}" height="{_num(h * PIXELS_PER_UNIT)}" '
                f'data-model="{html.escape(self.scene.model)}" data-layer="{self.scene.layer}">\n'
                f"<title>{title}</title>\n{defs}\n" + "\n".join(self.body) + "\n</svg>\n")


def to_svg(scene: Scene, root: Path | None = None) -> str:
    """The SVG text of a scene; *root* is the library folder, for ``Bitmap`` files."""
    return _Writer(scene, root or library.LIBRARY_ROOT).document()


def write(model: str, out: Path, layers: tuple[str, ...] = ("icon", "diagram"), root: Path | None = None) -> list[Path]:
    """Write ``<out>/<model>.<layer>.svg`` for each layer; returns the paths."""
    library.get_class(model, root)
    drawer = Drawer(root)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for which in layers:
        scene = drawer.icon(model) if which == "icon" else drawer.diagram(model)
        path = out / f"{model}.{which}.svg"
        path.write_text(to_svg(scene, drawer.root), encoding="utf-8")
        paths.append(path)
    return paths

