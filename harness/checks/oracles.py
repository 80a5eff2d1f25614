"""Closed-form (or independently computed) solutions of the verification models.

Each function here solves one model of ``OmniWheels.Verification`` from its
physics, as the model's Documentation states it, without compiling or
simulating the model: the results are references for the tests and the demo,
never copies of a simulation output. Every function takes the time points as
its first argument and the model's parameters as keyword arguments, with the
model's defaults, and returns a dict mapping signal names exactly as the
model spells them (``"inertia.w"``, ``"body.x"``, ``"h"``) to arrays shaped
like the time points.

:data:`ORACLES` maps the full model name to its function; :func:`evaluate`
wraps one into a :class:`~harness.result.Result` with route ``"oracle"``.
Event times that the models locate (contact start and end) come from
:func:`bouncing_ball_contacts` and :func:`short_contact_interval`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.optimize import brentq
from scipy.special import shichi

from harness.result import Result

__all__ = [
    "ORACLES",
    "ROUTE",
    "Oracle",
    "bouncing_ball",
    "bouncing_ball_contacts",
    "damped_oscillator",
    "evaluate",
    "inertia_constant_torque",
    "nonlinear_algebraic_loop",
    "nonlinear_loop_force_at_time",
    "nonlinear_loop_initial_force",
    "nonlinear_loop_time_at_force",
    "planar_spring_damper",
    "short_contact",
    "short_contact_contacts",
    "short_contact_interval",
    "CONTACTS",
    "SIGNALS_TO_COMPARE",
]

ROUTE = "oracle"

Oracle = Callable[..., dict[str, np.ndarray]]
"""``oracle(time, **params) -> {signal name: values at time}``."""


def _times(time: np.ndarray | float) -> np.ndarray:
    """The time points as a float array (at least 1-D)."""
    return np.atleast_1d(np.asarray(time, dtype=float))


# --- InertiaConstantTorque ----------------------------------------------------


def inertia_constant_torque(time: np.ndarray, *, J: float = 2.0, tau: float = 3.0) -> dict[str, np.ndarray]:
    """Inertia ``J`` accelerated from rest at ``phi = 0`` by a constant torque ``tau``.

    ``J*der(w) = tau``: ``w = tau/J*t``, ``phi = tau/(2*J)*t^2``; the driven
    flange carries ``tau`` into the inertia and the source flange ``-tau``.
    """
    if not J > 0:
        raise ValueError(f"inertia_constant_torque: J must be > 0 (got {J})")
    t = _times(time)
    alpha = tau / J
    return {
        "inertia.phi": 0.5 * alpha * t**2,
        "inertia.w": alpha * t,
        "inertia.a": np.full_like(t, alpha),
        "inertia.flange_a.tau": np.full_like(t, tau),
        "constantTorque.flange.tau": np.full_like(t, -tau),
    }


# --- PlanarSpringDamper -------------------------------------------------------


def damped_oscillator(time: np.ndarray, *, q0: float, k: float, b: float, M: float) -> tuple[np.ndarray, np.ndarray]:
    """Position and velocity of ``M*q'' + b*q' + k*q = 0`` released at rest from ``q0``.

    Underdamped (``zeta < 1``, the case of the verification model) as in the
    model's Documentation; the critically and over-damped cases are included
    so that a parameter study does not fall off the formula.
    """
    if not (k > 0 and M > 0 and b >= 0):
        raise ValueError(f"damped_oscillator: needs k > 0, M > 0, b >= 0 (got k={k}, M={M}, b={b})")
    t = _times(time)
    w0 = math.sqrt(k / M)
    zeta = b / (2.0 * math.sqrt(k * M))
    decay = np.exp(-zeta * w0 * t)
    if zeta < 1.0:
        wd = w0 * math.sqrt(1.0 - zeta**2)
        q = decay * (q0 * np.cos(wd * t) + zeta * w0 * q0 / wd * np.sin(wd * t))
        dq = -q0 * w0**2 / wd * decay * np.sin(wd * t)
    elif zeta == 1.0:
        q = q0 * (1.0 + w0 * t) * decay
        dq = -q0 * w0**2 * t * decay
    else:
        s = w0 * math.sqrt(zeta**2 - 1.0)
        r1, r2 = -zeta * w0 + s, -zeta * w0 - s  # both negative
        a1, a2 = q0 * -r2 / (r1 - r2), q0 * r1 / (r1 - r2)  # a1 + a2 = q0, a1*r1 + a2*r2 = 0
        q = a1 * np.exp(r1 * t) + a2 * np.exp(r2 * t)
        dq = a1 * r1 * np.exp(r1 * t) + a2 * r2 * np.exp(r2 * t)
    return q, dq


def planar_spring_damper(
    time: np.ndarray,
    *,
    m: float = 1.0,
    I: float = 0.1,  # noqa: E741 - the model's parameter name
    c: float = 100.0,
    d: float = 2.0,
    c_phi: float = 10.0,
    d_phi: float = 0.2,
    x0: float = 0.1,
    y0: float = -0.05,
    phi0: float = 0.2,
) -> dict[str, np.ndarray]:
    """Planar body on a spring-damper to the origin: three uncoupled damped oscillators.

    x and y with stiffness ``c``, damping ``d`` and mass ``m``; phi with
    ``c_phi``, ``d_phi`` and inertia ``I``; released at rest. The reaction
    at the fixed frame is ``fixed.frame.fx = c*x + d*vx`` (and likewise y, phi).
    """
    t = _times(time)
    x, vx = damped_oscillator(t, q0=x0, k=c, b=d, M=m)
    y, vy = damped_oscillator(t, q0=y0, k=c, b=d, M=m)
    phi, w = damped_oscillator(t, q0=phi0, k=c_phi, b=d_phi, M=I)
    return {
        "body.x": x,
        "body.y": y,
        "body.phi": phi,
        "body.vx": vx,
        "body.vy": vy,
        "body.w": w,
        "fixed.frame.fx": c * x + d * vx,
        "fixed.frame.fy": c * y + d * vy,
        "fixed.frame.t": c_phi * phi + d_phi * w,
    }


# --- NonlinearAlgebraicLoop ---------------------------------------------------


def _velocity_of_force(F: np.ndarray | float, d: float, v_ref: float, F_ref: float) -> np.ndarray | float:
    """``v(F) = F/d + v_ref*sinh(F/F_ref)``: the explicit side of the implicit law."""
    return F / d + v_ref * np.sinh(F / F_ref)


def nonlinear_loop_initial_force(*, d: float = 2.0, v_ref: float = 0.1, F_ref: float = 1.0, v0: float = 2.0) -> float:
    """``F0`` solving ``v0 = F0/d + v_ref*sinh(F0/F_ref)`` (unique, v(F) is increasing)."""
    if v0 == 0.0:
        return 0.0
    hi = abs(v0) * d  # v(F) >= F/d, so |F0| <= |v0|*d
    root = brentq(lambda F: float(_velocity_of_force(F, d, v_ref, F_ref)) - abs(v0), 0.0, hi, xtol=1e-300, rtol=1e-15)
    return math.copysign(root, v0)


def nonlinear_loop_time_at_force(
    F: np.ndarray | float, *, m: float = 1.0, d: float = 2.0, v_ref: float = 0.1, F_ref: float = 1.0, v0: float = 2.0
) -> np.ndarray | float:
    """Time at which the braking force has fallen from ``F0`` to ``F`` (0 < F <= F0).

    ``t(F) = m/d*ln(F0/F) + m*v_ref/F_ref*(Chi(F0/F_ref) - Chi(F/F_ref))``,
    from ``dt = -m*dv/F`` with ``dv/dF = 1/d + (v_ref/F_ref)*cosh(F/F_ref)``.
    """
    F0 = nonlinear_loop_initial_force(d=d, v_ref=v_ref, F_ref=F_ref, v0=v0)
    chi0 = shichi(F0 / F_ref)[1]
    return m / d * np.log(F0 / F) + m * v_ref / F_ref * (chi0 - shichi(np.asarray(F) / F_ref)[1])


def nonlinear_loop_force_at_time(
    time: np.ndarray, *, m: float = 1.0, d: float = 2.0, v_ref: float = 0.1, F_ref: float = 1.0, v0: float = 2.0
) -> np.ndarray:
    """Braking force ``F(t)``: the root of ``t(F) = t`` found by ``brentq`` in ln F."""
    t = _times(time)
    F0 = nonlinear_loop_initial_force(d=d, v_ref=v_ref, F_ref=F_ref, v0=v0)
    out = np.empty_like(t)
    if F0 == 0.0:
        out[:] = 0.0
        return out
    lnF0 = math.log(F0)
    chi0 = shichi(F0 / F_ref)[1]

    def residual(u: float, target: float) -> float:
        return m / d * (lnF0 - u) + m * v_ref / F_ref * (chi0 - shichi(math.exp(u) / F_ref)[1]) - target

    for i, ti in enumerate(t):
        if ti <= 0.0:
            out[i] = F0
            continue
        # t(F) >= m/d*ln(F0/F): the force at ti is below F0*exp(-ti*d/m); step down until bracketed.
        lo = lnF0 - ti * d / m
        while residual(lo, ti) < 0.0:
            lo -= max(1.0, ti * d / m)
        out[i] = math.exp(brentq(residual, lo, lnF0, args=(ti,), xtol=1e-14, rtol=1e-15))
    return out


def _nonlinear_loop_work(F: np.ndarray, d: float, v_ref: float, F_ref: float) -> np.ndarray:
    """An antiderivative of ``v(F)*v'(F)/F`` in F (gives the travelled distance)."""
    x = F / F_ref
    return (F / d**2 + v_ref / d * np.sinh(x) + v_ref / d * shichi(x)[0]
            + v_ref**2 / (2.0 * F_ref) * shichi(2.0 * x)[0])


def nonlinear_algebraic_loop(
    time: np.ndarray,
    *,
    m: float = 1.0,
    d: float = 2.0,
    v_ref: float = 0.1,
    F_ref: float = 1.0,
    v0: float = 2.0,
) -> dict[str, np.ndarray]:
    """Mass braked by a linear dashpot in series with a sinh (Eyring) dashpot.

    ``F(t)`` from the closed-form ``t(F)`` (hyperbolic cosine integral)
    inverted by ``brentq``; then ``v = F/d + v_ref*sinh(F/F_ref)``,
    ``v_lin = F/d`` and, with F as the variable of integration,
    ``s(t) = m*(G(F0) - G(F(t)))`` where
    ``G(F) = F/d^2 + v_ref/d*(sinh(F/F_ref) + Shi(F/F_ref)) + v_ref^2/(2*F_ref)*Shi(2*F/F_ref)``.
    Needs ``v0 > 0`` (the model's default) for the logarithms.
    """
    if not (m > 0 and d > 0 and v_ref > 0 and F_ref > 0 and v0 > 0):
        raise ValueError(f"nonlinear_algebraic_loop: needs m, d, v_ref, F_ref, v0 > 0 "
                         f"(got m={m}, d={d}, v_ref={v_ref}, F_ref={F_ref}, v0={v0})")
    t = _times(time)
    F = nonlinear_loop_force_at_time(t, m=m, d=d, v_ref=v_ref, F_ref=F_ref, v0=v0)
    F0 = nonlinear_loop_initial_force(d=d, v_ref=v_ref, F_ref=F_ref, v0=v0)
    s = m * (_nonlinear_loop_work(np.array([F0]), d, v_ref, F_ref)[0] - _nonlinear_loop_work(F, d, v_ref, F_ref))
    return {"s": s, "v": _velocity_of_force(F, d, v_ref, F_ref), "F": F, "v_lin": F / d}


# --- BouncingBall -------------------------------------------------------------


def _bouncing_ball_constants(m: float, g: float, c: float, d: float, h0: float) -> dict[str, float]:
    """Impact speed, first touch-down, contact frequency, static sag, contact time, period."""
    if d != 0.0:
        raise ValueError(f"bouncing_ball: the closed form needs d = 0 (got d = {d})")
    if not (m > 0 and g > 0 and c > 0 and h0 > 0):
        raise ValueError(f"bouncing_ball: needs m, g, c, h0 > 0 (got m={m}, g={g}, c={c}, h0={h0})")
    v1 = math.sqrt(2.0 * g * h0)
    w = math.sqrt(c / m)
    delta = m * g / c
    tc = 2.0 / w * (math.pi - math.atan(v1 / (w * delta)))
    return {"v1": v1, "t1": math.sqrt(2.0 * h0 / g), "w": w, "delta": delta, "tc": tc,
            "T": 2.0 * v1 / g + tc}


def bouncing_ball_contacts(
    stop_time: float, *, m: float = 1.0, g: float = 9.81, c: float = 1e5, d: float = 0.0, h0: float = 1.0
) -> list[tuple[float, float]]:
    """(touch-down, lift-off) times of every contact that starts before ``stop_time``.

    Touch-down k (k = 1, 2, ...) at ``t1 + (k-1)*T``, lift-off at
    ``t1 + tc + (k-1)*T``; the last lift-off may lie after ``stop_time``.
    """
    k = _bouncing_ball_constants(m, g, c, d, h0)
    contacts = []
    n = 0
    while k["t1"] + n * k["T"] < stop_time:
        start = k["t1"] + n * k["T"]
        contacts.append((start, start + k["tc"]))
        n += 1
    return contacts


def bouncing_ball(
    time: np.ndarray, *, m: float = 1.0, g: float = 9.81, c: float = 1e5, d: float = 0.0, h0: float = 1.0
) -> dict[str, np.ndarray]:
    """Undamped ball on a linear compliant ground, released at rest from ``h0``.

    Before the first touch-down ``h = h0 - g/2*t^2``. In contact (phase
    ``tau`` since touch-down) the ball oscillates about the static sag:
    ``h = -delta + delta*cos(w*tau) - v1/w*sin(w*tau)``, ``F = -c*h``; in
    flight (``sigma`` since lift-off) ``h = v1*sigma - g/2*sigma^2``, ``F = 0``.
    The motion repeats with the period ``T = 2*v1/g + tc``.
    """
    k = _bouncing_ball_constants(m, g, c, d, h0)
    v1, w, delta, tc, T = k["v1"], k["w"], k["delta"], k["tc"], k["T"]
    t = _times(time)
    h = np.empty_like(t)
    v = np.empty_like(t)
    fall = t < k["t1"]
    h[fall] = h0 - 0.5 * g * t[fall] ** 2
    v[fall] = -g * t[fall]
    phase = np.mod(t - k["t1"], T)
    contact = ~fall & (phase < tc)
    tau = phase[contact]
    h[contact] = -delta + delta * np.cos(w * tau) - v1 / w * np.sin(w * tau)
    v[contact] = -delta * w * np.sin(w * tau) - v1 * np.cos(w * tau)
    flight = ~fall & ~contact
    sigma = phase[flight] - tc
    h[flight] = v1 * sigma - 0.5 * g * sigma**2
    v[flight] = v1 - g * sigma
    F = np.where(contact, -c * h, 0.0)
    return {"h": h, "v": v, "F": F}


# --- ShortContact -------------------------------------------------------------


def short_contact_interval(
    *, m: float = 1.0, c: float = 1e6, x_w: float = 5.0, w: float = 5e-3, x0: float = 0.0, v0: float = 1.0
) -> tuple[float, float]:
    """(contact start, contact end): ``t_in = (x_w - x0)/v0``, ``t_out = t_in + pi*sqrt(m/c)``."""
    if not (v0 > 0 and x0 < x_w and m > 0 and c > 0):
        raise ValueError(f"short_contact: needs v0 > 0, x0 < x_w, m > 0, c > 0 "
                         f"(got v0={v0}, x0={x0}, x_w={x_w}, m={m}, c={c})")
    if not v0 * math.sqrt(m / c) < w:
        raise ValueError(f"short_contact: the penetration v0*sqrt(m/c) = {v0 * math.sqrt(m / c):g} m "
                         f"must stay below the fence thickness w = {w:g} m")
    t_in = (x_w - x0) / v0
    return t_in, t_in + math.pi * math.sqrt(m / c)


def short_contact(
    time: np.ndarray,
    *,
    m: float = 1.0,
    c: float = 1e6,
    x_w: float = 5.0,
    w: float = 5e-3,
    x0: float = 0.0,
    v0: float = 1.0,
) -> dict[str, np.ndarray]:
    """Mass at ``v0`` rebounding from an elastic fence: one half oscillation in contact.

    ``x = x0 + v0*t`` before ``t_in``, ``x = x_w + v0/wc*sin(wc*(t - t_in))``
    in contact (``wc = sqrt(c/m)``), ``x = x_w - v0*(t - t_out)`` after;
    ``pen = x - x_w`` and ``F = -c*pen`` in contact, 0 outside.
    """
    t_in, t_out = short_contact_interval(m=m, c=c, x_w=x_w, w=w, x0=x0, v0=v0)
    wc = math.sqrt(c / m)
    t = _times(time)
    before, after = t <= t_in, t >= t_out
    contact = ~before & ~after
    x = np.where(before, x0 + v0 * t, x_w - v0 * (t - t_out))
    v = np.where(before, v0, -v0)
    x[contact] = x_w + v0 / wc * np.sin(wc * (t[contact] - t_in))
    v = v.astype(float)
    v[contact] = v0 * np.cos(wc * (t[contact] - t_in))
    pen = x - x_w
    F = np.where(contact, -c * pen, 0.0)
    return {"x": x, "v": v, "pen": pen, "F": F}


def short_contact_contacts(
    stop_time: float, *, m: float = 1.0, c: float = 1e6, x_w: float = 5.0, w: float = 5e-3,
    x0: float = 0.0, v0: float = 1.0
) -> list[tuple[float, float]]:
    """The contact interval as a list (empty when it starts at or after ``stop_time``)."""
    start, end = short_contact_interval(m=m, c=c, x_w=x_w, w=w, x0=x0, v0=v0)
    return [(start, end)] if start < stop_time else []


# --- registry -----------------------------------------------------------------

ORACLES: dict[str, Oracle] = {
    "OmniWheels.Verification.InertiaConstantTorque": inertia_constant_torque,
    "OmniWheels.Verification.PlanarSpringDamper": planar_spring_damper,
    "OmniWheels.Verification.NonlinearAlgebraicLoop": nonlinear_algebraic_loop,
    "OmniWheels.Verification.BouncingBall": bouncing_ball,
    "OmniWheels.Verification.ShortContact": short_contact,
}
"""Model name -> oracle function ``(time, **params) -> {signal: values}``."""

CONTACTS: dict[str, Callable[..., list[tuple[float, float]]]] = {
    "OmniWheels.Verification.BouncingBall": bouncing_ball_contacts,
    "OmniWheels.Verification.ShortContact": short_contact_contacts,
}
"""Model name -> ``(stop_time, **params) -> [(contact start, contact end), ...]``.

The start and end of each contact are the state events the model must
locate; models without events have no entry."""

SIGNALS_TO_COMPARE: dict[str, tuple[str, ...]] = {
    "OmniWheels.Verification.InertiaConstantTorque": ("inertia.phi", "inertia.w"),
    "OmniWheels.Verification.PlanarSpringDamper": ("body.x", "body.y", "body.phi", "body.vx", "body.vy", "body.w"),
    "OmniWheels.Verification.NonlinearAlgebraicLoop": ("v", "F", "v_lin", "s"),
    "OmniWheels.Verification.BouncingBall": ("h", "v", "F"),
    "OmniWheels.Verification.ShortContact": ("x", "v", "F"),
}
"""The signals each model's Documentation names under "Signals to compare"."""


def evaluate(model: str, time: np.ndarray, **params: float) -> Result:
    """The oracle of *model* at *time* as a Result (route ``"oracle"``).

    Raises KeyError naming the models that have an oracle when *model* has none.
    """
    try:
        oracle = ORACLES[model]
    except KeyError:
        raise KeyError(f"no oracle for model {model!r}; oracles exist for {', '.join(sorted(ORACLES))}") from None
    t = _times(time)
    return Result(t, oracle(t, **params), model=model, route=ROUTE)
