"""Turn the residual equations of a :class:`FlatModel` into an explicit ODE.

Two steps that neither Rumoca nor CasADi do for us:

1. **Alias states.**  Rumoca keeps both sides of a connection as states (for
   example ``body.frame.x`` and ``body.x``); the equation between them involves
   no unknown at all and would leave the system singular.  An equation that
   relates exactly two states linearly is used to eliminate one of them
   (``b = k*a + c`` with constant ``k``, ``c``; ``der(b) = k*der(a)``).  Any
   other equation without unknowns is a constraint between states (a DAE of
   index above one) and is refused.
2. **Block sorting.**  The unknowns (state derivatives and algebraic
   variables) are matched to equations and put into block-triangular form
   (``Sparsity.btf``).  Each block is solved in order: a block that is linear
   in its unknowns symbolically (``casadi.solve``), a nonlinear one by a
   code-generated Newton iteration (CasADi's ``fast_newton``), seeded with the
   variables' ``start`` values.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca

from harness.errors import UnsupportedConstructError
from harness.fmu.dae import FlatModel, Scalar

NEWTON_TOLERANCE = 1e-12
NEWTON_ITERATIONS = 50


@dataclass
class Block:
    unknowns: list[str]
    linear: bool


@dataclass
class ExplicitModel:
    """States with their derivative expressions, algebraics in evaluation order."""

    flat: FlatModel
    states: list[Scalar]
    assignments: list[tuple[str, ca.MX]]  # (unknown name, expression), unknowns: "der(x)" or algebraic names
    aliases: dict[str, ca.MX] = field(default_factory=dict)  # eliminated state -> expression in states
    blocks: list[Block] = field(default_factory=list)
    nonlinear_residuals: list[tuple[str, ca.MX]] = field(default_factory=list)


def _linear_coefficients(expr: ca.MX, syms: list[ca.MX]) -> tuple[list[float], float] | None:
    """Constant coefficients and offset if ``expr`` is affine in ``syms`` and depends on nothing else."""
    vec = ca.vertcat(*syms)
    jac = ca.jacobian(expr, vec)
    if ca.depends_on(jac, vec):
        return None
    rest = ca.substitute(expr, vec, ca.DM.zeros(vec.shape))
    free = ca.symvar(ca.vertcat(jac.T, rest))
    if free:
        return None
    return [float(v) for v in ca.evalf(jac).full().ravel()], float(ca.evalf(rest))


def _parameter_names(flat: FlatModel) -> set[str]:
    return {s.name for s in flat.of_role("parameter")}


def _substitute_all(flat: FlatModel, syms: list[ca.MX], vals: list[ca.MX]) -> None:
    """Replace ``syms`` by ``vals`` in every equation and event expression."""
    if not syms:
        return
    sv, vv = ca.vertcat(*syms), ca.vertcat(*vals)
    flat.equations = list(ca.vertsplit(ca.substitute(ca.vertcat(*flat.equations), sv, vv))) if flat.equations else []
    for z in flat.zero_crossings:
        z.expression = ca.substitute(z.expression, sv, vv)
    for a in flat.assertions:
        a.violated = ca.substitute(a.violated, sv, vv)
        a.arguments = [ca.substitute(x, sv, vv) for x in a.arguments]
    for r in flat.reinits:
        r.condition = ca.substitute(r.condition, sv, vv)
        r.value = ca.substitute(r.value, sv, vv)


def eliminate_alias_algebraics(flat: FlatModel) -> dict[str, ca.MX]:
    """Remove equations ``a = +-b + p`` that define an algebraic ``a`` by one other variable.

    Connections produce many of them (``frame_a.x = body.frame.x``); leaving
    them to the block sorting works too, but removing them first exposes the
    state-state relations hidden behind chains of connector variables.
    """
    params = _parameter_names(flat)
    algebraic = {s.name: s for s in flat.of_role("algebraic")}
    aliases: dict[str, ca.MX] = {}
    alias_syms: list[ca.MX] = []
    alias_vals: list[ca.MX] = []
    keep_eqs: list[ca.MX] = []
    keep_origin: list[str] = []
    for eq, origin in zip(flat.equations, flat.equation_origin):
        if alias_syms:
            eq = ca.substitute(eq, ca.vertcat(*alias_syms), ca.vertcat(*alias_vals))
        free = [v for v in ca.symvar(eq) if str(v) not in params]
        target = None
        if 1 <= len(free) <= 2:
            for cand in free:
                if str(cand) not in algebraic:
                    continue
                others = [v for v in free if v is not cand and not ca.is_equal(v, cand)]
                coeff = _linear_coefficients_with_parameters(eq, [cand] + others, params)
                if coeff is not None and abs(abs(coeff[0][0]) - 1.0) < 1e-15:
                    target = cand
                    break
        if target is None:
            keep_eqs.append(eq)
            keep_origin.append(origin)
            continue
        jac = float(ca.evalf(ca.jacobian(eq, target)))
        value = -(ca.substitute(eq, target, ca.MX(0.0))) / jac
        # Earlier aliases may refer to the variable just eliminated.
        alias_vals = [ca.substitute(v, target, value) for v in alias_vals]
        alias_syms.append(target)
        alias_vals.append(value)
        algebraic[str(target)].role = "alias"
        del algebraic[str(target)]
    flat.equations, flat.equation_origin = keep_eqs, keep_origin
    _substitute_all(flat, alias_syms, alias_vals)
    for sym, val in zip(alias_syms, alias_vals):
        aliases[str(sym)] = val
    return aliases


def _linear_coefficients_with_parameters(expr: ca.MX, syms: list[ca.MX], params: set[str]
                                         ) -> tuple[list[float], ca.MX] | None:
    """Constant coefficients and a parameter-only offset if ``expr`` is affine in ``syms``."""
    vec = ca.vertcat(*syms)
    jac = ca.jacobian(expr, vec)
    if ca.symvar(jac):
        return None
    rest = ca.substitute(expr, vec, ca.DM.zeros(vec.shape))
    if any(str(v) not in params for v in ca.symvar(rest)):
        return None
    return [float(v) for v in ca.evalf(jac).full().ravel()], rest


def eliminate_alias_states(flat: FlatModel) -> dict[str, ca.MX]:
    """Remove state-state equations; return {eliminated state: expression}."""
    model = flat.name
    aliases: dict[str, ca.MX] = {}
    unknown_syms = [flat.derivatives[n] for n in flat.derivatives] + [
        s.symbol for s in flat.of_role("algebraic") if s.symbol is not None]
    unknown_vec = ca.vertcat(*unknown_syms) if unknown_syms else ca.MX()
    changed = True
    while changed:
        changed = False
        for k, eq in enumerate(flat.equations):
            if unknown_syms and ca.depends_on(eq, unknown_vec):
                continue
            states = [flat.scalars[str(s)] for s in ca.symvar(eq) if str(s) in flat.scalars
                      and flat.scalars[str(s)].role == "state"]
            if len(states) != 2:
                names = [str(s) for s in ca.symvar(eq)]
                raise UnsupportedConstructError(
                    model, f"{flat.equation_origin[k]} constrains states without any unknown "
                    "(a DAE of index above one; write the model with independent states)", names)
            coeff = _linear_coefficients_with_parameters(eq, [s.symbol for s in states], _parameter_names(flat))
            if coeff is None:
                raise UnsupportedConstructError(
                    model, f"{flat.equation_origin[k]} is a nonlinear constraint between states", [s.name for s in states])
            (ca_, cb), c0 = coeff
            keep, drop, ck, cd = (states[0], states[1], ca_, cb)
            # Keep the state with a fixed start value, so the initial condition survives.
            if drop.fixed and not keep.fixed:
                keep, drop, ck, cd = states[1], states[0], cb, ca_
            expr = -(ck * keep.symbol + c0) / cd
            dexpr = -(ck / cd) * flat.derivatives[keep.name]
            drop_sym, drop_der = drop.symbol, flat.derivatives.pop(drop.name)
            flat.equations.pop(k)
            flat.equation_origin.pop(k)
            flat.equations = [ca.substitute(e, ca.vertcat(drop_sym, drop_der), ca.vertcat(expr, dexpr))
                              for e in flat.equations]
            for z in flat.zero_crossings:
                z.expression = ca.substitute(z.expression, drop_sym, expr)
            for a in flat.assertions:
                a.violated = ca.substitute(a.violated, drop_sym, expr)
                a.arguments = [ca.substitute(x, drop_sym, expr) for x in a.arguments]
            for r in flat.reinits:
                r.condition = ca.substitute(r.condition, drop_sym, expr)
                r.value = ca.substitute(r.value, drop_sym, expr)
                if r.state == drop.name:
                    raise UnsupportedConstructError(model, f"reinit of the alias state {drop.name}", [drop.name])
            aliases = {n: ca.substitute(e, drop_sym, expr) for n, e in aliases.items()}
            aliases[drop.name] = expr
            drop.role = "alias"
            changed = True
            break
    return aliases


def causalize(flat: FlatModel) -> ExplicitModel:
    model = flat.name
    aliases = eliminate_alias_algebraics(flat)
    aliases.update(eliminate_alias_states(flat))
    states = flat.of_role("state")
    unknown_names = [f"der({s.name})" for s in states] + [s.name for s in flat.of_role("algebraic")]
    unknown_syms = [flat.derivatives[s.name] for s in states] + [s.symbol for s in flat.of_role("algebraic")]
    n_eq, n_unk = len(flat.equations), len(unknown_syms)
    if n_eq != n_unk:
        raise UnsupportedConstructError(
            model, f"after alias elimination {n_eq} equations for {n_unk} unknowns", unknown_names[:20])
    if n_unk == 0:
        return ExplicitModel(flat, states, [], aliases)
    u = ca.vertcat(*unknown_syms)
    r = ca.vertcat(*flat.equations)
    sp = ca.jacobian_sparsity(r, u)
    if ca.sprank(sp) < n_unk:
        # name the equations/unknowns outside the maximum matching
        _, rowperm, colperm, rowblock, colblock, _, _ = sp.btf()
        raise UnsupportedConstructError(
            model, "the equations are structurally singular (some unknowns are determined by no equation, "
            "others by several)", unknown_names[:20])
    nb, rowperm, colperm, rowblock, colblock, _, _ = sp.btf()
    assignments: list[tuple[str, ca.MX]] = []
    blocks: list[Block] = []
    residuals: list[tuple[str, ca.MX]] = []
    known_sub_syms: list[ca.MX] = []
    known_sub_vals: list[ca.MX] = []
    start_of = {f"der({s.name})": 0.0 for s in states}
    start_of.update({s.name: s.start for s in flat.of_role("algebraic")})
    for b in range(nb):
        rows = list(rowperm[rowblock[b]:rowblock[b + 1]])
        cols = list(colperm[colblock[b]:colblock[b + 1]])
        ub = ca.vertcat(*[unknown_syms[c] for c in cols])
        rb = ca.vertcat(*[flat.equations[i] for i in rows])
        names = [unknown_names[c] for c in cols]
        jac = ca.jacobian(rb, ub)
        if not ca.depends_on(jac, ub):
            rest = ca.substitute(rb, ub, ca.DM.zeros(ub.shape))
            if len(cols) == 1:
                sol = -rest / jac
            else:
                sol = ca.solve(jac, -rest)
            blocks.append(Block(names, True))
        else:
            others = [s for s in ca.symvar(rb) if not ca.depends_on(s, ub)]
            pvec = ca.vertcat(*others) if others else ca.MX.sym("none", 0)
            g = ca.Function(f"block{b}", [ub, pvec], [rb])
            rf = ca.rootfinder(f"newton{b}", "fast_newton", g,
                               {"abstol": NEWTON_TOLERANCE, "max_iter": NEWTON_ITERATIONS, "error_on_fail": False})
            guess = ca.DM([start_of[n] for n in names])
            sol = rf(guess, pvec)
            blocks.append(Block(names, False))
            residuals.append((", ".join(names), ca.norm_inf(ca.substitute(rb, ub, sol))))
        for k, name in enumerate(names):
            assignments.append((name, sol[k]))
    return ExplicitModel(flat, states, assignments, aliases, blocks, residuals)
