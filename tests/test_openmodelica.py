"""Tests of the OpenModelica backend.

The tests marked ``openmodelica`` need ``omc``: ``make test`` leaves them out
(CI has no OpenModelica) and ``make test-openmodelica`` runs them, failing
where ``omc`` is missing (tests/conftest.py); the others run everywhere.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import simulations

from harness.checks import om_check
from harness.errors import HarnessError, UnknownModelError
from harness.modelica import library
from harness.result import Result
from harness.routes import openmodelica

needs_omc = pytest.mark.openmodelica

MODEL = "OmniWheels.Verification.InertiaConstantTorque"
TAU, J = 3.0, 2.0  # the model's defaults


@pytest.fixture(scope="module")
def om_fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The FMU of the model built once by omc for this module."""
    return openmodelica.build_fmu(MODEL, tmp_path_factory.mktemp("om-fmu"))


@needs_omc
def test_fmu_is_built_and_valid(om_fmu: Path) -> None:
    from fmpy.validation import validate_fmu

    assert om_fmu.is_file() and om_fmu.suffix == ".fmu"
    assert validate_fmu(str(om_fmu)) == []


@needs_omc
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_fmu_matches_closed_form(om_fmu: Path, fmi_type: str) -> None:
    from fmpy import simulate_fmu

    res = simulate_fmu(
        str(om_fmu),
        fmi_type=fmi_type,
        stop_time=2.0,
        output_interval=1e-3,
        relative_tolerance=1e-8,
        output=["inertia.w"],
    )
    t, w = res["time"], res["inertia.w"]
    exact = TAU / J * t
    assert t[-1] == pytest.approx(2.0)
    assert np.max(np.abs(w - exact)) <= 1e-6 * np.max(np.abs(exact))


# Simulation through omc is checked against the closed forms in test_verification.py.


def test_availability_is_explained() -> None:
    assert openmodelica.available() == (openmodelica.unavailable_reason() == "")


def test_unknown_model_is_rejected_before_running_omc(tmp_path: Path) -> None:
    with pytest.raises(UnknownModelError):
        openmodelica.build_fmu(MODEL + "X", tmp_path)
    with pytest.raises(UnknownModelError):
        openmodelica.simulate(MODEL + "X")


# ------------------------------------------------------------------ every model in OpenModelica against the fmu route

EVERY_MODEL = [c.name for c in library.simulatable_models()]
SIMULATION_LIMIT = 60.0  # seconds of OpenModelica's simulation of one model (the check)


@needs_omc
@pytest.mark.parametrize("model", EVERY_MODEL, ids=lambda m: m.rsplit(".", 1)[-1])
def test_model_agrees_with_the_fmu_route(model: str) -> None:
    """OpenModelica's defaults: the stop time within a minute, every signal in the tube, event rows paired."""
    outcome = om_check.check(model)
    assert outcome.ok, outcome.describe()
    assert outcome.end_time == pytest.approx(outcome.stop_time)
    assert outcome.simulation_seconds is not None and outcome.simulation_seconds <= SIMULATION_LIMIT, \
        outcome.describe()


def test_check_without_omc_says_how_to_get_it(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("OMC", raising=False)
    with pytest.raises(HarnessError, match="docs/openmodelica.md"):
        om_check.main([MODEL])


# the comparison itself, on results written out by hand: a unit step at t = 0.5, output every 0.1 s

def _step(event_time: float, right_value: float = 1.0, offset: float = 0.0) -> Result:
    t = [0.0, 0.1, 0.2, 0.3, 0.4, event_time, event_time, 0.6, 0.7, 0.8]
    y = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, right_value, 1.0, 1.0, 1.0]
    return Result(np.array(t), {"y": np.array(y) + offset, "der(y)": np.zeros(len(t))})


def test_event_rows_are_paired_left_with_left_and_right_with_right() -> None:
    worst, signals, events, paired = om_check.compare(_step(0.5 + 1.5e-12), _step(0.5), interval=0.1)
    assert (signals, events, paired) == (1, 1, 1)  # der(...) is not compared
    assert worst is not None and worst.value == 0.0


def test_a_right_limit_with_the_old_branch_is_found_where_the_tube_sees_nothing() -> None:
    """The fmu route's row after the event still at 0 (the defect of issue 16): the tube holds, the pair does not."""
    worst, *_ = om_check.compare(_step(0.5), _step(0.5, right_value=0.0), interval=0.1)
    assert worst is not None and (worst.kind, worst.signal, worst.time) == ("event", "y", 0.5)
    assert worst.value == pytest.approx(1.0)  # the whole range of the step


def test_an_offset_outside_the_window_is_measured_in_range() -> None:
    worst, *_ = om_check.compare(_step(0.5, offset=0.01), _step(0.5), interval=0.1)
    assert worst is not None and worst.value == pytest.approx(0.01)
    assert om_check.event_instants(_step(0.5)).tolist() == [5]


def test_table_of_the_check_with_a_stand_in_for_omc(monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    """check/main end to end without omc: OpenModelica's result stood in by the fmu route's, once as it is,
    once with its right-limit rows replaced by the left ones (a bouncing ball whose force does not jump)."""

    model = "OmniWheels.Verification.BouncingBall"
    exact = simulations.simulate(model, params={"d": 100.0})
    stale = Result(exact.time.copy(), {k: v.copy() for k, v in exact.signals.items()})
    lefts = om_check.event_instants(stale)
    for values in stale.signals.values():
        values[lefts + 1] = values[lefts]
    answers = iter([exact, stale])
    monkeypatch.setattr(openmodelica, "available", lambda: True)
    monkeypatch.setattr(openmodelica, "simulate", lambda name, timeout: next(answers))
    monkeypatch.setattr(om_check.routes, "simulate", lambda name, route: exact)
    assert om_check.main([model, model]) == 1
    table = capsys.readouterr().out.splitlines()
    assert table[1].endswith("ok") and table[2].endswith("FAILED") and "(event)" in table[2]
    assert table[-1].startswith("1 of 2 models agree")
