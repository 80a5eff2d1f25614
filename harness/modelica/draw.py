"""``python -m harness draw MODEL``: a class's icon and diagram from its graphical annotations.

:class:`Drawer` collects what a tool draws, as :class:`Placed` graphic items in the coordinates
of the drawn layer (y up, as in Modelica):

- the **icon** of a class: the ``Icon`` graphics of the class and of every class it extends
  (bases first), and the icons of its public connectors at their ``iconTransformation``;
- the **diagram** of a class: the ``Diagram`` graphics (bases first), each component's icon
  (with its own connectors) mapped through its ``Placement`` (extent with flipping, rotation,
  origin), the class's own connectors drawn with their ``Diagram`` layer, and the ``Line`` of
  every ``connect``.

``Text`` strings get ``%name`` (the component's name), ``%class`` and ``%par`` / ``%{par}`` (the
parameter's value: the modifier on the component, else the declaration's binding) substituted.
:mod:`harness.modelica.svg` writes the result as SVG.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from harness.modelica import library
from harness.modelica.annotations import AnnotationError, Call, parse_arguments
from harness.modelica.elements import Component, Modifier
from harness.modelica.graphics import (
    DEFAULT_EXTENT,
    Affine,
    Item,
    Layer,
    Point,
    Rectangle,
    Style,
    Text,
    component_transform,
    layer,
    line_of_connect,
    placement,
)
from harness.modelica.index import LibraryIndex

__all__ = ["Drawer", "Placed", "Scene", "draw"]


_SUBSCRIPT = re.compile(r"\[[^\]]*\]")


@dataclass(frozen=True)
class Placed:
    """A graphic item and the map from its layer's coordinates to the drawn layer's."""

    item: Item
    transform: Affine
    owner: str = ""  # dotted path of the component it belongs to ('' for the class itself)
    kind: str = "graphic"  # "graphic", "component", "connector" or "connection"
    text: str | None = None  # the substituted string of a Text item
    connect: tuple[str, str] | None = None


@dataclass
class Scene:
    """Everything drawn for one layer of one class."""

    model: str
    layer: str
    extent: tuple[Point, Point]
    items: list[Placed] = field(default_factory=list)


_FALLBACK = Layer(DEFAULT_EXTENT, True, (
    Rectangle(extent=((-100.0, -100.0), (100.0, 100.0)),
              style=Style(line_color=(160, 160, 160), fill_color=(255, 255, 255), fill_pattern="Solid")),
    Text(extent=((-100.0, -30.0), (100.0, 30.0)), text="%name", color=(160, 160, 160)),
))


class Drawer:
    """Builds the :class:`Scene` of a class's icon or diagram from a library."""

    def __init__(self, root: Path | None = None, index: LibraryIndex | None = None) -> None:
        """Scan the library at *root* (default: OmniWheels), or draw from the *index* of it already made."""
        self.root = Path(root or library.LIBRARY_ROOT)
        self.index = index if index is not None else LibraryIndex(library.find_classes(self.root))
        self._annotations: dict[tuple[str, str], Call | None] = {}

    # --- annotations -----------------------------------------------------------------------
    def _where(self, name: str, offset: int | None = None) -> str:
        el = self.index.elements(name)
        cls = el.cls
        line = el.line(cls.offset if offset is None or offset < 0 else offset)
        return f"{cls.path}:{line}"

    def class_annotation(self, name: str) -> Call | None:
        """The parsed class annotation of class *name*."""
        key = (name, "")
        if key not in self._annotations:
            el = self.index.elements(name)
            text = el.annotation
            self._annotations[key] = parse_arguments(text, self._where(name, el.annotation_offset)) \
                if text is not None else None
        return self._annotations[key]

    def component_annotation(self, owner: str, comp: Component) -> Call | None:
        """The parsed annotation of a component declared in class *owner*."""
        key = (owner, comp.name)
        if key not in self._annotations:
            self._annotations[key] = parse_arguments(comp.annotation, self._where(owner, comp.offset)) \
                if comp.annotation is not None else None
        return self._annotations[key]

    def own_layer(self, name: str, which: str) -> Layer | None:
        """The ``Icon`` or ``Diagram`` layer that class *name* itself declares."""
        ann = self.class_annotation(name)
        try:
            return layer(ann.get(which)) if ann is not None else None
        except AnnotationError as exc:
            raise AnnotationError(f"{self._where(name)}: {which} of {name}: {exc}") from None

    def layers(self, name: str, which: str) -> tuple[tuple[Point, Point], list[Layer]]:
        """(coordinate extent, layers bases first) of a class, inherited graphics included."""
        present = [lay for n in self.index.drawing_order(name) if (lay := self.own_layer(n, which)) is not None]
        extent = present[-1].extent if present else DEFAULT_EXTENT
        return extent, present

    # --- components ------------------------------------------------------------------------
    def connectors(self, name: str) -> list[tuple[str, Component, str]]:
        """(declaring class, component, connector class) of the public connectors of a class."""
        out = []
        for owner, comp in self.index.components(name):
            full = self.index.type_of(owner, comp)
            if self.index.kind(full) == "connector" and not comp.protected:
                out.append((owner, comp, full or ""))
        return out

    def value(self, cls_name: str | None, mods: tuple[Modifier, ...], path: list[str]) -> str | None:
        """The value of parameter *path* (``["data", "R0"]``) of an instance of *cls_name*.

        The instance's modifiers (*mods*) win over the declaration's modifiers and binding, which
        win over the defaults of the component's own class.
        """
        head, rest = path[0], path[1:]
        mod = next((m for m in mods if m.name == head), None)
        if mod is not None:
            if not rest and mod.binding is not None:
                return mod.binding
            if rest:
                hit = self.value(None, mod.args, rest)
                if hit is not None:
                    return hit
        if cls_name is None or cls_name not in self.index.classes:
            return None
        found = self.index.find_component(cls_name, head)
        if found is None:
            return None
        owner, comp = found
        if not rest:
            return comp.binding
        return self.value(self.index.type_of(owner, comp), comp.modifiers, rest)

    def values(self, cls_name: str, comp: Component | None) -> Callable[[str], str | None]:
        """The ``%par`` lookup of an instance of *cls_name* declared as *comp* (None: the class itself)."""
        mods = comp.modifiers if comp is not None else ()
        return lambda key: self.value(cls_name, mods, key.split("."))

    def _substitute(self, text: str, name: str, cls_name: str, env: Callable[[str], str | None]) -> str:
        def value(m: re.Match[str]) -> str:
            key = m.group(1) or m.group(2)
            if key == "name":
                return name
            if key == "class":
                return cls_name.rsplit(".", 1)[-1]
            v = env(key)
            if v is None:
                return key
            try:
                return f"{float(v):.4g}"
            except ValueError:
                return v

        return re.sub(r"%(?:\{([\w.]+)\}|([A-Za-z_][\w.]*))", value, text.replace("%%", "\0")).replace("\0", "%")

    def _items(self, layers: list[Layer], transform: Affine, owner: str, kind: str, name: str, cls_name: str,
               env: Callable[[str], str | None]) -> list[Placed]:
        out = []
        for lay in layers:
            for it in lay.items:
                if not it.visible:
                    continue
                text = self._substitute(it.text, name, cls_name, env) if isinstance(it, Text) else None
                out.append(Placed(it, transform @ it.transform, owner, kind, text))
        return out

    def icon_items(self, cls_name: str | None, transform: Affine, owner: str, comp: Component | None,
                   kind: str = "component") -> list[Placed]:
        """A class's icon (with its connectors' icons) mapped by *transform*."""
        name = owner.rsplit(".", 1)[-1] if owner else (cls_name or "").rsplit(".", 1)[-1]
        if cls_name is None or cls_name not in self.index.classes:
            return self._items([_FALLBACK], transform, owner, kind, name, "", lambda key: None)
        extent, layers = self.layers(cls_name, "Icon")
        if not layers:
            layers = [_FALLBACK]
        out = self._items(layers, transform, owner, kind, name, cls_name, self.values(cls_name, comp))
        if self.index.kind(cls_name) == "connector":
            return out
        for decl, conn, conn_cls in self.connectors(cls_name):
            t = self._placement(decl, conn, icon=True)
            if t is None:
                continue
            c_extent, _ = self.layers(conn_cls, "Icon")
            out += self.icon_items(conn_cls, transform @ component_transform(t, c_extent),
                                   f"{owner}.{conn.name}" if owner else conn.name, conn, "connector")
        return out

    def _placement(self, owner: str, comp: Component, icon: bool):
        ann = self.component_annotation(owner, comp)
        try:
            return placement(ann.get("Placement") if ann is not None else None, icon)
        except AnnotationError as exc:
            raise AnnotationError(f"{self._where(owner, comp.offset)}: Placement of {comp.name}: {exc}") from None

    # --- the two layers ----------------------------------------------------------------------
    def icon(self, name: str) -> Scene:
        """The icon of class *name*, as a tool shows it in a library browser."""
        extent, _ = self.layers(name, "Icon")
        scene = Scene(name, "icon", extent)
        scene.items = self.icon_items(name, Affine(), "", None, "graphic")
        return scene

    def diagram(self, name: str) -> Scene:
        """The diagram of class *name*: its graphics, components and connections."""
        extent, layers = self.layers(name, "Diagram")
        scene = Scene(name, "diagram", extent)
        scene.items = self._items(layers, Affine(), "", "graphic", name.rsplit(".", 1)[-1], name,
                                  self.values(name, None))
        for owner, comp in self.index.components(name):
            t = self._placement(owner, comp, icon=False)
            if t is None:
                continue
            full = self.index.type_of(owner, comp)
            if self.index.kind(full) == "connector":
                c_extent, c_layers = self.layers(full or "", "Diagram")
                if not c_layers:
                    c_extent, c_layers = self.layers(full or "", "Icon")
                scene.items += self._items(c_layers or [_FALLBACK], component_transform(t, c_extent), comp.name,
                                           "connector", comp.name, full or "", self.values(full or "", comp))
                continue
            c_extent, _ = self.layers(full, "Icon") if full in self.index.classes else (DEFAULT_EXTENT, [])
            scene.items += self.icon_items(full, component_transform(t, c_extent), comp.name, comp)
        for owner in self.index.drawing_order(name):
            el = self.index.elements(owner)
            for conn in el.connects:
                ann = parse_arguments(conn.annotation, self._where(owner, conn.offset)) \
                    if conn.annotation is not None else None
                try:
                    ln = line_of_connect(ann)
                except AnnotationError as exc:
                    raise AnnotationError(f"{self._where(owner, conn.offset)}: Line of connect: {exc}") from None
                if ln is not None:
                    # An array of components has one placement: the ends name it without subscripts.
                    ends = (_SUBSCRIPT.sub("", conn.a), _SUBSCRIPT.sub("", conn.b))
                    scene.items.append(Placed(ln, ln.transform, "", "connection", None, ends))
        return scene


def draw(model: str, which: str = "diagram", root: Path | None = None) -> Scene:
    """The scene of one layer ('icon' or 'diagram') of *model*; raises UnknownModelError for a typo."""
    library.get_class(model, root)
    drawer = Drawer(root)
    return drawer.icon(model) if which == "icon" else drawer.diagram(model)
