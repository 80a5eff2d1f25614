"""Regression runs against the reference results (issue 9): every example within its tube, and a change caught.

A reference result is a guard against unintended change, not a proof: these
tests only check that the guard works (it passes on the library as it is, and
fails, naming the signal and the time, when an example's parameter moves by
5%) and that a missing or broken reference is a clear error.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness import cli, routes
from harness.checks import regress
from harness.errors import HarnessError
from harness.modelica import library
from harness.outputs.plots import plot_outside_tube
from harness.result import Result

EXAMPLES = regress.default_models()
RIG = "OmniWheels.Wheels.Examples.SingleRollerWheelOnRig"


def test_every_example_has_a_reference() -> None:
    assert len(EXAMPLES) >= 25
    for model in EXAMPLES:
        reference, signals = regress.load_reference(model)
        assert len(signals) >= 2 and all(s in reference for s in signals)


@pytest.mark.parametrize("model", EXAMPLES, ids=[m.rsplit(".", 2)[-2] + "." + m.rsplit(".", 1)[-1] for m in EXAMPLES])
def test_example_stays_within_its_reference_tube(model: str) -> None:
    outcome = regress.check(model, simulations.run(model))
    assert outcome.ok, "\n".join(outcome.failures)


@pytest.mark.parametrize("parameter", ["speed", "spin"])
def test_a_five_percent_change_fails_naming_the_signal_and_the_time(parameter: str, tmp_path: Path) -> None:
    value = {"speed": 1.0, "spin": 10.0}[parameter] * 1.05
    result = simulations.run(RIG, {parameter: value})
    outcome = regress.check(RIG, result)
    assert not outcome.ok
    failure = outcome.failures[0]
    signal = failure.split(":", 1)[0]
    assert signal in outcome.signals
    assert "outside the tube" in failure and "worst at t=" in failure
    assert signal in outcome.failing
    pictures = plot_outside_tube(result, outcome.reference, outcome.failing, regress.TUBE_TOL, tmp_path)
    assert len(pictures) == len(outcome.failing) and all(p.is_file() for p in pictures)


@pytest.fixture
def copied_reference(tmp_path: Path) -> Path:
    """The reference folder of the rig, copied under tmp_path/ReferenceResults."""
    root = tmp_path / "ReferenceResults"
    source = regress.reference_dir(RIG)
    shutil.copytree(source, regress.reference_dir(RIG, root))
    return root


def test_missing_reference_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(regress.ReferenceError) as info:
        regress.check(RIG, simulations.run(RIG), root=tmp_path)
    assert "has no reference result" in str(info.value)
    assert "regress --update" in str(info.value)


@pytest.mark.parametrize("damage, message", [
    ("listing", "malformed comparisonSignals.txt"),
    ("column", "no column(s) wheel.fFw"),
    ("number", "malformed data row"),
])
def test_malformed_reference_is_a_clear_error(copied_reference: Path, damage: str, message: str) -> None:
    folder = regress.reference_dir(RIG, copied_reference)
    csv = folder / "SingleRollerWheelOnRig.csv"
    if damage == "listing":
        (folder / "comparisonSignals.txt").write_text("wheel.fFw\ntime\n", encoding="utf-8")
    elif damage == "column":
        lines = csv.read_text(encoding="utf-8").splitlines()
        lines[0] = lines[0].replace('"wheel.fFw"', '"wheel.fFwRenamed"')
        csv.write_text("\n".join(lines) + "\n", encoding="utf-8")
    else:
        lines = csv.read_text(encoding="utf-8").splitlines()
        lines[5] = lines[5].replace(",", ",x", 1)
        csv.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(regress.ReferenceError) as info:
        regress.load_reference(RIG, copied_reference)
    assert message in str(info.value)
    assert isinstance(info.value, HarnessError)


def test_update_says_what_moved(copied_reference: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def simulate_faster(model: str, route: str, options: routes.Options) -> Result:
        experiment = library.get_class(model).experiment
        assert experiment is not None and options.tolerance == experiment.rtol / regress.TIGHTER
        return simulations.run(model, {"speed": 1.05})

    monkeypatch.setattr(routes, "simulate", simulate_faster)
    csv, changes = regress.update(RIG, root=copied_reference)
    assert csv.is_file()
    worst = max(changes, key=lambda c: c.relative)
    assert worst.relative > regress.TUBE_TOL  # the 5% faster carrier moved a signal out of the old tube
    reference, signals = regress.load_reference(RIG, copied_reference)
    assert regress.check(RIG, simulations.run(RIG, {"speed": 1.05}), root=copied_reference).ok


def test_cli_regress_reports_each_model(capsys) -> None:
    assert cli.main(["regress", RIG]) == 0
    out = capsys.readouterr().out
    assert RIG in out and "ok" in out and "1 of 1 models within their reference's tube" in out


def _step_response(event_time: float, scale: float = 1.0) -> Result:
    """A unit step at event_time on a 10 ms grid, the event instant sampled twice (as the FMU routes write it)."""
    grid = np.round(np.arange(0.0, 1.0 + 1e-12, 0.01), 12)
    before, after = grid[grid < event_time], grid[grid > event_time]
    time = np.concatenate([before, [event_time, event_time], after])
    value = scale * np.concatenate([np.zeros(len(before)), [0.0, 1.0], np.ones(len(after))])
    return Result(time, {"y": value})


def test_an_event_a_microsecond_apart_is_no_difference_but_a_changed_value_is() -> None:
    reference = _step_response(0.4321)
    moved = regress._changes(_step_response(0.4321 + 1e-6), reference, ["y"])[0]
    assert moved.relative < 1e-12  # interpolating across the jump would have said 100% of the range
    scaled = regress._changes(_step_response(0.4321, scale=1.05), reference, ["y"])[0]
    assert scaled.relative == pytest.approx(0.05) and scaled.at_time > 0.4321
