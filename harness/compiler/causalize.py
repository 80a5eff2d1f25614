"""Turn the residual equations of a :class:`FlatModel` into an explicit ODE.

Three steps that neither Rumoca nor CasADi do for us:

1. **Alias variables** (:func:`eliminate_alias_algebraics`).  Connections make
   many equations ``a = +-b + p``; they are merged in a signed union-find and
   substituted once, so the sorted system stays small.
2. **Index reduction of simple constraints** (:func:`eliminate_alias_states`,
   :func:`substitute_explicit_derivatives`).  Rumoca makes a variable a state
   whenever ``der()`` is applied to it, so both sides of a connection, a frame
   attached to a body, a prescribed carrier or a relative coordinate become
   states related by an equation without unknowns.  Such a constraint is
   solved for a state it contains linearly with a constant coefficient, and
   that state's derivative becomes the total time derivative of the solution.
   A constraint hidden behind ``der(x) = f(states, time)`` (an ideal speed
   source on an inertia) is exposed by substituting ``f``, and one hidden
   behind algebraics that are explicit functions of the states (a rotation
   matrix, a command computed by signal blocks) by substituting them first.
   Constraints nonlinear in all their states (a full Pantelides case) are
   refused.
3. **Block sorting** (:func:`causalize`).  The unknowns (state derivatives
   and algebraic variables) are matched to equations and put into
   block-triangular form (``Sparsity.btf``).  Each block is solved in order:
   a block that is linear in its unknowns symbolically (``casadi.solve``), a
   nonlinear one by a code-generated Newton iteration (CasADi's
   ``fast_newton``), seeded with the variables' ``start`` values.  A
   structurally singular system is reported with the undetermined variables
   and the over-determining equations (file and line).
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field

import casadi as ca

from harness.compiler.flat import FlatModel, Scalar
from harness.errors import CompileError, UnsupportedConstructError

NEWTON_TOLERANCE = 1e-12
# Linear blocks up to this size are solved by Cramer's rule: plain arithmetic that
# the compiled route can expand to scalar code (a casadi.solve node cannot be).
CRAMER_MAX = 3
NEWTON_ITERATIONS = 50
# Which state a constraint eliminates first: StateSelect.never before avoid, default, prefer, always.
_KEEP = {"Never": 0, "Avoid": 1, "Default": 2, "Prefer": 3, "Always": 4}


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


def _cramer(a: ca.MX, b: ca.MX) -> ca.MX:
    """Solve ``a*x = b`` for a 2x2 or 3x3 ``a`` by Cramer's rule (cofactors over the determinant)."""
    n = a.shape[0]
    if n == 2:
        det = a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
        return ca.vertcat(b[0] * a[1, 1] - a[0, 1] * b[1], a[0, 0] * b[1] - b[0] * a[1, 0]) / det

    def det3(m: list[list[ca.MX]]) -> ca.MX:
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))

    rows = [[a[i, j] for j in range(3)] for i in range(3)]
    det = det3(rows)
    out = []
    for k in range(3):
        replaced = [[b[i] if j == k else rows[i][j] for j in range(3)] for i in range(3)]
        out.append(det3(replaced) / det)
    return ca.vertcat(*out)


def _parameter_names(flat: FlatModel) -> set[str]:
    """Names that the continuous equations treat as known: parameters and the discrete variables' values."""
    return {str(s) for s in flat.known_symbols()}


def _substitute_all(flat: FlatModel, syms: list[ca.MX], vals: list[ca.MX]) -> None:
    """Replace ``syms`` by ``vals`` in every equation and event expression, in one pass."""
    if not syms:
        return
    events = flat.event_expressions()
    exprs: list[ca.MX] = list(flat.equations) + events
    if not exprs:
        return
    out = ca.substitute(exprs, syms, vals)
    n = len(flat.equations)
    flat.equations = list(out[:n])
    flat.set_event_expressions(list(out[n:]))


def eliminate_alias_algebraics(flat: FlatModel) -> dict[str, ca.MX]:
    """Remove equations ``a = +-b + p`` that define an algebraic ``a`` by one other variable.

    Connections produce many of them (``frame_a.x = body.frame.x``); removing
    them first keeps the sorted system small and exposes the state-state
    relations hidden behind chains of connector variables.  The alias sets are
    kept in a signed union-find (``v = sign*root + offset``, the offset a
    parameter expression), so no equation is rewritten until the end.  A
    state, derivative or parameter is always the root of its set.
    """
    params = _parameter_names(flat)
    algebraic = {s.name for s in flat.of_role("algebraic")}
    by_name: dict[str, ca.MX] = {}
    parent: dict[str, tuple[str | None, float, ca.MX]] = {}

    def find(name: str) -> tuple[str | None, float, ca.MX]:
        if name not in parent:
            return name, 1.0, ca.MX(0.0)
        root, sign, offset = parent[name]
        if root is None:
            return None, 0.0, offset
        r2, s2, o2 = find(root)
        result = (r2, sign * s2, sign * o2 + offset)
        parent[name] = result
        return result

    keep_eqs: list[ca.MX] = []
    keep_origin: list[str] = []
    for eq, origin in zip(flat.equations, flat.equation_origin, strict=False):
        free = [v for v in ca.symvar(eq) if str(v) not in params]
        merged = False
        if 1 <= len(free) <= 2 and any(str(v) in algebraic for v in free):
            coeff = _linear_coefficients_with_parameters(eq, free, params)
            if coeff is not None and all(abs(abs(c) - 1.0) < 1e-15 for c in coeff[0]):
                merged = _merge(free, coeff[0], coeff[1], algebraic, by_name, parent, find)
        if not merged:
            keep_eqs.append(eq)
            keep_origin.append(origin)
    syms, vals = [], []
    for name in parent:
        root, sign, offset = find(name)
        syms.append(by_name[name])
        vals.append(offset if root is None else sign * by_name[root] + offset)
        flat.scalars[name].role = "alias"
    flat.equations, flat.equation_origin = keep_eqs, keep_origin
    _substitute_all(flat, syms, vals)
    return {str(s): v for s, v in zip(syms, vals, strict=False)}


def _merge(free, coeffs, offset, algebraic, by_name, parent, find) -> bool:
    """Record ``sum(coeffs*free) + offset = 0`` in the union-find; False if it is no alias."""
    for v in free:
        by_name[str(v)] = v
    a = str(free[0])
    ca_ = coeffs[0]
    if len(free) == 1:
        if a not in algebraic:
            return False
        ra, sa, oa = find(a)
        if ra is None or ra not in algebraic:
            return False  # already fixed, or a state/derivative: a real equation
        # a = -offset/ca_  ->  ra = (a - oa)/sa
        parent[ra] = (None, 0.0, (-offset / ca_ - oa) / sa)
        return True
    b = str(free[1])
    cb = coeffs[1]
    ra, sa, oa = find(a)
    rb, sb, ob = find(b)
    if ra == rb or (ra is None and rb is None):
        return False  # a relation inside one alias set: keep it as an equation
    # a = k*b + q
    k, q = -cb / ca_, -offset / ca_
    if ra is not None and ra in algebraic:
        # sa*ra + oa = k*(sb*rb + ob) + q
        if rb is None:
            parent[ra] = (None, 0.0, (k * ob + q - oa) / sa)
        else:
            parent[ra] = (rb, k * sb / sa, (k * ob + q - oa) / sa)
        return True
    if rb is not None and rb in algebraic:
        # b = (a - q)/k ;  sb*rb + ob = (sa*ra + oa - q)/k
        if ra is None:
            parent[rb] = (None, 0.0, ((oa - q) / k - ob) / sb)
        else:
            parent[rb] = (ra, sa / (k * sb), ((oa - q) / k - ob) / sb)
        return True
    return False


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


def _resolve(expr: ca.MX, syms: list[ca.MX], vals: list[ca.MX], dropped: set[str]) -> ca.MX:
    """Substitute eliminated states into one expression until none is left."""
    while dropped and any(str(v) in dropped for v in ca.symvar(expr)):
        expr = ca.substitute([expr], syms, vals)[0]
    return expr


def eliminate_alias_states(flat: FlatModel, earlier: dict[str, ca.MX] | None = None) -> dict[str, ca.MX]:
    """Index reduction of constraints between states; return {eliminated state: expression}.

    ``earlier`` aliases (of algebraics, which may refer to the derivative of a
    state eliminated here) are rewritten in place.

    An equation without unknowns (no derivative, no algebraic) constrains the
    states: Rumoca makes a variable a state whenever ``der()`` is applied to
    it, so a frame whose position follows a body (``frame.x = body.x +
    R(phi)*r``), a prescribed carrier (``carrier.x = f(time)``) or a relative
    coordinate (``phi_rel = phi_b - phi_a``) each add one.  The constraint is
    solved for a state it contains linearly with a constant coefficient,
    preferring one without a fixed start value; that state becomes an alias
    and its derivative the total time derivative of the alias expression
    (chain rule over the remaining states, plus the partial derivative in
    time).  A constraint that is nonlinear in every one of its states is
    refused.
    """
    model = flat.name
    unknown_syms = [flat.derivatives[n] for n in flat.derivatives] + [
        s.symbol for s in flat.of_role("algebraic") if s.symbol is not None]
    unknown_vec = ca.vertcat(*unknown_syms) if unknown_syms else ca.MX()
    syms: list[ca.MX] = []
    vals: list[ca.MX] = []
    dropped: set[str] = set()
    keep_eqs: list[ca.MX] = []
    keep_origin: list[str] = []
    with_unknowns = _depend_on(flat.equations, unknown_vec)
    for eq, origin, has_unknowns in zip(flat.equations, flat.equation_origin, with_unknowns, strict=False):
        if has_unknowns:
            keep_eqs.append(eq)
            keep_origin.append(origin)
            continue
        eq = _resolve(eq, syms, vals, dropped)
        states = [flat.scalars[str(v)] for v in ca.symvar(eq)
                  if str(v) in flat.scalars and flat.scalars[str(v)].role == "state"]
        if not states:
            raise UnsupportedConstructError(
                model, f"{origin} relates only parameters once connected states are merged "
                "(a redundant or contradictory equation)", [str(v) for v in ca.symvar(eq)])
        candidates = []
        for i, st in enumerate(states):
            coef = ca.jacobian(eq, st.symbol)
            if not ca.symvar(coef) and float(ca.evalf(coef)) != 0.0:
                candidates.append(((_KEEP.get(st.state_select, 2), st.fixed), -i, st, float(ca.evalf(coef))))
        if not candidates:
            raise UnsupportedConstructError(
                model, f"{origin} is a constraint between states that is nonlinear in each of them (a DAE of "
                "index above one that needs a full index reduction: declare fewer states)", [x.name for x in states])
        _, _, drop, coef = min(candidates, key=lambda c: (c[0], c[1]))
        expr = -ca.substitute(eq, drop.symbol, ca.MX(0.0)) / coef
        others = [x for x in states if x is not drop]
        dexpr = ca.jacobian(expr, flat.time) if ca.depends_on(expr, flat.time) else ca.MX(0.0)
        if others:
            dexpr = dexpr + ca.mtimes(ca.jacobian(expr, ca.vertcat(*[x.symbol for x in others])),
                                      ca.vertcat(*[flat.derivatives[x.name] for x in others]))
        if any(r.state == drop.name for r in flat.reinits):
            raise UnsupportedConstructError(model, f"reinit of the state {drop.name}, which {origin} makes "
                                            "an alias of other states", [drop.name])
        drop_der = flat.derivatives.pop(drop.name)
        syms += [drop.symbol, drop_der]
        vals += [expr, dexpr]
        dropped |= {drop.name, str(drop_der)}
        drop.role = "alias"
    # Earlier alias expressions may name states eliminated later: resolve the
    # chains by repeated substitution (their depth, not their number, of passes).
    while syms and ca.depends_on(ca.vertcat(*vals), ca.vertcat(*syms)):
        vals = ca.substitute(vals, syms, vals)
    flat.equations, flat.equation_origin = keep_eqs, keep_origin
    _substitute_all(flat, syms, vals)
    if earlier and syms:
        names = list(earlier)
        rewritten = ca.substitute([earlier[n] for n in names], syms, vals)
        earlier.update(zip(names, rewritten, strict=False))
    return {str(sym): val for sym, val in zip(syms[0::2], vals[0::2], strict=False)}


def _depend_on(exprs: list[ca.MX], arg: ca.MX) -> list[bool]:
    """``ca.depends_on(e, arg)`` for each scalar ``e``, from one sparsity sweep instead of one sweep each."""
    if not exprs or arg.numel() == 0:
        return [False] * len(exprs)
    if any(e.numel() != 1 for e in exprs):
        return [bool(ca.depends_on(e, arg)) for e in exprs]
    hit = set(ca.jacobian_sparsity(ca.vertcat(*exprs), arg).row())
    return [k in hit for k in range(len(exprs))]


def _unknown_vector(flat: FlatModel) -> ca.MX:
    syms = [flat.derivatives[n] for n in flat.derivatives] + [s.symbol for s in flat.of_role("algebraic")]
    return ca.vertcat(*syms) if syms else ca.MX()


def _has_constraint(flat: FlatModel) -> bool:
    unknowns = _unknown_vector(flat)
    return not all(_depend_on(flat.equations, unknowns))


def substitute_explicit_derivatives(flat: FlatModel) -> None:
    """Use ``der(x) = f(states, parameters, time)`` to replace ``der(x)`` in the other equations.

    This changes nothing in the equations' meaning, but it turns an equation
    such as ``omega = der(phi)`` of a hub driven by an ideal speed source
    (``der(phi) = w_ref(time)``) into the constraint ``omega = w_ref(time)``,
    which :func:`eliminate_alias_states` then reduces: the classic index-2
    case of a prescribed speed on an inertia, without a full Pantelides pass.
    """
    unknowns = _unknown_vector(flat)
    der_names = {str(d): name for name, d in flat.derivatives.items()}
    syms: list[ca.MX] = []
    vals: list[ca.MX] = []
    definitions: set[int] = set()
    for k, eq in enumerate(flat.equations):
        ders = [v for v in ca.symvar(eq) if str(v) in der_names]
        if len(ders) != 1 or any(str(v) in flat.scalars and flat.scalars[str(v)].role == "algebraic"
                                 for v in ca.symvar(eq)):
            continue
        d = ders[0]
        if any(ca.is_equal(d, x) for x in syms):
            continue
        coef = ca.jacobian(eq, d)
        if ca.symvar(coef) or float(ca.evalf(coef)) == 0.0:
            continue
        value = -ca.substitute(eq, d, ca.MX(0.0)) / float(ca.evalf(coef))
        if unknowns.numel() and ca.depends_on(value, unknowns):
            continue
        syms.append(d)
        vals.append(value)
        definitions.add(k)
    if not syms:
        return
    others = [k for k in range(len(flat.equations)) if k not in definitions]
    if not others:
        return
    rewritten = ca.substitute([flat.equations[k] for k in others], syms, vals)
    for k, eq in zip(others, rewritten, strict=False):
        flat.equations[k] = eq


def substitute_explicit_algebraics(flat: FlatModel, aliases: dict[str, ca.MX]) -> int:
    """Substitute the algebraics that the equations give explicitly in states, time and parameters.

    An equation without derivatives in which a single algebraic is left
    unknown must determine that algebraic in every matching (a forced
    assignment); once it is solved, the next equation may be down to one.
    Repeating this peels off the explicit part of the model, e.g. a rotation
    matrix computed from a body's angles, or a speed command computed from
    ``time`` by signal blocks.  Substituting the solutions into the rest
    exposes the constraints hidden behind them: ``carrier.r_0 = r + T*d`` with
    ``T`` an algebraic becomes a constraint between states, and ``der(phi) =
    wRef`` with ``wRef`` a function of time an explicit derivative, which
    :func:`eliminate_alias_states` and :func:`substitute_explicit_derivatives`
    then reduce.  Only equations linear in their unknown are solved (as a 1x1
    linear block of :func:`causalize` would be).  The solved algebraics become
    aliases (recorded in ``aliases``).  Returns how many were solved.
    """
    derivative_names = {str(d) for d in flat.derivatives.values()}
    algebraic = {s.name: s for s in flat.of_role("algebraic")}
    unknowns_of: list[set[str]] = []
    has_derivative: list[bool] = []
    users: dict[str, list[int]] = {}
    for k, eq in enumerate(flat.equations):
        names = {str(v) for v in ca.symvar(eq)}
        mine = names & algebraic.keys()
        unknowns_of.append(mine)
        has_derivative.append(bool(names & derivative_names))
        for n in mine:
            users.setdefault(n, []).append(k)
    states = {s.name: s.symbol for s in flat.of_role("state")}

    def priority(k: int) -> int:
        """0: a definition; 1: it could also be a constraint on its states; 2: a non-constant coefficient.

        When two equations are left with the same single unknown (``T13 =
        f(angles)`` and ``r_0 = r + T*d``), one of them is a constraint; it must
        be the one that holds a state with a constant coefficient (``r_0``),
        which the index reduction can then solve for that state.
        """
        eq = flat.equations[k]
        (name,) = unknowns_of[k]
        coef = ca.jacobian(eq, algebraic[name].symbol)
        if ca.symvar(coef):
            return 2
        mine = [states[str(v)] for v in ca.symvar(eq) if str(v) in states]
        if mine and not all(ca.symvar(c) for c in ca.vertsplit(ca.jacobian(eq, ca.vertcat(*mine)).T)):
            return 1
        return 0

    queue = [(priority(k), k) for k, u in enumerate(unknowns_of) if len(u) == 1 and not has_derivative[k]]
    heapq.heapify(queue)
    solved: dict[str, ca.MX] = {}
    used: set[int] = set()
    while queue:
        _, k = heapq.heappop(queue)
        if k in used or len(unknowns_of[k]) != 1:
            continue
        (name,) = unknowns_of[k]
        sym = algebraic[name].symbol
        eq = flat.equations[k]
        coef = ca.jacobian(eq, sym)
        if ca.depends_on(coef, sym) or (not ca.symvar(coef) and float(ca.evalf(coef)) == 0.0):
            continue  # nonlinear in its unknown: left to the block solver
        solved[name] = -ca.substitute(eq, sym, ca.MX(0.0)) / coef
        used.add(k)
        for j in users.get(name, []):
            unknowns_of[j].discard(name)
            if j not in used and len(unknowns_of[j]) == 1 and not has_derivative[j]:
                heapq.heappush(queue, (priority(j), j))
    if not solved:
        return 0
    syms = [algebraic[n].symbol for n in solved]
    vals = list(solved.values())
    # Each solution may name algebraics solved before it: resolve the chains
    # (as many passes as they are deep).
    while ca.depends_on(ca.vertcat(*vals), ca.vertcat(*syms)):
        vals = ca.substitute(vals, syms, vals)
    for name in solved:
        algebraic[name].role = "alias"
    keep = [k for k in range(len(flat.equations)) if k not in used]
    flat.equations = [flat.equations[k] for k in keep]
    flat.equation_origin = [flat.equation_origin[k] for k in keep]
    _substitute_all(flat, syms, vals)
    if aliases:
        names = list(aliases)
        rewritten = ca.substitute([aliases[n] for n in names], syms, vals)
        aliases.update(zip(names, rewritten, strict=False))
    aliases.update({str(sym): val for sym, val in zip(syms, vals, strict=False)})
    return len(solved)


def _unknowns(flat: FlatModel) -> tuple[list[Scalar], list[str], list[ca.MX]]:
    states = flat.of_role("state")
    names = [f"der({s.name})" for s in states] + [s.name for s in flat.of_role("algebraic")]
    syms = [flat.derivatives[s.name] for s in states] + [s.symbol for s in flat.of_role("algebraic")]
    return states, names, syms


def _singularity(flat: FlatModel) -> UnsupportedConstructError | None:
    """Why the equations cannot be matched to the unknowns, or None when they can."""
    _, names, syms = _unknowns(flat)
    if len(flat.equations) != len(syms):
        return UnsupportedConstructError(
            flat.name, f"after alias elimination {len(flat.equations)} equations for {len(syms)} unknowns", names[:20])
    if not syms:
        return None
    sp = ca.jacobian_sparsity(ca.vertcat(*flat.equations), ca.vertcat(*syms))
    if ca.sprank(sp) == len(syms):
        return None
    # CasADi's Dulmage-Mendelsohn blocks: over-determined rows first (the
    # unmatched ones in coarse_rows[0]:[1]), unmatched columns last.
    _, rowperm, colperm, _, _, coarse_rows, coarse_cols = sp.btf()
    free = [names[c] for c in colperm[coarse_cols[3]:coarse_cols[4]]]
    extra = [flat.equation_origin[r] for r in rowperm[coarse_rows[0]:coarse_rows[1]]]
    return UnsupportedConstructError(
        flat.name, "the equations are structurally singular: no equation determines the variables listed, "
        f"while {', '.join(extra[:5]) or 'other equations'} over-determine(s) the rest", free[:20])


def _reduce_index(flat: FlatModel, aliases: dict[str, ca.MX]) -> None:
    """Alternate derivative substitution and constraint elimination until nothing changes."""
    while True:
        before = len(flat.of_role("state"))
        substitute_explicit_algebraics(flat, aliases)
        substitute_explicit_derivatives(flat)
        aliases.update(eliminate_alias_states(flat, aliases))
        if not _has_constraint(flat) and len(flat.of_role("state")) == before:
            return


def _check_state_select(flat: FlatModel) -> None:
    """A state declared StateSelect.never that stays a state (its der() is needed) is an error of the model."""
    never = [s.name for s in flat.of_role("state") if s.state_select == "Never"]
    if never:
        raise CompileError(flat.name, f"{', '.join(never)}: declared stateSelect = StateSelect.never, but the "
                           "equations need it as a state (its der() is used and no constraint determines it; "
                           "Modelica 3.4, section 4.8.7.1)", compiler="harness")


def causalize(flat: FlatModel) -> ExplicitModel:
    aliases = eliminate_alias_algebraics(flat)
    aliases.update(eliminate_alias_states(flat, aliases))
    problem = _singularity(flat)
    if problem is not None:
        # A singular system may be one of higher index (a prescribed speed on
        # an inertia); if reducing it does not help, the first diagnosis stands.
        try:
            _reduce_index(flat, aliases)
        except UnsupportedConstructError:
            raise problem from None
        if _singularity(flat) is not None:
            raise problem
    _check_state_select(flat)
    states, unknown_names, unknown_syms = _unknowns(flat)
    if not unknown_syms:
        return ExplicitModel(flat, states, [], aliases)
    sp = ca.jacobian_sparsity(ca.vertcat(*flat.equations), ca.vertcat(*unknown_syms))
    nb, rowperm, colperm, rowblock, colblock, _, _ = sp.btf()
    assignments: list[tuple[str, ca.MX]] = []
    blocks: list[Block] = []
    residuals: list[tuple[str, ca.MX]] = []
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
            elif len(cols) <= CRAMER_MAX:
                sol = _cramer(jac, -rest)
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
