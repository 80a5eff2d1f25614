"""Name lookup across a scanned library: types of components, base classes, inherited elements.

:class:`LibraryIndex` ties the classes of :mod:`harness.modelica.scan` and the
elements of :mod:`harness.modelica.elements` together with the scope-based name
lookup of :class:`harness.modelica.connectors.ConnectorCounter`, so that a modifier
``wheel(tire(data(xNom(FM=2500))))`` can be followed to the component it
changes, and a component's icon to the classes it inherits from.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from harness.modelica.connectors import BUILTIN_TYPES, ConnectorCounter
from harness.modelica.elements import Component, Elements, elements_of
from harness.modelica.scan import ModelicaClass

__all__ = ["LibraryIndex"]


class LibraryIndex:
    """The classes of one library, with lookup of names, bases and components."""

    def __init__(self, classes: Iterable[ModelicaClass]) -> None:
        """Index the scanned classes by full name."""
        self.classes: dict[str, ModelicaClass] = {c.name: c for c in classes}
        self._counter = ConnectorCounter(self.classes)

    def get(self, name: str) -> ModelicaClass | None:
        """The class of that full name, or None."""
        return self.classes.get(name)

    def elements(self, name: str) -> Elements:
        """The elements of the class of that full name."""
        return elements_of(self.classes[name])

    def resolve(self, type_name: str, scope: str) -> str | None:
        """The full name of *type_name* as seen from inside class *scope* (None: not in the library)."""
        if type_name in BUILTIN_TYPES:
            return None
        return self._counter.resolve(type_name, scope)

    def bases(self, name: str) -> list[str]:
        """The resolved direct base classes (``extends`` clauses, or the base of a short definition)."""
        out = []
        for ext in self.elements(name).extends:
            full = self.resolve(ext.type_name, self.classes[name].parent if self.classes[name].short else name)
            if full is not None and full != name:
                out.append(full)
        return out

    def ancestry(self, name: str) -> list[str]:
        """The class and all its base classes, depth first, each once (the class itself first)."""
        seen: list[str] = []

        def visit(n: str) -> None:
            if n in seen or n not in self.classes:
                return
            seen.append(n)
            for b in self.bases(n):
                visit(b)

        visit(name)
        return seen

    def drawing_order(self, name: str) -> list[str]:
        """The class and its bases in the order their graphics are drawn: every base before the
        class that extends it, bases in the order of the extends clauses (post-order)."""
        order: list[str] = []

        def visit(n: str, path: tuple[str, ...]) -> None:
            if n in order or n in path or n not in self.classes:
                return
            for b in self.bases(n):
                visit(b, (*path, n))
            order.append(n)

        visit(name, ())
        return order

    def components(self, name: str) -> Iterator[tuple[str, Component]]:
        """(declaring class, component) for every component of the class, inherited ones included."""
        for owner in self.ancestry(name):
            for comp in self.elements(owner).components:
                yield owner, comp

    def find_component(self, name: str, component: str) -> tuple[str, Component] | None:
        """The declaration of a component of the class (own or inherited), or None."""
        return next(((o, c) for o, c in self.components(name) if c.name == component), None)

    def type_of(self, owner: str, comp: Component) -> str | None:
        """The full name of a component's type, resolved from its declaring class."""
        return self.resolve(comp.type_name, owner)

    def kind(self, name: str | None) -> str:
        """The kind of a class ('model', 'record', ...); '' for None or an unknown class."""
        cls = self.classes.get(name or "")
        return cls.kind if cls is not None else ""

    def is_real_connector(self, name: str | None) -> bool:
        """True for a connector that is a plain (input or output) Real, such as ``RealInput``."""
        cls = self.classes.get(name or "")
        if cls is None or not cls.short or cls.kind != "connector":
            return False
        ext = self.elements(cls.name).extends
        return bool(ext) and ext[0].type_name == "Real"
