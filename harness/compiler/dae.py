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

Anything it does not know raises :class:`UnsupportedConstructError` naming the
model, the construct and the variables involved: the exporter never produces
a silently different model.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Callable, Mapping
from typing import Any

import casadi as ca
import numpy as np

from harness.compiler import hybrid
from harness.compiler.builtins import Builtins
from harness.compiler.flat import SAMPLE_TOLERANCE, Assertion, Branch, Discrete, FlatModel, Reinit, Scalar, ZeroCrossing
from harness.compiler.values import Value
from harness.compiler.values import depends as _depends
from harness.compiler.values import fold as _fold
from harness.compiler.values import if_else as _if_else
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import logic_and as _and
from harness.compiler.values import logic_not as _not
from harness.compiler.values import map_elements as _map
from harness.compiler.values import mx as _mx
from harness.errors import CompileError, UnsupportedConstructError

SCHEMA_VERSION = 43



_BINARY: dict[str, Callable[[Any, Any], Any]] = {
    "add": lambda a, b: a + b,
    "subtract": lambda a, b: a - b,
    "elementwise_add": lambda a, b: a + b,
    "elementwise_subtract": lambda a, b: a - b,
    "elementwise_multiply": lambda a, b: a * b,
    "elementwise_divide": lambda a, b: a / b,
    "divide": lambda a, b: a / b,
    "power": lambda a, b: a**b,
    "elementwise_power": lambda a, b: a**b,
}

# FMI types of top-level inputs (enumerations as their ordinals)
_INPUT_TYPES = {"real": "Real", "integer": "Integer", "enumeration": "Integer", "boolean": "Boolean"}
_RELATIONS = {"greater", "greater_equal", "less", "less_equal"}
WHILE_LIMIT = 10_000  # iterations of a while-loop in a function that the translation unrolls

# Marks where a run-time String(x) goes in an assert message (control characters
# never appear in Modelica source text).
_SLOT_OPEN, _SLOT_CLOSE = "\x02", "\x03"


def _crossing(x: Value, y: Value, op: str) -> ca.MX:
    """The crossing function g of the relation ``x op y``, oriented so that the relation holds for g > 0
    (g >= 0 for the non-strict ones)."""
    return _mx(_fold(lambda p, q: p - q, x, y) if op in ("greater", "greater_equal")
               else _fold(lambda p, q: q - p, x, y))


def _element(value: Any, idx: tuple, shape: tuple) -> Any:
    """Element ``idx`` of an attribute's value for an array variable of ``shape`` (a scalar is every element's)."""
    if isinstance(value, np.ndarray):
        return value[idx] if value.shape == shape else value.flat[0]
    return value


def _array_of(items: list) -> np.ndarray:
    """The elements of an array constructor or comprehension as one array: stacked where they are
    arrays themselves, else an object array (the elements may be CasADi expressions)."""
    if items and isinstance(items[0], np.ndarray):
        return np.stack(items)
    arr = np.empty(len(items), dtype=object)
    for k, it in enumerate(items):
        arr[k] = it
    return arr


class Translator(Builtins):
    """Evaluates the node pool of one model."""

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

    def build_discrete_variable(self, i: int, var: dict[str, Any]) -> None:
        """Symbols of a discrete variable's elements: the value held between events and pre()."""
        kind = self.scalar_type(var)
        if kind == "string":
            self.string_vars.add(i)
            return
        if kind not in ("real", "integer", "boolean", "enumeration"):
            raise self.unsupported(f"discrete variable {var['name']} of type {kind}", [var["name"]],
                                   where=self.declared_at(var))
        shape = self.shape(var)
        attrs = var["attributes"]
        elems = np.empty(shape, dtype=object) if shape else None
        pres = np.empty(shape, dtype=object) if shape else None
        for idx, ename in self.element_names(var["name"], shape):
            d = Discrete(ename, kind, ca.MX.sym(ename), ca.MX.sym(f"pre({ename})"),
                         description=attrs.get("description"),
                         unit=attrs.get("unit") if isinstance(attrs.get("unit"), str) else None,
                         origin=self.declared_at(var))
            self.flat.discrete[ename] = d
            if elems is not None and pres is not None:
                elems[idx], pres[idx] = d.symbol, d.pre
            else:
                self.var_values[i], self.pre_values[i] = d.symbol, d.pre
        if elems is not None:
            self.var_values[i], self.pre_values[i] = elems, pres

    def _modifier_copies(self) -> dict[int, int]:
        """Parameters whose binding Rumoca copied from an enclosing component's modifier: {copy: original}.

        With ``Mid mid(a=5)`` and ``Inner inA(a=a)`` inside ``Mid``, Rumoca binds
        ``mid.inA.a`` to the literal ``5`` of the modifier instead of to
        ``mid.a``, so that a change of ``mid.a`` in the FMU would not reach
        ``mid.inA.a`` (Rumoca 0.10.2).  Such copies are recognised by their
        binding's source span, which is the modifier's: a parameter is a copy of
        another when both bindings stand at the same place in the source and
        the other parameter belongs to a component that contains it. The
        translator then binds the copy to the original, as the source says.
        """
        provenance = self.s["expressions"].get("provenance", [])
        by_span: dict[tuple[Any, ...], list[int]] = {}
        for i, var in enumerate(self.variables):
            node = var["attributes"].get("binding")
            if var["role"] != "parameter" or node is None or node >= len(provenance):
                continue
            span = (provenance[node] or {}).get("span")
            if span:
                by_span.setdefault((span.get("source"), span.get("start"), span.get("end")), []).append(i)
        copies: dict[int, int] = {}
        for group in by_span.values():
            if len(group) < 2:
                continue
            for q in group:
                name = self.variables[q]["name"]
                # the innermost strictly enclosing component's parameter with the same binding (the fields
                # of one record bound whole, ``inv(geometry=platform.geometry)``, share a span: no copies)
                inner = self._component_of(name)
                owners = [p for p in group if p != q and len(self._component_of(self.variables[p]["name"])) < len(inner)
                          and inner.startswith(self._component_of(self.variables[p]["name"]))]
                if owners:
                    copies[q] = max(owners, key=lambda p: len(self._component_of(self.variables[p]["name"])))
        return copies

    @staticmethod
    def _component_of(name: str) -> str:
        """The component path a variable belongs to, with its trailing dot ('' at the top level)."""
        head, dot, _ = name.rpartition(".")
        return head + dot

    def build_variables(self) -> None:
        # Parameters first (in declaration order, resolving bindings lazily), then the rest.
        self.param_state: dict[int, str] = {}
        for i, var in enumerate(self.variables):
            role = var["role"]
            if role in ("parameter", "constant"):
                continue
            if role in ("discrete_real", "discrete_value"):
                self.build_discrete_variable(i, var)
                continue
            if role not in ("state", "algebraic", "output", "input"):
                raise self.unsupported(f"variable role '{role}' of {var['name']} (clocked variables "
                                       "are not exported)", [var["name"]], where=self.declared_at(var))
            # a top-level input is a symbol the equations read like a parameter, set by the importer
            if self.scalar_type(var) != "real" and not (role == "input" and self.scalar_type(var) in _INPUT_TYPES):
                raise self.unsupported(f"non-Real {role} variable {var['name']}", [var["name"]],
                                       where=self.declared_at(var))
            shape = self.shape(var)
            attrs = var["attributes"]
            elems = np.empty(shape, dtype=object) if shape else None
            for idx, ename in self.element_names(var["name"], shape):
                sym = ca.MX.sym(ename)
                scalar = Scalar(ename, role if role in ("state", "input") else "algebraic", sym,
                                type=_INPUT_TYPES.get(self.scalar_type(var), "Real"),
                                unit=attrs.get("unit") if isinstance(attrs.get("unit"), str) else None,
                                description=attrs.get("description"),
                                is_output=attrs.get("causality") == "output",  # top level only (not role)
                                fixed=bool(attrs.get("fixed")) and all(bool(f) for f in attrs["fixed"]),
                                state_select=str(attrs.get("state_select") or "Default"))
                if role != "state" and scalar.state_select == "Always":
                    raise CompileError(model=self.model, compiler="harness", diagnostics=(
                        f"{ename} is declared stateSelect = StateSelect.always, but nothing differentiates it, so it "
                        f"cannot be a state (Modelica 3.4, section 4.8.7.1; {self.declared_at(var)})"))
                self.flat.scalars[ename] = scalar
                if role == "state":
                    self.flat.derivatives[ename] = ca.MX.sym(f"der({ename})")
                if elems is not None:
                    elems[idx] = sym
                else:
                    self.var_values[i] = sym
            if elems is not None:
                self.var_values[i] = elems
        for i, var in enumerate(self.variables):
            if var["role"] in ("parameter", "constant"):
                self.parameter_value(i)
        self._building_parameters = False
        # Start values may depend on parameters: keep the expression, default numerically.
        for i, var in enumerate(self.variables):
            if var["role"] in ("parameter", "constant") or i in self.string_vars:
                continue
            start_node = var["attributes"].get("start")
            if var["role"] == "input" and var["attributes"].get("binding") is not None:
                start_node = var["attributes"]["binding"]  # a top-level input's binding: its value until set
            if start_node is None:
                continue
            value = self.eval(start_node, {})
            shape = self.shape(var)
            for idx, ename in self.element_names(var["name"], shape):
                self.set_start(self.flat.scalars.get(ename) or self.flat.discrete[ename], _element(value, idx, shape))
        self.nominal_values()
        self.initial_discrete_values()

    def nominal_values(self) -> None:
        """The ``nominal`` attributes of the Real unknowns, as numbers at the parameters' defaults.

        A solver scales a state's absolute tolerance with it (FMI: the relative
        tolerance times the nominal); a non-positive or non-finite value keeps 1.
        """
        for var in self.variables:
            node = var["attributes"].get("nominal")
            if node is None or var["role"] in ("parameter", "constant"):
                continue
            value = self.eval(node, {})
            shape = self.shape(var)
            for idx, ename in self.element_names(var["name"], shape):
                scalar = self.flat.scalars.get(ename)
                if scalar is None:
                    continue
                v = abs(self.at_defaults(_element(value, idx, shape)))
                if v > 0 and math.isfinite(v):
                    scalar.nominal = v

    def initial_discrete_values(self) -> None:
        """``initial equation d = <expr>`` of a discrete variable: its value at the start (expr of parameters)."""
        for entry in self.s.get("initial_discrete_values", []):
            var = self.variables[entry["target"]]
            where = self.position((entry.get("provenance") or {}).get("span")) or self.declared_at(var)
            value = self.eval(entry["value"], {})
            shape = self.shape(var)
            params = {s.name for s in self.flat.of_role("parameter", "dependent")}
            for idx, ename in self.element_names(var["name"], shape):
                v = value[idx] if isinstance(value, np.ndarray) and value.shape == shape else value
                if isinstance(v, ca.MX) and any(str(x) not in params for x in ca.symvar(v)):
                    raise self.unsupported(f"an initial equation for {ename} in terms of the model's variables "
                                           "(only parameters are exported)", [ename], where=where)
                if ename not in self.flat.discrete:
                    raise self.unsupported(f"an initial value for {ename}", [ename], where=where)
                self.set_start(self.flat.discrete[ename], v)
        if self.s.get("initial_parameter_values"):
            raise self.unsupported("parameters computed by initial equations (fixed = false)")

    def set_start(self, scalar: Scalar | Discrete, v: Value) -> None:
        if not _is_num(v):
            scalar.start_expr = _mx(v)
        scalar.start = self.at_defaults(v)

    def at_defaults(self, v: Value) -> float:
        """A value as a number: an expression of the parameters evaluated at their defaults."""
        if _is_num(v):
            return float(v)
        expr = _mx(v)
        params = [s.symbol for s in self.flat.of_role("parameter")]
        values = [s.start for s in self.flat.of_role("parameter")]
        return float(ca.evalf(ca.substitute(expr, ca.vertcat(*params), ca.DM(values)))) if params \
            else float(ca.evalf(expr))

    def parameter_value(self, i: int) -> Value:
        if i in self.var_values:
            return self.var_values[i]
        if self.param_state.get(i) == "busy":
            name = self.variables[i]["name"]
            raise self.unsupported(f"cyclic parameter binding of {name}", [name])
        self.param_state[i] = "busy"
        var = self.variables[i]
        attrs = var["attributes"]
        shape = self.shape(var)
        node = attrs.get("binding")
        if node is None:
            node = attrs.get("start")
        value: Value
        if var["name"] in self.overrides and not shape:
            # A modifier of the model replaces the parameter's binding (Rumoca's recompile
            # applies the structural ones only and keeps the binding of the others).
            override = self.overrides[var["name"]]
            value = float(override) if self.scalar_type(var) == "real" else int(override)
        elif i in self.copied_from and self.shape(self.variables[self.copied_from[i]]) == shape:
            value = self.parameter_value(self.copied_from[i])  # see _modifier_copies
        else:
            value = self.eval(node, {}) if node is not None else 0.0
        real = self.scalar_type(var) == "real"
        # Integer/Boolean parameters and constants fix the structure and are folded
        # to numbers; a Real parameter Rumoca calls non-tunable (final, or bound to
        # an expression) is folded when it is a number and kept as an expression
        # of the tunable parameters otherwise.
        structural = bool(attrs.get("evaluable")) and _is_num(value) or not real or var["role"] == "constant"
        result: Value
        if shape:
            arr = value if isinstance(value, np.ndarray) else np.full(shape, value, dtype=object)
            if arr.shape != shape:
                arr = np.broadcast_to(arr, shape).copy()
            result = np.empty(shape, dtype=object)
            for idx, ename in self.element_names(var["name"], shape):
                result[idx] = self._parameter_scalar(ename, arr[idx], structural, attrs, var["role"] == "constant")
        else:
            result = self._parameter_scalar(var["name"], value, structural, attrs, var["role"] == "constant")
        self.var_values[i] = result
        self.param_state[i] = "done"
        return result

    def numeric_value(self, value: Value, name: str) -> Value:
        """``value``, an expression of parameters, at the parameters' values (unchanged if it is more)."""
        if not isinstance(value, ca.MX):
            return value
        params = self.flat.of_role("parameter", "dependent")
        by_name = {s.name: s for s in params}
        if any(str(v) not in by_name for v in ca.symvar(value)):
            return value
        expr = value
        for _ in range(len(params) + 1):  # dependent parameters: resolve their bindings first
            deps = [v for v in ca.symvar(expr) if by_name[str(v)].role == "dependent"]
            if not deps:
                break
            expr = ca.substitute([expr], deps, [by_name[str(v)].start_expr for v in deps])[0]
        syms = ca.symvar(expr)
        if syms:
            expr = ca.substitute([expr], syms, [ca.MX(by_name[str(v)].start) for v in syms])[0]
        return float(ca.evalf(expr))

    def _parameter_scalar(self, name: str, value: Value, structural: bool, attrs: dict[str, Any],
                          constant: bool = False) -> Value:
        desc = attrs.get("description")
        unit = attrs.get("unit") if isinstance(attrs.get("unit"), str) else None
        if isinstance(value, str):
            return value
        if structural and not _is_num(value) and constant:
            # A constant bound to a parameter (a record constant whose field is a parameter):
            # a constant is fixed at translation, so it takes the parameter's value there.
            value = self.numeric_value(value, name)
        if structural:
            if not _is_num(value):
                raise self.unsupported(f"structural parameter {name} whose value depends on tunable parameters", [name])
            self.flat.scalars[name] = Scalar(name, "constant", None, start=float(value), unit=unit, description=desc)
            return value
        if _is_num(value):
            sym = ca.MX.sym(name)
            self.flat.scalars[name] = Scalar(name, "parameter", sym, start=float(value), unit=unit, description=desc)
            return sym
        # A binding in terms of other parameters: keep it an expression so that a
        # change of the independent parameter propagates, as Modelica requires.
        sym = ca.MX.sym(name)
        dep = Scalar(name, "dependent", sym, unit=unit, description=desc)
        dep.start_expr = _mx(value)
        self.flat.scalars[name] = dep
        return _mx(value)

    # ------------------------------------------------------------ expressions
    def operand_list(self, i: int, count: int) -> list[int]:
        start = self.operand_at[i]
        return self.operands[start:start + count]

    def eval(self, i: int, env: dict[str, Any], no_event: bool = False) -> Value:
        node = self.nodes[i]
        if isinstance(node, str):
            raise self.unsupported(f"expression node '{node}'")
        kind, body = next(iter(node.items()))
        if kind == "literal":
            lk, lv = next(iter(body.items()))
            if lk in ("integer", "real"):
                return float(lv) if lk == "real" else int(lv)
            if lk == "boolean":
                return bool(lv)
            if lk == "string":
                return str(lv)
            if lk == "enumeration":
                return int(lv)  # an enumeration literal is its ordinal (Integer(E.first) = 1)
            raise self.unsupported(f"literal of kind {lk}")
        if kind == "coordinate":
            return self.coordinate(body, env)
        if kind == "binary":
            op = body["operator"]
            a = self.eval(body["lhs"], env, no_event)
            b = self.eval(body["rhs"], env, no_event)
            return self.binary(op, a, b, no_event, env)
        if kind == "unary":
            op = body["operator"]
            a = self.eval(body["operand"], env, no_event)
            if op in ("negate", "minus"):
                return _map(lambda x: -x, a)
            if op == "plus":
                return a
            if op == "not":
                return _map(lambda x: (not x) if _is_num(x) else ca.logic_not(x), a)
            raise self.unsupported(f"unary operator '{op}'")
        if kind == "conditional":
            return self.conditional(self.operand_list(i, body["operand_count"]), env, no_event)
        if kind == "builtin":
            name = body["builtin"]
            ops = self.operand_list(i, body["operand_count"])
            inner_no_event = no_event or name in ("no_event", "smooth")
            args = [self.eval(o, env, inner_no_event) for o in ops]
            return self.builtin(name, args, no_event, env)
        if kind == "call":
            # (a, b) = f(x): the calls of the later outputs name the first one as their owner
            # and carry no operands of their own.
            owner = body.get("owner", i)
            if owner is not None and owner != i and body["operand_count"] == 0:
                source = self.nodes[owner]["call"]
                ops = self.operand_list(owner, source["operand_count"])
            else:
                ops = self.operand_list(i, body["operand_count"])
            args = [self.eval(o, env, no_event) for o in ops]
            if body.get("derivative") is not None:
                raise self.unsupported("call of a function's derivative annotation")
            return self.call(body["function"], body["output"], args, env.get("__guard__", True))
        if kind == "runtime_quotient_owner":
            args = [self.eval(body["lhs"], env, no_event), self.eval(body["rhs"], env, no_event)]
            return self.integer_part(body["builtin"], args, not no_event and not env.get("__in_function__"))
        if kind == "index":
            base = self.eval(body["base"], env, no_event)
            start = self.subscript_at[i]
            subs = self.subscripts[start:start + body["subscript_count"]]
            return self.index(base, subs, env, no_event)
        if kind == "array":
            ops = self.operand_list(i, body["operand_count"])
            items = [self.eval(o, env, no_event) for o in ops]
            return _array_of(items)
        if kind == "range":
            start = self.eval(body["start_expression"], env, no_event)
            stop = self.eval(body["stop_expression"], env, no_event)
            step = 1 if body.get("explicit_step_expression") is None else self.eval(
                body["explicit_step_expression"], env, no_event)
            if not all(_is_num(x) for x in (start, stop, step)):
                raise self.unsupported("range a:b whose bounds depend on variables")
            values = np.arange(start, stop + (0.5 * step), step)
            arr = np.empty(len(values), dtype=object)
            for k, x in enumerate(values):
                arr[k] = int(x) if float(x).is_integer() else float(x)
            return arr
        if kind == "comprehension":
            return self.comprehension(body["domain"], body["body"], env, no_event)
        if kind == "function_value":
            return env["__values__"][body["value"]]
        if kind == "string_conversion":
            value = self.eval(body["value"], env, True)
            if isinstance(value, str):
                return value
            if _is_num(value):
                return self.formatted(value, body, env)
            # String(x) of a run-time value: a placeholder filled in when the assertion fails.
            slots = env.setdefault("__string_args__", [])
            slots.append(_mx(value))
            return f"{_SLOT_OPEN}{len(slots) - 1}{_SLOT_CLOSE}"
        raise self.unsupported(f"expression node kind '{kind}'")

    def conditional(self, ops: list[int], env: dict[str, Any], no_event: bool) -> Value:
        """``if c1 then v1 elseif c2 then v2 else v3``: (c1, v1, c2, v2, ..., else).

        A branch is evaluated only where its condition may hold: a constant
        condition selects one branch (the others, e.g. a call of a function
        that asserts, are never translated); under a condition known only at
        run time, the branch's function assertions are guarded by it.
        """
        conds: list[Value] = []
        values: list[Value] = []
        guard_before = env.get("__guard__", True)
        reached: Value = True  # no earlier condition holds
        for k in range(0, len(ops) - 1, 2):
            cond = self.eval(ops[k], env, no_event)
            if _is_num(cond) and not bool(cond):
                continue
            here = cond if _is_num(reached) and bool(reached) else _and(reached, cond)
            values.append(self.eval(ops[k + 1], {**env, "__guard__": _and(guard_before, here)}, no_event))
            conds.append(cond)
            if _is_num(cond):
                break  # constant true: the later branches are never taken
            reached = _and(reached, _not(cond))
        else:
            if not (_is_num(reached) and not bool(reached)):
                values.append(self.eval(ops[-1], {**env, "__guard__": _and(guard_before, reached)}, no_event))
                conds.append(True)
        result = values[-1]
        for cond, value in zip(reversed(conds[:-1]), reversed(values[:-1]), strict=False):
            result = _if_else(cond, value, result)
        return result

    def comprehension(self, domain: int, body: int, env: dict[str, Any], no_event: bool) -> Value:
        """An array constructor with iterators, ``{e for i in u, j in v}``.

        As the specification defines it, the last iterator is the outermost
        dimension: the example equals ``{{e for i in u} for j in v}``.  The
        binders join those of enclosing for-equations or comprehensions.
        """
        binders = self.s["domains"][domain]["domain"]["binders"]
        for b in binders:
            if not all(isinstance(b.get(k, 1), int) for k in ("lower", "upper", "step")):
                raise self.unsupported(f"array constructor over '{b.get('display_name')}' whose range is not constant")

        def build(level: int, bound: dict[tuple[int, int], int]) -> Value:
            if level < 0:
                inner = dict(env)
                inner["__binders__"] = bound
                return self.eval(body, inner, no_event)
            b = binders[level]
            step = b.get("step", 1)
            items = [build(level - 1, {**bound, (domain, b["id"]): v})
                     for v in range(b["lower"], b["upper"] + (1 if step > 0 else -1), step)]
            return _array_of(items)

        return build(len(binders) - 1, dict(env.get("__binders__", {})))

    def coordinate(self, body: Any, env: dict[str, Any]) -> Value:
        if body == "time":
            return self.flat.time
        ck, cv = next(iter(body.items()))
        if ck in ("state", "algebraic", "output", "input", "discrete_real", "discrete_value"):
            if self._building_parameters:
                raise self.unsupported(f"parameter or start value that depends on the variable "
                                       f"{self.variables[cv]['name']}", [self.variables[cv]["name"]])
            if cv in self.string_vars:
                return self.string_value(cv)
            return self.var_values[cv]
        if ck in ("pre_discrete_real", "pre_discrete_value"):
            if cv in self.string_vars:
                return self.string_value(cv)
            return self.pre_values[cv]
        if ck in ("pre_state", "pre_algebraic", "pre_output", "pre_input"):
            # pre() of a continuous variable, read at an event: its value before the event's updates
            return self.var_values[cv]
        if ck == "condition":
            return self.condition(cv, events=True)
        if ck == "terminal":
            return self.terminal()
        if ck == "delay":
            raise self.unsupported("delay() (a time delay needs the solution's history, which the FMUs do not keep)")
        if ck in ("parameter", "constant"):
            return self.parameter_value(cv)
        if ck == "derivative":
            var = self.variables[cv]
            shape = self.shape(var)
            if not shape:
                return self.flat.derivatives[var["name"]]
            arr = np.empty(shape, dtype=object)
            for idx, ename in self.element_names(var["name"], shape):
                arr[idx] = self.flat.derivatives[ename]
            return arr
        if ck == "binder":
            if "__binders__" not in env:
                raise self.unsupported("a when-equation or assert inside a for-loop")
            return env["__binders__"][(cv["domain"], cv["ordinal"])]
        if ck == "function_parameter":
            return env["__args__"][cv["ordinal"]]
        raise self.unsupported(f"reference of kind '{ck}'")

    def binary(self, op: str, a: Value, b: Value, no_event: bool, env: dict[str, Any]) -> Value:
        if op == "power" and isinstance(a, np.ndarray):
            return self.matrix_power(a, b)
        if op in _BINARY:
            if isinstance(a, str) or isinstance(b, str):
                return f"{a}{b}" if op == "add" else self._bad(op)
            return _map(lambda x, y: _fold(_BINARY[op], x, y), a, b)
        if op == "multiply":
            if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
                return self.matmul(a, b)
            return _map(lambda x, y: _fold(lambda p, q: p * q, x, y), a, b)
        if op in _RELATIONS:
            events = not no_event and not env.get("__in_function__")
            if events:
                _map(lambda x, y: self.add_crossing(x, y, op), a, b)
            compare = {"greater": lambda x, y: x > y, "greater_equal": lambda x, y: x >= y,
                       "less": lambda x, y: x < y, "less_equal": lambda x, y: x <= y}[op]
            discrete = bool(env.get("__discrete__"))

            def relation(x: Value, y: Value) -> Value:
                if _is_num(x) and _is_num(y):
                    return compare(x, y)
                plain = compare(_mx(x), _mx(y))
                if discrete:
                    return self.right_limit(plain, x, y, op)
                return self.frozen(plain, x, y, op) if events else plain

            return _map(relation, a, b)
        if op in ("equal", "not_equal") and (isinstance(a, str) or isinstance(b, str)):
            if not (isinstance(a, str) and isinstance(b, str)):
                raise self.unsupported("a comparison of a String with a value computed at run time")
            return (a == b) if op == "equal" else (a != b)
        if op in ("equal", "not_equal"):
            eq = (lambda x, y: x == y) if op == "equal" else (lambda x, y: x != y)
            return _map(lambda x, y: eq(x, y) if _is_num(x) and _is_num(y) else
                        (ca.eq(_mx(x), _mx(y)) if op == "equal" else ca.ne(_mx(x), _mx(y))), a, b)
        if op in ("and", "or"):
            def logic(x: Value, y: Value) -> Value:
                if _is_num(x) and _is_num(y):
                    return (bool(x) and bool(y)) if op == "and" else (bool(x) or bool(y))
                return ca.logic_and(_mx(x), _mx(y)) if op == "and" else ca.logic_or(_mx(x), _mx(y))
            return _map(logic, a, b)
        return self._bad(op)

    def right_limit(self, plain: ca.MX, x: Value, y: Value, op: str) -> ca.MX:
        """A relation read at an event as the value it takes right after the event.

        The solver may locate a crossing exactly on its root (``time - 0.5``
        at an output point 0.5, ``x - 0.55`` with ``x = time``), where ``x >
        0.55`` still compares false although this is the event at which it
        becomes true; restarted there, the solver sees no further sign change
        and the when-clause never fires.  Where the crossing function ``g`` is
        exactly zero, the direction in which it moves decides: ``rate`` is a
        placeholder for dg/dt, which the event update fills in once the
        derivatives are known (:attr:`FlatModel.rates`).
        """
        g = _crossing(x, y, op)
        known = {str(v) for v in self.flat.known_symbols()}
        if all(str(v) in known for v in ca.symvar(g)):
            return plain  # changes at events only
        rate = ca.MX.sym(f"__rate_{len(self.flat.rates)}")
        self.flat.rates.append((rate, g))
        return ca.if_else(ca.logic_and(g == 0, rate != 0), rate > 0, plain)

    def frozen(self, plain: ca.MX, x: Value, y: Value, op: str) -> ca.MX:
        """A relation of the continuous equations, held between events.

        As in OpenModelica and Dymola, the branch of an if-expression changes
        at events only: between them the relation keeps the value of the last
        event iteration (a Boolean in the discrete memory, computed there as the
        right limit), while its crossing function ``x - y`` tells the solver
        where the next event is.  Read live instead, a step that straddles the
        crossing mixes both branches, and the state the solver interpolates
        back to the event carries the other branch's slope (the kiwi on a slope
        was 3 % of range off at the end of its speed ramp).
        """
        g = _crossing(x, y, op)
        if self.constant_between_events(g):
            return plain
        strict = op in ("greater", "less")
        key = f"{'>' if strict else '>='} {g}"
        held = self.frozen_relations.get(key)
        if held is not None:
            return held
        name = f"__relation_{len(self.frozen_relations)}"
        symbol, pre = ca.MX.sym(name), ca.MX.sym(f"pre({name})")
        where = self.current_where or "a relation"
        self.flat.discrete[name] = Discrete(name, "relation", symbol, pre, 0.0,
                                            branches=[Branch(None, self.right_limit(plain, x, y, op), where)],
                                            description=f"{'>' if strict else '>='} 0 of the crossing at {where}"[:200],
                                            origin=where)
        self.frozen_relations[key] = symbol
        return symbol

    def _bad(self, op: str) -> Value:
        raise self.unsupported(f"binary operator '{op}'")

    def constant_between_events(self, expr: ca.MX) -> bool:
        """Whether ``expr`` reads only parameters and discrete values: a relation of it never switches between
        events."""
        fixed = {str(v) for v in self.flat.known_symbols()}
        return all(str(v) in fixed or (self.flat.scalars.get(str(v)) is not None
                                       and self.flat.scalars[str(v)].role in ("parameter", "dependent"))
                   for v in ca.symvar(expr))

    def add_crossing(self, x: Value, y: Value, origin: str) -> None:
        expr = _fold(lambda p, q: p - q, x, y)
        if not _depends(expr) or self.constant_between_events(_mx(expr)):
            return
        key = str(expr)
        if key in self.crossing_keys:
            return
        self.crossing_keys.add(key)
        self.flat.zero_crossings.append(ZeroCrossing(_mx(expr), origin))

    def index(self, base: Value, subs: list[dict[str, Any]], env: dict[str, Any], no_event: bool) -> Value:
        if not isinstance(base, np.ndarray):
            raise self.unsupported("subscript of a scalar expression")
        key: list[Any] = []
        for sub in subs:
            kind = sub["kind"]
            if isinstance(kind, dict) and "index" in kind:
                v = self.eval(kind["index"], env, no_event)
                if isinstance(v, np.ndarray):
                    key.append([int(x) - 1 for x in v.flat])
                elif not _is_num(v):
                    raise self.unsupported("array subscript that depends on a variable")
                else:
                    key.append(int(v) - 1)
            elif kind in ("colon", "all", ":", "whole") or (isinstance(kind, dict) and "colon" in kind):
                key.append(slice(None))
            elif isinstance(kind, dict) and "slice" in kind:
                v = self.eval(kind["slice"], env, no_event)
                if not isinstance(v, np.ndarray) or not all(_is_num(x) for x in v.flat):
                    raise self.unsupported("array slice that depends on a variable")
                key.append([int(x) - 1 for x in v.flat])
            else:
                raise self.unsupported(f"subscript of kind {kind}")
        out = base[tuple(key)]
        return out.copy() if isinstance(out, np.ndarray) else out

    # -------------------------------------------------------------- functions
    def call(self, fi: int, output: int, args: list[Value], guard: Value = True) -> Value:
        fn = self.functions[fi]
        if fn.get("external"):
            where = self.position((fn.get("declaration") or {}).get("span"))
            raise self.unsupported(f"external function {fn['name']}{' declared at ' + where if where else ''} "
                                   "(the FMUs call no external C code)")
        flat_args: list[Value] = []
        for a in args:
            flat_args.append(a)
        if len(flat_args) != len(fn["parameters"]):
            raise self.unsupported(f"call of {fn['name']} with {len(flat_args)} arguments for "
                                   f"{len(fn['parameters'])} inputs (default arguments are not supported)")
        slots: list[Value] = [0.0] * (len(fn["outputs"]) + len(fn["locals"]))
        env = {"__args__": flat_args, "__values__": slots, "__in_function__": True, "__guard__": guard}
        self.run_statements(fn, fn["statements"], env)
        return slots[output]

    def run_statements(self, fn: dict[str, Any], statements: list[dict[str, Any]], env: dict[str, Any]) -> None:
        for st in statements:
            kind, body = next(iter(st.items()))
            if kind == "assignment":
                env["__values__"][body["target"]] = self.eval(body["rhs"], env, True)
            elif kind == "assignment_group":
                # Rumoca folds if-statements into conditional right-hand sides; the
                # assignments of a group read the values from before the group.
                values = [self.eval(a["rhs"], env, True) for a in body["assignments"]]
                for a, v in zip(body["assignments"], values, strict=False):
                    env["__values__"][a["target"]] = v
            elif kind == "for":
                for binders in self.domain_bindings(body["domain"]):
                    inner = dict(env)
                    inner["__binders__"] = {**env.get("__binders__", {}), **binders}
                    self.run_statements(fn, body["statements"], inner)
            elif kind == "while":
                self.run_while(fn, body, env)
            elif kind == "assertion":
                self.function_assertion(fn, body, env)
            else:
                raise self.unsupported(f"statement '{kind}' in function {fn['name']}")

    def function_assertion(self, fn: dict[str, Any], body: dict[str, Any], env: dict[str, Any]) -> None:
        """assert() in a function: a model assertion, guarded by the conditions under which the call runs."""
        holds = self.eval(body["condition"], env, True)
        violated = _and(env.get("__guard__", True), _not(holds))
        if _is_num(violated) and not bool(violated):
            return
        message, arguments = self.message(body["message"], {**env, "__guard__": violated})
        where = self.position((body.get("provenance") or {}).get("span"))
        message = f"{message} (in function {fn['name']}{', ' + where if where else ''})"
        level = "warning" if body.get("level") == "warning" else "error"
        flag = ca.MX(1.0) if _is_num(violated) else ca.if_else(_mx(violated), 1.0, 0.0)
        self.flat.assertions.append(Assertion(flag, message, arguments, level))

    def run_while(self, fn: dict[str, Any], body: dict[str, Any], env: dict[str, Any]) -> None:
        """A while-loop whose condition the translation can decide (it depends on constants only)."""
        for _ in range(WHILE_LIMIT):
            cond = self.eval(body["condition"], env, True)
            if not _is_num(cond):
                raise self.unsupported(f"while-loop in function {fn['name']} whose condition depends on the "
                                       "model's variables (only loops over constants are unrolled)")
            if not bool(cond):
                return
            self.run_statements(fn, body["statements"], env)
        raise self.unsupported(f"while-loop in function {fn['name']} that runs more than {WHILE_LIMIT} times")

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

    def condition(self, c: int, events: bool = False) -> Value:
        """The Boolean value of Rumoca's condition ``c``.

        ``events``: a condition of the discrete part (a when-clause, a
        discrete equation), evaluated at events: its relations become event
        indicators and are read as right limits (see :meth:`binary`).  Without
        it (an assert's guard), relations are plain comparisons.
        """
        node = self.s["conditions"][c]["node"]
        env: dict[str, Any] = {"__discrete__": True} if events else {}
        if node == "always":
            return True
        if node == "initial":
            self.flat.uses_initial = True
            return self.flat.initial_flag
        if node == "terminal":
            return self.terminal()
        ck, cv = next(iter(node.items()))
        if ck == "relation":
            return self.eval(self.s["relations"][cv]["relation"]["expression"], env, not events)
        if ck == "discrete":
            return self.eval(cv, env, not events)
        if ck == "clock":
            return self.sample_pulse(cv)
        if ck == "not":
            inner = self.condition(cv, events)
            return (not inner) if _is_num(inner) else ca.logic_not(inner)
        if ck in ("and", "or"):
            return self.binary(ck, self.condition(cv["lhs"], events), self.condition(cv["rhs"], events), True, {})
        if ck == "any_rise":
            # as a value (not a when's trigger): true while any of its parts holds
            return self.binary("or", self.condition(cv["lhs"], events), self.condition(cv["rhs"], events), True, {})
        raise self.unsupported(f"event condition of kind '{ck}'")

    def terminal(self) -> bool:
        """terminal(): true only at the end of the simulation.

        Only an assert can act there (when terminal() then assert(...)): its
        guard is read with terminal() true and it becomes an assertion
        checked at the end; anywhere else terminal() is false throughout.
        """
        self.saw_terminal = True
        return self.terminal_value

    def sample_pulse(self, k: int) -> ca.MX:
        """``sample(start, interval)``: true during the event iteration at start + i*interval, else false."""
        kind = self.s["clocks"][k].get("kind", {})
        lattice = (kind.get("periodic") or {}).get("lattice") if isinstance(kind, dict) else None
        if not lattice:
            raise self.unsupported(f"clock of kind {kind} (only sample(start, interval) is exported)")
        interval = lattice["period"]["num"] / lattice["period"]["den"]
        start = lattice["phase"]["num"] / lattice["phase"]["den"]
        if not interval > 0:
            raise self.unsupported(f"sample(start, interval) with interval {interval} (it must be > 0)")
        if (start, interval) not in self.flat.samples:
            self.flat.samples.append((start, interval))
        u = (self.flat.time - start) / interval
        tick = ca.logic_and(ca.fabs(u - ca.floor(u + 0.5)) < SAMPLE_TOLERANCE, u > -SAMPLE_TOLERANCE)
        return ca.logic_and(self.flat.event_flag > 0.5, tick)

    def relation_crossing(self, c: int) -> ca.MX:
        """The expression that becomes negative when condition ``c`` becomes true."""
        node = self.s["conditions"][c]["node"]
        if not (isinstance(node, dict) and "relation" in node):
            raise self.unsupported("when-condition that is not a single relation")
        rel = self.nodes[self.s["relations"][node["relation"]]["relation"]["expression"]]
        body = rel.get("binary", {})
        op = body.get("operator")
        lhs, rhs = self.eval(body["lhs"], {}, True), self.eval(body["rhs"], {}, True)
        if op in ("greater", "greater_equal"):
            return _mx(_fold(lambda p, q: q - p, lhs, rhs))
        if op in ("less", "less_equal"):
            return _mx(_fold(lambda p, q: p - q, lhs, rhs))
        raise self.unsupported(f"when-condition with operator '{op}'")

    def message(self, node: int, outer: dict[str, Any] | None = None) -> tuple[str, list[ca.MX]]:
        env: dict[str, Any] = {k: v for k, v in (outer or {}).items() if k != "__string_args__"}
        v = self.eval(node, env, True)
        text = v if isinstance(v, str) else str(v)
        args = env.get("__string_args__", [])
        # Literal braces of the message are escaped; the slots become {k} for str.format.
        text = text.replace("{", "{{").replace("}", "}}")
        text = re.sub(f"{_SLOT_OPEN}(\\d+){_SLOT_CLOSE}", r"{\1}", text)
        return text, args

    def build_events(self) -> None:
        for action in self.s["event_actions"]:
            kind, body = next(iter(action["kind"].items()))
            if kind in ("assert", "warning"):
                # An assert's guard is its violation; a warning (AssertionLevel.warning)
                # has the guard "always" and carries the condition that must hold.
                self.terminal_value, self.saw_terminal = True, False
                guard = self.condition(action["guard"])
                if kind == "warning":
                    holds = self.eval(body["condition"], {}, True)
                    guard = (not holds) if _is_num(holds) else ca.logic_and(_mx(guard), ca.logic_not(holds))
                at_end = self.saw_terminal
                self.terminal_value = False
                # The message is evaluated only when the assertion fails: functions it calls
                # run (and assert) under that condition.
                msg, args = self.message(body["message"], {"__guard__": guard})
                level = "error" if kind == "assert" else "warning"
                if _is_num(guard):
                    if bool(guard):
                        self.flat.assertions.append(Assertion(ca.MX(1.0), msg, args, level, at_end))
                    continue
                self.flat.assertions.append(Assertion(ca.if_else(guard, 1.0, 0.0), msg, args, level, at_end))
            elif kind == "reinitialize":
                var = self.variables[body["state"]]
                if self.shape(var):
                    raise self.unsupported(f"reinit of the array state {var['name']}", [var["name"]])
                value = _mx(self.eval(body["value"], {"__discrete__": True}, True))
                trigger = hybrid.trigger_of(self, action["trigger"])
                try:
                    crossing: ca.MX | None = self.relation_crossing(action["trigger"])
                except UnsupportedConstructError:
                    crossing = None  # not a single relation: only the compiled route's event update handles it
                self.flat.reinits.append(Reinit(crossing, var["name"], value, trigger))
            elif not hybrid.build_actions(self, action, kind, body):
                raise self.unsupported(f"event action '{kind}'")
        for section in ("model_event_transactions",):
            if self.s.get(section):
                raise self.unsupported(f"{section.replace('_', ' ')}")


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
