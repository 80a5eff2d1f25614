"""Count flow and potential variables of connector classes (connector balance).

Modelica 3 requires every (non-expandable) connector to have as many flow
variables as potential variables, where a potential variable is one without
the ``flow``, ``stream``, ``parameter``, ``constant``, ``input`` or ``output``
prefix (Modelica Language Specification, section 4.7). Rumoca does not check
this, so the harness does. Connectors made only of ``input``/``output``
variables (``connector RealInput = input Real``) are causal and exempt; their
:class:`Balance` has ``causal=True``.

The counter works on the masked class texts of :mod:`harness.modelica.scan`: it
resolves type names through the enclosing scopes and ``import`` clauses,
follows ``extends`` and short class definitions, expands records, types and
nested connectors, and multiplies by array dimensions (literals, or
parameters/constants declared in the connector).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from harness.modelica.scan import ModelicaClass, eval_number, split_top, strip_annotations

BUILTIN_TYPES = frozenset({"Real", "Integer", "Boolean", "String"})

_ELEMENT_PREFIXES = (
    "flow|stream|parameter|constant|discrete|input|output|final|replaceable"
    "|inner|outer|redeclare|public|protected|each"
)
_DECL = re.compile(
    rf"^\s*(?P<prefixes>(?:(?:{_ELEMENT_PREFIXES})\s+)*)"
    r"(?P<type>\.?[A-Za-z_]\w*(?:\s*\.\s*[A-Za-z_]\w*)*)\s*(?P<dims>\[[^\]]*\])?\s*(?P<rest>.*)$",
    re.DOTALL,
)
_COMPONENT = re.compile(r"^\s*(?P<name>[A-Za-z_]\w*)\s*(?P<dims>\[[^\]]*\])?(?P<rest>.*)$", re.DOTALL)
_IMPORT = re.compile(
    r"\bimport\s+(?:(?P<alias>[A-Za-z_]\w*)\s*=\s*)?"
    r"(?P<target>[A-Za-z_]\w*(?:\s*\.\s*[A-Za-z_]\w*)*)"
    r"\s*(?P<tail>\.\s*\*|\.\s*\{(?P<names>[^}]*)\})?\s*;"
)
_HEADER = re.compile(
    r"^\s*(?:[A-Za-z_]\w*\s+)*?(?:model|block|class|package|function|record|connector|type)\s+"
    r"(?:extends\s+)?[A-Za-z_]\w*\s*"
)


class Balance(tuple[int, int]):
    """``(flows, potentials)`` of one connector, with ``causal`` telling exemption.

    It compares equal to a plain tuple, so ``balance == (6, 6)`` works.
    """

    flows: int
    potentials: int
    causal: bool

    def __new__(cls, flows: int, potentials: int, causal: bool = False) -> Balance:
        """Create the pair and attach the causal flag."""
        obj = super().__new__(cls, (flows, potentials))
        obj.flows = flows
        obj.potentials = potentials
        obj.causal = causal
        return obj

    @property
    def balanced(self) -> bool:
        """True when exempt (causal) or when flows equal potentials."""
        return self.causal or self.flows == self.potentials

    def __repr__(self) -> str:
        """Show the counts and the causal flag."""
        return f"Balance(flows={self.flows}, potentials={self.potentials}, causal={self.causal})"


@dataclass
class _Count:
    """Running totals while expanding a connector."""

    flows: int = 0
    potentials: int = 0
    causal: int = 0

    def add(self, other: _Count, times: int = 1) -> None:
        """Add *other* multiplied by *times*."""
        self.flows += other.flows * times
        self.potentials += other.potentials * times
        self.causal += other.causal * times


@dataclass
class _Element:
    """A component declaration or an extends clause in a class body."""

    prefixes: frozenset[str]
    type_name: str
    dims: list[str] = field(default_factory=list)
    name: str = ""
    binding: str = ""
    is_extends: bool = False


class ConnectorCounter:
    """Expands connector classes of one set of scanned classes."""

    def __init__(self, classes: Mapping[str, ModelicaClass]) -> None:
        """Index the classes by full name."""
        self.classes = dict(classes)

    # --- name lookup -----------------------------------------------------
    def _imports(self, scope: str) -> list[tuple[str | None, str, str]]:
        """``(alias, target, tail)`` of the import clauses of class *scope*."""
        cls = self.classes.get(scope)
        if cls is None:
            return []
        found = []
        for m in _IMPORT.finditer(cls.body):
            target = re.sub(r"\s+", "", m.group("target"))
            tail = re.sub(r"\s+", "", m.group("tail") or "")
            found.append((m.group("alias"), target, tail))
        return found

    def resolve(self, name: str, scope: str) -> str | None:
        """Full name of the class *name* as seen from inside class *scope*."""
        name = re.sub(r"\s+", "", name)
        if name.startswith("."):
            return name[1:] if name[1:] in self.classes else None
        first, _, rest = name.partition(".")
        suffix = f".{rest}" if rest else ""
        s: str | None = scope
        while s is not None:
            candidate = f"{s}.{first}" if s else first
            if candidate in self.classes:
                full = candidate + suffix
                return full if full in self.classes else None
            for alias, target, tail in self._imports(s):
                if tail == ".*":
                    if f"{target}.{first}" in self.classes:
                        full = f"{target}.{first}{suffix}"
                        return full if full in self.classes else None
                elif tail.startswith(".{"):
                    listed = [x.strip() for x in tail[2:-1].split(",")]
                    if first in listed:
                        full = f"{target}.{first}{suffix}"
                        return full if full in self.classes else None
                elif (alias or target.rsplit(".", 1)[-1]) == first:
                    full = target + suffix
                    return full if full in self.classes else None
            s = s.rpartition(".")[0] if s else None
        return None

    # --- parsing ---------------------------------------------------------
    @staticmethod
    def _clean(text: str) -> str:
        """Drop annotations and (blanked) strings from masked text."""
        text = strip_annotations(text)
        return re.sub(r'"[^"]*"', " ", text)

    def elements(self, cls: ModelicaClass) -> list[_Element]:
        """The component declarations and extends clauses of a long class."""
        body = self._clean(cls.body)
        body = re.sub(rf"\bend\s+{re.escape(cls.short_name)}\s*;\s*$", "", body.rstrip())
        head = _HEADER.match(body)
        if head:
            body = body[head.end() :]
        cut = re.search(r"\b(?:equation|algorithm|initial\s+equation|initial\s+algorithm)\b", body)
        if cut:
            body = body[: cut.start()]
        found = []
        for stmt in split_top(body, ";"):
            stmt = stmt.strip()
            if not stmt or stmt.startswith("import "):
                continue
            stmt = re.sub(r"^(?:public|protected)\b", "", stmt).strip()
            if stmt.startswith("extends"):
                m = re.match(r"extends\s+(\.?[\w.\s]+?)\s*(?:\(|$)", stmt, re.DOTALL)
                if m:
                    found.append(_Element(frozenset(), m.group(1), is_extends=True))
                continue
            found.extend(self._declarations(stmt))
        return found

    @staticmethod
    def _dims(text: str | None) -> list[str]:
        """The dimension expressions of ``[a, b]`` (empty when None)."""
        if not text:
            return []
        return [d.strip() for d in split_top(text.strip()[1:-1], ",")]

    def _declarations(self, stmt: str) -> list[_Element]:
        """Parse ``prefixes Type[dims] a[dims](mods) = binding, b ...``."""
        m = _DECL.match(stmt)
        if m is None:
            return []
        prefixes = frozenset(m.group("prefixes").split())
        type_dims = self._dims(m.group("dims"))
        out = []
        for comp in split_top(m.group("rest"), ","):
            c = _COMPONENT.match(comp)
            if c is None:
                continue
            binding = ""
            parts = split_top(c.group("rest"), "=")
            if len(parts) > 1:
                binding = re.split(r"\bif\b", "=".join(parts[1:]))[0].strip()
            out.append(
                _Element(
                    prefixes,
                    m.group("type"),
                    type_dims + self._dims(c.group("dims")),
                    c.group("name"),
                    binding,
                )
            )
        return out

    def _short_base(self, cls: ModelicaClass) -> _Element | None:
        """The base of a short class definition ``kind X = prefixes Base[dims](mods)``."""
        text = self._clean(cls.body)
        _, eq, rhs = text.partition("=")
        if not eq:
            return None
        rhs = rhs.strip().rstrip(";")
        m = _DECL.match(rhs)
        if m is None:
            return None
        return _Element(frozenset(m.group("prefixes").split()), m.group("type"), self._dims(m.group("dims")))

    # --- counting --------------------------------------------------------
    def count(self, name: str, seen: tuple[str, ...] = ()) -> _Count:
        """Count the variables of class *name* (full name), by kind of prefix."""
        if name in seen:
            raise ValueError(f"recursive class structure through {name}")
        cls = self.classes[name]
        seen = (*seen, name)
        total = _Count()
        if cls.short:
            base = self._short_base(cls)
            if base is None:
                raise ValueError(f"cannot read the short definition of {name}")
            total.add(self._count_element(base, cls.parent, {}, seen))
            return total
        if cls.kind == "type":
            return _Count(potentials=1)
        elements = self.elements(cls)
        env: dict[str, float] = {}
        params = [el for el in elements if el.prefixes & {"parameter", "constant"} and not el.is_extends]
        for _ in range(len(params)):  # bindings may refer to later declarations
            for el in params:
                try:
                    env[el.name] = eval_number(el.binding, env)
                except ValueError:
                    pass
        for el in elements:
            if el.is_extends:
                full = self.resolve(el.type_name, name)
                if full is None:
                    raise ValueError(f"{name}: cannot find base class {el.type_name}")
                total.add(self.count(full, seen))
            elif not el.prefixes & {"parameter", "constant"}:
                total.add(self._count_element(el, name, env, seen))
        return total

    def _count_element(
        self, el: _Element, scope: str, env: Mapping[str, float], seen: tuple[str, ...]
    ) -> _Count:
        """Count one declaration (with its array size) seen from class *scope*."""
        size = 1
        for d in el.dims:
            try:
                size *= int(eval_number(d, dict(env)))
            except ValueError as exc:
                raise ValueError(f"{seen[-1]}: cannot evaluate array dimension [{d}] of {el.name}") from exc
        type_name = re.sub(r"\s+", "", el.type_name)
        if type_name in BUILTIN_TYPES:
            inner = _Count(potentials=1)
        else:
            full = self.resolve(type_name, scope)
            if full is None:
                raise ValueError(f"{seen[-1]}: cannot find type {type_name} of {el.name or 'base'}")
            inner = self.count(full, seen)
        n = inner.flows + inner.potentials + inner.causal
        if "stream" in el.prefixes:
            return _Count()
        if "flow" in el.prefixes:
            return _Count(flows=n * size)
        if el.prefixes & {"input", "output"}:
            return _Count(causal=n * size)
        result = _Count()
        result.add(inner, size)
        return result


def connector_balance(classes: Mapping[str, ModelicaClass]) -> dict[str, Balance]:
    """``{connector name: Balance(flows, potentials, causal)}`` for every connector.

    Expandable connectors and connectors made only of input/output variables
    are marked ``causal=True`` (exempt from the balance rule).
    """
    counter = ConnectorCounter(classes)
    out: dict[str, Balance] = {}
    for name, cls in sorted(classes.items()):
        if cls.kind != "connector":
            continue
        c = counter.count(name)
        causal = "expandable" in cls.prefixes or (c.flows == 0 and c.potentials == 0 and c.causal > 0)
        out[name] = Balance(c.flows, c.potentials, causal)
    return out
