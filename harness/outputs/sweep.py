"""Parameter studies on Dask: a grid or samples of parameters, one compiled FMU, one table and plots.

:func:`sweep` (``python -m harness sweep``) builds the model's compiled
Co-Simulation FMU once (:func:`harness.compiler.build_compiled`) and once more per
value of each *structural* parameter (one that the FMU cannot change at run
time, such as ``nRollers``, an array size: those builds run side by side in
processes of their own and are cached), scatters the FMU's bytes to the Dask
workers (they need the harness's Python package and fmpy, no Modelica tool),
and runs every case there with :func:`run_case`.  By default the cluster is a
``LocalCluster`` on this machine (``workers``: how many processes, one
thread each); ``scheduler`` takes any running Dask scheduler's address.

VALUES, the values of one ``--param NAME=VALUES``:

``1,2,3``
    these values (one value: a constant);
``lo:hi:n``
    ``n`` evenly spaced values from ``lo`` to ``hi`` (both included);
``lo:hi``
    a range to sample: with ``samples=N``, N points of every range
    together (a Latin hypercube by default, ``method="random"`` for plain
    uniform draws), from ``seed``;
``x...``
    any of the above as factors of the parameter's default value.

A grid is the product of all lists; with samples, the lists are crossed with
the N samples.  NAME is a parameter of the model as the FMU names it
(``platform.rLoad[1]``); ``*`` in NAME matches any part of a name between dots
and ``?`` one character, so that one column sets several parameters
(``platform.wheel[*].tire.data.*.F?=x0.5:1.5`` scales the tire force curves'
peak and sliding forces of every wheel, i.e. the friction).

The output folder holds ``sweep.json`` (the study and its cases),
``cases.jsonl`` (one line per finished case, written as it arrives),
``results.csv`` (the table: ``case``, one column per parameter under its own
name, ``status``, the metrics, ``NAME.final``/``.min``/``.max`` for each
``outputs`` variable, ``rtf``, ``seconds``, ``worker``, ``error``) and
``plots/`` (each metric against each parameter).  CSV rather than Parquet:
the table is small (one row per case), and Parquet would need pandas and
pyarrow, about 100 MB, for it; Python writes each float as its shortest
repr, so the CSV reads back bit for bit.  Run again on the same folder, a
sweep resumes: the finished cases (failed ones too) are not rerun.

A case whose simulation fails gets ``status`` ``failed`` and its error; a
worker that dies has its cases rerun elsewhere by the Dask scheduler (a case
that kills ``distributed.scheduler.allowed-failures`` + 1 workers is recorded as
failed).  Each case runs the same code on the same FMU bytes whatever the
worker, so the table equals that of running the cases one by one.

Metrics: for a platform example (:mod:`harness.checks.platforms`), the maximum
position error along the path over its length against the kinematic
reference (with k(n) for individual-roller Mecanum wheels,
``position_error``) and against eqs. (8)/(9) as printed
(``position_error_plain``), the heading error, k(n) (``k``), the k whose
kinematics follow the simulated path best (``k_fitted``, Mecanum only), the
peak wheel load (N) and the wheels' slip (``slip_rms``: RMS of the wheel speeds
against the kinematics of the motion made, rad/s); for every model the
real-time factor of the integration (``rtf``).
"""

from __future__ import annotations

import csv
import functools
import hashlib
import itertools
import json
import math
import multiprocessing
import os
import re
import sys
import tempfile
import time
import types
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from difflib import get_close_matches
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from scipy.optimize import minimize_scalar

from harness.checks import platforms
from harness.compiler import build_compiled, frontend
from harness.errors import HarnessError
from harness.modelica.userlib import LibraryPaths
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import SolverOptions

__all__ = ["Axis", "CaseSpec", "SweepError", "Table", "parse_values", "plan", "platform_signals", "plot",
           "roller_modifiers", "run_case", "sweep", "END_RADIUS_SHARE", "METHODS", "SCHEDULER_TIMEOUT"]

METHODS = ("lhs", "random")
SCHEDULER_TIMEOUT = 10.0  # s to reach a scheduler given by address
PLATFORM_METRICS = ("position_error", "position_error_plain", "heading_error_deg", "k", "k_fitted",
                    "peak_wheel_load", "slip_rms")
K_BOUNDS = (0.8, 1.6)  # where the k that best explains a Mecanum platform's path is looked for
END_RADIUS_SHARE = 0.2  # of a roller's middle radius that a roller sweep leaves at its ends where the default cannot
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


class SweepError(HarnessError):
    """A sweep that cannot start: bad parameters or values, no FMU, no scheduler, another study in the folder."""


# ----------------------------------------------------------------- the study


@dataclass(frozen=True)
class Axis:
    """One ``--param``: its values (a grid axis) or its range (to sample); ``relative``: factors of the default."""

    name: str
    values: tuple[float, ...] | None = None
    low: float | None = None
    high: float | None = None
    relative: bool = False

    @property
    def sampled(self) -> bool:
        return self.values is None


def _number(name: str, token: str, text: str) -> float:
    token = token.strip()
    if not re.fullmatch(_NUMBER, token):
        raise SweepError(f"--param {name}={text}: {token!r} is not a number "
                         "(VALUES: 1,2,3 or lo:hi:n for a grid, lo:hi for a range to sample, x... for factors)")
    return float(token)


def parse_values(name: str, text: str | Sequence[float]) -> Axis:
    """The axis of ``--param NAME=VALUES`` (see the module docstring); a sequence of numbers is a list."""
    if not name or not re.fullmatch(r"[A-Za-z_][\w.\[\],*?']*", name):
        raise SweepError(f"--param {name}={text}: {name!r} is not a parameter name")
    if not isinstance(text, str):
        values = tuple(float(v) for v in text)
        if not values:
            raise SweepError(f"parameter {name}: no values given")
        return Axis(name, values)
    body = text.strip()
    relative = body.startswith(("x", "*"))
    body = body[1:] if relative else body
    if not body:
        raise SweepError(f"--param {name}={text}: no values given (VALUES: 1,2,3 or lo:hi:n or lo:hi)")
    if ":" in body:
        parts = body.split(":")
        if len(parts) not in (2, 3):
            raise SweepError(f"--param {name}={text}: a range is lo:hi (to sample) or lo:hi:n (a grid)")
        low, high = (_number(name, p, text) for p in parts[:2])
        if len(parts) == 3:
            count = parts[2].strip()
            if not re.fullmatch(r"\d+", count) or int(count) < 1 or (int(count) == 1 and low != high):
                raise SweepError(f"--param {name}={text}: n in lo:hi:n must be a whole number >= 2, got {count!r}")
            return Axis(name, tuple(float(v) for v in np.linspace(low, high, int(count))), relative=relative)
        if not high > low:
            raise SweepError(f"--param {name}={text}: empty range (needs lo < hi)")
        return Axis(name, None, low, high, relative)
    values = tuple(_number(name, p, text) for p in body.split(","))
    return Axis(name, values, relative=relative)


def _samples(axes: list[Axis], n: int, method: str, seed: int) -> np.ndarray:
    """``n`` points in the unit cube of the sampled axes (rows), scaled to their ranges."""
    if method == "lhs":
        from scipy.stats import qmc

        unit = qmc.LatinHypercube(d=len(axes), seed=seed).random(n)
    elif method == "random":
        unit = np.random.default_rng(seed).random((n, len(axes)))
    else:
        raise SweepError(f"sampling method {method!r}: one of {', '.join(METHODS)}")
    low = np.array([a.low for a in axes])
    high = np.array([a.high for a in axes])
    return low + unit * (high - low)


def plan(axes: list[Axis], samples: int | None, method: str = "lhs", seed: int = 0) -> list[dict[str, float]]:
    """Every case's values, by axis name: the product of the lists, crossed with the samples of the ranges."""
    grid = [a for a in axes if not a.sampled]
    ranged = [a for a in axes if a.sampled]
    if samples is None and ranged:
        raise SweepError(f"--param {ranged[0].name}: lo:hi is a range to sample: give --samples N, "
                         "or lo:hi:n for a grid of n values")
    if samples is not None and samples < 1:
        raise SweepError(f"--samples must be at least 1, got {samples}")
    if samples is not None and not ranged:
        raise SweepError("--samples needs at least one --param NAME=lo:hi range to sample")
    points = _samples(ranged, samples, method, seed) if ranged else np.zeros((1, 0))
    cases = []
    for combo in itertools.product(*(a.values for a in grid)):
        for point in points:
            values = dict(zip((a.name for a in grid), combo, strict=False))
            values.update(zip((a.name for a in ranged), (float(v) for v in point), strict=False))
            cases.append({a.name: values[a.name] for a in axes})
    return cases


def roller_modifiers(n: int, defaults: Mapping[str, float], n_wheels: int = 4) -> dict[str, float]:
    """The structural parameters of ``nRollers = n`` on a platform example (the wheel's geometry kept valid).

    The wheel's default geometry (spoke ``R0 = 0.75*R``, profile radius
    ``0.95*R``) leaves a roller a radius at its ends,
    ``R - R0 - profileRadius*(1 - cos(pi/n))``, only for n >= 5 (the wheel's
    assert). Below that the spokes are shortened, i.e. bigger rollers are
    used as real 3- and 4-roller wheels do, so that the ends keep
    ``END_RADIUS_SHARE`` of the middle radius: ``R - R0 = profileRadius*(1 -
    cos(pi/n))/(1 - END_RADIUS_SHARE)`` (n = 3: R0 = 0.41*R, n = 4: 0.65*R).
    """
    mods: dict[str, float] = {"nRollers": n}
    R = defaults[f"{platforms.PLATFORM}.R"]
    profile = defaults.get(f"{platforms.PLATFORM}.wheel[1].profileRadius", 0.95 * R)
    r0 = defaults.get(f"{platforms.PLATFORM}.wheel[1].R0", 0.75 * R)
    need = profile * (1 - math.cos(math.pi / n)) / (1 - END_RADIUS_SHARE)
    if R - r0 < need:
        mods.update({f"{platforms.PLATFORM}.wheel[{i}].R0": R - need for i in range(1, n_wheels + 1)})
    return mods


# ----------------------------------------------------------------- one case


@dataclass(frozen=True)
class CaseSpec:
    """What a worker needs besides the FMU: the values to set, the grid, what to record and measure."""

    start_values: dict[str, float]
    options: SolverOptions
    outputs: tuple[str, ...]
    platform: bool


_LOCAL_FMUS: dict[str, Path] = {}


def _local_fmu(fmu: bytes | Path, digest: str) -> Path:
    """The FMU as a file on this worker: a given path, or the shipped bytes written once per process."""
    if isinstance(fmu, Path):
        return fmu
    path = _LOCAL_FMUS.get(digest)
    if path is None or not path.exists():
        folder = Path(tempfile.gettempdir()) / f"omniwheels-sweep-{os.getuid()}"
        folder.mkdir(exist_ok=True)
        path = folder / f"{digest}.fmu"
        if not path.exists():
            partial = path.with_suffix(f".{os.getpid()}.tmp")
            partial.write_bytes(fmu)
            partial.replace(path)
        _LOCAL_FMUS[digest] = path
    return path


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except ValueError:  # not inside a Dask worker
        return "local"


def _platform_metrics(result, fmu: Path, values: Mapping[str, float]) -> dict[str, float]:
    setup = platforms.setup_of(fmu, values)
    _, metrics = platforms.evaluate(result, setup)
    _, plain = platforms.evaluate(result, replace(setup, reference=setup.geometry))
    loads = platforms.wheel_signals(result, "Fz", setup.n_wheels)
    k = getattr(setup.reference, "k", math.nan)
    return {"position_error": metrics.relative_position_error, "position_error_plain": plain.relative_position_error,
            "heading_error_deg": metrics.max_heading_error_deg, "k": float(k), "k_fitted": _fitted_k(result, setup),
            "peak_wheel_load": float(loads.max()), "slip_rms": metrics.rms_wheel_speed_error}


def _fitted_k(result, setup: platforms.PlatformSetup) -> float:
    """The finite-roller factor whose kinematics (eq. 8 with k*tan(delta)) follow the simulated path best
    (least maximum position error); NaN for a kiwi platform, which has none."""
    if setup.kind != "mecanum":
        return math.nan

    def error(k: float) -> float:
        _, m = platforms.evaluate(result, replace(setup, reference=replace(setup.geometry, k=k)))
        return m.max_position_error

    return float(minimize_scalar(error, bounds=K_BOUNDS, method="bounded", options={"xatol": 1e-5}).x)


def run_case(fmu: bytes | Path, digest: str, spec: CaseSpec) -> dict:
    """Run one case on a worker (or here) and measure it: metrics, or ``status`` failed and the error."""
    record: dict = {"worker": _worker_name()}
    t0 = time.perf_counter()
    try:
        path = _local_fmu(fmu, digest)
        names = list(spec.outputs)
        if spec.platform:
            names += [n for n in platform_signals(path) if n not in names]
        result = simulate_cs(path, spec.options, start_values=spec.start_values, outputs=names)
        if spec.platform:
            record.update(_platform_metrics(result, path, spec.start_values))
        for name in spec.outputs:
            series = result[name]
            record.update({f"{name}.final": float(series[-1]), f"{name}.min": float(series.min()),
                           f"{name}.max": float(series.max())})
        integration = result.stats.get("integration_seconds")
        span = spec.options.stop_time - spec.options.start_time
        record["rtf"] = span / integration if integration else math.nan
        record["status"] = "ok"
    except Exception as error:  # noqa: BLE001 - any failure of a case is recorded and the sweep goes on
        text = str(error) if isinstance(error, HarnessError) else f"{type(error).__name__}: {error}"
        record.update(status="failed", error=text.strip()[:2000])
    record["seconds"] = time.perf_counter() - t0
    return record


@functools.lru_cache(maxsize=64)
def platform_signals(fmu: Path) -> list[str]:
    """The signals :func:`harness.checks.platforms.evaluate` reads, as this FMU names them (read once per FMU file: a
    worker's FMU files are named by their content's hash)."""
    md = read_model_description(str(fmu))
    names = {v.name for v in md.modelVariables}
    fixed = [f"{platforms.PLATFORM}.{s}" for s in ("x", "y", "psi", "vx", "vy", "Omega")]
    wheels = [n for n in names if re.fullmatch(rf"{platforms.PLATFORM}\.(omega|wRef|Fz)\[\d+\]", n)]
    return fixed + sorted(wheels)


# ----------------------------------------------------------------- the table


@dataclass
class Table:
    """The sweep's result: one row (a dict) per case, in case order; ``table["name"]`` is a column as an array."""

    columns: list[str]
    rows: list[dict] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self.columns:
            raise KeyError(f"no column {name!r}; the columns: {', '.join(self.columns)}")
        values = [row.get(name) for row in self.rows]
        try:
            return np.array([math.nan if v is None or v == "" else float(v) for v in values])
        except (TypeError, ValueError):
            return np.array(["" if v is None else str(v) for v in values], dtype=object)

    def to_csv(self, path: Path) -> Path:
        tmp = path.with_suffix(".tmp")
        with tmp.open("w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, self.columns, extrasaction="ignore")
            writer.writeheader()
            for row in self.rows:
                writer.writerow({k: _cell(row.get(k)) for k in self.columns})
        tmp.replace(path)
        return path

    @classmethod
    def read_csv(cls, path: Path) -> Table:
        with Path(path).open(newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            rows = [{k: _parse_cell(v) for k, v in row.items()} for row in reader]
            return cls(list(reader.fieldnames or []), rows)


def _cell(value: object) -> object:
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return int(value)
    return "" if value is None else value


def _parse_cell(text: str) -> object:
    if re.fullmatch(_NUMBER, text) or text in ("nan", "inf", "-inf"):
        return float(text)
    return text


# ----------------------------------------------------------------- progress


class Progress:
    """A progress bar with an ETA on a terminal; a line every tenth of the sweep (and at the end) elsewhere."""

    def __init__(self, total: int, done: int = 0, stream=None) -> None:
        self.total, self.done, self.failed = total, done, 0
        self.start_done, self.t0 = done, time.monotonic()
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._printed = -1

    def update(self, failed: bool) -> None:
        self.done += 1
        self.failed += failed
        tenth = 10 * self.done // max(self.total, 1)
        if self.tty or tenth != self._printed or self.done == self.total:
            self._printed = tenth
            end = "" if self.tty and self.done < self.total else "\n"
            self.stream.write(("\r" if self.tty else "") + self.line() + end)
            self.stream.flush()

    def line(self) -> str:
        width = 30
        filled = int(width * self.done / max(self.total, 1))
        ran = self.done - self.start_done
        elapsed = time.monotonic() - self.t0
        eta = elapsed / ran * (self.total - self.done) if ran else math.nan
        eta_text = "--:--" if math.isnan(eta) else time.strftime("%H:%M:%S", time.gmtime(eta))
        failed = f", {self.failed} failed" if self.failed else ""
        return f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} cases{failed}, ETA {eta_text}"


# ----------------------------------------------------------------- builds


@dataclass(frozen=True)
class _Group:
    """The cases that share one FMU: the structural values they have in common."""

    structural: tuple[tuple[str, float], ...]
    modifiers: dict[str, float]


def _build(model: str, library_file: LibraryPaths, modifiers: dict[str, float]) -> tuple[str | None, str]:
    """Build in a process of its own: (path of the FMI 3.0 CS FMU, '') or (None, the error)."""
    try:
        return str(build_compiled(model, library_file=library_file, modifiers=modifiers or None).fmu("3.0")), ""
    except HarnessError as error:
        return None, str(error)


def _build_all(model: str, library_file: LibraryPaths, groups: list[_Group], jobs: int) -> list[tuple[str | None, str]]:
    if len(groups) == 1:
        return [_build(model, library_file, groups[0].modifiers)]
    # spawn, not fork: the parent holds threads (a Dask client's, the compiler's), and a forked child can
    # inherit one of their locks held and wait on it for ever (seen: the builds of a structural sweep hung).
    with ProcessPoolExecutor(max_workers=max(1, min(jobs, len(groups))),
                             mp_context=multiprocessing.get_context("spawn")) as pool:
        return list(pool.map(_build, *zip(*[(model, library_file, g.modifiers) for g in groups], strict=False)))


# ----------------------------------------------------------------- parameters


def _pattern(name: str) -> re.Pattern[str] | None:
    if "*" not in name and "?" not in name:
        return None
    return re.compile("".join("[^.]*" if c == "*" else "[^.]" if c == "?" else re.escape(c) for c in name))


@dataclass
class _Parameters:
    """What a model's FMU can set at run time and the defaults of its parameters."""

    model: str
    settable: dict[str, float]  # FMU parameter -> start value
    structural: dict[str, float]  # the model's other parameters (rebuilt with modifiers) -> default
    n_wheels: int

    def targets(self, axis: Axis) -> list[str]:
        """The FMU parameters an axis sets ([] for a structural one); a clear error for an unknown name."""
        pattern = _pattern(axis.name)
        if pattern is not None:
            found = sorted(n for n in self.settable if pattern.fullmatch(n))
            if not found:
                raise SweepError(f"model {self.model}: the pattern {axis.name!r} matches no parameter of its FMU")
            return found
        if axis.name in self.settable:
            return [axis.name]
        if axis.name in self.structural:
            if axis.sampled:
                raise SweepError(f"model {self.model}: {axis.name} is structural (a build per value): "
                                 "give it a list or lo:hi:n, not a range to sample")
            return []
        close = get_close_matches(axis.name, [*self.settable, *self.structural], n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise SweepError(f"model {self.model}: no parameter named {axis.name!r}{hint}")

    def default(self, name: str) -> float:
        return self.settable.get(name, self.structural.get(name, math.nan))


def _parameters(model: str, fmu: Path, library_file: LibraryPaths) -> _Parameters:
    md = read_model_description(str(fmu))
    settable = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and v.variability in ("fixed", "tunable") and v.start is not None:
            try:
                settable[v.name] = float(v.start)
            except ValueError:
                continue
    exact = platforms.parameters_of(fmu)
    settable = {n: exact.get(n, s) for n, s in settable.items()}
    handle = frontend.load(model, library_file=library_file)
    values = frontend.parameter_values(model, library_file=library_file)
    structural = {n: values.get(n, math.nan) for n in handle.parameters.names if n not in settable}
    wheels = {int(m.group(1)) for v in md.modelVariables
              if (m := re.match(rf"{platforms.PLATFORM}\.wheel\[(\d+)\]\.", v.name))}
    return _Parameters(model, settable, structural, len(wheels) or 4)


# ----------------------------------------------------------------- the cluster


def _client(scheduler: str | None, workers: int | None):
    """A Dask client: of the scheduler at ``scheduler``, else of a new local cluster of ``workers`` processes."""
    import logging

    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=SCHEDULER_TIMEOUT), None
        except (OSError, TimeoutError, ValueError) as error:
            raise SweepError(f"cannot reach the Dask scheduler at {scheduler!r} within {SCHEDULER_TIMEOUT:g} s: "
                             f"{error}") from None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=logging.CRITICAL)
    return Client(cluster), cluster


# ----------------------------------------------------------------- the sweep


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:20]


def _columns(axes: list[Axis], records: list[dict], outputs: Sequence[str]) -> list[str]:
    present = {k for r in records for k in r}
    metrics = [m for m in PLATFORM_METRICS if m in present]
    per_output = [f"{o}.{s}" for o in outputs for s in ("final", "min", "max")]
    return ["case", *(a.name for a in axes), "status", *metrics, *per_output, "rtf", "seconds", "worker", "error"]


def _journal(path: Path) -> dict[int, dict]:
    """The finished cases of an earlier run (a line cut short by a stop is ignored)."""
    done: dict[int, dict] = {}
    if path.exists():
        for line in path.read_text(encoding="utf-8").splitlines():
            try:
                record = json.loads(line)
            except json.JSONDecodeError:
                continue
            done[int(record["case"])] = record
    return done


def _study_file(out: Path, study: dict) -> None:
    """Write the study into ``out``, or check that the study already there is this one."""
    path = out / "sweep.json"
    if path.exists():
        before = json.loads(path.read_text(encoding="utf-8"))
        if before != study:
            changed = sorted(k for k in set(before) | set(study) if before.get(k) != study.get(k))
            raise SweepError(f"{out} holds another sweep (it differs in {', '.join(changed)}): "
                             "give a new output folder, or remove this one to start over")
        return
    out.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(study, indent=1), encoding="utf-8")
    tmp.replace(path)


def sweep(
    model: str,
    params: Mapping[str, str | Sequence[float]],
    *,
    out: Path | str,
    samples: int | None = None,
    method: str = "lhs",
    seed: int = 0,
    outputs: Sequence[str] = (),
    scheduler: str | None = None,
    workers: int | None = None,
    stop_time: float | None = None,
    library_file: LibraryPaths = None,
    plots: bool = True,
    progress: bool | Callable[[dict], None] = True,
) -> Table:
    """Run the parameter study of ``model`` on Dask and return its table (also ``out/results.csv``).

    ``params``: parameter name -> VALUES text (see the module docstring) or a
    list of numbers.  ``progress``: True for the bar on stderr, or a function
    called with each finished case's record (after the bar).  Raises
    :class:`SweepError` for bad input, naming what and where.
    """
    out = Path(out)
    if not params:
        raise SweepError("a sweep needs at least one --param NAME=VALUES")
    axes = [parse_values(name, text) for name, text in params.items()]
    cases = plan(axes, samples, method, seed)
    try:
        t0, t1, dt, rtol = frontend.resolve(model, library_file).experiment.resolve(None, stop_time, None, None)
    except ValueError as error:
        raise SweepError(f"model {model}: {error}") from None
    base, error = _build(model, library_file, {})
    if base is None:
        raise SweepError(f"model {model} has no compiled Co-Simulation FMU: {error}")
    known = _parameters(model, Path(base), library_file)
    targets = {a.name: known.targets(a) for a in axes}
    structural = [a.name for a in axes if not targets[a.name]]
    unknown_outputs = [o for o in outputs if o not in _variables(Path(base))]
    if unknown_outputs:
        raise SweepError(f"model {model}: no variable named {', '.join(map(repr, unknown_outputs))} to record")
    by_name = {a.name: a for a in axes}

    def value(name: str, case: dict) -> float:
        return case[name] * known.default(name) if by_name[name].relative else case[name]

    groups: dict[tuple, _Group] = {}
    case_group = []
    for case in cases:
        key = tuple((n, value(n, case)) for n in structural)
        if key not in groups:
            mods: dict[str, float] = {}
            for n, v in key:
                if n == "nRollers" and platforms.is_platform_example(known.settable):
                    mods.update(roller_modifiers(int(v), known.settable, known.n_wheels))
                else:
                    mods[n] = v
            groups[key] = _Group(key, mods)
        case_group.append(key)
    order = list(groups)
    built = _build_all(model, library_file, [groups[k] for k in order], workers or os.cpu_count() or 1) \
        if structural else [(base, "")]
    fmus = {k: (Path(p) if p else None, e) for k, (p, e) in zip(order, built, strict=False)}
    payload = {k: Path(p).read_bytes() for k, (p, _) in fmus.items() if p is not None}
    digests = {k: _digest(b) for k, b in payload.items()}
    options = SolverOptions(t0, t1, dt, rtol)
    study = {"model": model, "library": str(library_file or ""), "params": {a.name: _jsonable(params[a.name])
                                                                           for a in axes},
             "samples": samples, "method": method, "seed": seed, "outputs": list(outputs),
             "experiment": [t0, t1, dt, rtol], "fmus": {json.dumps(k): digests.get(k, "") for k in order},
             "cases": cases}
    _study_file(out, study)
    journal_path = out / "cases.jsonl"
    done = _journal(journal_path)
    is_platform = platforms.is_platform_example(known.settable)
    specs: dict[int, CaseSpec] = {}
    records: dict[int, dict] = dict(done)
    for index, (case, key) in enumerate(zip(cases, case_group, strict=False)):
        if index in done:
            continue
        fmu, build_error = fmus[key]
        if fmu is None:
            records[index] = {"status": "failed", "error": f"build with {dict(key)}: {build_error}"}
            continue
        start = {t: case[a.name] * known.settable[t] if a.relative else case[a.name]
                 for a in axes for t in targets[a.name]}
        specs[index] = CaseSpec(start, options, tuple(outputs), is_platform)
    bar = Progress(len(cases), len(done)) if progress else None
    with journal_path.open("a", encoding="utf-8") as journal:
        if journal.tell() and not journal_path.read_bytes().endswith(b"\n"):
            journal.write("\n")  # after a line cut short by a stop
        def finish(index: int, record: dict) -> None:
            record = {"case": index, **cases[index], **record}
            records[index] = record
            journal.write(json.dumps(record) + "\n")
            journal.flush()
            if bar is not None:
                bar.update(record["status"] != "ok")
            if callable(progress):
                progress(record)

        for index in [i for i in records if i not in done]:
            finish(index, records[index])
        if specs:
            _run_on_dask(specs, case_group, payload, digests, scheduler, workers, finish)
    rows = [{"case": i, **cases[i], **records[i]} for i in sorted(records)]
    table = Table(_columns(axes, rows, outputs), rows)
    table.to_csv(out / "results.csv")
    if plots:
        plot(table, [a.name for a in axes], out / "plots", title=model)
    return table


def _variables(fmu: Path) -> set[str]:
    return {v.name for v in read_model_description(str(fmu)).modelVariables}


def _jsonable(text: str | Sequence[float]) -> str | list[float]:
    return text if isinstance(text, str) else [float(v) for v in text]


def _run_on_dask(specs: dict[int, CaseSpec], case_group: list[tuple], payload: dict[tuple, bytes],
                 digests: dict[tuple, str], scheduler: str | None, workers: int | None,
                 finish: Callable[[int, dict], None]) -> None:
    from distributed import as_completed

    client, cluster = _client(scheduler, workers)
    try:
        shipped = {k: client.scatter(b, broadcast=True, hash=False) for k, b in payload.items()}
        run = int(time.time() * 1e3)
        futures = {}
        for index, spec in specs.items():
            key = case_group[index]
            future = client.submit(run_case, shipped[key], digests[key], spec, pure=False,
                                   key=f"omniwheels-case-{index}-{run}")
            futures[future] = index
        for future in as_completed(futures):
            try:
                record = future.result()
            except Exception as error:  # noqa: BLE001 - KilledWorker and the like: the case failed, the sweep goes on
                record = {"status": "failed", "error": f"{type(error).__name__}: {error}"}
            finish(futures[future], record)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# ----------------------------------------------------------------- plots


def plot(table: Table, parameters: Sequence[str], folder: Path, title: str = "") -> list[Path]:
    """One figure per swept parameter, a panel per metric against it (successful cases)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    skip = {"case", "status", "seconds", "worker", "error", *parameters}
    metrics = [c for c in table.columns if c not in skip and table[c].dtype != object]
    ok = table["status"] == "ok"
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for name in parameters:
        # a metric that is the same in every case (k of single-roller wheels) says nothing against a parameter
        shown = [m for m in metrics if len(set(_finite(table[m][ok]))) > 1]
        if not shown or not ok.any():
            continue
        cols = min(3, len(shown))
        rows = math.ceil(len(shown) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
        x = table[name][ok]
        alone = len(parameters) == 1
        for ax, metric in zip(axes.flat, shown, strict=False):
            y = table[metric][ok]
            if alone:
                order = np.argsort(x)
                ax.plot(x[order], y[order], "o-", ms=4)
            else:
                ax.plot(x, y, ".", ms=4, alpha=0.7)
            ax.set_xlabel(name)
            ax.set_ylabel(metric)
            ax.grid(True, alpha=0.3)
        for ax in list(axes.flat)[len(shown):]:
            ax.set_visible(False)
        failed = int((~ok).sum())
        fig.suptitle(f"{title}: {len(table)} cases" + (f", {failed} failed" if failed else ""), fontsize=10)
        fig.tight_layout()
        path = folder / f"{re.sub(r'[^A-Za-z0-9_.-]', '_', name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def _finite(values: np.ndarray) -> np.ndarray:
    return values[np.isfinite(values)]


class _CallableModule(types.ModuleType):
    """``harness.sweep(...)`` is this module's :func:`sweep`: the module and the function share the name."""

    def __call__(self, *args, **kwargs) -> Table:
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
