"""The FMU route: exporter + the harness's own ME loop, against closed forms.

Every expected value here comes from physics written out in the test (or an
independent SciPy integration), never from a simulation of the model.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness.checks import oracles
from harness.compiler import build_fmu
from harness.errors import CompileError, SimulationError, UnknownModelError, UnsupportedConstructError
from harness.modelica import library
from harness.routes.model_exchange import EventLog, SolverOptions, simulate_fmu, validate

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


def test_nonlinear_block_is_solved_by_newton() -> None:
    """The verification model's implicit damper law is a nonlinear block, solved inside the FMU."""
    info = build_fmu("OmniWheels.Verification.NonlinearAlgebraicLoop")
    assert info.nonlinear_blocks == 1
    r = simulations.simulate("OmniWheels.Verification.NonlinearAlgebraicLoop", tolerance=TIGHT)
    # the implicit relation v = F/d + v_ref*sinh(F/F_ref) holds at every output point
    np.testing.assert_allclose(r["v"], r["F"] / 2.0 + 0.1 * np.sinh(r["F"]), atol=1e-9)


# ------------------------------------------------------------------ state events

@pytest.mark.parametrize("params", [{}, {"h0": 0.5, "c": 2e5}], ids=["defaults", "h0.5_c2e5"])
def test_bouncing_ball_events_located(params: dict[str, float], fmus: dict[str, Path]) -> None:
    events = EventLog()
    r = run("OmniWheels.Verification.BouncingBall", fmus, tol=1e-9, params=params, events=events)
    touch, lift = oracles.bouncing_ball_contacts(1.0, **params)[0]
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
    start, end = oracles.short_contact_interval()
    assert events.times[0] == pytest.approx(start, abs=1e-6)
    assert events.times[1] == pytest.approx(end, abs=1e-6)
    exact = oracles.short_contact(np.array([10.0]))
    assert r["x"][-1] == pytest.approx(exact["x"][0], abs=1e-5)
    assert r["v"][-1] == pytest.approx(exact["v"][0], rel=1e-6)


def test_assert_stops_the_fmu_with_its_message(fmus: dict[str, Path]) -> None:
    with pytest.raises(SimulationError, match=r"assertion failed at t = 0: ShortContact: needs v0 > 0.*v0 = -1"):
        run("OmniWheels.Verification.ShortContact", fmus, params={"v0": -1.0})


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
    "unsupported": ("package Bad\n model M\n  Real x(start=1, fixed=true); Real y;\n equation\n"
                    "  der(x) = -x;\n  y = delay(x, 0.1);\n end M;\nend Bad;\n",
                    UnsupportedConstructError, r"Bad\.M.*unsupported construct: delay\(\) \(.*package\.mo:6\)"),
    "singular": ("package Bad\n model M\n  Real x(start=1, fixed=true); Real a; Real b;\n equation\n"
                 "  der(x) = a;\n  a = 2*x;\n  a = 3*time;\n end M;\nend Bad;\n",
                 UnsupportedConstructError, r"Bad\.M.*structurally singular.*package\.mo:7: a = 3\*time.*variables: b"),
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
    r = simulations.simulate("OmniWheels.Verification.InertiaConstantTorque")
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(2.0)
    assert len(r.time) == 2001  # Interval=0.001 over 2 s, no events


def test_a_computed_parameter_cannot_be_set(fmus: dict[str, Path]) -> None:
    """inertia.J is bound to J: setting it would change nothing, so it is an error."""
    with pytest.raises(SimulationError, match=r"\['inertia.J'\] cannot be set: computed from other parameters"):
        run("OmniWheels.Verification.InertiaConstantTorque", fmus, params={"inertia.J": 5.0})
