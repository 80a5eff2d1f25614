"""Rumoca's DAE JSON -> a small scalar equation IR in CasADi expressions.

Rumoca 0.10.2 (schema 43) stores the flattened model as a pool of expression
nodes; nodes with a variable number of arguments (calls, arrays, conditionals,
index expressions) take their operands and subscripts, in node order, from two
shared lists.  This module evaluates that pool into CasADi ``MX`` expressions,
scalarises arrays (``x[2]`` becomes its own variable), expands for-equations,
inlines the library's functions symbolically (their if-statements are already
folded into conditional expressions by Rumoca), folds structural parameters to
numbers, and collects what the FMU needs besides the equations:

* zero-crossing functions (event indicators) for every relation outside
  ``noEvent``/``smooth`` and every ``min``/``max``/``abs``/``sign`` outside
  them, because the individual-roller wheel's contact hand-overs are such
  relations and a variable-step solver steps over them otherwise;
* ``reinit`` actions of ``when`` equations;
* ``assert`` conditions with their messages.

The :class:`Translator` is made of parts, one module each:
:mod:`~harness.compiler.declarations` (variables, attributes, parameter values),
:mod:`~harness.compiler.expressions` (the node pool, operators, functions),
:mod:`~harness.compiler.events` (relations, when, sample, asserts) and
:mod:`~harness.compiler.builtins` (Modelica's built-in functions); this module
holds its state and the equations.

Anything it does not know raises :class:`UnsupportedConstructError` naming the
model, the construct and the variables involved: the exporter never produces
a silently different model.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from typing import Any

import casadi as ca
import numpy as np

from harness.compiler import hybrid
from harness.compiler.builtins import Builtins
from harness.compiler.declarations import Declarations
from harness.compiler.events import Events
from harness.compiler.expressions import Expressions
from harness.compiler.flat import FlatModel
from harness.compiler.values import Value
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import mx as _mx
from harness.errors import UnsupportedConstructError

SCHEMA_VERSION = 43


class Translator(Declarations, Expressions, Events, Builtins):
    """Evaluates the node pool of one model: its declarations, expressions, equations and events."""

    def __init__(self, dae: dict[str, Any], model: str, overrides: Mapping[str, float] | None = None) -> None:
        self.model = model
        self.overrides = dict(overrides or {})
        version = dae.get("schema_version")
        if version != SCHEMA_VERSION:
            raise UnsupportedConstructError(
                model, f"Rumoca DAE schema version {version} (the exporter reads version {SCHEMA_VERSION}; "
                "pin rumoca==0.10.2)")
        self.s = dae["storage"]
        self.sources = {f[0]: (f[1], f[2]) for f in dae.get("source_map", {}).get("files", [])}
        ex = self.s["expressions"]
        self.nodes: list[dict[str, Any]] = ex["nodes"]
        self.operands: list[int] = ex["operands"]
        self.subscripts: list[dict[str, Any]] = ex["subscripts"]
        self.operand_at: dict[int, int] = {}
        self.subscript_at: dict[int, int] = {}
        o = sidx = 0
        for i, node in enumerate(self.nodes):
            body = next(iter(node.values())) if isinstance(node, dict) else None
            if isinstance(body, dict):
                if "operand_count" in body:
                    self.operand_at[i] = o
                    o += body["operand_count"]
                if "subscript_count" in body:
                    self.subscript_at[i] = sidx
                    sidx += body["subscript_count"]
        self.value_types = self.s["value_types"]
        self.variables = self.s["variables"]
        self.functions = self.s["functions"]
        self.flat = FlatModel(model)
        self.var_values: dict[int, Value] = {}
        self.pre_values: dict[int, Value] = {}  # pre() of the discrete variables
        self.string_vars: set[int] = set()  # String variables: constants, folded where they are bound
        self.crossing_keys: set[str] = set()
        self.frozen_relations: dict[str, ca.MX] = {}  # key of a relation -> its held value (see frozen())
        self.copied_from = self._modifier_copies()
        self._building_parameters = True
        self.current_where = ""  # file:line of the equation being translated, for error messages
        self.terminal_value = False  # what terminal() reads as (see terminal())
        self.saw_terminal = False

    # ----------------------------------------------------------------- errors
    def unsupported(self, construct: str, variables: list[str] | None = None,
                    where: str = "") -> UnsupportedConstructError:
        """The error for a construct the exporter cannot translate; ``where`` is ``file:line`` if known."""
        where = where or self.current_where
        return UnsupportedConstructError(self.model, f"{construct} ({where})" if where else construct,
                                         variables or [])

    # -------------------------------------------------------------- variables
    def shape(self, var: dict[str, Any]) -> tuple[int, ...]:
        vt = self.value_types[var["value_type"]]
        if vt.get("record_name"):
            raise self.unsupported(f"record-typed variable {var['name']} (records are flattened to fields by Rumoca)",
                                   [var["name"]])
        return tuple(int(d) for d in vt["dimensions"])

    def scalar_type(self, var: dict[str, Any]) -> str:
        return self.value_types[var["value_type"]]["scalar"]

    @staticmethod
    def element_names(name: str, shape: tuple[int, ...]) -> list[tuple[tuple[int, ...], str]]:
        if not shape:
            return [((), name)]
        return [(idx, f"{name}[{','.join(str(i + 1) for i in idx)}]") for idx in np.ndindex(shape)]

    def declared_at(self, var: dict[str, Any]) -> str:
        """``file:line`` of a variable's declaration, or '' when Rumoca gives no position."""
        return self.position((var.get("declaration") or {}).get("span"))

    def position(self, span: dict[str, Any] | None) -> str:
        if not span or span.get("source") not in self.sources:
            return ""
        path, text = self.sources[span["source"]]
        return f"{path}:{text.count(chr(10), 0, span['start']) + 1}"

    # -------------------------------------------------------------- equations
    def add_residual(self, value: Value, origin: str) -> None:
        if isinstance(value, np.ndarray):
            for k, v in enumerate(value.flat):
                self.add_residual(v, f"{origin}[{k + 1}]")
            return
        if _is_num(value):
            if abs(float(value)) > 0:
                raise self.unsupported(f"equation {origin} reduces to the contradiction {value} = 0")
            raise self.unsupported(f"equation {origin} reduces to 0 = 0 (a redundant equation)")
        self.flat.equations.append(_mx(value))
        self.flat.equation_origin.append(origin)

    def domain_bindings(self, d: int) -> list[dict[tuple[int, int], int]]:
        entry = self.s["domains"][d]
        binders = entry["domain"]["binders"]
        ranges = []
        for b in binders:
            lo, hi, step = b["lower"], b["upper"], b.get("step", 1)
            if not all(isinstance(v, int) for v in (lo, hi, step)):
                raise self.unsupported(f"for-equation range over '{b.get('display_name')}' that is not constant")
            ranges.append([(d, b["id"], v) for v in range(lo, hi + 1 if step > 0 else hi - 1, step)])
        parents = self.domain_bindings(entry["parent"]) if entry.get("parent") is not None else [{}]
        out = []
        for p in parents:
            for combo in itertools.product(*ranges):
                env = dict(p)
                for dom, bid, v in combo:
                    env[(dom, bid)] = v
                out.append(env)
        return out

    def build_equations(self) -> None:
        for k, op in enumerate(self.s["continuous_equation_operations"]):
            kind, body = next(iter(op.items()))
            self.current_where = self.position((body.get("provenance") or {}).get("span"))
            if kind == "residual":
                self.add_residual(self.eval(body["residual"], {}), self.where(body, f"equation {k + 1}"))
            elif kind == "structured" and body.get("scalar_view") == "RowMajorProjection":
                # A whole-array equation: its domain only counts the elements.
                for node in body["bodies"]:
                    self.add_residual(self.eval(node, {}), self.where(body, f"array equation {k + 1}"))
            elif kind == "structured":
                # BinderSubstitution: a for-equation; BinderPrefixProjection: one whose
                # body is itself an array (u[i, :] = ...), every element an equation.
                view = body.get("scalar_view")
                if not (view in (None, "BinderSubstitution")
                        or (isinstance(view, dict) and "BinderPrefixProjection" in view)):
                    raise self.unsupported(f"structured equation with scalar view '{view}'")
                prefix = view["BinderPrefixProjection"]["binder_count"] if isinstance(view, dict) else None
                order = [b["id"] for b in self.s["domains"][body["domain"]]["domain"]["binders"]]
                for binders in self.domain_bindings(body["domain"]):
                    env = {"__binders__": binders}
                    where = self.where(body, f"for-equation {k + 1} at {list(binders.values())}")
                    for node in body["bodies"]:
                        value = self.eval(node, env)
                        if prefix is not None:
                            # the binders after the first `prefix` index the body's array
                            idx = tuple(binders[(body["domain"], b)] - 1 for b in order[prefix:])
                            value = np.asarray(value, dtype=object)[idx] if idx else value
                        self.add_residual(value, where)
            else:
                raise self.unsupported(f"equation of kind '{kind}'")
        self.current_where = ""
        for event in self.s.get("time_events", []):
            # Relations of time alone; an event indicator time - t_k finds them exactly.
            instant = event.get("instant") if isinstance(event, dict) else None
            if not instant:
                raise self.unsupported(f"time event {event}")
            self.add_crossing(self.flat.time, instant["num"] / instant["den"], "time event")
        hybrid.build_owners(self)
        hybrid.build_discrete_reals(self)
        if any(o.get("sampled") for o in self.s.get("clock_ownerships", [])):
            raise self.unsupported("clocked (synchronous) variables: sample(u, clock), Clock()")
        unsupported = {
            "initialization_equation_operations": "initial equations",
            "delays": "delay()",
            "previous_values": "previous() of a clocked variable",
        }
        for section, construct in unsupported.items():
            if self.s.get(section):
                entry = self.s[section][0]
                span = (entry.get("provenance") or {}).get("span") if isinstance(entry, dict) else None
                if span is None and isinstance(entry, dict):
                    inner = next(iter(entry.values()), None)
                    span = (inner.get("provenance") or {}).get("span") if isinstance(inner, dict) else None
                raise self.unsupported(construct, where=self.position(span))

    def string_value(self, i: int) -> str:
        return hybrid.string_value(self, i)

    def where(self, body: dict[str, Any], fallback: str) -> str:
        """``file:line: source text`` of an equation, from Rumoca's provenance spans."""
        span = (body.get("provenance") or {}).get("span")
        if not span or span.get("source") not in self.sources:
            return fallback
        path, text = self.sources[span["source"]]
        line = text.count("\n", 0, span["start"]) + 1
        snippet = " ".join(text[span["start"]:span["end"]].split())
        if len(snippet) > 80:
            snippet = snippet[:77] + "..."
        return f"{fallback} ({path}:{line}: {snippet})"


def translate(dae: dict[str, Any], model: str, overrides: Mapping[str, float] | None = None) -> FlatModel:
    """Build the scalar IR of ``model`` from Rumoca's ``to_dict("dae")``.

    ``overrides`` (the modifiers of the build, ``{"platform.wheel[1].R0": 0.04}``) replace the
    bindings of the scalar parameters they name.
    """
    tr = Translator(dae, model, overrides)
    tr.build_variables()
    tr.build_equations()
    tr.build_events()
    return tr.flat


__all__ = ["Translator", "translate"]
