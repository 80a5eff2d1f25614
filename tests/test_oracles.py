"""Tests of the closed-form oracles in harness.checks.oracles against independent facts.

The oracles are the references of the verification models, so they are
checked here without the models: the ODE residual of each closed form by
finite differences, conservation laws, the oscillator's frequency and decay,
an independent numerical integration (scipy's solve_ivp, with event location
for the contacts) and the numbers printed in the models' Documentation.
The only link to the library is the check that the oracles' default
parameter values are the models' defaults.
"""

from __future__ import annotations

import inspect
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from harness.checks import oracles
from harness.routes import native

VERIFICATION = "OmniWheels.Verification."
MODELS = sorted(oracles.ORACLES)


def _short(model: str) -> str:
    """Test id: the model name without the package."""
    return model.removeprefix(VERIFICATION)


def _derivative(f, t: np.ndarray, h: float) -> dict[str, np.ndarray]:
    """Central finite difference of every signal of ``f(t)`` (error O(h^2))."""
    plus, minus = f(t + h), f(t - h)
    return {k: (plus[k] - minus[k]) / (2 * h) for k in plus}


# --- the registry -------------------------------------------------------------


def test_every_verification_model_has_an_oracle() -> None:
    from harness.modelica import library

    models = {c.name for c in library.simulatable_models() if c.name.startswith(VERIFICATION)}
    assert models == set(oracles.ORACLES)
    assert set(oracles.SIGNALS_TO_COMPARE) == set(oracles.ORACLES)
    assert set(oracles.CONTACTS) <= set(oracles.ORACLES)


@pytest.mark.parametrize("model", MODELS, ids=_short)
def test_oracle_defaults_are_the_model_defaults(model: str) -> None:
    defaults = {name: p.default for name, p in inspect.signature(oracles.ORACLES[model]).parameters.items()
                if p.kind is inspect.Parameter.KEYWORD_ONLY}
    values = native.parameter_values(model)
    assert set(defaults) <= set(values), f"oracle parameters not in the model: {set(defaults) - set(values)}"
    for name, default in defaults.items():
        assert values[name] == pytest.approx(default, rel=1e-15), name


@pytest.mark.parametrize("model", MODELS, ids=_short)
def test_oracle_shapes_and_signals(model: str) -> None:
    t = np.linspace(0.0, 2.0, 57)
    out = oracles.ORACLES[model](t)
    assert set(oracles.SIGNALS_TO_COMPARE[model]) <= set(out)
    for name, values in out.items():
        assert values.shape == t.shape, name
        assert np.all(np.isfinite(values)), name
    result = oracles.evaluate(model, t)
    assert result.route == oracles.ROUTE and result.model == model
    np.testing.assert_array_equal(result[next(iter(out))], next(iter(out.values())))


def test_evaluate_names_the_known_models() -> None:
    with pytest.raises(KeyError, match="InertiaConstantTorque"):
        oracles.evaluate(VERIFICATION + "NoSuchModel", np.zeros(1))


# --- InertiaConstantTorque ----------------------------------------------------


@pytest.mark.parametrize("J, tau", [(2.0, 3.0), (0.5, -1.0), (7.0, 0.25)], ids=["defaults", "negative", "slow"])
def test_inertia_ode_residual(J: float, tau: float) -> None:
    f = lambda t: oracles.inertia_constant_torque(t, J=J, tau=tau)  # noqa: E731
    t = np.linspace(0.1, 2.0, 50)
    y, dy = f(t), _derivative(f, t, 1e-4)
    np.testing.assert_allclose(dy["inertia.phi"], y["inertia.w"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(J * dy["inertia.w"], tau, rtol=1e-9)
    np.testing.assert_allclose(y["inertia.flange_a.tau"] + y["constantTorque.flange.tau"], 0.0)
    start = f(np.zeros(1))
    assert start["inertia.phi"][0] == 0.0 and start["inertia.w"][0] == 0.0


def test_inertia_documented_values() -> None:
    end = oracles.inertia_constant_torque(np.array([2.0]))
    assert end["inertia.w"][0] == pytest.approx(3.0) and end["inertia.phi"][0] == pytest.approx(3.0)


# --- PlanarSpringDamper -------------------------------------------------------

OSCILLATORS = {
    "defaults": dict(k=100.0, b=2.0, M=1.0, q0=0.1),
    "light": dict(k=10.0, b=0.05, M=0.1, q0=-0.3),
    "critical": dict(k=100.0, b=20.0, M=1.0, q0=0.1),
    "overdamped": dict(k=100.0, b=50.0, M=1.0, q0=0.1),
}


@pytest.mark.parametrize("case", OSCILLATORS)
def test_damped_oscillator_ode_residual(case: str) -> None:
    p = OSCILLATORS[case]
    f = lambda t: dict(zip(("q", "dq"), oracles.damped_oscillator(t, **p), strict=False))  # noqa: E731
    t = np.linspace(0.01, 3.0, 300)
    y, dy = f(t), _derivative(f, t, 1e-5)
    scale = abs(p["q0"]) * p["k"]
    np.testing.assert_allclose(dy["q"], y["dq"], atol=1e-6 * scale)
    residual = p["M"] * dy["dq"] + p["b"] * y["dq"] + p["k"] * y["q"]
    assert np.max(np.abs(residual)) < 1e-5 * scale
    q0, dq0 = oracles.damped_oscillator(np.zeros(1), **p)
    assert q0[0] == pytest.approx(p["q0"], rel=1e-14) and dq0[0] == pytest.approx(0.0, abs=1e-14)


@pytest.mark.parametrize("case", ["defaults", "light"])
def test_damped_oscillator_frequency_and_decay(case: str) -> None:
    p = OSCILLATORS[case]
    w0 = math.sqrt(p["k"] / p["M"])
    zeta = p["b"] / (2 * math.sqrt(p["k"] * p["M"]))
    wd = w0 * math.sqrt(1 - zeta**2)
    t = np.linspace(0.0, 8 * 2 * math.pi / wd, 400_001)
    q, dq = oracles.damped_oscillator(t, **p)
    # Zeros of the velocity (the extrema of q) are exactly pi/wd apart.
    i = np.flatnonzero(np.sign(dq[1:-1]) != np.sign(dq[2:])) + 1
    crossings = t[i] - dq[i] * (t[i + 1] - t[i]) / (dq[i + 1] - dq[i])
    np.testing.assert_allclose(np.diff(crossings), math.pi / wd, rtol=1e-6)
    # Successive maxima of |q| shrink by the logarithmic decrement zeta*w0*pi/wd.
    peaks = np.abs(q[i])
    np.testing.assert_allclose(peaks[1:] / peaks[:-1], math.exp(-zeta * w0 * math.pi / wd), rtol=1e-6)


def test_planar_spring_damper_is_three_oscillators() -> None:
    t = np.linspace(0.0, 3.0, 301)
    out = oracles.planar_spring_damper(t, c=50.0, d=1.0, m=2.0, c_phi=3.0, d_phi=0.1, I=0.2)
    x, vx = oracles.damped_oscillator(t, q0=0.1, k=50.0, b=1.0, M=2.0)
    phi, w = oracles.damped_oscillator(t, q0=0.2, k=3.0, b=0.1, M=0.2)
    np.testing.assert_array_equal(out["body.x"], x)
    np.testing.assert_array_equal(out["body.y"], x * (-0.05 / 0.1))
    np.testing.assert_array_equal(out["body.w"], w)
    np.testing.assert_allclose(out["fixed.frame.fx"], 50.0 * x + 1.0 * vx)
    np.testing.assert_allclose(out["fixed.frame.t"], 3.0 * phi + 0.1 * w)


# --- NonlinearAlgebraicLoop ---------------------------------------------------

LOOP_CASES = {
    "defaults": dict(m=1.0, d=2.0, v_ref=0.1, F_ref=1.0, v0=2.0),
    "stiff_sinh": dict(m=2.0, d=5.0, v_ref=0.02, F_ref=0.5, v0=3.0),
    "weak_sinh": dict(m=0.5, d=1.0, v_ref=1.0, F_ref=4.0, v0=0.5),
}


def test_nonlinear_loop_documented_initial_force() -> None:
    assert oracles.nonlinear_loop_initial_force() == pytest.approx(2.6257, abs=5e-5)


@pytest.mark.parametrize("case", LOOP_CASES)
def test_nonlinear_loop_residuals(case: str) -> None:
    p = LOOP_CASES[case]
    f = lambda t: oracles.nonlinear_algebraic_loop(t, **p)  # noqa: E731
    t = np.linspace(0.05, 2.0, 80)
    y, dy = f(t), _derivative(f, t, 1e-5)
    # The model's equations, not the oracle's route through t(F):
    np.testing.assert_allclose(y["v"] - y["v_lin"], p["v_ref"] * np.sinh(y["F"] / p["F_ref"]), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(y["F"], p["d"] * y["v_lin"], rtol=1e-14)
    np.testing.assert_allclose(dy["s"], y["v"], rtol=1e-7, atol=1e-10)
    np.testing.assert_allclose(p["m"] * dy["v"], -y["F"], rtol=1e-6, atol=1e-10)
    start = f(np.zeros(1))
    assert start["v"][0] == pytest.approx(p["v0"], rel=1e-13) and start["s"][0] == 0.0


@pytest.mark.parametrize("case", LOOP_CASES)
def test_nonlinear_loop_against_solve_ivp(case: str) -> None:
    """The explicit ODE in F, integrated numerically, and the momentum balance."""
    p = LOOP_CASES[case]
    m, d, v_ref, F_ref = p["m"], p["d"], p["v_ref"], p["F_ref"]
    t = np.linspace(0.0, 2.0, 201)
    y = oracles.nonlinear_algebraic_loop(t, **p)

    def rhs(_t: float, z: np.ndarray) -> list[float]:
        F = z[0]
        return [-(F / m) / (1 / d + v_ref / F_ref * np.cosh(F / F_ref)), F / d + v_ref * np.sinh(F / F_ref)]

    sol = solve_ivp(rhs, (0.0, 2.0), [y["F"][0], 0.0], t_eval=t, method="DOP853", rtol=1e-12, atol=1e-14)
    assert sol.success
    np.testing.assert_allclose(y["F"], sol.y[0], rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(y["s"], sol.y[1], rtol=1e-8, atol=1e-12)
    # m*(v0 - v(t)) = integral of F, by the trapezoidal rule on a fine grid.
    tf = np.linspace(0.0, 2.0, 20_001)
    F = oracles.nonlinear_loop_force_at_time(tf, **p)
    impulse = np.sum((F[1:] + F[:-1]) / 2 * np.diff(tf))
    v_end = oracles.nonlinear_algebraic_loop(np.array([2.0]), **p)["v"][0]
    assert m * (p["v0"] - v_end) == pytest.approx(impulse, rel=1e-7)


# --- BouncingBall -------------------------------------------------------------

BALL_CASES = {
    "defaults": dict(m=1.0, g=9.81, c=1e5, d=0.0, h0=1.0),
    "soft": dict(m=2.0, g=9.81, c=2e3, d=0.0, h0=0.3),
    "moon": dict(m=0.5, g=1.62, c=1e4, d=0.0, h0=2.0),
}


def _ball_energy(y: dict[str, np.ndarray], m: float, g: float, c: float) -> np.ndarray:
    """Kinetic + potential + elastic energy (the spring acts only for h < 0)."""
    h, v = y["h"], y["v"]
    return 0.5 * m * v**2 + m * g * h + np.where(h < 0, 0.5 * c * h**2, 0.0)


def test_bouncing_ball_documented_numbers() -> None:
    (start, end), *_ = oracles.bouncing_ball_contacts(2.5)
    assert start == pytest.approx(0.451524, abs=5e-7)
    assert end - start == pytest.approx(9.9789e-3, abs=5e-8)
    contacts = oracles.bouncing_ball_contacts(2.5)
    assert len(contacts) == 3
    assert contacts[1][0] - contacts[0][0] == pytest.approx(0.913026, abs=5e-7)
    t = np.linspace(start, end, 100_001)
    y = oracles.bouncing_ball(t)
    assert -np.min(y["h"]) == pytest.approx(14.106e-3, abs=5e-7)
    assert abs(oracles.bouncing_ball(np.array([start]))["v"][0]) == pytest.approx(4.42945, abs=5e-6)
    # Gravity still accelerates the ball until the static sag: the top speed is sqrt(v1^2 + (w*delta)^2).
    w, delta = math.sqrt(1e5), 9.81 / 1e5
    assert np.max(np.abs(y["v"])) == pytest.approx(math.hypot(math.sqrt(2 * 9.81), w * delta), rel=1e-9)


@pytest.mark.parametrize("case", BALL_CASES)
def test_bouncing_ball_conserves_energy(case: str) -> None:
    p = BALL_CASES[case]
    contacts = oracles.bouncing_ball_contacts(4.0, **p)
    dense = np.concatenate([np.linspace(a, b, 2001) for a, b in contacts])
    t = np.sort(np.concatenate([np.linspace(0.0, 4.0, 4001), dense]))
    energy = _ball_energy(oracles.bouncing_ball(t, **p), p["m"], p["g"], p["c"])
    e0 = p["m"] * p["g"] * p["h0"]
    np.testing.assert_allclose(energy, e0, rtol=1e-10)


@pytest.mark.parametrize("case", BALL_CASES)
def test_bouncing_ball_ode_residual_and_contacts(case: str) -> None:
    p = BALL_CASES[case]
    m, g, c = p["m"], p["g"], p["c"]
    contacts = oracles.bouncing_ball_contacts(4.0, **p)
    tc = contacts[0][1] - contacts[0][0]
    h = tc * 1e-4
    f = lambda t: oracles.bouncing_ball(t, **p)  # noqa: E731
    t = np.concatenate([np.linspace(0.0, 4.0, 2001)] + [np.linspace(a, b, 501) for a, b in contacts])
    bounds = np.array([x for pair in contacts for x in pair])
    t = t[np.min(np.abs(t[:, None] - bounds[None, :]), axis=1) > 3 * h]  # stencils off the kinks
    y, dy = f(t), _derivative(f, t, h)
    np.testing.assert_allclose(dy["h"], y["v"], atol=1e-6 * math.sqrt(2 * g * p["h0"]))
    residual = m * dy["v"] - (-m * g + y["F"])
    assert np.max(np.abs(residual)) < 1e-5 * m * g * (1 + c * 0.02 / (m * g))
    # At every touch-down and lift-off h = 0 and |v| is the impact speed.
    at = f(bounds)
    np.testing.assert_allclose(at["h"], 0.0, atol=1e-12 * p["h0"])
    np.testing.assert_allclose(np.abs(at["v"]), math.sqrt(2 * g * p["h0"]), rtol=1e-10)
    np.testing.assert_allclose(np.sign(at["v"]), np.tile([-1.0, 1.0], len(contacts)))


@pytest.mark.parametrize("case", BALL_CASES)
def test_bouncing_ball_against_solve_ivp(case: str) -> None:
    """An independent integration (solve_ivp, events located) touches down and lifts off at the same times."""
    p = BALL_CASES[case]
    m, g, c, h0 = p["m"], p["g"], p["c"], p["h0"]
    expected = oracles.bouncing_ball_contacts(4.0, **p)

    def flight(_t: float, z: np.ndarray) -> list[float]:
        return [z[1], -g]

    def contact(_t: float, z: np.ndarray) -> list[float]:
        return [z[1], -g - c * z[0] / m]

    def ground(_t: float, z: np.ndarray) -> float:
        return z[0]

    ground.terminal = True
    max_step = (expected[0][1] - expected[0][0]) / 20
    t_now, z, times, in_contact = 0.0, [h0, 0.0], [], False
    while t_now < 4.0:
        ground.direction = 1.0 if in_contact else -1.0  # lift-off rises through h = 0, touch-down falls
        sol = solve_ivp(contact if in_contact else flight, (t_now, 4.0), z, method="DOP853", events=ground,
                        rtol=1e-12, atol=1e-14, max_step=max_step)
        if not sol.t_events[0].size:
            break
        t_now, z = float(sol.t_events[0][0]), [0.0, float(sol.y_events[0][0][1])]
        times.append(t_now)
        in_contact = not in_contact
    flat = [x for pair in expected for x in pair if x <= 4.0]
    np.testing.assert_allclose(times[: len(flat)], flat, rtol=0, atol=1e-8)


def test_bouncing_ball_rejects_damping() -> None:
    with pytest.raises(ValueError, match="d = 0"):
        oracles.bouncing_ball(np.zeros(1), d=10.0)


# --- ShortContact -------------------------------------------------------------

SHORT_CASES = {
    "defaults": dict(m=1.0, c=1e6, x_w=5.0, w=5e-3, x0=0.0, v0=1.0),
    "fast": dict(m=0.2, c=1e5, x_w=2.0, w=5e-3, x0=-1.0, v0=3.0),
}


def test_short_contact_documented_numbers() -> None:
    t_in, t_out = oracles.short_contact_interval()
    assert t_in == pytest.approx(5.0) and t_out - t_in == pytest.approx(3.14159e-3, abs=5e-9)
    assert oracles.short_contact(np.array([10.0]))["x"][0] == pytest.approx(3.14159e-3, abs=5e-9)


@pytest.mark.parametrize("case", SHORT_CASES)
def test_short_contact_energy_impulse_residual(case: str) -> None:
    p = SHORT_CASES[case]
    m, c, v0 = p["m"], p["c"], p["v0"]
    t_in, t_out = oracles.short_contact_interval(**p)
    f = lambda t: oracles.short_contact(t, **p)  # noqa: E731
    inside = np.linspace(t_in, t_out, 20_001)
    y = f(inside)
    energy = 0.5 * m * y["v"] ** 2 + 0.5 * c * y["pen"] ** 2
    np.testing.assert_allclose(energy, 0.5 * m * v0**2, rtol=1e-12)
    impulse = np.sum((y["F"][1:] + y["F"][:-1]) / 2 * np.diff(inside))
    assert impulse == pytest.approx(-2 * m * v0, rel=1e-8)
    assert np.max(y["pen"]) == pytest.approx(v0 * math.sqrt(m / c), rel=1e-9)
    assert np.max(y["pen"]) < p["w"]
    h = (t_out - t_in) * 1e-4
    t = np.concatenate([np.linspace(0, 10, 1001), inside[50:-50:100]])
    t = t[(np.abs(t - t_in) > 3 * h) & (np.abs(t - t_out) > 3 * h)]
    yt, dy = f(t), _derivative(f, t, h)
    np.testing.assert_allclose(dy["x"], yt["v"], atol=1e-6 * v0)
    np.testing.assert_allclose(m * dy["v"], yt["F"], atol=1e-5 * v0 * math.sqrt(c * m))
    ends = f(np.array([0.0, t_in, t_out]))
    np.testing.assert_allclose(ends["x"], [p["x0"], p["x_w"], p["x_w"]], atol=1e-12)
    np.testing.assert_allclose(ends["v"], [v0, v0, -v0], rtol=1e-12)


def test_short_contact_rejects_a_penetration_past_the_fence() -> None:
    with pytest.raises(ValueError, match="fence thickness"):
        oracles.short_contact(np.zeros(1), c=1e3)
