"""The expressions of a translated model: Rumoca's node pool evaluated into CasADi values, with
conditionals, comprehensions, subscripts, operators and the statements of the library's functions.

A part of :class:`harness.compiler.dae.Translator`, which holds the node pool and the flat model
these methods fill.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

from harness.compiler.flat import Assertion
from harness.compiler.values import Value
from harness.compiler.values import fold as _fold
from harness.compiler.values import if_else as _if_else
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import logic_and as _and
from harness.compiler.values import logic_not as _not
from harness.compiler.values import map_elements as _map
from harness.compiler.values import mx as _mx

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
WHILE_LIMIT = 10_000  # iterations of a while-loop in a function that the translation unrolls

# Marks where a run-time String(x) goes in an assert message (control characters
# never appear in Modelica source text).
SLOT_OPEN, SLOT_CLOSE = "\x02", "\x03"


def _array_of(items: list) -> np.ndarray:
    """The elements of an array constructor or comprehension as one array: stacked where they are
    arrays themselves, else an object array (the elements may be CasADi expressions)."""
    if items and isinstance(items[0], np.ndarray):
        return np.stack(items)
    arr = np.empty(len(items), dtype=object)
    for k, it in enumerate(items):
        arr[k] = it
    return arr


class Expressions:
    """The expressions part of the Translator (its state lives in the Translator)."""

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
            return f"{SLOT_OPEN}{len(slots) - 1}{SLOT_CLOSE}"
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
