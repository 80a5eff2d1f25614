"""The FMU route: exporter + the harness's own ME loop, against closed forms.

Every expected value here comes from physics written out in the test (or an
independent SciPy integration), never from a simulation of the model.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from harness import library
from harness.errors import CompileError, SimulationError, UnknownModelError, UnsupportedConstructError
from harness.fmu import build_fmu
from harness.simulate import EventLog, SolverOptions, simulate_fmu, simulate_model, validate

VERIFICATION = [c.name for c in library.simulatable_models() if c.name.startswith("OmniWheels.Verification.")]
TIGHT = 1e-10


@pytest.fixture(scope="session")
def fmus() -> dict[str, Path]:
    """Each verification model's FMU, built once per session (cached across sessions)."""
    return {m: build_fmu(m).fmu for m in VERIFICATION}


def run(model: str, fmus: dict[str, Path], *, tol: float = TIGHT, max_step: float | None = None,
        params: dict[str, float] | None = None, events: EventLog | None = None):
    exp = library.get_class(model).experiment
    assert exp is not None
    options = SolverOptions(exp.start_time, exp.stop_time, exp.interval, tol, max_step)
    return simulate_fmu(fmus[model], options, start_values=params, model=model, events=events)


@pytest.mark.parametrize("model", VERIFICATION, ids=lambda m: m.rsplit(".", 1)[-1])
def test_fmu_passes_fmpy_validation(model: str, fmus: dict[str, Path]) -> None:
    assert validate(fmus[model]) == []


def test_verification_models_are_found() -> None:
    assert len(VERIFICATION) >= 5


# ---------------------------------------------------------------- closed forms

@pytest.mark.parametrize("params", [{}, {"J": 4.0, "tau": 1.0}, {"J": 0.5, "tau": -2.0}],
                         ids=["defaults", "J4_tau1", "J0.5_tau-2"])
def test_inertia_under_constant_torque(params: dict[str, float], fmus: dict[str, Path]) -> None:
    J, tau = params.get("J", 2.0), params.get("tau", 3.0)
    r = run("OmniWheels.Verification.InertiaConstantTorque", fmus, params=params)
    t = r.time
    np.testing.assert_allclose(r["inertia.w"], tau / J * t, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["inertia.phi"], tau / (2 * J) * t**2, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["constantTorque.flange.tau"], -tau, rtol=1e-12)


def damped(t: np.ndarray, q0: float, stiffness: float, damping: float, mass: float) -> np.ndarray:
    """Free response from rest at q0 of mass*q'' + damping*q' + stiffness*q = 0 (underdamped)."""
    w0 = math.sqrt(stiffness / mass)
    zeta = damping / (2 * math.sqrt(stiffness * mass))
    wd = w0 * math.sqrt(1 - zeta**2)
    return np.exp(-zeta * w0 * t) * (q0 * np.cos(wd * t) + zeta * w0 * q0 / wd * np.sin(wd * t))


@pytest.mark.parametrize("params", [{}, {"c": 400.0}, {"m": 2.0, "d": 1.0}], ids=["defaults", "c400", "m2_d1"])
def test_planar_spring_damper(params: dict[str, float], fmus: dict[str, Path]) -> None:
    p = {"m": 1.0, "I": 0.1, "c": 100.0, "d": 2.0, "c_phi": 10.0, "d_phi": 0.2, "x0": 0.1, "y0": -0.05,
         "phi0": 0.2} | params
    r = run("OmniWheels.Verification.PlanarSpringDamper", fmus, params=params)
    t = r.time
    np.testing.assert_allclose(r["body.x"], damped(t, p["x0"], p["c"], p["d"], p["m"]), atol=1e-7 * p["x0"] * 10)
    np.testing.assert_allclose(r["body.y"], damped(t, p["y0"], p["c"], p["d"], p["m"]), atol=1e-7)
    np.testing.assert_allclose(r["body.phi"], damped(t, p["phi0"], p["c_phi"], p["d_phi"], p["I"]), atol=1e-7)


def test_start_values_follow_changed_parameters(fmus: dict[str, Path]) -> None:
    """x0 is a parameter the state's start depends on: the FMU must start there."""
    r = run("OmniWheels.Verification.PlanarSpringDamper", fmus, params={"x0": 0.3})
    assert r["body.x"][0] == pytest.approx(0.3, abs=1e-12)
    np.testing.assert_allclose(r["body.x"], damped(r.time, 0.3, 100.0, 2.0, 1.0), atol=1e-6)


# ------------------------------------------------------- nonlinear algebraic loop

def nonlinear_damper_reference(t: np.ndarray, m=1.0, d=2.0, v_ref=0.1, F_ref=1.0, v0=2.0) -> np.ndarray:
    """v(t) of m v' = -F, v = F/d + v_ref sinh(F/F_ref), by SciPy with a scalar root solve per step."""
    def force(v: float) -> float:
        return brentq(lambda F: F / d + v_ref * math.sinh(F / F_ref) - v, -50.0, 50.0, xtol=1e-15)

    sol = solve_ivp(lambda _t, y: [-force(y[0]) / m], (t[0], t[-1]), [v0], t_eval=t, rtol=1e-12, atol=1e-14)
    return sol.y[0]


@pytest.mark.parametrize("params", [{}, {"d": 5.0, "v0": 1.0}], ids=["defaults", "d5_v1"])
def test_nonlinear_algebraic_loop_matches_scipy(params: dict[str, float], fmus: dict[str, Path]) -> None:
    info = build_fmu("OmniWheels.Verification.NonlinearAlgebraicLoop")
    r = run("OmniWheels.Verification.NonlinearAlgebraicLoop", fmus, params=params)
    ref = nonlinear_damper_reference(r.time, **params)
    np.testing.assert_allclose(r["v"], ref, rtol=1e-6, atol=1e-9)
    # the implicit relation itself holds at every output point
    d = params.get("d", 2.0)
    np.testing.assert_allclose(r["v"], r["F"] / d + 0.1 * np.sinh(r["F"]), atol=1e-9)
    assert info.nonlinear_blocks == 1


# ------------------------------------------------------------------ state events

def ball_contact_times(h0=1.0, g=9.81, c=1e5, m=1.0) -> tuple[float, float]:
    """First touch-down and lift-off of a ball dropped from rest onto a linear spring ground (no damping)."""
    t1 = math.sqrt(2 * h0 / g)
    v1 = math.sqrt(2 * g * h0)
    w = math.sqrt(c / m)
    delta = m * g / c  # static compression: the contact oscillation is centred below the surface
    tc = 2 / w * (math.pi - math.atan(v1 / (w * delta)))
    return t1, t1 + tc


@pytest.mark.parametrize("params", [{}, {"h0": 0.5, "c": 2e5}], ids=["defaults", "h0.5_c2e5"])
def test_bouncing_ball_events_located(params: dict[str, float], fmus: dict[str, Path]) -> None:
    events = EventLog()
    r = run("OmniWheels.Verification.BouncingBall", fmus, tol=1e-9, params=params, events=events)
    touch, lift = ball_contact_times(params.get("h0", 1.0), 9.81, params.get("c", 1e5))
    assert events.times[0] == pytest.approx(touch, abs=1e-6)
    assert events.times[1] == pytest.approx(lift, abs=1e-6)
    # before the first contact: free fall
    before = r.time < touch - 1e-9
    h0 = params.get("h0", 1.0)
    np.testing.assert_allclose(r["h"][before], h0 - 9.81 / 2 * r.time[before] ** 2, atol=1e-8)
    # without damping the ball flies off with the energy it came with
    flight = (r.time > lift + 1e-6) & (r.time < lift + 0.5)
    energy = r["v"][flight] ** 2 / 2 + 9.81 * r["h"][flight]
    np.testing.assert_allclose(energy, 9.81 * h0, rtol=1e-6)
    assert np.all(r["v"][flight][:5] > 0)


@pytest.mark.parametrize("max_step", [None, 0.2, 2.0], ids=["interval", "fmpy_cap", "huge"])
def test_short_contact_is_not_skipped(max_step: float | None, fmus: dict[str, Path]) -> None:
    """A 3 ms contact in 10 s: caught by the event indicators even with a step of 0.2 s or 2 s."""
    events = EventLog()
    r = run("OmniWheels.Verification.ShortContact", fmus, tol=1e-9, max_step=max_step, events=events)
    m, c, x_w, v0 = 1.0, 1e6, 5.0, 1.0
    tc = math.pi * math.sqrt(m / c)
    assert events.times[0] == pytest.approx(x_w / v0, abs=1e-6)
    assert events.times[1] == pytest.approx(x_w / v0 + tc, abs=1e-6)
    assert r["x"][-1] == pytest.approx(x_w - v0 * (10 - x_w / v0 - tc), abs=1e-5)
    assert r["v"][-1] == pytest.approx(-v0, rel=1e-6)


def test_assert_stops_the_fmu_with_its_message(fmus: dict[str, Path]) -> None:
    with pytest.raises(SimulationError, match=r"assertion failed at t = 0: ShortContact: needs v0 > 0.*v0 = -1"):
        run("OmniWheels.Verification.ShortContact", fmus, params={"v0": -1.0})


# --------------------------------------------------------------- routes agree

@pytest.mark.parametrize("model", VERIFICATION, ids=lambda m: m.rsplit(".", 1)[-1])
def test_fmu_and_native_routes_agree(model: str, fmus: dict[str, Path]) -> None:
    from harness import native

    nat = native.simulate(model, tolerance=1e-9)
    fmu = run(model, fmus, tol=1e-9)
    for name in nat.names:
        if name not in fmu.signals:
            continue
        values = nat[name]
        scale = max(float(np.ptp(values)), 1e-3)
        # compare on the fixed output grid only (event instants are sampled differently by each route)
        grid = np.isin(np.round(nat.time, 9), np.round(fmu.time, 9))
        mine = np.interp(nat.time[grid], fmu.time, fmu[name])
        deviation = float(np.max(np.abs(mine - values[grid]))) / scale
        assert deviation < 2e-3, f"{name}: routes differ by {deviation:.2e} of its range"


# ------------------------------------------------------------------------ cache

def test_unchanged_model_is_not_rebuilt(write_mo) -> None:
    source = "package Cache\n model Decay\n  parameter Real k = 1;\n  Real x(start=1, fixed=true);\n" \
             " equation\n  der(x) = -k*x;\n  annotation(experiment(StopTime=1));\n end Decay;\nend Cache;\n"
    path = write_mo("Cache", source)
    first = build_fmu("Cache.Decay", library_file=path, cache_dir=path.parent / "cache")
    again = build_fmu("Cache.Decay", library_file=path, cache_dir=path.parent / "cache")
    assert not first.cached and again.cached and again.fmu == first.fmu
    path.write_text(source.replace("k = 1", "k = 2"), encoding="utf-8")
    changed = build_fmu("Cache.Decay", library_file=path, cache_dir=path.parent / "cache")
    assert not changed.cached and changed.fmu != first.fmu
    r = simulate_fmu(changed.fmu, SolverOptions(0, 1, 0.01, TIGHT))
    np.testing.assert_allclose(r["x"], np.exp(-2 * r.time), rtol=1e-7)


# ------------------------------------------------------------------------ errors

BAD_MODELS = {
    "syntax": ("package Bad\n model M\n  Real x(start=1);\n equation\n  der(x) = -x +;\n end M;\nend Bad;\n",
               CompileError, r"Bad\.M.*unexpected"),
    "unbalanced": ("package Bad\n model M\n  Real x(start=1); Real y;\n equation\n  der(x) = -x;\n end M;\nend Bad;\n",
                   CompileError, r"Bad\.M.*unbalanced"),
    "unsupported": ("package Bad\n model M\n  Real x(start=1, fixed=true); discrete Real s(start=0);\n equation\n"
                    "  der(x) = -x;\n  when x < 0.5 then\n   s = pre(s) + 1;\n  end when;\n end M;\nend Bad;\n",
                    UnsupportedConstructError, r"Bad\.M.*unsupported construct"),
    "index2": ("package Bad\n model M\n  Real x(start=1, fixed=true); Real y(start=1);\n equation\n"
               "  der(x) = -x;\n  der(y) = -y;\n  x*x = y;\n end M;\nend Bad;\n",
               (UnsupportedConstructError, CompileError), r"Bad\.M"),
}


@pytest.mark.parametrize("case", sorted(BAD_MODELS))
def test_bad_model_gives_a_message_naming_model_and_problem(case: str, write_mo) -> None:
    source, error, pattern = BAD_MODELS[case]
    path = write_mo("Bad", source)
    with pytest.raises(error, match=pattern):
        build_fmu("Bad.M", library_file=path, cache_dir=path.parent / "cache")


def test_unknown_model_suggests_close_match() -> None:
    with pytest.raises(UnknownModelError, match="InertiaConstantTorque"):
        build_fmu("OmniWheels.Verification.InertiaConstantTorq")


@pytest.mark.parametrize("case", ["syntax", "unbalanced", "unsupported"])
def test_cli_exits_nonzero_with_message(case: str, write_mo) -> None:
    source, _, pattern = BAD_MODELS[case]
    path = write_mo("Bad", source)
    proc = subprocess.run([sys.executable, "-m", "harness", "build", "Bad.M", "--library", str(path)],
                          capture_output=True, text=True, cwd=Path(__file__).resolve().parents[1])
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    import re

    assert re.search(pattern, proc.stderr, re.S), proc.stderr


def test_cli_unknown_model() -> None:
    proc = subprocess.run([sys.executable, "-m", "harness", "simulate", "OmniWheels.Nope.Model"],
                          capture_output=True, text=True, cwd=Path(__file__).resolve().parents[1])
    assert proc.returncode == 1 and "unknown model 'OmniWheels.Nope.Model'" in proc.stderr


def test_unknown_start_value_is_an_error(fmus: dict[str, Path]) -> None:
    with pytest.raises(SimulationError, match="no variables named"):
        run("OmniWheels.Verification.InertiaConstantTorque", fmus, params={"Jx": 1.0})


def test_simulate_model_uses_experiment_annotation() -> None:
    r = simulate_model("OmniWheels.Verification.InertiaConstantTorque")
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(2.0)
    assert len(r.time) == 2001  # Interval=0.001 over 2 s, no events
