"""Every simulation route behind one interface: a model and solver options in, a :class:`Result` out.

The routes:

``native``
    Rumoca's own simulator (no FMU; DAEs of index one only).
``fmu``
    the compiled FMI 3.0 FMU's Model Exchange interface in the harness's own
    CVode loop (:mod:`harness.simulate`; Python for every right-hand side).
``cs``
    the same FMU's Co-Simulation interface (FMI 3.0 or 2.0), CVODE inside
    (:mod:`harness.cosim`; Python only before and after the run).
``openmodelica``
    omc's ``simulate`` where ``omc`` is on PATH (:mod:`harness.openmodelica`).

All of them take the model through the one front end (:mod:`harness.frontend`:
Rumoca load and diagnostics, experiment annotation) and fill ``None`` options
from the model's experiment annotation.  :func:`prepare` builds what a route
needs (cached), so that :func:`simulate` can be timed on its own; both raise
:class:`~harness.errors.HarnessError` subclasses naming the model.  The CLI,
the demo, the bench and the tests call these two functions.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from harness.errors import SimulationError
from harness.result import Result
from harness.simulate import EventLog
from harness.userlib import LibraryPaths

ROUTES = ("native", "fmu", "cs", "openmodelica")
DEFAULT_ROUTE = "cs"  # the compiled FMU's own CVODE: the fastest, and what the demo reports
DESCRIPTIONS = {
    "native": "Rumoca's own simulator",
    "fmu": "compiled FMI 3.0 FMU, its Model Exchange interface in the harness's Python CVode loop",
    "cs": "compiled FMU (FMI 3.0 or 2.0 Co-Simulation), CVODE inside, C output loop",
    "openmodelica": "OpenModelica's simulate (omc on PATH)",
}


@dataclass(frozen=True)
class Options:
    """What a route is asked to do; ``None`` takes the experiment annotation's value (or the route's default)."""

    stop_time: float | None = None
    start_time: float | None = None
    interval: float | None = None
    tolerance: float | None = None
    max_step: float | None = None  # fmu and cs routes: bound on the solver's step (default: the interval)
    params: Mapping[str, float] = field(default_factory=dict)
    modifiers: Mapping[str, float] = field(default_factory=dict)  # structural parameters: a build of their own
    outputs: list[str] | None = None  # fmu and cs routes: the variables to record (default: all)
    fmi_version: str = "3.0"  # cs route
    library_file: LibraryPaths = None  # one user library (file or package folder), or several


@dataclass
class Build:
    """What :func:`prepare` made for a route: the FMU (None for native and openmodelica) and its sizes."""

    route: str
    fmu: Path | None
    cached: bool
    seconds: float
    states: int = -1
    event_indicators: int = -1
    nonlinear_blocks: int = -1


def _check(route: str) -> None:
    if route not in ROUTES:
        raise ValueError(f"unknown route {route!r}: one of {', '.join(ROUTES)}")


def prepare(model: str, route: str, options: Options | None = None) -> Build:
    """Compile or build (cached) what ``route`` needs for ``model``."""
    _check(route)
    o = options or Options()
    modifiers = dict(o.modifiers) or None
    if route == "native":
        from harness import frontend

        t0 = time.perf_counter()
        frontend.load(model, library_file=o.library_file)
        return Build(route, None, False, time.perf_counter() - t0)
    if route == "openmodelica":
        return Build(route, None, False, 0.0)
    from harness.fmu import build_compiled, build_fmu

    if route == "fmu":
        info = build_fmu(model, library_file=o.library_file, modifiers=modifiers)
        return Build(route, info.fmu, info.cached, info.seconds, info.states, info.event_indicators,
                     info.nonlinear_blocks)
    compiled = build_compiled(model, library_file=o.library_file, modifiers=modifiers)
    counts = compiled.counts
    return Build(route, compiled.fmu(o.fmi_version), compiled.cached, compiled.seconds,
                 int(counts.get("states", -1)), int(counts.get("event_indicators", -1)),
                 int(counts.get("nonlinear_blocks", -1)))


def simulate(model: str, route: str = DEFAULT_ROUTE, options: Options | None = None, *,
             events: EventLog | None = None) -> Result:
    """Simulate ``model`` on ``route``; ``events`` collects the located state events (fmu and cs routes)."""
    _check(route)
    o = options or Options()
    params = dict(o.params)
    modifiers = dict(o.modifiers) or None
    if route == "native":
        from harness import native

        if modifiers:
            params = {**params, **modifiers}  # Rumoca recompiles for a structural parameter
        return native.simulate(model, stop_time=o.stop_time, start_time=o.start_time, interval=o.interval,
                               tolerance=o.tolerance, params=params or None, library_file=o.library_file)
    if route == "openmodelica":
        from harness import openmodelica

        if o.library_file is not None or modifiers:
            raise SimulationError(model, route, "the openmodelica route runs library models without modifiers only")
        return openmodelica.simulate(model, stop_time=o.stop_time, start_time=o.start_time, interval=o.interval,
                                     tolerance=o.tolerance, params=params or None)
    if route == "fmu":
        from harness.simulate import simulate_model

        return simulate_model(model, stop_time=o.stop_time, start_time=o.start_time, interval=o.interval,
                              tolerance=o.tolerance, max_step=o.max_step, params=params or None,
                              library_file=o.library_file, events=events, outputs=o.outputs, modifiers=modifiers)
    from harness.cosim import simulate_model_cs

    return simulate_model_cs(model, stop_time=o.stop_time, start_time=o.start_time, interval=o.interval,
                             tolerance=o.tolerance, max_step=o.max_step, params=params or None,
                             library_file=o.library_file, events=events, outputs=o.outputs,
                             version=o.fmi_version, modifiers=modifiers)


__all__ = ["Build", "DEFAULT_ROUTE", "DESCRIPTIONS", "Options", "ROUTES", "prepare", "simulate"]
