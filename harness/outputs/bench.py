"""Benchmark (``make bench``): what each route costs on every example, the roller-count sweep, MuJoCo beside it.

For every example and route (:mod:`harness.routes`): build time, wall time of
the simulation (median of ``--repeat``, default 5; the cs route's integration
as the route times it, without unpacking the FMU), real-time factor (model
time / wall time), states and event indicators; for the platform examples also
the trajectory error against the kinematic reference (eqs. 8/9; the
finite-roller k(n) one for individual-roller Mecanum wheels), printed next to
the time.  A platform's run records what that error is computed from (the
pose, the body speeds, the wheel signals: ``sweep.platform_signals``), as a
user records what they look at; the FMU evaluates its other variables only
when they are read.  Then the cost of the individual-roller forklift (cs route, 10 s of
the zigzag) for nRollers = 3..16 (below 5 with shorter spokes, see
:func:`sweep_modifiers`), as a plot; then MuJoCo models of the same
forklift and kiwi platform with roller bodies (:mod:`harness.outputs.mujoco_models`,
bench-only dependency), run in the same process, with the ratio of real-time
factors and each one's deviation from eqs. (8)/(9) and from the finite-roller
reference; the ratio is one of medians of ``--repeat`` runs of each side taken
in turn (:func:`interleaved`: the machine's load drifts, by a factor of two
within a minute on a busy one, and so falls on both sides alike); MuJoCo's step is chosen as its users would
(:func:`harness.outputs.mujoco_models.choose_timestep`) and printed.  At the end one
table of the cs route (states, steps, RHS, Jacobians, events, wall, RTF, error
vs reference, the RTFs of the runs in turn with MuJoCo's step, the ratio; ``build/bench/table.md``) and a
profile of one run of each of ``--profile MODEL ...`` (default: the four
examples beside MuJoCo) that records every variable: the right-hand sides, the root function,
the Jacobian, the linear algebra and the outputs' evaluation from the runtime's
clocks (``solver.*Seconds``), reading the outputs from a second run that records
the states only, and CVODE's own work as the rest; with it, where the steps go:
the share of them taken in the 50 ms after each event (the hand-overs) against
the steps per second between (:func:`step_density`), and which states set them, the one with the largest
weighted local error in each step (:func:`step_limits`).  Then the throughput of
:mod:`harness.outputs.sweep` (cases per second on a
local Dask cluster of 1 and of 2 workers, ``--sweep-cases`` cases of
MecanumStraight varying the load) and its overhead per case against a bare
``simulate_cs`` of the same FMU.  Everything goes into
``build/bench/bench.json`` and ``build/bench/rollers.png``.

``--smoke`` (``make bench-smoke``, for CI): one short example, the cs route,
no sweep, no MuJoCo, no Dask.  Speed is measured here, never asserted in the tests.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import re
import shutil
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from harness import routes
from harness.checks import platforms
from harness.checks.kinematics import (
    MecanumGeometry,
    finite_roller_factor,
    integrate_pose,
    tracking_metrics,
    turn_while_translate,
)
from harness.compiler import frontend, read_resource
from harness.errors import HarnessError
from harness.modelica import library
from harness.outputs.sweep import END_RADIUS_SHARE, CaseSpec, platform_signals, roller_modifiers, run_case
from harness.outputs.sweep import sweep as run_sweep
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import SolverOptions

OUT = library.REPO_ROOT / "build" / "bench"
SWEEP_MODEL = "OmniWheels.Examples.MecanumZigzagRollers"
MANOEUVRE = 10.0  # s of the paper's zigzag
INTERVAL = 0.01
SMOKE_MODEL = "OmniWheels.Examples.MecanumStraight"
BENCH_ROUTES = ("native", "fmu", "cs")
# Against MuJoCo: the forklift with massless rollers, with roller inertia and with single-roller wheels (all
# against the one MuJoCo forklift with roller bodies), the kiwi.
MUJOCO_MODELS = ("OmniWheels.Examples.MecanumZigzagRollers", "OmniWheels.Examples.MecanumZigzagRollerInertia",
                 "OmniWheels.Examples.MecanumZigzag", "OmniWheels.Examples.KiwiZigzagRollers")


@dataclass
class Row:
    model: str
    route: str
    model_time: float
    build_s: float | None = None
    wall_s: float | None = None  # median
    states: int | None = None
    event_indicators: int | None = None
    position_error: float | None = None  # max position error / path length
    heading_error_deg: float | None = None
    position_error_plain: float | None = None  # against plain eqs. (8)/(9), without the finite-roller factor
    stats: dict[str, float] = field(default_factory=dict)
    error: str | None = None

    @property
    def rtf(self) -> float | None:
        return None if not self.wall_s else self.model_time / self.wall_s


def _timed(build: routes.Build, options: routes.Options) -> tuple[float, object]:
    t0 = time.perf_counter()
    result = routes.simulate(build, build.route, options)
    wall = time.perf_counter() - t0
    return float(result.stats.get("integration_seconds", wall)), result


def _tracking(result, build: routes.Build | None) -> tuple[float | None, float | None, float | None]:
    """Position error / path and heading error (deg) against the reference kinematics of the example
    (k(n) for individual-roller Mecanum wheels), and the position error against plain eqs. (8)/(9)."""
    if build is None or build.fmu is None:
        return None, None, None
    if not platforms.is_platform_example(platforms.parameters_of(build.fmu)):
        return None, None, None
    setup = platforms.setup_of(build.fmu)
    try:
        _, metrics = platforms.evaluate(result, setup)
        _, plain = platforms.evaluate(result, replace(setup, reference=setup.geometry))
    except KeyError:
        return None, None, None
    return metrics.relative_position_error, metrics.max_heading_error_deg, plain.relative_position_error


def _recording(build: routes.Build, options: routes.Options) -> routes.Options:
    """A platform's run records what its row is computed from (the pose, speeds and wheel signals), as a user
    records what they look at; every other variable stays available on request."""
    if build.fmu is not None and platforms.is_platform_example(platforms.parameters_of(build.fmu)):
        return replace(options, outputs=platform_signals(build.fmu))
    return options


def _seconds(build: routes.Build, options: routes.Options) -> float:
    return _timed(build, options)[0]


def _mujoco_seconds(parameters: dict[str, float], setup: platforms.PlatformSetup, n_rollers: int,
                    timestep: float) -> float:
    from harness.outputs import mujoco_models

    return mujoco_models.run(parameters, setup, n_rollers, MANOEUVRE, INTERVAL, timestep).seconds


def interleaved(ours: Callable[[], float], theirs: Callable[[], float], repeat: int) -> tuple[float, float]:
    """The medians of ``repeat`` timings of each, taken in turn (ours, theirs, ours, ...): a change in the
    machine's load during the bench then falls on both sides of the ratio alike."""
    walls: tuple[list[float], list[float]] = ([], [])
    for _ in range(max(1, repeat)):
        walls[0].append(ours())
        walls[1].append(theirs())
    return statistics.median(walls[0]), statistics.median(walls[1])


def measure(model: str, route: str, repeat: int, options: routes.Options, stop_time: float) -> Row:
    row = Row(model, route, stop_time)
    try:
        build = routes.prepare(model, route, options)
        row.build_s = build.seconds
        row.states, row.event_indicators = build.states, build.event_indicators
        options = _recording(build, options)
        walls, result = [], None
        for _ in range(repeat):
            wall, result = _timed(build, options)
            walls.append(wall)
        row.wall_s = statistics.median(walls)
        row.stats = {k: float(v) for k, v in getattr(result, "stats", {}).items()}
        cs_build = build if build.fmu is not None else None
        if cs_build is None:
            try:
                cs_build = routes.prepare(model, "cs", options)
            except HarnessError:
                cs_build = None
        row.position_error, row.heading_error_deg, row.position_error_plain = _tracking(result, cs_build)
    except HarnessError as error:
        row.error = str(error).splitlines()[0]
    return row


# The roller geometry of the sweep lives in harness.outputs.sweep, whose nRollers sweeps use it too.
sweep_modifiers = roller_modifiers
__all__ = ["END_RADIUS_SHARE", "sweep_modifiers", "main"]


def sweep(counts: list[int], repeat: int) -> list[dict]:
    """cs-route cost of the individual-roller forklift against nRollers."""
    out = []
    defaults = frontend.parameter_values(SWEEP_MODEL)
    for n in counts:
        options = routes.Options(stop_time=MANOEUVRE, modifiers=sweep_modifiers(n, defaults))
        row = measure(SWEEP_MODEL, "cs", repeat, options, MANOEUVRE)
        out.append({"nRollers": n, "modifiers": dict(options.modifiers), **asdict(row), "rtf": row.rtf})
        _print_row(row, f"nRollers={n}")
    return out


THROUGHPUT_MODEL = SMOKE_MODEL
THROUGHPUT_LOAD = "platform.mLoad"


def sweep_throughput(cases: int, out: Path) -> dict:
    """Cases per second of harness.outputs.sweep on 1 and 2 local workers; its overhead per case over a bare run.

    The rate is that of the results' arrival from the first to the last (the
    cluster's start-up apart, which is given on its own); the bare run is
    ``simulate_cs`` of the same FMU with the same outputs in this process, and
    ``run_case`` is the same plus what a case measures (the tracking metrics).
    """
    build = routes.prepare(THROUGHPUT_MODEL, "cs")
    exp = library.get_class(THROUGHPUT_MODEL).experiment
    options = SolverOptions(exp.start_time, exp.stop_time, exp.interval, exp.rtol)
    loads = [50 + 100 * k / max(cases - 1, 1) for k in range(cases)]
    signals = platform_signals(build.fmu)  # what the sweep records of a platform example
    bare, measured = [], []
    for load in loads:
        spec = CaseSpec({THROUGHPUT_LOAD: load}, options, (), True)
        t0 = time.perf_counter()
        simulate_cs(build.fmu, options, start_values=spec.start_values, outputs=signals)
        bare.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        run_case(build.fmu, "bench", spec)
        measured.append(time.perf_counter() - t0)
    entry: dict = {"model": THROUGHPUT_MODEL, "cases": cases, "model_time": options.stop_time - options.start_time,
                   "bare_seconds_per_case": statistics.mean(bare),
                   "run_case_seconds_per_case": statistics.mean(measured)}
    for workers in (1, 2):
        folder = out / f"sweep-{workers}w"
        shutil.rmtree(folder, ignore_errors=True)
        arrivals: list[float] = []
        t0 = time.perf_counter()
        run_sweep(THROUGHPUT_MODEL, {THROUGHPUT_LOAD: loads}, out=folder, workers=workers, plots=False,
                  progress=lambda record: arrivals.append(time.perf_counter()))  # noqa: B023 - called in this pass
        total = time.perf_counter() - t0
        steady = (len(arrivals) - 1) / (arrivals[-1] - arrivals[0]) if len(arrivals) > 1 else math.nan
        entry[f"{workers}w"] = {"cases_per_second": steady, "total_seconds": total,
                                "start_up_seconds": arrivals[0] - t0 if arrivals else math.nan}
    per_case = 1 / entry["1w"]["cases_per_second"]
    entry["overhead_seconds_per_case"] = per_case - entry["bare_seconds_per_case"]
    entry["dask_overhead_seconds_per_case"] = per_case - entry["run_case_seconds_per_case"]
    print(f"sweep ({THROUGHPUT_MODEL.rsplit('.', 1)[-1]}, {cases} cases of {entry['model_time']:g} s): "
          f"{entry['1w']['cases_per_second']:.2f} cases/s on 1 worker, {entry['2w']['cases_per_second']:.2f} on 2 "
          f"(start-up {entry['1w']['start_up_seconds']:.1f} s / {entry['2w']['start_up_seconds']:.1f} s); bare run "
          f"{1e3 * entry['bare_seconds_per_case']:.1f} ms, with the metrics "
          f"{1e3 * entry['run_case_seconds_per_case']:.1f}"
          f" ms, on 1 worker {1e3 * per_case:.1f} ms: overhead {1e3 * entry['overhead_seconds_per_case']:.1f} ms per "
          f"case ({1e3 * entry['dask_overhead_seconds_per_case']:.1f} ms of it Dask's)")
    return entry


def mujoco_side_by_side(rows: dict[tuple[str, str], Row], repeat: int = 5, n_rollers: int = 6) -> list[dict]:
    """The forklift and the kiwi in MuJoCo with roller bodies, against our cs route on the same manoeuvre.

    The ratio is one of medians of ``repeat`` runs of each side, taken in turn (:func:`interleaved`).
    """
    try:
        from harness.outputs import mujoco_models
    except ImportError as error:  # pragma: no cover - the bench extra is missing
        print(f"MuJoCo: not run ({error}; pip install -r requirements-bench.txt)")
        return []
    out = []
    runs: dict[str, object] = {}  # one MuJoCo step choice and run per robot: the forklift's serves both roller models
    for model in MUJOCO_MODELS:
        ours = rows.get((model, "cs"))
        try:
            build = routes.prepare(model, "cs", routes.Options(stop_time=MANOEUVRE))
        except HarnessError as error:
            print(f"MuJoCo {model}: our build failed: {error}")
            continue
        setup = platforms.setup_of(build.fmu)
        if setup.kind not in runs:
            runs[setup.kind] = mujoco_models.choose_timestep(platforms.parameters_of(build.fmu), setup, n_rollers,
                                                             MANOEUVRE, INTERVAL)
        choice = runs[setup.kind]
        run = choice.run
        parameters = platforms.parameters_of(build.fmu)
        seconds = run.seconds
        if ours is not None and ours.rtf:
            recorded = _recording(build, routes.Options(stop_time=MANOEUVRE))
            ours_seconds, seconds = interleaved(
                functools.partial(_seconds, build, recorded),
                functools.partial(_mujoco_seconds, parameters, setup, n_rollers, choice.timestep), repeat)
        vx, vy, om = turn_while_translate(run.t)
        w = setup.geometry.inverse(vx, vy, om)
        finite = (MecanumGeometry(setup.geometry.L, setup.geometry.W, setup.geometry.R, setup.geometry.roller_angle,
                                  finite_roller_factor(n_rollers)) if setup.kind == "mecanum" else setup.geometry)
        entry: dict = {"model": model, "nRollers": n_rollers, "mujoco_seconds": seconds,
                       "mujoco_rtf": MANOEUVRE / seconds, "mujoco_steps": run.steps,
                       "timestep": choice.timestep, "timestep_tried": choice.tried,
                       "armature": mujoco_models.reflected_inertia(parameters, setup.n_wheels)}
        for label, geometry in (("plain", setup.geometry), ("finite_roller", finite)):
            ref = integrate_pose(run.t, *geometry.forward(w))
            m = tracking_metrics(ref, run.t, run.x, run.y, run.psi, run.wheel_speeds, run.body_velocity, geometry)
            entry[f"mujoco_position_error_{label}"] = m.relative_position_error
            entry[f"mujoco_heading_error_deg_{label}"] = m.max_heading_error_deg
        if ours is not None and ours.rtf:
            entry["ours_seconds"] = ours_seconds
            entry["ours_rtf"] = MANOEUVRE / ours_seconds
            entry["rtf_ratio_ours_over_mujoco"] = seconds / ours_seconds
            entry["ours_position_error"] = ours.position_error
            entry["ours_position_error_plain"] = ours.position_error_plain
        out.append(entry)
        tried = ", ".join(f"{h * 1e3:g} ms " + ("unstable" if d is None else f"{100 * d:.2f}%")
                          for h, d in choice.tried)
        print(f"MuJoCo {model.rsplit('.', 1)[-1]} ({n_rollers} rollers, step {choice.timestep * 1e3:g} ms"
              + (", none of 2 ms or more within 1 %" if choice.below_floor else "") + f"; tried {tried}): "
              f"RTF {entry['mujoco_rtf']:.1f}; off eq. (8)/(9) {100 * entry['mujoco_position_error_plain']:.2f}%, "
              f"off finite-roller {100 * entry['mujoco_position_error_finite_roller']:.2f}% of path"
              + (f"; ours (cs) RTF {entry['ours_rtf']:.1f}, ratio {entry['rtf_ratio_ours_over_mujoco']:.2f}"
                 if "ours_rtf" in entry else ""))
    return out


TABLE_COLUMNS = ("example", "states", "steps", "RHS", "Jacobians", "events", "wall s", "RTF", "error vs reference",
                 "in turn: ours RTF / MuJoCo RTF (step)", "ratio ours/MuJoCo")


def summary_table(rows: dict[tuple[str, str], Row], mujoco: list[dict]) -> list[str]:
    """The cs route of every example as one Markdown table, MuJoCo's same robot beside it where it was run."""
    theirs = {entry["model"]: entry for entry in mujoco}
    lines = ["| " + " | ".join(TABLE_COLUMNS) + " |", "|" + "---|" + "---:|" * (len(TABLE_COLUMNS) - 2) + "---:|"]
    for (model, route), row in rows.items():
        if route != "cs" or row.error:
            continue
        st = row.stats
        err = "-" if row.position_error is None else \
            f"{100 * row.position_error:.3f} % / {row.heading_error_deg:.3f} deg"
        mj = theirs.get(model, {})
        cells = [model.rsplit(".", 1)[-1], _fmt(row.states, "d"), *(_fmt(st.get(k), ".0f") for k in
                 ("steps", "rhsEvaluations", "jacobianEvaluations", "events")), _fmt(row.wall_s, ".4f"),
                 _fmt(row.rtf, ".1f"), err,
                 (f"{_fmt(mj.get('ours_rtf'), '.1f')} / {mj['mujoco_rtf']:.1f} ({1e3 * mj['timestep']:g} ms)"
                  if mj else "-"),
                 _fmt(mj.get("rtf_ratio_ours_over_mujoco"), ".2f")]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


# The runtime's clocks (codegen.SOLVER_CLOCKS) under the names the profile prints.
PROFILE_CLOCKS = {"odeSeconds": "model code: right-hand sides (with the event indicators at their points)",
                  "rootSeconds": "model code: root function alone (the corrected state of each step)",
                  "jacobianSeconds": "Jacobian",
                  "linearSolverSeconds": "linear algebra: factorisations and solves",
                  "outputSeconds": "outputs: evaluating every variable at each output point"}


def profile(model: str, repeat: int, stop_time: float | None) -> dict:
    """Where one cs-route run's time goes: the runtime's clocks (``solver.odeSeconds``, ``solver.rootSeconds``,
    ``solver.jacobianSeconds``, ``solver.linearSolverSeconds``, ``solver.outputSeconds``), the reading of the
    outputs (against a run that records the states only, which evaluates no outputs), and CVODE's own work
    (the rest: its step and error control, the Newton iteration's vector work, the root search's logic)."""
    options = routes.Options(stop_time=stop_time)
    build = routes.prepare(model, "cs", options)
    states = list((read_resource(build.fmu) or {}).get("states", []))
    runs: list[dict] = []

    def recording_all() -> float:
        runs.append(routes.simulate(build, "cs", options).stats)
        return float(runs[-1]["integration_seconds"])

    def recording_states() -> float:
        return float(routes.simulate(build, "cs", replace(options, outputs=states)).stats["integration_seconds"])

    # in turn, as against MuJoCo: the reading is the difference of the two, and the first share to go wrong
    # when the machine's speed drifts between them
    _, quiet = interleaved(recording_all, recording_states, repeat)
    median = sorted(runs, key=lambda st: st["integration_seconds"])[len(runs) // 2]
    total = median["integration_seconds"]
    parts = {label: median.get(clock, 0.0) for clock, label in PROFILE_CLOCKS.items()}
    counted = sum(parts.values())
    # timing noise kept inside the total
    reading = min(max(0.0, total - quiet - median.get("outputSeconds", 0.0)), max(0.0, total - counted))
    parts["outputs: reading them into the result table"] = reading
    parts["CVODE: steps, error control, Newton and root-search logic (rest)"] = max(0.0, total - counted - reading)
    return {"model": model, "total_seconds": total, "states_only_seconds": quiet, "parts": parts,
            "stats": {k: v for k, v in median.items() if not k.endswith("econds")}}


AFTER_EVENT = 0.05  # s: the window after an event whose steps step_density counts apart
DENSITY_GRID = 1e-3  # s: where the steps are counted (CVODE steps past these points, which cut none of its steps)


def step_density(model: str, stop_time: float | None) -> dict:
    """Where one cs-route run's steps go: those taken within ``AFTER_EVENT`` after an event (a roller hand-over,
    whose load step the chassis answers with a transient the solver resolves) against the steps per second
    between, from the solver's step and event counters read every ``DENSITY_GRID`` (the maximum step stays the
    experiment's interval, so the run takes the steps of the measured one)."""
    _, _, interval, _ = frontend.resolve(model).window("cs", stop_time=stop_time)
    options = routes.Options(stop_time=stop_time, interval=DENSITY_GRID, max_step=interval,
                             outputs=["solver.steps", "solver.events"])
    result = routes.simulate(model, "cs", options)
    t, steps, events = result.time, result["solver.steps"], result["solver.events"]
    fired = t[1:][np.diff(events) > 0]
    new_steps = np.diff(steps)
    last = np.searchsorted(fired, t[1:], side="right") - 1  # the last event in or before each grid interval
    since = t[1:] - np.concatenate([[-np.inf], fired])[last + 1]  # inf before the first event
    after = since <= AFTER_EVENT
    quiet_time = float(np.sum(np.diff(t)[~after]))
    return {"model": model, "steps": float(steps[-1]), "events": len(fired), "seconds": float(t[-1] - t[0]),
            "steps_after_events": float(new_steps[after].sum()),
            "steps_per_event": float(new_steps[after].sum()) / max(1, len(fired)),
            "seconds_between": quiet_time,
            "steps_per_second_between": float(new_steps[~after].sum()) / quiet_time if quiet_time else math.nan}


def step_limits(model: str, stop_time: float | None, library_file: Path | None = None) -> dict:
    """Which states set one cs-route run's steps: for each step, the state whose estimated local error, weighted as
    CVODE's error test weighs it, was the largest (the FMU's ``logStepLimits``), counted over the run and gathered
    over the indices of arrays (``platform.wheel[*].w[*]``: every roller spin), largest share first."""
    events = routes.EventLog(count_step_limits=True)
    options = routes.Options(stop_time=stop_time, library_file=library_file)
    result = routes.simulate(model, "cs", options, events=events)
    groups: dict[str, int] = {}
    for state, count in events.step_limits.items():
        group = re.sub(r"\[[0-9,]+\]", "[*]", state)
        groups[group] = groups.get(group, 0) + count
    total = sum(groups.values())
    return {"model": model, "steps": float(result.stats.get("steps", total)), "counted": total,
            "states": dict(sorted(groups.items(), key=lambda kv: -kv[1])),
            "each": dict(sorted(events.step_limits.items(), key=lambda kv: -kv[1]))}


def print_step_limits(entry: dict, shown: int = 4) -> None:
    total = entry["counted"] or 1
    parts = [f"{state} {100 * count / total:.0f} %" for state, count in list(entry["states"].items())[:shown]]
    each = [f"{state} {100 * count / total:.0f} %" for state, count in list(entry["each"].items())[:shown]]
    print(f"  steps set by (the state with the largest weighted local error, {entry['counted']} steps): "
          + ", ".join(parts) + "; the single states: " + ", ".join(each))


def print_step_density(entry: dict) -> None:
    share = entry["steps_after_events"] / entry["steps"] if entry["steps"] else 0.0
    after = 1 - entry["seconds_between"] / entry["seconds"] if entry["seconds"] else 0.0
    print(f"  steps: {100 * share:.0f} % of the {entry['steps']:.0f} within {1e3 * AFTER_EVENT:.0f} ms after one "
          f"of the {entry['events']} events ({100 * after:.0f} % of the time; {entry['steps_per_event']:.0f} per "
          f"event); between them {entry['steps_per_second_between']:.0f} steps per second of model time")


def print_profile(entry: dict) -> None:
    st = entry["stats"]
    print(f"profile of one run: {entry['model'].rsplit('.', 1)[-1]}, cs route, integration "
          f"{entry['total_seconds']:.4f} s ({st.get('steps', 0):.0f} steps, {st.get('rhsEvaluations', 0):.0f} RHS, "
          f"{st.get('rootEvaluations', 0):.0f} root evaluations, {st.get('jacobianEvaluations', 0):.0f} Jacobians, "
          f"{st.get('linearSolverSetups', 0):.0f} linear solver set-ups, {st.get('newtonIterations', 0):.0f} Newton "
          f"iterations, {st.get('events', 0):.0f} events); recording the states only: "
          f"{entry['states_only_seconds']:.4f} s")
    for part, seconds in entry["parts"].items():
        share = seconds / entry["total_seconds"] if entry["total_seconds"] else 0.0
        print(f"  {part:72s} {seconds:9.4f} s {100 * share:5.1f} %")


def _fmt(v: float | None, spec: str) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)


def _print_row(row: Row, label: str | None = None) -> None:
    name = label or row.model.replace("OmniWheels.", "")
    if row.error:
        print(f"{name:46s} {row.route:6s} failed: {row.error}")
        return
    err = "" if row.position_error is None else \
        f"  err {100 * row.position_error:.3f}% / {row.heading_error_deg:.3f} deg"
    if row.position_error_plain is not None and abs(row.position_error_plain - row.position_error) > 1e-12:
        err += f" (eq. 8/9: {100 * row.position_error_plain:.2f}%)"
    print(f"{name:46s} {row.route:6s} {row.model_time:5.1f} {_fmt(row.build_s, '8.2f')} {_fmt(row.wall_s, '9.4f')} "
          f"{_fmt(row.rtf, '9.1f')} {_fmt(row.states, '6d')} {_fmt(row.event_indicators, '5d')}{err}")


def plot_sweep(points: list[dict], path: Path) -> Path | None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    good = [p for p in points if p.get("wall_s")]
    if not good:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    n = [p["nRollers"] for p in good]
    ax.plot(n, [p["wall_s"] for p in good], "o-", label="wall time, cs route (s)")
    if all(p["stats"].get("rhsEvaluations") for p in good):
        ax2 = ax.twinx()
        ax2.plot(n, [p["stats"]["steps"] / 1e3 for p in good], "s--", color="tab:orange", label="steps (1000)")
        ax2.set_ylabel("CVODE steps (thousands)")
        ax2.legend(loc="lower right")
    ax.set_xlabel("rollers per wheel")
    ax.set_ylabel(f"wall time for {MANOEUVRE:g} s of the zigzag (s)")
    ax.set_title("Individual-roller Mecanum forklift: cost against nRollers")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.outputs.bench", description=__doc__.splitlines()[0])
    p.add_argument("models", nargs="*", help="default: every example")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--routes", default=",".join(BENCH_ROUTES), help="comma-separated (native, fmu, cs, openmodelica)")
    p.add_argument("--rollers", default="3-16",
                   help="nRollers of the sweep, e.g. 3-16 or 6,8 ('' for none); below 5 the sweep shortens the spokes "
                        "R0 (bigger rollers) so that the roller ends keep a radius (see sweep_modifiers)")
    p.add_argument("--no-mujoco", action="store_true")
    p.add_argument("--profile", nargs="*", default=list(MUJOCO_MODELS), metavar="MODEL",
                   help="the examples whose cs-route time is split into model code, root function, Jacobian, linear "
                        "algebra, outputs and CVODE, with where their steps go (default: the four beside MuJoCo; "
                        "none without a MODEL)")
    p.add_argument("--sweep-cases", type=int, default=24,
                   help="cases of the Dask sweep's throughput run on 1 and 2 workers (0: none)")
    p.add_argument("--smoke", action="store_true", help="CI: one short example, cs route, no sweep, no MuJoCo")
    p.add_argument("--out", type=Path, default=OUT)
    args = p.parse_args(argv)
    if args.smoke:
        models, chosen, repeat, counts, mujoco = [SMOKE_MODEL], ["cs"], 1, [], False
    else:
        models = args.models or [c.name for c in library.simulatable_models() if ".Examples." in c.name]
        chosen, repeat, mujoco = [r for r in args.routes.split(",") if r], args.repeat, not args.no_mujoco
        counts = []
        for part in filter(None, args.rollers.split(",")):
            lo, _, hi = part.partition("-")
            counts += list(range(int(lo), int(hi or lo) + 1))
    args.out.mkdir(parents=True, exist_ok=True)
    print(f"{'model':46s} {'route':6s} {'T/s':>5s} {'build s':>8s} {'wall s':>9s} {'RTF':>9s} {'states':>6s} "
          f"{'ev.i.':>5s}  (wall: median of {repeat}; err: max position error / path, heading)")
    rows: dict[tuple[str, str], Row] = {}
    for model in models:
        exp = library.get_class(model).experiment
        is_zigzag = "Zigzag" in model and not args.smoke
        stop = MANOEUVRE if is_zigzag else (exp.stop_time - exp.start_time if exp else 1.0)
        options = routes.Options(stop_time=MANOEUVRE if is_zigzag else None)
        for route in chosen:
            # The Python-loop ME route of a 10 s individual-roller run takes minutes: once is enough.
            reps = 1 if (route in ("fmu", "native") and "Roller" in model) else repeat
            row = measure(model, route, reps, options, stop)
            rows[(model, route)] = row
            _print_row(row)
    report: dict = {"created": time.strftime("%Y-%m-%d %H:%M:%S"), "python": sys.version.split()[0],
                    "repeat": repeat, "rows": [{**asdict(r), "rtf": r.rtf} for r in rows.values()]}
    if counts:
        report["rollers"] = sweep(counts, repeat)
        figure = plot_sweep(report["rollers"], args.out / "rollers.png")
        if figure:
            print(f"roller-count plot: {figure}")
    if args.sweep_cases and not args.smoke:
        report["sweep"] = sweep_throughput(args.sweep_cases, args.out)
    if mujoco:
        report["mujoco"] = mujoco_side_by_side(rows, repeat)
    table = summary_table(rows, report.get("mujoco", []))
    print("\n".join(["", f"cs route, one run ({time.strftime('%Y-%m-%d %H:%M')}, load "
                     f"{os.getloadavg()[0]:.1f}; wall: median of {repeat}"
                     + (f"; MuJoCo and the ratio: medians of {repeat} runs of each side in turn" if mujoco else "")
                     + ")", *table]))
    (args.out / ("table-smoke.md" if args.smoke else "table.md")).write_text("\n".join(table) + "\n")
    profiled = [SMOKE_MODEL] if args.smoke else [m if "." in m else f"OmniWheels.Examples.{m}" for m in args.profile]
    if "cs" in chosen:
        report["profiles"] = []
        for model in profiled:
            stop = MANOEUVRE if "Zigzag" in model and not args.smoke else None
            entry = profile(model, repeat, stop) | {"steps": step_density(model, stop),
                                                    "step_limits": step_limits(model, stop)}
            print_profile(entry)
            print_step_density(entry["steps"])
            print_step_limits(entry["step_limits"])
            report["profiles"].append(entry)
    path = args.out / ("bench-smoke.json" if args.smoke else "bench.json")
    path.write_text(json.dumps(report, indent=1))
    print(f"results: {path}")
    return 1 if any(r.error for r in rows.values()) else 0


if __name__ == "__main__":
    raise SystemExit(main())
