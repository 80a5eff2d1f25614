"""Parameter sweeps on Dask (harness.outputs.sweep): a real scheduler and workers started here, and the local cluster.

The oracles: the same cases run one by one (simulate_cs on the same FMU, compared bit for bit), and closed
forms: the bouncing ball's deepest penetration and top speed (energy, d = 0), an oscillator's cos(w*T) and a
chain of decays sum(exp(-i*T)) whose length is structural (a build per value).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from harness import cli
from harness.checks import platforms
from harness.compiler import build_compiled
from harness.errors import HarnessError
from harness.modelica import library
from harness.outputs import sweep as sweep_module
from harness.outputs.sweep import SweepError, Table, sweep
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import SolverOptions

BALL = "OmniWheels.Verification.BouncingBall"
G = 9.81
STARTUP = 60.0  # s that a scheduler or a worker may take to come up on a busy machine
TIMING = ("rtf", "seconds", "worker")

USER_LIBRARY = """package SweepUser "A user's library outside OmniWheels"
  model Oscillator "Undamped mass on a spring: x = cos(sqrt(k/m)*t)"
    parameter Real k = 4 "Spring constant";
    parameter Real m = 1 "Mass";
    Real x(start = 1, fixed = true);
    Real v(start = 0, fixed = true);
  equation
    der(x) = v;
    m*der(v) = -k*x;
    annotation(experiment(StartTime = 0, StopTime = 1, Interval = 0.01, Tolerance = 1e-10));
  end Oscillator;
  model Chain "n independent decays der(x[i]) = -i*x[i] from 1: s = sum(exp(-i*t))"
    parameter Integer n = 2 "Length of the chain (an array size: structural)";
    Real x[n](each start = 1, each fixed = true);
    Real s;
  equation
    for i in 1:n loop
      der(x[i]) = -i*x[i];
    end for;
    s = sum(x);
    annotation(experiment(StartTime = 0, StopTime = 0.5, Interval = 0.01, Tolerance = 1e-10));
  end Chain;
end SweepUser;
"""


# ----------------------------------------------------------------- a cluster of separate processes


class Cluster:
    """``dask scheduler`` and ``dask worker`` processes on localhost, ended by :meth:`close`."""

    def __init__(self, folder: Path, workers: int) -> None:
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)
        self.env = {**os.environ, "PYTHONPATH": str(library.REPO_ROOT)}
        file = folder / "scheduler.json"
        self.scheduler = self._start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                     "--scheduler-file", str(file))
        deadline = time.monotonic() + STARTUP
        while not file.exists():
            if time.monotonic() > deadline or self.scheduler.poll() is not None:
                self.close()
                raise RuntimeError(f"dask scheduler did not start: {(folder / 'scheduler.log').read_text()[-2000:]}")
            time.sleep(0.2)
        import json

        self.address = json.loads(file.read_text())["address"]
        self.workers = [self._start("worker", self.address, "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                    "--name", f"w{k}", log=f"worker{k}") for k in range(workers)]
        self.wait_for(workers)

    def _start(self, *args: str, log: str | None = None) -> subprocess.Popen:
        out = (self.folder / f"{log or args[0]}.log").open("w")
        return subprocess.Popen([sys.executable, "-m", "dask", *args], env=self.env, stdout=out,
                                stderr=subprocess.STDOUT, cwd=library.REPO_ROOT)

    def client(self):
        from distributed import Client

        return Client(self.address, timeout=STARTUP)

    def wait_for(self, n: int) -> None:
        with self.client() as client:
            client.wait_for_workers(n, timeout=STARTUP)

    def close(self) -> None:
        # The workers hold nothing worth a graceful shutdown; the scheduler gets SIGTERM, then SIGKILL.
        for proc in getattr(self, "workers", []):
            proc.kill()
        self.scheduler.terminate()
        for proc in [*getattr(self, "workers", []), self.scheduler]:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=10)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Cluster]:
    c = Cluster(tmp_path_factory.mktemp("dask"), workers=2)
    try:
        yield c
    finally:
        c.close()


@pytest.fixture(scope="module")
def ball_fmu() -> Path:
    return build_compiled(BALL).fmu("3.0")


@pytest.fixture(scope="module")
def user_library(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("user") / "SweepUser"
    folder.mkdir()
    path = folder / "package.mo"
    path.write_text(USER_LIBRARY, encoding="utf-8")
    return path


def ball_options(stop_time: float) -> SolverOptions:
    return SolverOptions(0.0, stop_time, 0.001, 1e-6)


def serial_row(fmu: Path, options: SolverOptions, values: dict[str, float], outputs: list[str]) -> dict[str, float]:
    """The case run alone: final, min and max of each output, as the table has them."""
    result = simulate_cs(fmu, options, start_values=values, outputs=outputs)
    row = {}
    for name in outputs:
        row.update({f"{name}.final": result[name][-1], f"{name}.min": result[name].min(),
                    f"{name}.max": result[name].max()})
    return row


def assert_ball_physics(table: Table, rel: float, interval: float = 0.001) -> None:
    """Closed forms of the ball dropped from rest at h0 onto a spring c (d = 0, m = 1): energy m*g*h0 is kept.

    In contact it swings about the equilibrium depth m*g/c with the amplitude a = depth - m*g/c and the angular
    frequency w = sqrt(c/m); an output grid of ``interval`` can miss the bottom by up to a*(1 - cos(w*interval/2)).
    """
    c, h0 = table["c"], table["h0"]
    depth = (G + np.sqrt(G ** 2 + 2 * c * G * h0)) / c  # m*g*(h0 + depth) = c*depth^2/2
    top_speed = np.sqrt(2 * G * h0 + G ** 2 / c)  # at the equilibrium depth
    w = np.sqrt(c)
    amplitude = depth - G / c
    miss = 1 - np.cos(w * interval / 2)
    assert np.all(np.abs(table["h.min"] + depth) <= amplitude * miss + rel * depth)
    assert np.all(np.abs(table["v.min"] + top_speed) <= amplitude * w * miss + rel * top_speed)
    assert np.all(table["h.min"] >= -depth * (1 + rel)) and np.all(table["v.min"] >= -top_speed * (1 + rel))


def assert_equals_serial(table: Table, fmu: Path, options: SolverOptions, params: list[str],
                         outputs: list[str]) -> None:
    for row in table.rows:
        assert row["status"] == "ok", row
        alone = serial_row(fmu, options, {p: row[p] for p in params}, outputs)
        assert {k: row[k] for k in alone} == alone  # bit for bit


# ----------------------------------------------------------------- tests


@pytest.mark.parametrize("where", ["scheduler", "local"])
def test_table_equals_serial_runs_and_the_closed_form(where: str, cluster: Cluster, ball_fmu: Path,
                                                      tmp_path: Path) -> None:
    """4 cases on the separate-process cluster, or on the default local cluster of 2 workers."""
    place = {"scheduler": cluster.address} if where == "scheduler" else {"workers": 2}
    table = sweep(BALL, {"c": "1e4,1e5", "h0": "0.5:1:2"}, outputs=["h", "v"], stop_time=1.0, out=tmp_path,
                  progress=False, **place)
    assert len(table) == 4 and list(table["case"]) == [0, 1, 2, 3]
    assert table.columns[:4] == ["case", "c", "h0", "status"]
    assert sorted(zip(table["c"], table["h0"], strict=False)) == [(1e4, 0.5), (1e4, 1.0), (1e5, 0.5), (1e5, 1.0)]
    assert_equals_serial(table, ball_fmu, ball_options(1.0), ["c", "h0"], ["h", "v"])
    assert_ball_physics(table, rel=1e-4)
    written = Table.read_csv(tmp_path / "results.csv")
    assert [{k: r[k] for k in written.columns if k not in TIMING} for r in written.rows] == \
        [{k: r.get(k, "") for k in written.columns if k not in TIMING} for r in table.rows]
    assert sorted(p.name for p in (tmp_path / "plots").glob("*.png")) == ["c.png", "h0.png"]


def test_a_killed_worker_loses_no_case(ball_fmu: Path, tmp_path: Path) -> None:
    """SIGKILL the other worker when the first case comes in (it is busy with its own first case): its cases
    are rerun on the survivor and the table is the serial one.

    The callback kills by process only: a second client asking the scheduler from inside the sweep's
    result loop meets that loop's asyncio objects (distributed 2026.8: "bound to a different event loop").
    """
    own = Cluster(tmp_path / "dask", workers=2)
    with own.client() as watcher:
        pids = watcher.run(os.getpid)  # worker address -> its process id, asked before the sweep
    processes = {address: next(p for p in own.workers if p.pid == pid) for address, pid in pids.items()}
    killed: dict[str, object] = {}

    def kill_the_other_worker(record: dict) -> None:
        if killed:
            return
        other = next(address for address in processes if address != record["worker"])
        processes[other].kill()
        processes[other].wait(timeout=15)
        killed.update(name=other, first=record["case"])

    try:
        # 100 s of bouncing per case (a few tenths of a second of work), so that both workers are busy at the start
        table = sweep(BALL, {"c": "1e4,1e5", "h0": "0.5,0.75,1,1.25"}, outputs=["h", "v"], stop_time=100.0,
                      out=tmp_path / "out", scheduler=own.address, progress=kill_the_other_worker)
    finally:
        own.close()
    assert killed, "no case came in"
    assert len(table) == 8 and set(table["status"]) == {"ok"}, [r.get("error") for r in table.rows
                                                                  if r["status"] != "ok"]
    on_killed = [r["case"] for r in table.rows if r["worker"] == killed["name"]]
    assert len(on_killed) <= 1  # at most the case it had finished as the first one came in
    assert sum(r["worker"] != killed["name"] for r in table.rows) >= 7  # the survivor ran the rest
    assert_equals_serial(table, ball_fmu, ball_options(100.0), ["c", "h0"], ["h", "v"])
    assert_ball_physics(table, rel=2e-3)


def test_a_stopped_sweep_resumes_without_rerunning_finished_cases(cluster: Cluster, tmp_path: Path) -> None:
    args = dict(params={"c": "1e4,1e5", "h0": "0.5,1"}, outputs=["h"], stop_time=1.0, out=tmp_path,
                scheduler=cluster.address)
    first = sweep(BALL, **args, progress=False)
    journal = tmp_path / "cases.jsonl"
    lines = journal.read_text().splitlines()
    kept = [line for line in lines if '"case": 1,' not in line and '"case": 2,' not in line]
    journal.write_text("\n".join(kept) + "\n" + lines[0][:25])  # as if stopped while writing a line
    ran: list[int] = []
    again = sweep(BALL, **args, progress=lambda record: ran.append(record["case"]))
    assert sorted(ran) == [1, 2]
    strip = [{k: v for k, v in r.items() if k not in TIMING} for r in first.rows]
    assert [{k: v for k, v in r.items() if k not in TIMING} for r in again.rows] == strip
    ran.clear()
    sweep(BALL, **args, progress=lambda record: ran.append(record["case"]))
    assert ran == []
    with pytest.raises(SweepError, match=rf"{tmp_path}.*another sweep.*params"):
        sweep(BALL, **{**args, "params": {"c": "1e4"}}, progress=False)


def test_a_failing_case_is_recorded_and_the_sweep_goes_on(cluster: Cluster, tmp_path: Path) -> None:
    table = sweep(BALL, {"solver.tolerance": "1e-6,-1", "h0": "1"}, outputs=["h"], stop_time=1.0, out=tmp_path,
                  scheduler=cluster.address, progress=False)
    ok, failed = table.rows
    assert ok["status"] == "ok" and not ok.get("error")
    assert failed["status"] == "failed" and "tolerance" in failed["error"] and BALL in failed["error"]
    assert math.isnan(table["h.min"][1]) and table["h.min"][0] < 0


def test_a_user_model_with_a_structural_parameter(cluster: Cluster, user_library: Path, tmp_path: Path) -> None:
    """Outside the library: k at run time against cos(sqrt(k)*T); the array size n, a build per value."""
    table = sweep("SweepUser.Oscillator", {"k": "x0.25,1,2.25"}, outputs=["x"], out=tmp_path / "osc",
                  library_file=user_library, scheduler=cluster.address, progress=False)
    np.testing.assert_allclose(table["k"], [0.25, 1, 2.25])  # factors of the default k = 4
    np.testing.assert_allclose(table["x.final"], np.cos(np.sqrt(4 * table["k"]) * 1.0), atol=1e-6)
    chain = sweep("SweepUser.Chain", {"n": "1:3:3"}, outputs=["s"], out=tmp_path / "chain",
                  library_file=user_library, scheduler=cluster.address, progress=False)
    assert list(chain["status"]) == ["ok"] * 3
    expected = [sum(math.exp(-i * 0.5) for i in range(1, n + 1)) for n in (1, 2, 3)]
    np.testing.assert_allclose(chain["s.final"], expected, rtol=1e-6)
    np.testing.assert_allclose(chain["s.min"], expected, rtol=1e-6)  # every decay falls
    np.testing.assert_allclose(chain["s.max"], [1, 2, 3])  # the start


def test_a_platform_case_measures_its_tracking_against_the_kinematic_reference(cluster: Cluster,
                                                                                tmp_path: Path) -> None:
    model = "OmniWheels.Examples.MecanumZigzag"
    table = sweep(model, {"platform.rLoad[1]": "0.2"}, stop_time=1.0, out=tmp_path, scheduler=cluster.address,
                  progress=False)
    (row,) = table.rows
    assert row["status"] == "ok", row
    fmu = build_compiled(model).fmu("3.0")
    result = simulate_cs(fmu, SolverOptions(0.0, 1.0, 0.01, 1e-8), start_values={"platform.rLoad[1]": 0.2})
    setup = platforms.setup_of(fmu, {"platform.rLoad[1]": 0.2})
    _, metrics = platforms.evaluate(result, setup)
    assert row["position_error"] == pytest.approx(metrics.relative_position_error, rel=1e-9)
    assert 0 < row["position_error"] < 0.01 and row["k"] == 1  # single-roller wheels: plain eq. (8)
    assert row["slip_rms"] == pytest.approx(metrics.rms_wheel_speed_error, rel=1e-9)
    assert row["peak_wheel_load"] == pytest.approx(platforms.wheel_signals(result, "Fz", 4).max(), rel=1e-9)
    assert row["k_fitted"] == pytest.approx(1, abs=0.02)  # the path of single-roller wheels is eq. (8)'s


# ----------------------------------------------------------------- bad input


@pytest.mark.parametrize("params, message", [
    ({"cc": "1,2"}, rf"model {BALL}: no parameter named 'cc'; did you mean c\b"),
    ({"c": "5:5"}, r"--param c=5:5: empty range"),
    ({"c": ""}, r"--param c=: no values given"),
    ({"c": "1e4,stiff"}, r"--param c=1e4,stiff: 'stiff' is not a number"),
    ({"c": "1e4:1e5"}, r"--param c: lo:hi is a range to sample: give --samples N"),
    ({"c": "1:2:x"}, r"--param c=1:2:x: n in lo:hi:n must be a whole number"),
])
def test_bad_parameters_are_named(params: dict, message: str, tmp_path: Path) -> None:
    with pytest.raises(SweepError, match=message):
        sweep(BALL, params, out=tmp_path, workers=1, progress=False)
    assert not (tmp_path / "cases.jsonl").exists()


def test_an_unreachable_scheduler_is_named(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setattr(sweep_module, "SCHEDULER_TIMEOUT", 2.0)
    with pytest.raises(SweepError, match=r"cannot reach the Dask scheduler at 'tcp://127.0.0.1:9'"):
        sweep(BALL, {"c": "1e4"}, out=tmp_path, scheduler="tcp://127.0.0.1:9", progress=False)


@pytest.mark.parametrize("model", ["OmniWheels.Examples.BaseClasses.PartialMecanumExample", "OmniWheels.NoSuchModel"])
def test_a_model_without_a_compiled_fmu_is_named(model: str, tmp_path: Path) -> None:
    with pytest.raises(HarnessError, match=rf"model '?{model}"):
        sweep(model, {"platform.R": "0.1"}, out=tmp_path, workers=1, progress=False)


def test_the_cli_exits_2_on_bad_values_and_1_on_an_unknown_parameter(tmp_path: Path,
                                                                      capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["sweep", BALL, "--param", "c=1,two", "--out", str(tmp_path)]) == 2
    assert "'two' is not a number" in capsys.readouterr().err
    assert cli.main(["sweep", BALL, "--param", "nope=1", "--out", str(tmp_path)]) == 1
    assert "no parameter named 'nope'" in capsys.readouterr().err


def test_lhs_samples_cover_each_range_once_per_stratum() -> None:
    """Latin hypercube: each of N equal bins of every range holds exactly one of the N samples."""
    axes = [sweep_module.parse_values("a", "0:1"), sweep_module.parse_values("b", "-2:2"),
            sweep_module.parse_values("n", "3,4")]
    cases = sweep_module.plan(axes, samples=10, seed=3)
    assert len(cases) == 20 and [c["n"] for c in cases] == [3.0] * 10 + [4.0] * 10
    for name, low, high in (("a", 0, 1), ("b", -2, 2)):
        values = np.array([c[name] for c in cases[:10]])
        assert sorted(((values - low) / (high - low) * 10).astype(int)) == list(range(10))
    assert cases == sweep_module.plan(axes, samples=10, seed=3)
    assert cases != sweep_module.plan(axes, samples=10, seed=4)


def test_harness_sweep_is_the_api() -> None:
    import harness

    assert callable(harness.outputs.sweep) and harness.outputs.sweep.sweep is sweep
