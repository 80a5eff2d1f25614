"""The OpenModelica check: every example and rig in omc, with its default settings, against the fmu route.

``python -m harness check --route openmodelica [MODEL ...]`` runs, per model,
one omc process (``simulate`` as the experiment annotation says, nothing else
set: OpenModelica's defaults) under a time limit, then the harness's fmu route
as the reference, and compares them:

* the **tube**: every point of OpenModelica's result must lie within
  ``TUBE = 2e-3`` of the signal's range of the reference's values within
  +-2 output intervals of its time (the range is the fmu result's, at least
  1e-3 of its magnitude); this allows for events found a little apart;
* the **event rows**: both routes record an event as two rows at its instant,
  the left and the right limit; OpenModelica's pair is compared with the fmu
  route's pair at the same event (within ``EVENT_MATCH`` output intervals),
  left with left and right with right, held to the same ``TUBE``.

Every variable of the fmu result that OpenModelica writes too (``der(...)``
aside) is compared. :func:`main` prints a table (omc's time, the end time
reached, the events, the largest deviation, its signal and time).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from harness import routes
from harness.errors import HarnessError
from harness.modelica import library
from harness.result import Result
from harness.routes import openmodelica

__all__ = ["EVENT_MATCH", "TIME_LIMIT", "TUBE", "WINDOW", "Deviation", "Outcome", "check", "compare", "event_instants",
           "main"]

TUBE = 2e-3  # of the signal's range
WINDOW = 2.0  # output intervals either side
EVENT_MATCH = 0.01  # output intervals: two routes' events closer than this are the same event
# Seconds for one omc process: translation, C compilation and simulation. The roller models take
# 50-90 s of translation and compilation on 2 cores before they simulate (the paper's roller with
# inertia: 138 s in all, 49 s of it simulation); the tests bound the simulation itself to a minute.
TIME_LIMIT = 300.0


@dataclass(frozen=True)
class Deviation:
    """The largest deviation of one comparison, as a fraction of the signal's range."""

    value: float
    signal: str
    time: float
    kind: str  # "tube" or "event"


@dataclass
class Outcome:
    """What the check of one model found."""

    model: str
    omc_seconds: float = 0.0
    simulation_seconds: float | None = None
    end_time: float | None = None
    stop_time: float = 0.0
    signals: int = 0
    events_om: int = 0
    events_paired: int = 0
    worst: Deviation | None = None
    error: str = ""
    notes: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.error and self.worst is not None and self.worst.value <= TUBE

    def describe(self) -> str:
        """One paragraph: the figures, and what failed."""
        if self.error:
            return f"{self.model}: {self.error}"
        w = self.worst
        where = f"{w.value:.2e} of range in {w.signal} at t = {w.time:.9g} s ({w.kind})" if w else "no signal compared"
        return (f"{self.model}: omc {self.omc_seconds:.1f} s, t_end {self.end_time:g} s, {self.signals} signals, "
                f"{self.events_paired} of {self.events_om} OpenModelica events paired; largest deviation {where}")


def event_instants(r: Result) -> np.ndarray:
    """Indices i of the left-limit rows: ``time[i] == time[i + 1]`` (the right limit is row i + 1)."""
    same = np.flatnonzero(np.diff(r.time) == 0)
    # three rows at one instant (two events at once): the first and the last are the limits
    return same[np.concatenate([[True], np.diff(same) > 1])] if same.size else same


def _right_of(r: Result, left: int) -> int:
    k = left + 1
    while k + 1 < len(r.time) and r.time[k + 1] == r.time[left]:
        k += 1
    return k


def _ranges(reference: Result, names: list[str]) -> dict[str, float]:
    out = {}
    for name in names:
        y = reference[name]
        out[name] = max(float(np.ptp(y)), 1e-3 * max(1.0, float(np.max(np.abs(y)))), 1e-9)
    return out


def compare(om: Result, reference: Result, interval: float) -> tuple[Deviation | None, int, int, int]:
    """(largest deviation, signals compared, OpenModelica's events, events paired) of *om* against *reference*."""
    names = [n for n in reference.names if n in om and not n.startswith("der(")]
    ranges = _ranges(reference, names)
    t_ref, t_om = reference.time, om.time
    lo = np.searchsorted(t_ref, t_om - WINDOW * interval, side="left")
    hi = np.searchsorted(t_ref, t_om + WINDOW * interval, side="right") - 1
    covered = hi >= lo
    lo_c, hi_c = lo[covered], hi[covered]
    width = int(np.max(hi_c - lo_c)) + 1 if covered.any() else 0
    worst: Deviation | None = None

    def consider(value: float, name: str, at: float, kind: str) -> None:
        nonlocal worst
        if worst is None or value > worst.value:
            worst = Deviation(value, name, at, kind)

    for name in names:
        y_ref, y_om = reference[name], om[name][covered]
        wmin = np.full(y_om.shape, np.inf)
        wmax = np.full(y_om.shape, -np.inf)
        for j in range(width):
            values = y_ref[np.minimum(lo_c + j, hi_c)]
            wmin, wmax = np.minimum(wmin, values), np.maximum(wmax, values)
        excess = np.maximum(np.maximum(wmin - y_om, y_om - wmax), 0.0) / ranges[name]
        excess = np.where(np.isfinite(y_om), excess, np.inf)
        k = int(np.argmax(excess)) if excess.size else 0
        consider(float(excess[k]) if excess.size else 0.0, name, float(t_om[covered][k]) if excess.size else 0.0,
                 "tube")
    om_events, ref_events = event_instants(om), event_instants(reference)
    paired = 0
    for left in om_events:
        t = om.time[left]
        if ref_events.size == 0:
            break
        nearest = ref_events[int(np.argmin(np.abs(reference.time[ref_events] - t)))]
        if abs(reference.time[nearest] - t) > EVENT_MATCH * interval:
            continue
        paired += 1
        rows = ((left, nearest), (_right_of(om, left), _right_of(reference, nearest)))
        for name in names:
            for i_om, i_ref in rows:
                consider(abs(float(om[name][i_om]) - float(reference[name][i_ref])) / ranges[name], name, float(t),
                         "event")
    return worst, len(names), int(om_events.size), paired


def check(model: str, time_limit: float = TIME_LIMIT) -> Outcome:
    """Simulate *model* in OpenModelica (its defaults, within *time_limit* s) and on the fmu route; compare."""
    cls = library.get_class(model)
    exp = cls.experiment
    if exp is None:
        raise HarnessError(f"{model} has no experiment annotation: nothing to simulate")
    t0, t1, interval, _ = exp.resolve(None, None, None, None)
    outcome = Outcome(model, stop_time=t1)
    start = time.perf_counter()
    try:
        om = openmodelica.simulate(model, timeout=time_limit)
    except HarnessError as error:
        outcome.omc_seconds = time.perf_counter() - start
        outcome.error = f"OpenModelica: {error}"
        return outcome
    outcome.omc_seconds = time.perf_counter() - start
    outcome.simulation_seconds = om.stats.get("timeSimulation")
    outcome.end_time = float(om.time[-1])
    try:
        reference = routes.simulate(model, "fmu")
    except HarnessError as error:
        outcome.error = f"fmu route: {error}"
        return outcome
    outcome.worst, outcome.signals, outcome.events_om, outcome.events_paired = compare(om, reference, interval)
    return outcome


def main(models: list[str] | None = None, time_limit: float = TIME_LIMIT) -> int:
    """Check every model (default: every class with an experiment annotation), print the table; 1 on a failure."""
    if not openmodelica.available():
        raise HarnessError(openmodelica.unavailable_reason())
    names = models or [c.name for c in library.simulatable_models()]
    header = (f"{'model':58s} {'omc s':>7s} {'sim s':>7s} {'t_end':>7s} {'events':>9s} "
              f"{'largest deviation':>34s}  status")
    print(header)
    outcomes = []
    for name in names:
        o = check(name, time_limit)
        outcomes.append(o)
        sim = f"{o.simulation_seconds:.2f}" if o.simulation_seconds is not None else "-"
        end = f"{o.end_time:g}" if o.end_time is not None else "-"
        worst = f"{o.worst.value:.1e} {o.worst.signal} ({o.worst.kind})" if o.worst else "-"
        status = "ok" if o.ok else "FAILED"
        print(f"{name:58s} {o.omc_seconds:7.1f} {sim:>7s} {end:>7s} {o.events_paired:4d}/{o.events_om:<4d} "
              f"{worst:>34s}  {status}", flush=True)
        if o.error:
            print(f"    {o.error}".replace("\n", "\n    "))
    failed = sum(not o.ok for o in outcomes)
    print(f"{len(outcomes) - failed} of {len(outcomes)} models agree with the fmu route within {TUBE:g} of range "
          f"(+-{WINDOW:g} output intervals; event rows as left/right limits; omc limit {time_limit:g} s)")
    return 1 if failed else 0
