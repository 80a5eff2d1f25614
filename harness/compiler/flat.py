"""The flat model: the scalar equations and event data that :mod:`harness.compiler.dae` translates a model into.

Each piece says what one construct of the model became: a scalar variable
(:class:`Scalar`), an event indicator (:class:`ZeroCrossing`), a ``reinit``
(:class:`Reinit`), an ``assert`` (:class:`Assertion`), a discrete-time
variable with its ways of getting a value (:class:`Discrete`,
:class:`Branch`), the when-conditions (:class:`Trigger` over
:class:`WhenAtom`) and ``terminate()`` (:class:`Terminate`).
:class:`FlatModel` holds them all; :mod:`harness.compiler.causalize` sorts its
equations and :mod:`harness.compiler.update` builds its event update.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import casadi as ca

__all__ = ["SAMPLE_TOLERANCE", "Assertion", "Branch", "Discrete", "FlatModel", "Reinit", "Scalar", "Terminate",
           "Translation", "Trigger", "WhenAtom", "ZeroCrossing"]

# A time is an instant of sample(start, interval) when (time - start)/interval is this close to an integer.
SAMPLE_TOLERANCE = 1e-9


@dataclass
class Scalar:
    """One scalar variable of the flattened model."""

    name: str
    role: str  # "state", "algebraic", "input", "parameter", "dependent", "constant"; "alias" once eliminated
    symbol: ca.MX | None
    start: float = 0.0
    start_expr: ca.MX | None = None  # start value that depends on parameters
    fixed: bool = False
    unit: str | None = None
    description: str | None = None
    is_output: bool = False
    state_select: str = "Default"  # Never, Avoid, Default, Prefer, Always (Modelica's StateSelect)
    nominal: float = 1.0  # |nominal| attribute (at the parameters' defaults): scales a state's absolute tolerance
    type: str = "Real"  # of a top-level input: "Real", "Integer" (also enumerations) or "Boolean"


@dataclass
class ZeroCrossing:
    """``expression`` changes sign where the relation ``origin`` switches."""

    expression: ca.MX
    origin: str


@dataclass
class Reinit:
    """``when <condition> then reinit(state, value)``.

    ``condition`` is the crossing form the CasADi route uses (the when fires as
    it becomes negative; None when the condition is no single relation);
    ``trigger`` indexes :attr:`FlatModel.triggers`, which the compiled route's
    event update uses.
    """

    condition: ca.MX | None
    state: str
    value: ca.MX
    trigger: int = -1


@dataclass
class Branch:
    """One way a discrete variable gets its value: at every event iteration, or when a trigger fires."""

    trigger: int | None  # index into FlatModel.triggers; None: an equation outside any when-clause
    value: ca.MX
    origin: str


@dataclass
class Discrete:
    """A discrete-time variable (discrete Real, Integer, Boolean, enumeration).

    ``symbol`` is its value, held between events (the continuous equations
    read it like a parameter); ``pre`` is ``pre(name)``.  ``branches`` are in
    priority order (``when`` before ``elsewhen``); when none is active the
    variable keeps its value.
    """

    name: str
    kind: str  # "real", "integer", "boolean", "enumeration", "relation" (a held relation, see Translator.frozen)
    symbol: ca.MX
    pre: ca.MX
    start: float = 0.0
    start_expr: ca.MX | None = None
    branches: list[Branch] = field(default_factory=list)
    description: str | None = None
    unit: str | None = None
    origin: str = ""


@dataclass
class WhenAtom:
    """A Boolean condition of a when-clause whose rise (false -> true) fires it."""

    expression: ca.MX
    origin: str
    at_initial: bool = False  # holds initial(): may fire at initialisation


@dataclass
class Trigger:
    """A when-clause's condition: fires when any of its atoms rises (a vector condition has several)."""

    atoms: list[int]
    origin: str


@dataclass
class Terminate:
    """``when <trigger> then terminate(message)``: the simulation ends, successfully, there."""

    trigger: int
    message: str


@dataclass
class Assertion:
    """``violated`` > 0.5 when the assertion fails; ``message`` has ``{k}`` for ``arguments[k]``."""

    violated: ca.MX
    message: str
    arguments: list[ca.MX] = field(default_factory=list)
    level: str = "error"  # "warning": reported once, the simulation goes on
    at_end: bool = False  # in 'when terminal()': checked once, when the simulation ends


@dataclass
class FlatModel:
    """The scalarised model: symbols, residual equations and event data."""

    name: str
    scalars: dict[str, Scalar] = field(default_factory=dict)
    derivatives: dict[str, ca.MX] = field(default_factory=dict)  # state name -> der symbol
    equations: list[ca.MX] = field(default_factory=list)
    equation_origin: list[str] = field(default_factory=list)
    zero_crossings: list[ZeroCrossing] = field(default_factory=list)
    reinits: list[Reinit] = field(default_factory=list)
    assertions: list[Assertion] = field(default_factory=list)
    time: ca.MX = field(default_factory=lambda: ca.MX.sym("time"))
    # The discrete half: variables, when-clause triggers and their atoms, terminate(), sample() instants.
    discrete: dict[str, Discrete] = field(default_factory=dict)
    triggers: list[Trigger] = field(default_factory=list)
    atoms: list[WhenAtom] = field(default_factory=list)
    terminates: list[Terminate] = field(default_factory=list)
    samples: list[tuple[float, float]] = field(default_factory=list)  # (start, interval) of sample()
    # initial() (1 during initialisation) and the event-iteration flag (1 while an event is
    # handled: sample() is true only then); both are inputs the FMU sets.
    initial_flag: ca.MX = field(default_factory=lambda: ca.MX.sym("__initial"))
    event_flag: ca.MX = field(default_factory=lambda: ca.MX.sym("__event"))
    uses_initial: bool = False
    # (placeholder, g): dg/dt, filled in by the event update (see Translator.right_limit)
    rates: list[tuple[ca.MX, ca.MX]] = field(default_factory=list)

    def of_role(self, *roles: str) -> list[Scalar]:
        return [s for s in self.scalars.values() if s.role in roles]

    def is_hybrid(self) -> bool:
        """Whether the model has a discrete part beyond reinit on single relations, or top-level inputs
        (the CasADi route's limits)."""
        return bool(self.discrete or self.terminates or self.samples or self.uses_initial or self.of_role("input")
                    or any(r.condition is None for r in self.reinits))

    def known_symbols(self) -> list[ca.MX]:
        """Symbols that the continuous equations read but do not determine: parameters, top-level inputs
        (constant between the importer's settings, which the FMU treats as events) and discrete values."""
        syms = [s.symbol for s in self.of_role("parameter", "input") if s.symbol is not None]
        return syms + [d.symbol for d in self.discrete.values()] + [self.initial_flag, self.event_flag]

    def event_expressions(self) -> list[ca.MX]:
        """Every expression besides the equations, in the order :meth:`set_event_expressions` takes them."""
        out: list[ca.MX] = [z.expression for z in self.zero_crossings]
        for a in self.assertions:
            out += [a.violated, *a.arguments]
        for r in self.reinits:
            out += [r.condition if r.condition is not None else ca.MX(0), r.value]
        for d in self.discrete.values():
            out += [b.value for b in d.branches]
        out += [a.expression for a in self.atoms]
        out += [g for _, g in self.rates]
        return out

    def set_event_expressions(self, values: list[ca.MX]) -> None:
        it = iter(values)
        for z in self.zero_crossings:
            z.expression = next(it)
        for a in self.assertions:
            a.violated = next(it)
            a.arguments = [next(it) for _ in a.arguments]
        for r in self.reinits:
            cond = next(it)
            r.condition = cond if r.condition is not None else None
            r.value = next(it)
        for d in self.discrete.values():
            for b in d.branches:
                b.value = next(it)
        for atom in self.atoms:
            atom.expression = next(it)
        self.rates = [(r, next(it)) for r, _ in self.rates]


class Translation(Protocol):
    """What the translation of the discrete part (:mod:`harness.compiler.hybrid`) reads of the translator
    (:class:`harness.compiler.dae.Translator`): Rumoca's JSON ``s``, the flat model being built, and the
    translator's evaluation of expressions, conditions and messages."""

    s: dict[str, Any]
    flat: FlatModel
    variables: list[dict[str, Any]]
    sources: dict[Any, tuple[str, str]]
    string_vars: set[int]
    current_where: str

    def eval(self, i: int, env: dict[str, Any], no_event: bool = False) -> Any: ...

    def condition(self, c: int, events: bool = False) -> Any: ...

    def message(self, node: int, outer: dict[str, Any] | None = None) -> tuple[str, list[ca.MX]]: ...

    def shape(self, var: dict[str, Any]) -> tuple[int, ...]: ...

    @staticmethod
    def element_names(name: str, shape: tuple[int, ...]) -> list[tuple[tuple[int, ...], str]]: ...

    def declared_at(self, var: dict[str, Any]) -> str: ...

    def position(self, span: dict[str, Any] | None) -> str: ...

    def unsupported(self, construct: str, variables: list[str] | None = None, where: str = "") -> Exception: ...
