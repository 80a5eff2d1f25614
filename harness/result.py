"""The one result type of the harness, its CSV form and the tube comparison.

Every route (Rumoca native, FMU in fmpy, OpenModelica) returns a
:class:`Result`. Its CSV file follows the MSL reference-results layout: a
header line of quoted names, ``"time"`` first, then one row per time point,
numbers written with ``%.16g``.

:func:`compare` follows the idea of the Modelica Association's csv-compare
tool: around the reference curve lies a tube, half-width ``tol*(t_max -
t_min)`` in time and ``tol*max(y_max - y_min, 0.001)`` in value; the result,
interpolated onto the reference time grid, must stay inside it. A signal
missing on either side is a failure, not a warning.
"""

from __future__ import annotations

import csv
import difflib
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["Result", "compare"]


@dataclass
class Result:
    """Time series of named signals from one simulation.

    ``time`` is non-decreasing (events may repeat a time point); every array
    in ``signals`` has the same length as ``time``. ``model`` and ``route``
    say where the result comes from; ``stats`` holds the solver's counters
    where the route reports them (steps, right-hand sides, Jacobians, events,
    Newton failures, seconds spent in the model); ``warnings`` holds the
    messages of the model's warning-level assertions that failed during the
    run (with the time).
    """

    time: np.ndarray
    signals: dict[str, np.ndarray] = field(default_factory=dict)
    model: str = ""
    route: str = ""
    stats: dict[str, float] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        """Convert to float arrays and check the lengths."""
        self.time = np.asarray(self.time, dtype=float)
        self.signals = {str(k): np.asarray(v, dtype=float) for k, v in self.signals.items()}
        for name, values in self.signals.items():
            if values.shape != self.time.shape:
                raise ValueError(
                    f"signal {name!r} has shape {values.shape}, time has shape {self.time.shape}"
                )

    @property
    def names(self) -> list[str]:
        """Signal names (without ``time``), in insertion order."""
        return list(self.signals)

    def __contains__(self, name: object) -> bool:
        """True for ``"time"`` and for every signal name."""
        return name == "time" or name in self.signals

    def __getitem__(self, name: str) -> np.ndarray:
        """The values of signal *name* (``"time"`` gives the time vector).

        Raises ``KeyError`` naming close matches when the signal is missing.
        """
        if name == "time":
            return self.time
        try:
            return self.signals[name]
        except KeyError:
            close = difflib.get_close_matches(name, self.names, n=5, cutoff=0.5)
            hint = f"; close matches: {', '.join(close)}" if close else ""
            where = f" of {self.model}" if self.model else ""
            raise KeyError(f"no signal {name!r} in the result{where}{hint}") from None

    def __iter__(self) -> Iterator[str]:
        """Iterate over the signal names."""
        return iter(self.signals)

    def __len__(self) -> int:
        """Number of time points."""
        return len(self.time)

    def at(self, name: str, t: float | np.ndarray) -> float | np.ndarray:
        """Signal *name* at time(s) *t*, by linear interpolation (held constant outside)."""
        values = np.interp(t, self.time, self[name])
        return float(values) if np.ndim(values) == 0 else values

    def final(self, name: str) -> float:
        """The last value of signal *name*."""
        return float(self[name][-1])

    def select(self, names: Iterable[str]) -> Result:
        """A new Result with only the given signals (raises KeyError for a missing one)."""
        return Result(self.time.copy(), {n: self[n].copy() for n in names if n != "time"}, self.model, self.route,
                      stats=dict(self.stats), warnings=list(self.warnings))

    def to_csv(self, path: Path | str, digits: int = 16) -> Path:
        """Write the result in the MSL reference-results CSV layout with ``digits`` significant digits."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        header = ",".join(f'"{n}"' for n in ["time", *self.names])
        data = (np.column_stack([self.time, *self.signals.values()]) if len(self.time)
                else np.zeros((0, 1 + len(self.signals))))
        with path.open("w", encoding="utf-8", newline="\n") as fh:
            fh.write(header + "\n")
            for row in data:
                fh.write(",".join(f"{v:.{digits}g}" for v in row) + "\n")
        return path

    @classmethod
    def from_csv(cls, path: Path | str, model: str = "", route: str = "csv") -> Result:
        """Read a CSV file written by :meth:`to_csv` (or an MSL reference result)."""
        path = Path(path)
        with path.open(encoding="utf-8", newline="") as fh:
            rows = list(csv.reader(fh))
        if not rows:
            raise ValueError(f"{path}: empty CSV file")
        # OpenModelica ends every line with a comma: drop trailing empty fields.
        rows = [r[:-1] if r and not r[-1].strip() else r for r in rows]
        header = [h.strip() for h in rows[0]]
        if not header or header[0] != "time":
            raise ValueError(f"{path}: the first column must be 'time', found {header[:1]}")
        body = [r for r in rows[1:] if r and any(x.strip() for x in r)]
        try:
            data = np.array([[float(x) for x in r] for r in body], dtype=float).reshape(len(body), len(header))
        except ValueError as exc:
            raise ValueError(f"{path}: malformed data row ({exc})") from exc
        signals = {name: data[:, i] for i, name in enumerate(header) if i > 0}
        return cls(data[:, 0], signals, model, route)


def _window_extrema(y: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum and maximum of ``y[lo[i]:hi[i]+1]`` for every i (sparse table, O(n log n))."""
    mins, maxs = [y], [y]
    k = 1
    while 2 * k <= len(y):
        mins.append(np.minimum(mins[-1][:-k], mins[-1][k:]))
        maxs.append(np.maximum(maxs[-1][:-k], maxs[-1][k:]))
        k *= 2
    length = hi - lo + 1
    level = np.floor(np.log2(length)).astype(int)
    span = 1 << level
    wmin = np.empty_like(y)
    wmax = np.empty_like(y)
    for j in np.unique(level):
        sel = level == j
        a, b = lo[sel], hi[sel] - span[sel] + 1
        wmin[sel] = np.minimum(mins[j][a], mins[j][b])
        wmax[sel] = np.maximum(maxs[j][a], maxs[j][b])
    return wmin, wmax


def compare(
    result: Result,
    reference: Result,
    signals: Iterable[str] | None = None,
    tol: float = 2e-3,
    magnitude_floor: float = 0.0,
    range_floor: float = 0.001,
) -> list[str]:
    """Check *result* against *reference* inside a tube; return failure messages.

    *signals* defaults to all signals of the reference. For each signal the
    tube around the reference has half-width ``tol*(t_max - t_min)`` in time
    and ``tol*max(y_max - y_min, range_floor)`` in value (csv-compare, whose
    *range_floor* is 0.001); the result is
    interpolated onto the reference time grid and every point must lie in
    the tube. An empty list means the result passes.

    *magnitude_floor* > 0 also floors the value half-width at
    ``tol*magnitude_floor*max|y|``: for comparing two routes, where a signal
    that hardly varies (a wheel load of 147 N constant to 1e-7 N) would
    otherwise be held to the absolute floor of 0.001 and fail on solver noise.
    """
    names = list(reference.names if signals is None else signals)
    failures: list[str] = []
    t_ref = reference.time
    if len(t_ref) == 0:
        return ["the reference has no time points"]
    t0, t1 = float(t_ref[0]), float(t_ref[-1])
    dt = tol * (t1 - t0)
    if len(result.time) == 0 or result.time[0] > t0 + dt or result.time[-1] < t1 - dt:
        span = f"[{result.time[0]:g}, {result.time[-1]:g}]" if len(result.time) else "nothing"
        failures.append(f"the result covers {span}, the reference [{t0:g}, {t1:g}]")
        return failures
    lo = np.searchsorted(t_ref, t_ref - dt, side="left")
    hi = np.searchsorted(t_ref, t_ref + dt, side="right") - 1
    for name in names:
        if name == "time":
            continue
        if name not in reference:
            failures.append(f"{name}: missing in the reference")
            continue
        if name not in result:
            failures.append(f"{name}: missing in the result")
            continue
        y_ref = reference[name]
        y = np.interp(t_ref, result.time, result[name])
        if not np.all(np.isfinite(y)):
            failures.append(f"{name}: the result is not finite")
            continue
        dv = tol * max(float(np.max(y_ref) - np.min(y_ref)), range_floor,
                       magnitude_floor * float(np.max(np.abs(y_ref))))
        wmin, wmax = _window_extrema(y_ref, lo, hi)
        excess = np.maximum(y - (wmax + dv), (wmin - dv) - y)
        bad = np.flatnonzero(excess > 0)
        if bad.size:
            i = int(bad[np.argmax(excess[bad])])
            failures.append(
                f"{name}: {bad.size} of {len(t_ref)} points outside the tube "
                f"(value tolerance {dv:.3g}); worst at t={t_ref[i]:.6g}: "
                f"result {y[i]:.6g}, reference {y_ref[i]:.6g}"
            )
    return failures
