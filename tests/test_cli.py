"""The command line as fmpy's users know it: start values, chosen outputs, an output file, info, an FMU file.

The bouncing ball in free fall is the oracle: h(t) = h0 - g t^2/2 until it reaches the ground at
t = sqrt(2 h0/g), with h0 set on the command line.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from test_compiled_fmu import SCALES  # a decay beside a fast oscillator, a user's own package

from harness import cli
from harness.checks import oracles
from harness.compiler import build_compiled
from harness.result import Result

BALL = "OmniWheels.Verification.BouncingBall"
G, H0 = 9.81, 0.5
FALL = math.sqrt(2 * H0 / G)  # the first touch-down


def free_fall(t: np.ndarray) -> np.ndarray:
    return H0 - G * t**2 / 2


@pytest.fixture(scope="module")
def ball_fmu() -> Path:
    return build_compiled(BALL).fmu("3.0")


@pytest.mark.parametrize("route", ["cs", "fmu"])
def test_start_value_output_variables_and_output_file(tmp_path: Path, route: str) -> None:
    out = tmp_path / "sub" / "ball.csv"
    code = cli.main(["simulate", BALL, "--route", route, "--start-value", "h0", str(H0), "--output-variables", "h",
                     "--output-file", str(out), "--start-time", "0", "--stop-time", "0.3",
                     "--output-interval", "0.01"])
    assert code == 0
    r = Result.from_csv(out)
    assert r.names == ["h"]  # only what was asked for
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(0.3)
    assert np.diff(r.time).max() == pytest.approx(0.01)
    np.testing.assert_allclose(r["h"], free_fall(r.time), atol=1e-6)


@pytest.mark.parametrize("route", ["cs", "fmu"])
def test_an_fmu_file_is_simulated_as_it_stands(tmp_path: Path, ball_fmu: Path, route: str) -> None:
    out = tmp_path / "ball.csv"
    assert cli.main(["simulate", str(ball_fmu), "--route", route, "--param", f"h0={H0}", "--stop-time",
                     f"{FALL:.6f}", "--output-file", str(out)]) == 0
    r = Result.from_csv(out)
    np.testing.assert_allclose(r["h"], free_fall(r.time), atol=1e-6)
    assert r["h"][-1] == pytest.approx(0.0, abs=1e-5)


def test_info_lists_what_a_master_sees(capsys: pytest.CaptureFixture[str], ball_fmu: Path) -> None:
    for target in (BALL, str(ball_fmu)):
        assert cli.main(["info", target]) == 0
        text = capsys.readouterr().out
        assert "FMI 3.0 OmniWheels.Verification.BouncingBall" in text
        assert "Model Exchange" in text and "Co-Simulation" in text
        assert "h0" in text and "parameters (" in text


@pytest.mark.parametrize("argv, message", [
    (["simulate", BALL, "--param", "h0=high"], "--param h0: 'high' is not a number"),
    (["simulate", BALL, "--start-value", "h0", "high"], "--start-value h0: 'high' is not a number"),
    (["simulate", BALL, "--param", "h0"], "--param expects name=value"),
    (["simulate", BALL, "--route", "native", "--output-variables", "h"], "needs the fmu or the cs route"),
    (["simulate", BALL, "--route", "fmu", "--step-limits"], "--step-limits needs the cs route"),
])
def test_a_usage_error_exits_2_naming_it(capsys: pytest.CaptureFixture[str], argv: list[str],
                                          message: str) -> None:
    assert cli.main(argv) == 2
    assert message in capsys.readouterr().err


def test_the_readmes_python_example_runs_as_printed(capsys: pytest.CaptureFixture[str]) -> None:
    """The README's route interface from Python: the ball it simulates lands where the closed form says."""
    text = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
    code = text.split("The same from Python:", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    namespace: dict[str, object] = {}
    exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102 - our own README's example
    result = namespace["result"]
    assert isinstance(result, Result) and result.time[-1] == pytest.approx(2.0)
    exact = oracles.evaluate("OmniWheels.Verification.BouncingBall", result.time, c=2e5)
    np.testing.assert_allclose(result["h"], exact["h"], atol=1e-3)
    printed = capsys.readouterr().out.split()
    assert float(printed[0]) == pytest.approx(float(result["h"][-1])) and float(printed[1]) > 0


def test_step_limits_of_a_users_own_model(capsys: pytest.CaptureFixture[str], write_mo, tmp_path: Path) -> None:
    """--step-limits on a model outside the library: the 5 Hz oscillator, not the decay beside it, sets the steps
    (its derivatives are omega^k times larger), and the counts add up to the steps of --stats."""
    library = write_mo("Scales", SCALES)
    assert cli.main(["simulate", "Scales.SlowAndFast", "--library", str(library), "--stats", "--step-limits",
                     "--out", str(tmp_path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    steps = int(float(next(line.split()[1] for line in lines if line.split()[:1] == ["steps"])))
    counted = {line.split()[0]: int(line.split()[1]) for line in lines[lines.index(next(
        line for line in lines if "steps set by" in line)) + 1:]}
    assert sum(counted.values()) == steps
    assert set(counted) <= {"x", "v", "slow"} and counted.get("slow", 0) <= 0.01 * steps
