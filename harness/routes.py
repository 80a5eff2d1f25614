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
:class:`~harness.errors.HarnessError` subclasses naming the model.  Each
route is one object of the :class:`Route` interface in :data:`REGISTRY`
(name -> route); the CLI takes its route choices, their help and the default
from it, and the CLI, the demo, the check, the bench and the tests call
:func:`prepare` and :func:`simulate`, which dispatch through it.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from harness.errors import SimulationError
from harness.result import Result
from harness.simulate import EventLog
from harness.userlib import LibraryPaths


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


class Route(Protocol):
    """One way to simulate a model: ``prepare`` builds what it needs (cached), ``simulate`` runs it."""

    name: str
    description: str

    def prepare(self, model: str, options: Options) -> Build: ...

    def simulate(self, model: str, options: Options, events: EventLog | None) -> Result: ...


def _modifiers(options: Options) -> dict[str, float] | None:
    return dict(options.modifiers) or None


class _Native:
    name = "native"
    description = "Rumoca's own simulator"

    def prepare(self, model: str, options: Options) -> Build:
        from harness import frontend

        t0 = time.perf_counter()
        frontend.load(model, library_file=options.library_file)
        return Build(self.name, None, False, time.perf_counter() - t0)

    def simulate(self, model: str, options: Options, events: EventLog | None) -> Result:
        from harness import native

        # Rumoca recompiles for a structural parameter: it is one more parameter here
        params = {**options.params, **options.modifiers}
        return native.simulate(model, stop_time=options.stop_time, start_time=options.start_time,
                               interval=options.interval, tolerance=options.tolerance, params=params or None,
                               library_file=options.library_file)


class _ModelExchange:
    name = "fmu"
    description = "compiled FMI 3.0 FMU, its Model Exchange interface in the harness's Python CVode loop"

    def prepare(self, model: str, options: Options) -> Build:
        from harness.fmu import build_fmu

        info = build_fmu(model, library_file=options.library_file, modifiers=_modifiers(options))
        return Build(self.name, info.fmu, info.cached, info.seconds, info.states, info.event_indicators,
                     info.nonlinear_blocks)

    def simulate(self, model: str, options: Options, events: EventLog | None) -> Result:
        from harness.simulate import simulate_model

        return simulate_model(model, stop_time=options.stop_time, start_time=options.start_time,
                              interval=options.interval, tolerance=options.tolerance, max_step=options.max_step,
                              params=dict(options.params) or None, library_file=options.library_file,
                              events=events, outputs=options.outputs, modifiers=_modifiers(options))


class _CoSimulation:
    name = "cs"
    description = "compiled FMU (FMI 3.0 or 2.0 Co-Simulation), CVODE inside, C output loop"

    def prepare(self, model: str, options: Options) -> Build:
        from harness.fmu import build_compiled

        compiled = build_compiled(model, library_file=options.library_file, modifiers=_modifiers(options))
        counts = compiled.counts
        return Build(self.name, compiled.fmu(options.fmi_version), compiled.cached, compiled.seconds,
                     int(counts.get("states", -1)), int(counts.get("event_indicators", -1)),
                     int(counts.get("nonlinear_blocks", -1)))

    def simulate(self, model: str, options: Options, events: EventLog | None) -> Result:
        from harness.cosim import simulate_model_cs

        return simulate_model_cs(model, stop_time=options.stop_time, start_time=options.start_time,
                                 interval=options.interval, tolerance=options.tolerance, max_step=options.max_step,
                                 params=dict(options.params) or None, library_file=options.library_file,
                                 events=events, outputs=options.outputs, version=options.fmi_version,
                                 modifiers=_modifiers(options))


class _OpenModelica:
    name = "openmodelica"
    description = "OpenModelica's simulate (omc on PATH)"

    def prepare(self, model: str, options: Options) -> Build:
        return Build(self.name, None, False, 0.0)  # omc translates and compiles in its own run

    def simulate(self, model: str, options: Options, events: EventLog | None) -> Result:
        from harness import openmodelica

        if options.library_file is not None or options.modifiers:
            raise SimulationError(model, self.name, "the openmodelica route runs library models without modifiers only")
        return openmodelica.simulate(model, stop_time=options.stop_time, start_time=options.start_time,
                                     interval=options.interval, tolerance=options.tolerance,
                                     params=dict(options.params) or None)


REGISTRY: dict[str, Route] = {r.name: r for r in (_Native(), _ModelExchange(), _CoSimulation(), _OpenModelica())}
ROUTES = tuple(REGISTRY)
DEFAULT_ROUTE = "cs"  # the compiled FMU's own CVODE: the fastest, and what the demo reports
DESCRIPTIONS = {name: r.description for name, r in REGISTRY.items()}


def get(route: str) -> Route:
    """The route named ``route``; ValueError naming the routes for another name."""
    try:
        return REGISTRY[route]
    except KeyError:
        raise ValueError(f"unknown route {route!r}: one of {', '.join(ROUTES)}") from None


def prepare(model: str, route: str, options: Options | None = None) -> Build:
    """Compile or build (cached) what ``route`` needs for ``model``."""
    return get(route).prepare(model, options or Options())


def simulate(model: str, route: str = DEFAULT_ROUTE, options: Options | None = None, *,
             events: EventLog | None = None) -> Result:
    """Simulate ``model`` on ``route``; ``events`` collects the located state events (fmu and cs routes)."""
    return get(route).simulate(model, options or Options(), events)


__all__ = ["Build", "DEFAULT_ROUTE", "DESCRIPTIONS", "Options", "REGISTRY", "ROUTES", "Route", "get", "prepare",
           "simulate"]
