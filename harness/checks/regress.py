"""Reference results for regression runs, in the layout of the Modelica Standard Library's.

For every example the folder ``ReferenceResults/<model path>/`` holds

* ``comparisonSignals.txt``: ``time``, then one signal per line, the signals
  that matter (poses, wheel speeds, forces), which the demo plots too
  (:mod:`harness.modelica.examples`);
* ``<Model>.csv``: those signals, made from the model at a tolerance 100 times
  tighter than its experiment's (MSL CSV layout);
* ``creation.txt``: how the reference was made (route, tolerance, tools, date).

:func:`check` simulates an example as its experiment says and compares it with
its reference inside the csv-compare tube (``tol = 2e-3``, the Modelica
Association's default: half-width ``tol*(t_max - t_min)`` in time and
``tol*max(y_max - y_min, 0.001)`` in value); a missing signal is a failure.
:func:`update` rewrites a reference and says what moved.  A reference guards
against unintended change; it proves nothing about correctness, which the
tests against independent oracles do.
"""

from __future__ import annotations

import datetime
from collections.abc import Sequence
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import numpy as np

from harness import routes
from harness.errors import HarnessError
from harness.modelica import library
from harness.modelica.examples import REFERENCE_ROOT, is_example, read_listing, reference_dir, signals_of
from harness.result import Result, compare

__all__ = ["REFERENCE_ROOT", "TUBE_TOL", "Outcome", "ReferenceError", "check", "comparison_signals_for",
           "default_models", "load_reference", "reference_dir", "update"]

TUBE_TOL = 2e-3
# References are made this much tighter than the experiment's tolerance.
TIGHTER = 100.0
# Significant digits of a reference CSV: far below the tube, and a third of the file size of 16.
DIGITS = 10



class ReferenceError(HarnessError):
    """A reference result that is missing or cannot be read."""


@dataclass
class SignalChange:
    """The largest difference of one signal against its reference, relative to the reference's range.

    Taken at the output points both share (event instants left out), so that it
    measures the values, not an event found a microsecond apart; the pass/fail
    check is the tube of ``compare``, which allows for that.
    """

    signal: str
    max_abs: float
    relative: float  # max_abs / max(range, 0.001)
    at_time: float


@dataclass
class Outcome:
    """What a regression run of one model found."""

    model: str
    signals: list[str]
    reference: Result
    failures: list[str] = field(default_factory=list)
    changes: list[SignalChange] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.failures

    @property
    def failing(self) -> list[str]:
        """The signals that left their tube, in the listing's order."""
        return [n for n in self.signals if any(f.startswith(f"{n}:") for f in self.failures)]

    @property
    def largest(self) -> SignalChange | None:
        return max(self.changes, key=lambda c: c.relative, default=None)


def default_models() -> list[str]:
    """Every simulatable model that is an example (the Verification models have closed forms instead)."""
    return [c.name for c in library.find_classes() if is_example(c)]


def _csv_path(model: str, root: Path | None = None) -> Path:
    return reference_dir(model, root) / f"{model.rsplit('.', 1)[-1]}.csv"


def comparison_signals_for(model: str, result: Result) -> list[str]:
    """The signals a new reference of ``model`` records.

    A platform example: the pose, the body velocity, and each wheel's speed and
    load; another example: the signals its documentation says to plot.
    """
    if "platform.x" in result:
        wheels = [n for n in result.names if n.startswith("platform.omega[")]
        loads = [n for n in result.names if n.startswith("platform.Fz[")]
        return ["platform.x", "platform.y", "platform.psi", "platform.vx", "platform.vy", "platform.Omega",
                *wheels, *loads]
    states = [n[4:-1] for n in result.names if n.startswith("der(") and n.endswith(")")]
    return [s for s in signals_of(model, states) if s in result]


def load_reference(model: str, root: Path | None = None) -> tuple[Result, list[str]]:
    """The reference result of ``model`` and its comparison signals; ReferenceError when missing or malformed."""
    folder = reference_dir(model, root)
    listing = folder / "comparisonSignals.txt"
    csv = _csv_path(model, root)
    hint = f"(make one with: python -m harness regress --update {model})"
    for path in (listing, csv):
        if not path.is_file():
            raise ReferenceError(f"model {model!r} has no reference result: {path} is missing {hint}")
    try:
        names = ["time", *read_listing(listing)]
    except ValueError as exc:
        raise ReferenceError(str(exc)) from None
    try:
        reference = Result.from_csv(csv, model=model, route="reference")
    except (ValueError, OSError) as exc:
        raise ReferenceError(f"reference result of {model!r} cannot be read: {exc}") from None
    missing = [n for n in names[1:] if n not in reference]
    if missing:
        raise ReferenceError(f"{csv}: no column(s) {', '.join(missing)} that {listing.name} lists")
    if len(reference.time) < 2 or np.any(np.diff(reference.time) < 0):
        raise ReferenceError(f"{csv}: the time column must have at least two points and never decrease")
    return reference, names[1:]


def _output_points(time: np.ndarray) -> np.ndarray:
    """Mask of the samples that are output points, not the two samples of an event instant."""
    same = np.diff(time) == 0
    event = np.zeros(len(time), dtype=bool)
    event[1:] |= same
    event[:-1] |= same
    return ~event


def _common_points(result: Result, reference: Result) -> tuple[np.ndarray, np.ndarray] | None:
    """Indices of the output points both results share (same times), event instants left out.

    At an event instant a signal jumps; an event located 1e-7 s later in one run
    would compare the value before the jump with the value after it.  None if the
    two have no common output grid (another interval), where interpolation must do.
    """
    t, t_ref = np.asarray(result.time, dtype=float), np.asarray(reference.time, dtype=float)
    keep, keep_ref = np.flatnonzero(_output_points(t)), np.flatnonzero(_output_points(t_ref))
    if not len(keep) or not len(keep_ref):
        return None
    j = np.clip(np.searchsorted(t[keep], t_ref[keep_ref]), 0, len(keep) - 1)
    match = np.abs(t[keep][j] - t_ref[keep_ref]) <= 1e-9 * np.maximum(1.0, np.abs(t_ref[keep_ref]))
    if match.sum() < 0.9 * len(keep_ref):
        return None
    return keep[j[match]], keep_ref[match]


def _without_event_samples(reference: Result, result: Result) -> Result:
    """The reference at its output points only, where ``result`` has no samples at events (the cs route).

    Between two output points the result is interpolated linearly; at an event
    instant of the reference that falls between them, a signal in a fast
    transient (a hand-over's) would be compared with a chord, not with itself.
    """
    if not np.all(_output_points(np.asarray(result.time, dtype=float))):
        return reference
    keep = _output_points(np.asarray(reference.time, dtype=float))
    return Result(reference.time[keep], {n: reference[n][keep] for n in reference.names}, reference.model,
                  reference.route)


def _changes(result: Result, reference: Result, signals: Sequence[str]) -> list[SignalChange]:
    common = _common_points(result, reference)
    out = []
    for name in signals:
        if name not in result:
            continue
        if common is not None:
            y, y_ref, t_ref = (np.asarray(result[name])[common[0]], np.asarray(reference[name])[common[1]],
                               np.asarray(reference.time)[common[1]])
        else:
            y_ref, t_ref = np.asarray(reference[name]), np.asarray(reference.time)
            y = np.interp(t_ref, result.time, result[name])
        diff = np.abs(y - y_ref)
        i = int(np.argmax(diff))
        scale = max(float(np.ptp(reference[name])), 0.001)
        out.append(SignalChange(name, float(diff[i]), float(diff[i]) / scale, float(t_ref[i])))
    return out


def check(model: str, result: Result, *, root: Path | None = None) -> Outcome:
    """Compare a result of ``model`` (simulated as its experiment says) with its reference."""
    reference, signals = load_reference(model, root)
    outcome = Outcome(model, signals, reference)
    outcome.failures = compare(result, _without_event_samples(reference, result), signals, tol=TUBE_TOL)
    outcome.changes = _changes(result, reference, signals)
    return outcome


def update(model: str, *, root: Path | None = None, route: str = "fmu",
           tolerance: float | None = None) -> tuple[Path, list[SignalChange]]:
    """Make (or remake) the reference of ``model``, simulated on ``route`` as its experiment says but tighter.

    The tolerance defaults to the experiment's divided by 100. Keeps an existing
    comparisonSignals.txt; returns the CSV written and how every signal moved
    against the old reference (empty for a new one).
    """
    exp = library.get_class(model).experiment
    tight = tolerance if tolerance is not None else (exp.rtol if exp else 1e-6) / TIGHTER
    result = routes.simulate(model, route, routes.Options(tolerance=tight))
    folder = reference_dir(model, root)
    listing = folder / "comparisonSignals.txt"
    try:
        old, signals = load_reference(model, root)
    except ReferenceError:
        old, signals = None, comparison_signals_for(model, result)
    if not signals:
        raise ReferenceError(f"{listing}: {model} has no signals to compare (list them in its comparisonSignals.txt)")
    missing = [s for s in signals if s not in result]
    if missing:
        raise ReferenceError(f"{listing}: {model} has no signal(s) {', '.join(missing)}")
    folder.mkdir(parents=True, exist_ok=True)
    listing.write_text("\n".join(["time", *signals]) + "\n", encoding="utf-8")
    csv = result.select(signals).to_csv(_csv_path(model, root), digits=DIGITS)
    versions = ", ".join(f"{p} {metadata.version(p)}" for p in ("rumoca", "casadi", "fmpy"))
    (folder / "creation.txt").write_text(
        f"Reference result of {model}\n"
        f"made by: python -m harness regress --update {model}\n"
        f"route: {route}; relative tolerance {tight:g} (the experiment's / {TIGHTER:g}); "
        f"output as the experiment annotation says\n"
        f"tools: {versions}\n"
        f"date: {datetime.date.today().isoformat()}\n", encoding="utf-8")
    changes = _changes(result, old, signals) if old is not None else []
    return csv, changes
