"""The discrete half of a model: Rumoca's discrete equations and when-clauses -> :class:`FlatModel` data.

Rumoca 0.10.2 lowers every discrete-time equation to one of two forms:

* ``discrete_value_owners`` (Integer, Boolean and enumeration variables):
  per target variable a list of branches, each an activation (``always``, an
  equation outside any when-clause, or ``when`` with a trigger condition) and
  the value; the branches of ``when ... elsewhen ...`` come in priority order;
* ``discrete_real_equations`` (``discrete Real`` variables): residuals with
  their activation, one per when-branch.

``edge(b)`` and ``change(v)`` arrive already lowered to ``b and not pre(b)``
and ``v <> pre(v)``, ``initial()`` and ``sample(start, interval)`` as
conditions.  A when-condition ``{c1, c2}`` is an ``any_rise`` of its parts.
Here each becomes a :class:`~harness.compiler.flat.Discrete` with its
:class:`~harness.compiler.flat.Branch` list, and each distinct trigger a
:class:`~harness.compiler.flat.Trigger` over :class:`~harness.compiler.flat.WhenAtom`
(the Boolean conditions whose rise fires it).  The FMU's event update
(:mod:`harness.compiler.update`) evaluates them.
"""

from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

from harness.compiler.flat import Branch, Terminate, Translation, Trigger, WhenAtom
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import mx as _mx


def trigger_of(tr: Translation, c: int) -> int:
    """The :class:`Trigger` index of Rumoca's condition ``c`` used as a when-condition (cached)."""
    cache: dict[int, int] = tr.__dict__.setdefault("_triggers", {})
    if c in cache:
        return cache[c]
    atoms: list[int] = []

    def collect(k: int) -> None:
        node = tr.s["conditions"][k]["node"]
        if isinstance(node, dict) and "any_rise" in node:
            collect(node["any_rise"]["lhs"])
            collect(node["any_rise"]["rhs"])
            return
        uses_before = tr.flat.uses_initial
        tr.flat.uses_initial = False
        value = tr.condition(k, events=True)
        at_initial = tr.flat.uses_initial
        tr.flat.uses_initial = uses_before or at_initial
        where = tr.position((tr.s["conditions"][k].get("provenance") or {}).get("span"))
        if _is_num(value) and not isinstance(value, ca.MX):
            value = ca.MX(1.0 if bool(value) else 0.0)
        atoms.append(len(tr.flat.atoms))
        tr.flat.atoms.append(WhenAtom(_mx(value), where or f"condition {k}", at_initial))

    collect(c)
    where = tr.position((tr.s["conditions"][c].get("provenance") or {}).get("span"))
    cache[c] = len(tr.flat.triggers)
    tr.flat.triggers.append(Trigger(atoms, where or f"condition {c}"))
    return cache[c]


def _activation(tr: Translation, activation: Any) -> int | None:
    """None for an equation outside when-clauses, else the trigger index."""
    if activation == "always":
        return None
    if isinstance(activation, dict) and "when" in activation:
        when = activation["when"]
        if when.get("guard") not in (None, when.get("trigger")):
            raise tr.unsupported("a when-clause whose guard differs from its trigger")
        return trigger_of(tr, when["trigger"])
    raise tr.unsupported(f"discrete equation activation {activation}")


def _elements(value: Any, shape: tuple[int, ...]) -> list[Any]:
    """The elements of ``value`` for a target of ``shape`` (a scalar is broadcast)."""
    if not shape:
        return [value.flat[0] if isinstance(value, np.ndarray) and value.size == 1 else value]
    arr = value if isinstance(value, np.ndarray) else np.full(shape, value, dtype=object)
    if arr.shape != shape:
        arr = np.broadcast_to(arr, shape)
    return [arr[idx] for idx in np.ndindex(shape)]


def _as_discrete(tr: Translation, value: Any, kind: str, where: str) -> ca.MX:
    if isinstance(value, str):
        raise tr.unsupported("a String value in a discrete equation of a non-String variable", where=where)
    if isinstance(value, np.ndarray):
        raise tr.unsupported("an array value assigned to a scalar discrete variable", where=where)
    if kind == "boolean" and isinstance(value, ca.MX):
        return ca.if_else(value, 1.0, 0.0)
    return _mx(value)


def build_owners(tr: Translation) -> None:
    """Integer, Boolean and enumeration equations (``discrete_value_owners``)."""
    for owner in tr.s.get("discrete_value_owners", []):
        where = tr.position((owner.get("provenance") or {}).get("span"))
        tr.current_where = where
        structure = owner.get("structure")
        if structure and structure.get("scalar_view") not in (None, "RowMajorProjection"):
            raise tr.unsupported(f"discrete equation with scalar view {structure.get('scalar_view')}")
        targets = owner["targets"]
        if any(t in tr.string_vars for t in targets):
            continue  # String variables are folded where they are read (string_value)
        for branch in owner["branches"]:
            trigger = _activation(tr, branch["activation"])
            values = branch["values"]
            if len(values) != len(targets):
                raise tr.unsupported(f"a discrete equation with {len(values)} values for {len(targets)} targets")
            for target, item in zip(targets, values, strict=False):
                var = tr.variables[target]
                shape = tr.shape(var)
                value = tr.eval(item["value"], {"__discrete__": True})
                for (_, ename), v in zip(tr.element_names(var["name"], shape), _elements(value, shape), strict=False):
                    d = tr.flat.discrete[ename]
                    d.branches.append(Branch(trigger, _as_discrete(tr, v, d.kind, where), where))
    tr.current_where = ""


def build_discrete_reals(tr: Translation) -> None:
    """``discrete Real`` equations: residuals, each solved for the discrete variable it determines.

    Rumoca keeps the position of each equation's left-hand side, which names
    the variable a when-clause assigns (``y3 = 2*x + y1`` determines y3, not
    y1); where it does not, an equation whose other candidates are all
    determined elsewhere takes the one left.
    """
    pres = {str(d.pre) for d in tr.flat.discrete.values()}
    equations: list[tuple[ca.MX, str, int | None, str]] = []
    for eq in tr.s.get("discrete_real_equations", []):
        span = (eq.get("provenance") or {}).get("span")
        where = tr.position(span)
        tr.current_where = where
        trigger = _activation(tr, eq["activation"])
        residual = tr.eval(eq["residual"], {"__discrete__": True})
        lhs = _span_text(tr, span)
        for r in (residual.flat if isinstance(residual, np.ndarray) else [residual]):
            equations.append((_mx(r), where, trigger, lhs))
    for (r, where, trigger, _), d in zip(equations, _match(tr, equations, pres), strict=False):
        coef = ca.jacobian(r, d.symbol)
        if ca.depends_on(coef, d.symbol) or (not ca.symvar(coef) and float(ca.evalf(coef)) == 0.0):
            raise tr.unsupported(f"a discrete Real equation nonlinear in {d.name}", [d.name], where=where)
        d.branches.append(Branch(trigger, -ca.substitute(r, d.symbol, ca.MX(0.0)) / coef, where))
    tr.current_where = ""


def _span_text(tr: Translation, span: dict[str, Any] | None) -> str:
    if not span or span.get("source") not in tr.sources:
        return ""
    return " ".join(tr.sources[span["source"]][1][span["start"]:span["end"]].split())


def _match(tr: Translation, equations: list[tuple[ca.MX, str, int | None, str]], pres: set[str]) -> list[Any]:
    """The discrete Real variable each equation determines (in the order of ``equations``)."""
    def candidates(r: ca.MX) -> list[Any]:
        return [tr.flat.discrete[str(v)] for v in ca.symvar(r)
                if str(v) in tr.flat.discrete and str(v) not in pres and tr.flat.discrete[str(v)].kind == "real"]

    chosen: list[Any] = [None] * len(equations)
    for k, (r, _, _, lhs) in enumerate(equations):
        named = [d for d in candidates(r) if lhs and (d.name == lhs or d.name.split("[")[0] == lhs)]
        if len(named) == 1:
            chosen[k] = named[0]
    while any(c is None for c in chosen):
        owned = {c.name for c in chosen if c is not None}
        progress = False
        for k, (r, _, _, _) in enumerate(equations):
            if chosen[k] is not None:
                continue
            free = [d for d in candidates(r) if d.name not in owned]
            if len(free) == 1:
                chosen[k] = free[0]
                owned.add(free[0].name)
                progress = True
        if not progress:
            k = chosen.index(None)
            r, where, _, _ = equations[k]
            names = [d.name for d in candidates(r)]
            raise tr.unsupported(f"a discrete Real equation that determines none of {', '.join(names) or 'no'} "
                                 "variable alone", names, where=where)
    return chosen


def build_actions(tr: Translation, action: dict[str, Any], kind: str, body: dict[str, Any]) -> bool:
    """``reinit`` and ``terminate`` of a when-clause; False for an action kind this does not handle."""
    if kind == "terminate":
        message, _ = tr.message(body["message"])
        tr.flat.terminates.append(Terminate(trigger_of(tr, action["trigger"]), message.replace("{{", "{")
                                            .replace("}}", "}")))
        return True
    return False


def string_value(tr: Translation, i: int) -> str:
    """The value of a String variable: constant, given by one equation outside when-clauses."""
    var = tr.variables[i]
    if tr.shape(var):
        raise tr.unsupported(f"String array {var['name']}", [var["name"]], where=tr.declared_at(var))
    for owner in tr.s.get("discrete_value_owners", []):
        if owner["targets"] != [i]:
            continue
        branches = owner["branches"]
        if len(branches) == 1 and branches[0]["activation"] == "always":
            value = tr.eval(branches[0]["values"][0]["value"], {})
            if isinstance(value, str):
                return value
        break
    start = var["attributes"].get("start")
    if start is not None and not any(i in o["targets"] for o in tr.s.get("discrete_value_owners", [])):
        value = tr.eval(start, {})
        if isinstance(value, str):
            return value
    raise tr.unsupported(f"String variable {var['name']} computed during the simulation (only constant Strings "
                         "are exported)", [var["name"]], where=tr.declared_at(var))
