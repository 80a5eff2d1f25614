"""The event update of a compiled FMU: discrete values, when-clauses, reinit, terminate, sample() instants.

The runtime keeps the discrete memory ``d`` in the FMU's value array, right
after the parameters, and hands parameters and ``d`` together to the model's
functions: between events the discrete variables are constants to the
continuous equations, like parameters.  ``d`` holds, in this order:

``__initial``, ``__event``
    flags the runtime sets: ``initial()``, and whether an event is being
    handled (``sample()`` is true only then);
the discrete variables
    Integer, Boolean, enumeration and discrete Real values (Booleans as 0/1);
``__when_<k>``
    the value of each when-condition atom at the last update, whose rise
    (false -> true against this memory) fires the when-clause;
``__terminate``
    the number (1, 2, ...) of the ``terminate()`` that fired, 0 if none.

One pass of :func:`build` computes, from the held values (``pre``), the
states and the time, the new discrete values and states: every discrete
equation in dependency order (a value read before it is computed in the
same pass is a loop, refused), each when-clause branch in priority order,
``reinit`` from the states before the event.  The runtime repeats passes
until ``d`` settles, first with ``__event`` = 1, then once more with 0 so
that ``sample()`` is false again between events (event iteration).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca

from harness.compiler.flat import SAMPLE_TOLERANCE, FlatModel
from harness.errors import UnsupportedConstructError

INITIAL, EVENT = 0, 1


@dataclass
class Memory:
    """One entry of the discrete memory ``d``."""

    name: str
    kind: str  # "flag", "real", "integer", "boolean", "enumeration", "relation", "memory", "terminate"
    symbol: ca.MX
    start: float = 0.0
    start_expr: ca.MX | None = None
    description: str = ""
    unit: str | None = None


@dataclass
class Update:
    """What one pass of the event update computes, in terms of (time, states, parameters, d)."""

    memory: list[Memory]
    d_new: list[ca.MX]
    x_new: list[ca.MX]
    next_time: ca.MX  # the next sample() instant after time (+inf when there is none)
    terminate_messages: list[str] = field(default_factory=list)

    @property
    def symbols(self) -> list[ca.MX]:
        return [m.symbol for m in self.memory]


def memory_of(flat: FlatModel) -> list[Memory]:
    """The layout of ``d`` (see the module docstring)."""
    out = [Memory("__initial", "flag", flat.initial_flag, 0.0, description="initial(): 1 during initialisation"),
           Memory("__event", "flag", flat.event_flag, 0.0, description="1 while an event is handled")]
    for d in flat.discrete.values():
        out.append(Memory(d.name, d.kind, d.symbol, d.start, d.start_expr, d.description or "", d.unit))
    for k, atom in enumerate(flat.atoms):
        # No when-clause fires at initialisation unless its condition holds initial() or a sample()
        # instant: the memory starts true, so that a condition true at the start does not rise.
        fires_at_start = atom.at_initial or ca.depends_on(atom.expression, flat.event_flag)
        out.append(Memory(f"__when_{k}", "memory", ca.MX.sym(f"__when_{k}"), 0.0 if fires_at_start else 1.0,
                          description=f"when-condition at {atom.origin}"[:200]))
    out.append(Memory("__terminate", "terminate", ca.MX.sym("__terminate"), 0.0,
                      description="number of the terminate() that ended the simulation"))
    return out


def build(flat: FlatModel, state_names: list[str], resolve: Callable[[ca.MX], ca.MX],
          derivatives: list[ca.MX]) -> Update:
    """One pass of the event update.

    ``resolve`` turns algebraics into expressions of t, x, p and d;
    ``derivatives`` are the states' derivatives (resolved), for the rates of
    the relations read as right limits.
    """
    memory = memory_of(flat)
    by_name = {m.name: m for m in memory}
    atom_memory = [by_name[f"__when_{k}"].symbol for k in range(len(flat.atoms))]
    discrete = list(flat.discrete.values())
    for d in discrete:
        always = [b for b in d.branches if b.trigger is None]
        if always and len(d.branches) > 1:
            raise UnsupportedConstructError(flat.name, f"{d.name} is given both outside and inside when-clauses "
                                            f"({always[0].origin})", [d.name])
    # Everything the pass reads, resolved in one call, so that the algebraics they share are built once.
    branches = [b for d in discrete for b in d.branches]
    resolved = _with_rates(flat, state_names, resolve, derivatives,
                           [a.expression for a in flat.atoms] + [b.value for b in branches]
                           + [r.value for r in flat.reinits])
    atoms_now = resolved[:len(flat.atoms)]
    branch_values = iter(resolved[len(flat.atoms):len(flat.atoms) + len(branches)])
    reinit_values = resolved[len(flat.atoms) + len(branches):]
    fire = [_fire(t.atoms, atoms_now, atom_memory) for t in flat.triggers]

    values: list[ca.MX] = []
    for d in discrete:
        value: ca.MX = d.pre
        resolved_branches = [next(branch_values) for _ in d.branches]
        for b, v in reversed(list(zip(d.branches, resolved_branches, strict=True))):
            value = v if b.trigger is None else ca.if_else(fire[b.trigger], v, value)
        values.append(value)

    current = [d.symbol for d in discrete]
    relations = [k for k, d in enumerate(discrete) if d.kind == "relation"]
    if relations:
        # A held relation is recomputed from the solution with the held relations (dae.py's frozen()):
        # read in the same pass, it would chain through any loop whose equations hold it.
        held_syms = [discrete[k].symbol for k in relations]
        held_pres = [discrete[k].pre for k in relations]
        new = ca.substitute([values[k] for k in relations], held_syms, held_pres)
        for k, v in zip(relations, new, strict=False):
            values[k] = v
    if current:
        values = _settle_order(flat, discrete, values)
    rest = atoms_now + fire
    terminate_fire = [fire[t.trigger] for t in flat.terminates]
    if current:
        # Everything else reads the discrete variables' new values of this pass.
        n_rest = len(rest)
        out = ca.substitute(rest + reinit_values + terminate_fire, current, values) if (
            rest or reinit_values or terminate_fire) else []
        rest, reinit_values, terminate_fire = list(out[:n_rest]), list(out[n_rest:n_rest + len(reinit_values)]), \
            list(out[n_rest + len(reinit_values):])
    atoms_now, fire = rest[:len(atoms_now)], rest[len(atoms_now):]

    x_new = _reinit(flat, state_names, fire, reinit_values)
    terminate: ca.MX = by_name["__terminate"].symbol
    for k in reversed(range(len(flat.terminates))):
        terminate = ca.if_else(terminate_fire[k], float(k + 1), terminate)
    d_new = [flat.initial_flag, flat.event_flag] + values + [ca.if_else(a, 1.0, 0.0) for a in atoms_now] + [terminate]

    # pre(v) is the value held in d: after the substitutions no current value is left to confuse it with.
    pre_syms = [d.pre for d in discrete]
    if pre_syms:
        renamed = ca.substitute(d_new + x_new, pre_syms, current)
        d_new, x_new = list(renamed[:len(d_new)]), list(renamed[len(d_new):])
    return Update(memory, d_new, x_new, _next_sample(flat), [t.message for t in flat.terminates])


def _with_rates(flat: FlatModel, state_names: list[str], resolve: Callable[[ca.MX], ca.MX],
                derivatives: list[ca.MX], exprs: list[ca.MX]) -> list[ca.MX]:
    """``exprs`` resolved, and the rate placeholders of dae.py's right limits replaced by dg/dt along the
    solution: one directional derivative of all crossing functions g along (1, xdot) in (t, x).

    All rates at once: a jacobian and a substitution per rate copied the states' derivatives into each
    (24 copies in MecanumZigzagRollers), and every later substitution of the pass walked all of them.
    """
    out = _resolve_all(resolve, exprs + [g for _, g in flat.rates])
    if not flat.rates or not exprs:
        return out[:len(exprs)]
    g = ca.vertcat(*[ca.vec(e) for e in out[len(exprs):]])
    symbols = {s.name: s.symbol for s in flat.of_role("state")}
    along = ca.vertcat(flat.time, *[symbols[n] for n in state_names])
    rates = ca.jtimes(g, along, ca.vertcat(ca.MX(1), *derivatives))
    current = [d.symbol for d in flat.discrete.values()]
    if current:
        # the direction of motion as the solver saw it, with the values held before this
        # pass (the new ones may depend on the very relation being read)
        rates = ca.substitute([rates], current, [d.pre for d in flat.discrete.values()])[0]
    return list(ca.substitute(out[:len(exprs)], [p for p, _ in flat.rates], ca.vertsplit(rates)))


def _resolve_all(resolve: Callable[[ca.MX], ca.MX], exprs: list[ca.MX]) -> list[ca.MX]:
    """``[resolve(e) for e in exprs]`` in a single call of ``resolve``."""
    if not exprs:
        return []
    exprs = [e if isinstance(e, ca.MX) else ca.MX(e) for e in exprs]
    offsets = [0]
    for e in exprs:
        offsets.append(offsets[-1] + e.numel())
    parts = ca.vertsplit(resolve(ca.vertcat(*[ca.vec(e) for e in exprs])), offsets)
    return [ca.reshape(part, e.shape) for part, e in zip(parts, exprs, strict=True)]


def _fire(atom_ids: list[int], now: list[ca.MX], before: list[ca.MX]) -> ca.MX:
    """A when-clause fires when any of its atoms rises against the memory."""
    rises = [ca.logic_and(now[a], before[a] < 0.5) for a in atom_ids]
    out = rises[0]
    for r in rises[1:]:
        out = ca.logic_or(out, r)
    return out


def _settle_order(flat: FlatModel, discrete: list, values: list[ca.MX]) -> list[ca.MX]:
    """Substitute the values of discrete variables read in the same pass, as deep as they chain."""
    current = ca.vertcat(*[d.symbol for d in discrete])
    for _ in range(len(discrete) + 1):
        if not ca.depends_on(ca.vertcat(*values), current):
            return values
        values = ca.substitute(values, [d.symbol for d in discrete], values)
    loop = [d.name for d, v in zip(discrete, values, strict=False) if ca.depends_on(v, current)]
    raise UnsupportedConstructError(
        flat.name, "discrete variables whose equations read each other's new values in a loop (break it with "
        f"pre(); {discrete[0].origin})", loop)


def _reinit(flat: FlatModel, state_names: list[str], fire: list[ca.MX], values: list[ca.MX]) -> list[ca.MX]:
    index = {n: k for k, n in enumerate(state_names)}
    x_new: list[ca.MX] = []
    symbols = {s.name: s.symbol for s in flat.of_role("state")}
    for name in state_names:
        x_new.append(symbols[name])
    for r, value in reversed(list(zip(flat.reinits, values, strict=False))):
        if r.state not in index:
            raise UnsupportedConstructError(flat.name, f"reinit of {r.state}, which is no state of the exported "
                                            "model (an alias of other states)", [r.state])
        i = index[r.state]
        x_new[i] = ca.if_else(fire[r.trigger], value, x_new[i])
    return x_new


def _next_sample(flat: FlatModel) -> ca.MX:
    """The first sample() instant after the current time, +inf if there is none."""
    t = flat.time
    best: ca.MX = ca.MX(float("inf"))
    for start, interval in flat.samples:
        u = (t - start) / interval
        k = ca.floor(u + SAMPLE_TOLERANCE) + 1
        tick = ca.if_else(u < -SAMPLE_TOLERANCE, start, start + k * interval)
        best = ca.fmin(best, tick)
    return best
