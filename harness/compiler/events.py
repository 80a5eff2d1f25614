"""The events of a translated model: relations held between events and their crossing functions,
when-conditions, sample() and terminal(), assert messages, reinit and terminate actions.

A part of :class:`harness.compiler.dae.Translator`, which holds the node pool and the flat model
these methods fill.
"""

from __future__ import annotations

import re
from typing import Any

import casadi as ca

from harness.compiler import hybrid
from harness.compiler.expressions import SLOT_CLOSE, SLOT_OPEN
from harness.compiler.flat import SAMPLE_TOLERANCE, Assertion, Branch, Discrete, Reinit, ZeroCrossing
from harness.compiler.values import Value
from harness.compiler.values import depends as _depends
from harness.compiler.values import fold as _fold
from harness.compiler.values import is_num as _is_num
from harness.compiler.values import mx as _mx
from harness.errors import UnsupportedConstructError


def _crossing(x: Value, y: Value, op: str) -> ca.MX:
    """The crossing function g of the relation ``x op y``, oriented so that the relation holds for g > 0
    (g >= 0 for the non-strict ones)."""
    return _mx(_fold(lambda p, q: p - q, x, y) if op in ("greater", "greater_equal")
               else _fold(lambda p, q: q - p, x, y))


class Events:
    """The events part of the Translator (its state lives in the Translator)."""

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
        text = re.sub(f"{SLOT_OPEN}(\\d+){SLOT_CLOSE}", r"{\1}", text)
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
