"""Tests of the Rumoca native route: error reporting and the verification models.

The verification models are checked against their closed-form (or independent
SciPy) solutions, written here from the physics, never from model output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from harness import native
from harness.errors import CompileError, HarnessError, SimulationError, UnknownModelError

V = "OmniWheels.Verification."

# --- errors -----------------------------------------------------------------------------


def test_unknown_library_model_is_named_and_suggested() -> None:
    with pytest.raises(UnknownModelError) as info:
        native.simulate(V + "InertiaConstantTorqe")
    message = str(info.value)
    assert V + "InertiaConstantTorqe" in message
    assert V + "InertiaConstantTorque" in message


def test_unknown_model_in_other_file(write_mo) -> None:
    path = write_mo("Other", "package Other\n  model Good\n    Real x = time;\n  end Good;\nend Other;\n")
    with pytest.raises(UnknownModelError) as info:
        native.load("Other.Goood", library_file=path)
    assert "Other.Goood" in str(info.value) and "Other.Good" in str(info.value)


def test_syntax_error_reports_model_and_rumoca_diagnostics(write_mo) -> None:
    path = write_mo(
        "Broken",
        "package Broken\n  model M\n    Real w(start=0, fixed=true)\n  equation\n    der(w) = 1;\n  end M;\nend Broken;\n",
    )
    with pytest.raises(CompileError) as info:
        native.simulate("Broken.M", library_file=path)
    message = str(info.value)
    assert isinstance(info.value, HarnessError)
    assert "Broken.M" in message
    assert "unexpected `equation`" in message  # Rumoca's own diagnostic text
    assert "unexpected `equation`" in info.value.diagnostics


def test_unbalanced_model_is_a_compile_error(write_mo) -> None:
    path = write_mo(
        "Unbal",
        "package Unbal\n  model M\n    Real w(start=0, fixed=true);\n    Real y;\n  equation\n"
        "    der(w) = 1;\n  end M;\nend Unbal;\n",
    )
    with pytest.raises(CompileError) as info:
        native.simulate("Unbal.M", library_file=path)
    assert "Unbal.M" in str(info.value) and "unbalanced" in str(info.value)


def test_failing_assert_is_a_simulation_error(write_mo) -> None:
    path = write_mo(
        "Decay",
        "package Decay\n  model M\n    Real x(start=1, fixed=true);\n  equation\n    der(x) = -x;\n"
        '    assert(x > 0.5, "x fell below 0.5");\n    annotation(experiment(StopTime=2));\n  end M;\nend Decay;\n',
    )
    with pytest.raises(SimulationError) as info:
        native.simulate("Decay.M", library_file=path)
    assert info.value.route == "native"
    assert "Decay.M" in str(info.value) and "x fell below 0.5" in str(info.value)


def test_unknown_parameter_is_reported_with_suggestion() -> None:
    with pytest.raises(SimulationError) as info:
        native.simulate(V + "InertiaConstantTorque", params={"JJ": 1.0})
    assert "JJ" in str(info.value) and "J" in str(info.value)


def test_structural_parameter_recompiles(write_mo) -> None:
    path = write_mo(
        "Arr",
        "package Arr\n  model M\n    parameter Integer n = 2;\n    parameter Real k = 1;\n"
        "    Real x[n](each start=1, each fixed=true);\n  equation\n    der(x) = -k*x;\n"
        "    annotation(experiment(StopTime=1));\n  end M;\nend Arr;\n",
    )
    r = native.simulate("Arr.M", library_file=path, params={"n": 3, "k": 2.0})
    assert r.names == ["x[1]", "x[2]", "x[3]"]
    assert r.final("x[3]") == pytest.approx(math.exp(-2.0), rel=1e-4)


def test_time_span_from_annotation_and_overrides() -> None:
    r = native.simulate(V + "InertiaConstantTorque")
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(2.0)  # experiment(StopTime=2, Interval=0.001)
    assert len(r) == 2001 and r.model == V + "InertiaConstantTorque" and r.route == "native"
    r = native.simulate(V + "InertiaConstantTorque", start_time=0.5, stop_time=1.0, interval=0.01)
    assert r.time[0] == pytest.approx(0.5) and r.time[-1] == pytest.approx(1.0) and len(r) == 51


# --- verification models vs closed forms ------------------------------------------------


def _maxerr(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)))


@pytest.mark.parametrize("J,tau", [(2.0, 3.0), (4.0, 2.0)], ids=["defaults", "J=4,tau=2"])
def test_inertia_constant_torque(J: float, tau: float) -> None:
    params = None if (J, tau) == (2.0, 3.0) else {"J": J, "tau": tau}
    r = native.simulate(V + "InertiaConstantTorque", params=params)
    t = r.time
    w, phi = tau / J * t, tau / (2 * J) * t**2
    assert _maxerr(r["inertia.w"], w) <= 1e-6 * np.max(np.abs(w))
    assert _maxerr(r["inertia.phi"], phi) <= 1e-6 * np.max(np.abs(phi))
    assert r.final("inertia.flange_a.tau") == pytest.approx(tau, rel=1e-9)


def _damped(t: np.ndarray, q0: float, k: float, b: float, M: float) -> tuple[np.ndarray, np.ndarray]:
    """Released-at-rest underdamped oscillator: position and velocity."""
    w0 = math.sqrt(k / M)
    zeta = b / (2 * math.sqrt(k * M))
    wd = w0 * math.sqrt(1 - zeta**2)
    env = np.exp(-zeta * w0 * t)
    q = env * (q0 * np.cos(wd * t) + zeta * w0 * q0 / wd * np.sin(wd * t))
    dq = -q0 * w0**2 / wd * env * np.sin(wd * t)
    return q, dq


def test_planar_spring_damper() -> None:
    r = native.simulate(V + "PlanarSpringDamper")
    cases = {  # coordinate: (velocity name, q0, k, b, M) from the model's defaults
        "x": ("vx", 0.1, 100.0, 2.0, 1.0),
        "y": ("vy", -0.05, 100.0, 2.0, 1.0),
        "phi": ("w", 0.2, 10.0, 0.2, 0.1),
    }
    for name, (vname, q0, k, b, M) in cases.items():
        q, dq = _damped(r.time, q0, k, b, M)
        assert _maxerr(r["body." + name], q) <= 3e-4 * abs(q0), name
        assert _maxerr(r["body." + vname], dq) <= 3e-4 * abs(q0) * math.sqrt(k / M), vname
    assert r.at("fixed.frame.fx", 1.0) == pytest.approx(
        100.0 * r.at("body.x", 1.0) + 2.0 * r.at("body.vx", 1.0), abs=1e-6
    )


def test_nonlinear_algebraic_loop() -> None:
    m, d, v_ref, F_ref, v0 = 1.0, 2.0, 0.1, 1.0, 2.0
    r = native.simulate(V + "NonlinearAlgebraicLoop")
    F0 = brentq(lambda F: F / d + v_ref * math.sinh(F / F_ref) - v0, 0.0, 10.0, xtol=1e-14)
    # Independent route: F as the state of an explicit ODE (no implicit solve).
    sol = solve_ivp(
        lambda _t, y: [
            -(y[0] / m) / (1 / d + v_ref / F_ref * math.cosh(y[0] / F_ref)),
            y[0] / d + v_ref * math.sinh(y[0] / F_ref),
        ],
        (0.0, float(r.time[-1])),
        [F0, 0.0],
        rtol=1e-12,
        atol=1e-14,
        dense_output=True,
    )
    F, s = sol.sol(r.time)
    v = F / d + v_ref * np.sinh(F / F_ref)
    assert _maxerr(r["F"], F) <= 1e-4
    assert _maxerr(r["v"], v) <= 5e-5
    assert _maxerr(r["s"], s) <= 5e-5


def _bouncing_ball(t: np.ndarray, m=1.0, g=9.81, c=1e5, h0=1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closed-form height and velocity of the undamped bouncing ball; mask of contact."""
    v1, t1 = math.sqrt(2 * g * h0), math.sqrt(2 * h0 / g)
    w, delta = math.sqrt(c / m), m * g / c
    tc = 2 / w * (math.pi - math.atan(v1 / (w * delta)))
    period = 2 * v1 / g + tc
    h, v = np.empty_like(t), np.empty_like(t)
    before = t < t1
    h[before], v[before] = h0 - g * t[before] ** 2 / 2, -g * t[before]
    tau = t - t1 - np.floor((t - t1) / period) * period
    contact = ~before & (tau < tc)
    flight = ~before & ~contact
    tk = tau[contact]
    h[contact] = -delta + delta * np.cos(w * tk) - v1 / w * np.sin(w * tk)
    v[contact] = -delta * w * np.sin(w * tk) - v1 * np.cos(w * tk)
    s = tau[flight] - tc
    h[flight], v[flight] = v1 * s - g * s**2 / 2, v1 - g * s
    return h, v, contact


def test_bouncing_ball() -> None:
    r = native.simulate(V + "BouncingBall")
    h, v, contact = _bouncing_ball(r.time)
    assert _maxerr(r["h"], h) <= 1e-3
    assert _maxerr(r["v"][~contact], v[~contact]) <= 5e-3
    # Three touch-downs in 2.5 s, each located as an event.
    downs = np.flatnonzero((r["h"][:-1] >= 0) & (r["h"][1:] < 0))
    assert len(downs) == 3


def test_bouncing_ball_converges_with_tolerance() -> None:
    errors = []
    for tol in (1e-6, 1e-9):
        r = native.simulate(V + "BouncingBall", tolerance=tol)
        errors.append(_maxerr(r["h"], _bouncing_ball(r.time)[0]))
    assert errors[1] <= errors[0] / 10 and errors[1] <= 1e-5


def _short_contact(t: np.ndarray, m=1.0, c=1e6, x_w=5.0, x0=0.0, v0=1.0) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form position and velocity of the mass rebounding from the fence."""
    wc = math.sqrt(c / m)
    t_in = (x_w - x0) / v0
    t_out = t_in + math.pi / wc
    x = np.where(t <= t_in, x0 + v0 * t, np.where(t < t_out, x_w + v0 / wc * np.sin(wc * (t - t_in)), x_w - v0 * (t - t_out)))
    v = np.where(t <= t_in, v0, np.where(t < t_out, v0 * np.cos(wc * (t - t_in)), -v0))
    return x, v


@pytest.mark.parametrize("tol,atol", [(1e-6, 1e-3), (1e-9, 1e-5)], ids=["tol=1e-6", "tol=1e-9"])
def test_short_contact(tol: float, atol: float) -> None:
    r = native.simulate(V + "ShortContact", tolerance=tol)
    x, v = _short_contact(r.time)
    assert _maxerr(r["x"], x) <= atol
    assert _maxerr(r["v"], v) <= atol
    assert r.final("x") == pytest.approx(math.pi * 1e-3, abs=atol)
