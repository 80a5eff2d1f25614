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
import re
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import casadi as ca
import numpy as np

from harness.errors import UnsupportedConstructError

SCHEMA_VERSION = 43

Value = Any  # float | int | bool | str | ca.MX | np.ndarray (dtype=object) of those


@dataclass
class Scalar:
    """One scalar variable of the flattened model."""

    name: str
    role: str  # "state", "algebraic", "parameter", "dependent", "constant"; "alias" once eliminated
    symbol: ca.MX | None
    start: float = 0.0
    start_expr: ca.MX | None = None  # start value that depends on parameters
    fixed: bool = False
    unit: str | None = None
    description: str | None = None
    is_output: bool = False


@dataclass
class ZeroCrossing:
    """``expression`` changes sign where the relation ``origin`` switches."""

    expression: ca.MX
    origin: str


@dataclass
class Reinit:
    """``when <crossing becomes negative> then reinit(state, value)``."""

    condition: ca.MX  # fires when this expression becomes negative
    state: str
    value: ca.MX


@dataclass
class Assertion:
    """``violated`` > 0.5 when the assertion fails; ``message`` has ``{k}`` for ``arguments[k]``."""

    violated: ca.MX
    message: str
    arguments: list[ca.MX] = field(default_factory=list)
    level: str = "error"  # "warning": reported once, the simulation goes on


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

    def of_role(self, *roles: str) -> list[Scalar]:
        return [s for s in self.scalars.values() if s.role in roles]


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

_RELATIONS = {"greater", "greater_equal", "less", "less_equal"}

_UNARY_MATH: dict[str, Callable[[Any], Any]] = {
    "sin": ca.sin, "cos": ca.cos, "tan": ca.tan, "asin": ca.asin, "acos": ca.acos,
    "atan": ca.atan, "sinh": ca.sinh, "cosh": ca.cosh, "tanh": ca.tanh, "exp": ca.exp,
    "log": ca.log, "log10": ca.log10, "sqrt": ca.sqrt,
}


# Marks where a run-time String(x) goes in an assert message (control characters
# never appear in Modelica source text).
_SLOT_OPEN, _SLOT_CLOSE = "\x02", "\x03"


def _is_num(v: Value) -> bool:
    return isinstance(v, (int, float, bool, np.integer, np.floating, np.bool_))


def _fold(f: Callable[..., Any], *args: Value) -> Value:
    """Apply ``f`` numerically when every argument is a number, else symbolically."""
    if all(_is_num(a) for a in args):
        return f(*[float(a) for a in args])
    return f(*[a if not _is_num(a) else float(a) for a in args])


def _map(f: Callable[..., Any], *args: Value) -> Value:
    """Elementwise application with scalar broadcast over object arrays."""
    if not any(isinstance(a, np.ndarray) for a in args):
        return f(*args)
    shape = np.broadcast_shapes(*[a.shape for a in args if isinstance(a, np.ndarray)])
    spread = [np.broadcast_to(a, shape) if isinstance(a, np.ndarray) else a for a in args]
    out = np.empty(shape, dtype=object)
    for idx in np.ndindex(shape):
        out[idx] = f(*[a[idx] if isinstance(a, np.ndarray) else a for a in spread])
    return out


def _mx(v: Value) -> ca.MX:
    if isinstance(v, ca.MX):
        return v
    if isinstance(v, (bool, np.bool_)):
        return ca.MX(1.0 if v else 0.0)
    return ca.MX(float(v))


def _if_else(c: Value, a: Value, b: Value) -> Value:
    if _is_num(c):
        return a if bool(c) else b
    return _map(lambda x, y: ca.if_else(c, _mx(x), _mx(y)), a, b)


def _depends(v: Value) -> bool:
    return isinstance(v, ca.MX) and not v.is_constant()


class _Translator:
    """Evaluates the node pool of one model."""

    def __init__(self, dae: dict[str, Any], model: str, overrides: Mapping[str, float] | None = None) -> None:
        self.model = model
        self.overrides = dict(overrides or {})
        version = dae.get("schema_version")
        if version != SCHEMA_VERSION:
            raise UnsupportedConstructError(
                model, f"Rumoca DAE schema version {version} (the exporter reads version {SCHEMA_VERSION}; pin rumoca==0.10.2)")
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
        self.crossing_keys: set[str] = set()
        self.copied_from = self._modifier_copies()
        self._building_parameters = True

    # ----------------------------------------------------------------- errors
    def unsupported(self, construct: str, variables: list[str] | None = None) -> UnsupportedConstructError:
        return UnsupportedConstructError(self.model, construct, variables or [])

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
                # the innermost enclosing component's parameter with the same binding
                owners = [p for p in group if p != q and name.startswith(self._component_of(self.variables[p]["name"]))]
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
            if role not in ("state", "algebraic", "output"):
                raise self.unsupported(f"variable role '{role}' of {var['name']} (discrete variables, inputs and "
                                       "clocked variables are not exported)", [var["name"]])
            if self.scalar_type(var) != "real":
                raise self.unsupported(f"non-Real {role} variable {var['name']}", [var["name"]])
            shape = self.shape(var)
            attrs = var["attributes"]
            elems = np.empty(shape, dtype=object) if shape else None
            for idx, ename in self.element_names(var["name"], shape):
                sym = ca.MX.sym(ename)
                scalar = Scalar(ename, "state" if role == "state" else "algebraic", sym,
                                unit=attrs.get("unit") if isinstance(attrs.get("unit"), str) else None,
                                description=attrs.get("description"),
                                is_output=attrs.get("causality") == "output" or role == "output",
                                fixed=bool(attrs.get("fixed")) and all(bool(f) for f in attrs["fixed"]))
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
            if var["role"] in ("parameter", "constant"):
                continue
            start_node = var["attributes"].get("start")
            if start_node is None:
                continue
            value = self.eval(start_node, {})
            shape = self.shape(var)
            for idx, ename in self.element_names(var["name"], shape):
                v = value[idx] if isinstance(value, np.ndarray) and value.shape == shape else (
                    value.flat[0] if isinstance(value, np.ndarray) else value)
                self.set_start(self.flat.scalars[ename], v)

    def set_start(self, scalar: Scalar, v: Value) -> None:
        if _is_num(v):
            scalar.start = float(v)
        else:
            expr = _mx(v)
            scalar.start_expr = expr
            params = [s.symbol for s in self.flat.of_role("parameter")]
            values = [s.start for s in self.flat.of_role("parameter")]
            scalar.start = float(ca.evalf(ca.substitute(expr, ca.vertcat(*params), ca.DM(values)))) if params \
                else float(ca.evalf(expr))

    def parameter_value(self, i: int) -> Value:
        if i in self.var_values:
            return self.var_values[i]
        if self.param_state.get(i) == "busy":
            raise self.unsupported(f"cyclic parameter binding of {self.variables[i]['name']}", [self.variables[i]["name"]])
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
                result[idx] = self._parameter_scalar(ename, arr[idx], structural, attrs)
        else:
            result = self._parameter_scalar(var["name"], value, structural, attrs)
        self.var_values[i] = result
        self.param_state[i] = "done"
        return result

    def _parameter_scalar(self, name: str, value: Value, structural: bool, attrs: dict[str, Any]) -> Value:
        desc = attrs.get("description")
        unit = attrs.get("unit") if isinstance(attrs.get("unit"), str) else None
        if isinstance(value, str):
            return value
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
            ops = self.operand_list(i, body["operand_count"])
            # (cond1, value1, cond2, value2, ..., else)
            result = self.eval(ops[-1], env, no_event)
            for k in range(len(ops) - 3, -1, -2):
                cond = self.eval(ops[k], env, no_event)
                result = _if_else(cond, self.eval(ops[k + 1], env, no_event), result)
            return result
        if kind == "builtin":
            name = body["builtin"]
            ops = self.operand_list(i, body["operand_count"])
            inner_no_event = no_event or name in ("no_event", "smooth")
            args = [self.eval(o, env, inner_no_event) for o in ops]
            return self.builtin(name, args, no_event, env)
        if kind == "call":
            ops = self.operand_list(i, body["operand_count"])
            args = [self.eval(o, env, no_event) for o in ops]
            if body.get("derivative") is not None:
                raise self.unsupported("call of a function's derivative annotation")
            return self.call(body["function"], body["output"], args)
        if kind == "index":
            base = self.eval(body["base"], env, no_event)
            start = self.subscript_at[i]
            subs = self.subscripts[start:start + body["subscript_count"]]
            return self.index(base, subs, env, no_event)
        if kind == "array":
            ops = self.operand_list(i, body["operand_count"])
            items = [self.eval(o, env, no_event) for o in ops]
            if items and isinstance(items[0], np.ndarray):
                return np.stack(items)
            arr = np.empty(len(items), dtype=object)
            for k, it in enumerate(items):
                arr[k] = it
            return arr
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
            if _is_num(value):
                return f"{float(value):g}"
            # String(x) of a run-time value: a placeholder filled in when the assertion fails.
            slots = env.setdefault("__string_args__", [])
            slots.append(_mx(value))
            return f"{_SLOT_OPEN}{len(slots) - 1}{_SLOT_CLOSE}"
        raise self.unsupported(f"expression node kind '{kind}'")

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
            if items and isinstance(items[0], np.ndarray):
                return np.stack(items)
            arr = np.empty(len(items), dtype=object)
            for k, it in enumerate(items):
                arr[k] = it
            return arr

        return build(len(binders) - 1, dict(env.get("__binders__", {})))

    def coordinate(self, body: Any, env: dict[str, Any]) -> Value:
        if body == "time":
            return self.flat.time
        ck, cv = next(iter(body.items()))
        if ck in ("state", "algebraic", "output"):
            if self._building_parameters:
                raise self.unsupported(f"parameter or start value that depends on the variable "
                                       f"{self.variables[cv]['name']}", [self.variables[cv]["name"]])
            return self.var_values[cv]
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
        if op in _BINARY:
            if isinstance(a, str) or isinstance(b, str):
                return f"{a}{b}" if op == "add" else self._bad(op)
            return _map(lambda x, y: _fold(_BINARY[op], x, y), a, b)
        if op == "multiply":
            if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
                return self.matmul(a, b)
            return _map(lambda x, y: _fold(lambda p, q: p * q, x, y), a, b)
        if op in _RELATIONS:
            if not no_event and not env.get("__in_function__"):
                _map(lambda x, y: self.add_crossing(x, y, op), a, b)
            compare = {"greater": lambda x, y: x > y, "greater_equal": lambda x, y: x >= y,
                       "less": lambda x, y: x < y, "less_equal": lambda x, y: x <= y}[op]
            return _map(lambda x, y: compare(x, y) if _is_num(x) and _is_num(y) else compare(_mx(x), _mx(y)), a, b)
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

    def _bad(self, op: str) -> Value:
        raise self.unsupported(f"binary operator '{op}'")

    def matmul(self, a: np.ndarray, b: np.ndarray) -> Value:
        if a.ndim == 1 and b.ndim == 1:
            terms = [_fold(lambda p, q: p * q, x, y) for x, y in zip(a, b)]
            return sum(terms[1:], terms[0]) if terms else 0.0
        out = np.dot(a, b)  # object arrays: uses the elements' * and +
        return out

    def add_crossing(self, x: Value, y: Value, origin: str) -> None:
        expr = _fold(lambda p, q: p - q, x, y)
        if not _depends(expr) or all(self.flat.scalars.get(str(v)) is not None
                                     and self.flat.scalars[str(v)].role in ("parameter", "dependent")
                                     for v in ca.symvar(expr)):
            return  # a relation of parameters only never switches during a run
        key = str(expr)
        if key in self.crossing_keys:
            return
        self.crossing_keys.add(key)
        self.flat.zero_crossings.append(ZeroCrossing(_mx(expr), origin))

    def builtin(self, name: str, args: list[Value], no_event: bool, env: dict[str, Any]) -> Value:
        events = not no_event and not env.get("__in_function__")
        if name in _UNARY_MATH:
            return _map(lambda x: _fold(_UNARY_MATH[name], x), args[0])
        if name == "atan2":
            return _map(lambda y, x: _fold(ca.atan2, y, x), args[0], args[1])
        if name in ("no_event", "no_event_"):
            return args[0]
        if name == "smooth":
            return args[1]
        if name == "abs":
            if events:
                _map(lambda x: self.add_crossing(x, 0.0, "abs"), args[0])
            return _map(lambda x: abs(x) if _is_num(x) else ca.fabs(x), args[0])
        if name == "sign":
            if events:
                _map(lambda x: self.add_crossing(x, 0.0, "sign"), args[0])
            return _map(lambda x: float(np.sign(x)) if _is_num(x) else ca.sign(x), args[0])
        if name in ("min", "max"):
            pick = (ca.fmin if name == "min" else ca.fmax)
            pynum = (min if name == "min" else max)
            if len(args) == 1:
                items = list(np.asarray(args[0], dtype=object).flat)
            else:
                items = args
            result = items[0]
            for it in items[1:]:
                if events:
                    _map(lambda p, q: self.add_crossing(p, q, name), result, it)
                result = _map(lambda p, q: pynum(p, q) if _is_num(p) and _is_num(q) else pick(_mx(p), _mx(q)),
                              result, it)
            return result
        if name == "sum":
            items = list(np.asarray(args[0], dtype=object).flat)
            return sum(items[1:], items[0]) if items else 0.0
        if name == "product":
            items = list(np.asarray(args[0], dtype=object).flat)
            out: Value = 1.0
            for it in items:
                out = _fold(lambda p, q: p * q, out, it)
            return out
        if name == "size":
            arr = np.asarray(args[0], dtype=object)
            return int(arr.shape[int(args[1]) - 1]) if len(args) > 1 else np.array(arr.shape, dtype=object)
        if name == "transpose":
            return np.asarray(args[0], dtype=object).T.copy()
        if name == "cross":
            a, b = args
            return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
                            dtype=object)
        if name in ("zeros", "ones", "fill"):
            if name == "fill":
                value, dims = args[0], args[1:]
            else:
                value, dims = (0.0 if name == "zeros" else 1.0), args
            arr = np.empty(tuple(int(d) for d in dims), dtype=object)
            arr.fill(value)
            return arr
        if name == "identity":
            n = int(args[0])
            return np.array([[1.0 if r == c else 0.0 for c in range(n)] for r in range(n)], dtype=object)
        if name in ("vector", "scalar"):
            arr = np.asarray(args[0], dtype=object)
            return arr.reshape(-1).copy() if name == "vector" else arr.flat[0]
        if name in ("string", "String"):
            # Only assert messages use String(); a symbolic value is shown by name.
            v = args[0]
            return f"{float(v):g}" if _is_num(v) else f"<{v}>"
        if name.startswith("promoted_cat") or name == "cat":
            return self.concatenate(name, args)
        if name == "homotopy":
            return args[0]
        if name == "der":
            raise self.unsupported("der() of an expression (only der of a variable is supported)")
        raise self.unsupported(f"built-in function '{name}'")

    def concatenate(self, name: str, args: list[Value]) -> Value:
        """``cat(k, a, b, ...)`` and the matrix constructor ``[a, b; c, d]``.

        Rumoca spells them ``promoted_cat<k>``: every operand is promoted to
        at least ``k`` dimensions by trailing singleton dimensions (a vector
        becomes a column, a scalar a 1x1 matrix), then they are joined along
        dimension ``k``.
        """
        if name == "cat":
            dim, operands = int(args[0]), args[1:]
        else:
            dim, operands = int(name[len("promoted_cat"):]), args
        arrays = [np.asarray(a, dtype=object) if isinstance(a, np.ndarray) else np.array(a, dtype=object)
                  for a in operands]
        ndim = max([dim] + [a.ndim for a in arrays])
        arrays = [a.reshape(a.shape + (1,) * (ndim - a.ndim)) for a in arrays]
        try:
            return np.concatenate(arrays, axis=dim - 1)
        except ValueError as error:
            raise self.unsupported(f"concatenation along dimension {dim} of arrays of shapes "
                                   f"{[a.shape for a in arrays]} ({error})") from None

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
    def call(self, fi: int, output: int, args: list[Value]) -> Value:
        fn = self.functions[fi]
        if fn.get("external"):
            raise self.unsupported(f"external function {fn['name']}")
        flat_args: list[Value] = []
        for a in args:
            flat_args.append(a)
        if len(flat_args) != len(fn["parameters"]):
            raise self.unsupported(f"call of {fn['name']} with {len(flat_args)} arguments for "
                                   f"{len(fn['parameters'])} inputs (default arguments are not supported)")
        slots: list[Value] = [0.0] * (len(fn["outputs"]) + len(fn["locals"]))
        env = {"__args__": flat_args, "__values__": slots, "__in_function__": True}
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
                for a, v in zip(body["assignments"], values):
                    env["__values__"][a["target"]] = v
            else:
                raise self.unsupported(f"statement '{kind}' in function {fn['name']}")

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
        for event in self.s.get("time_events", []):
            # Relations of time alone; an event indicator time - t_k finds them exactly.
            instant = event.get("instant") if isinstance(event, dict) else None
            if not instant:
                raise self.unsupported(f"time event {event}")
            self.add_crossing(self.flat.time, instant["num"] / instant["den"], "time event")
        for section in ("initialization_equation_operations", "discrete_real_equations", "clocks", "delays",
                        "previous_values", "discrete_value_owners"):
            if self.s.get(section):
                raise self.unsupported(f"{section.replace('_', ' ')} (not exported by the CasADi route)")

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

    def condition(self, c: int) -> Value:
        node = self.s["conditions"][c]["node"]
        if node == "always":
            return True
        ck, cv = next(iter(node.items()))
        if ck == "relation":
            return self.eval(self.s["relations"][cv]["relation"]["expression"], {}, True)
        if ck == "discrete":
            return self.eval(cv, {}, True)
        if ck == "not":
            inner = self.condition(cv)
            return (not inner) if _is_num(inner) else ca.logic_not(inner)
        if ck in ("and", "or"):
            return self.binary(ck, self.condition(cv["lhs"]), self.condition(cv["rhs"]), True, {})
        raise self.unsupported(f"event condition of kind '{ck}'")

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

    def message(self, node: int) -> tuple[str, list[ca.MX]]:
        env: dict[str, Any] = {}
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
                guard = self.condition(action["guard"])
                if kind == "warning":
                    holds = self.eval(body["condition"], {}, True)
                    guard = (not holds) if _is_num(holds) else ca.logic_and(_mx(guard), ca.logic_not(holds))
                msg, args = self.message(body["message"])
                level = "error" if kind == "assert" else "warning"
                if _is_num(guard):
                    if bool(guard):
                        self.flat.assertions.append(Assertion(ca.MX(1.0), msg, args, level))
                    continue
                self.flat.assertions.append(Assertion(ca.if_else(guard, 1.0, 0.0), msg, args, level))
            elif kind == "reinitialize":
                var = self.variables[body["state"]]
                if self.shape(var):
                    raise self.unsupported(f"reinit of the array state {var['name']}", [var["name"]])
                value = _mx(self.eval(body["value"], {}, True))
                self.flat.reinits.append(Reinit(self.relation_crossing(action["trigger"]), var["name"], value))
            else:
                raise self.unsupported(f"event action '{kind}'")
        for section in ("model_event_transactions", "clock_ownerships", "terminals"):
            if self.s.get(section):
                raise self.unsupported(f"{section.replace('_', ' ')}")


def translate(dae: dict[str, Any], model: str, overrides: Mapping[str, float] | None = None) -> FlatModel:
    """Build the scalar IR of ``model`` from Rumoca's ``to_dict("dae")``.

    ``overrides`` (the modifiers of the build, ``{"platform.wheel[1].R0": 0.04}``) replace the
    bindings of the scalar parameters they name.
    """
    tr = _Translator(dae, model, overrides)
    tr.build_variables()
    tr.build_equations()
    tr.build_events()
    return tr.flat


__all__ = ["FlatModel", "Scalar", "ZeroCrossing", "Reinit", "Assertion", "translate"]
