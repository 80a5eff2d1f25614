"""Every simulation route behind one interface: a model and solver options in, a :class:`Result` out.

The routes:

``native``
    Rumoca's own simulator (no FMU; DAEs of index one only).
``fmu``
    the compiled FMI 3.0 FMU's Model Exchange interface in the harness's own
    CVode loop (:mod:`harness.routes.model_exchange`; Python for every right-hand side).
``cs``
    the same FMU's Co-Simulation interface (FMI 3.0 or 2.0), CVODE inside
    (:mod:`harness.routes.co_simulation`; Python only before and after the run).
``openmodelica``
    omc's ``simulate`` where ``omc`` is on PATH (:mod:`harness.routes.openmodelica`).

A model is resolved once, by the one front end (:func:`harness.compiler.frontend.resolve`:
the library that holds it, its experiment annotation), into a
:class:`~harness.compiler.frontend.ModelSpec`; a route's ``prepare(spec, options)``
builds what it needs (cached) into a :class:`Build`, and its
``simulate(build, options)`` runs it, filling ``None`` options from the
spec's experiment, so that a run can be timed without its build.  Both raise
:class:`~harness.errors.HarnessError` subclasses naming the model.  Each
route is one object of the :class:`Route` interface in :data:`REGISTRY`
(name -> route); the CLI takes its route choices, their help and the default
from it.  :func:`prepare` and :func:`simulate` resolve a name and dispatch;
the CLI, the demo, the check, the regression run, the bench and the tests
call them.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from harness.compiler import build_compiled, build_fmu, frontend
from harness.compiler.frontend import ModelSpec
from harness.errors import SimulationError
from harness.modelica.userlib import LibraryPaths
from harness.result import Result
from harness.routes import native, openmodelica
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import EventLog, SolverOptions, simulate_fmu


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
    """What a route's ``prepare`` made for a model: the FMU (None for native and openmodelica) and its sizes."""

    route: str
    model: ModelSpec
    fmu: Path | None
    cached: bool
    seconds: float
    states: int = -1
    event_indicators: int = -1
    nonlinear_blocks: int = -1


class Route(Protocol):
    """One way to simulate a model: ``prepare`` builds what it needs (cached), ``simulate`` runs what it built."""

    name: str
    description: str

    def prepare(self, model: ModelSpec, options: Options) -> Build: ...

    def simulate(self, build: Build, options: Options, events: EventLog | None) -> Result: ...


def _modifiers(options: Options) -> dict[str, float] | None:
    return dict(options.modifiers) or None


def _solver(build: Build, options: Options) -> SolverOptions:
    t0, t1, dt, rtol = build.model.window(build.route, options.start_time, options.stop_time, options.interval,
                                          options.tolerance)
    return SolverOptions(t0, t1, dt, rtol, options.max_step)


class _Native:
    name = "native"
    description = "Rumoca's own simulator"

    def prepare(self, model: ModelSpec, options: Options) -> Build:
        t0 = time.perf_counter()
        frontend.load(model.name, library_file=model.library_file)
        return Build(self.name, model, None, False, time.perf_counter() - t0)

    def simulate(self, build: Build, options: Options, events: EventLog | None) -> Result:
        # Rumoca recompiles for a structural parameter: it is one more parameter here
        params = {**options.params, **options.modifiers}
        return native.simulate(build.model, stop_time=options.stop_time, start_time=options.start_time,
                               interval=options.interval, tolerance=options.tolerance, params=params or None)


class _CompiledFmu:
    """What the two routes of the compiled FMU share: the run of its file by the route's ``runner``."""

    runner: Callable[..., Result]

    def simulate(self, build: Build, options: Options, events: EventLog | None) -> Result:
        assert build.fmu is not None
        return self.runner(build.fmu, _solver(build, options), start_values=dict(options.params) or None,
                           model=build.model.name, events=events, outputs=options.outputs)


class _ModelExchange(_CompiledFmu):
    name = "fmu"
    description = "compiled FMI 3.0 FMU, its Model Exchange interface in the harness's Python CVode loop"
    runner = staticmethod(simulate_fmu)

    def prepare(self, model: ModelSpec, options: Options) -> Build:
        info = build_fmu(model, modifiers=_modifiers(options))
        return Build(self.name, model, info.fmu, info.cached, info.seconds, info.states, info.event_indicators,
                     info.nonlinear_blocks)


class _CoSimulation(_CompiledFmu):
    name = "cs"
    description = "compiled FMU (FMI 3.0 or 2.0 Co-Simulation), CVODE inside, C output loop"
    runner = staticmethod(simulate_cs)

    def prepare(self, model: ModelSpec, options: Options) -> Build:
        compiled = build_compiled(model, modifiers=_modifiers(options))
        counts = compiled.counts
        return Build(self.name, model, compiled.fmu(options.fmi_version), compiled.cached, compiled.seconds,
                     int(counts.get("states", -1)), int(counts.get("event_indicators", -1)),
                     int(counts.get("nonlinear_blocks", -1)))


class _OpenModelica:
    name = "openmodelica"
    description = "OpenModelica's simulate (omc on PATH)"

    def prepare(self, model: ModelSpec, options: Options) -> Build:
        if model.library_file is not None or options.modifiers:
            raise SimulationError(model.name, self.name,
                                  "the openmodelica route runs library models without modifiers only")
        return Build(self.name, model, None, False, 0.0)  # omc translates and compiles in its own run

    def simulate(self, build: Build, options: Options, events: EventLog | None) -> Result:
        return openmodelica.simulate(build.model.name, stop_time=options.stop_time, start_time=options.start_time,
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


def prepare(model: str | ModelSpec, route: str, options: Options | None = None) -> Build:
    """Compile or build (cached) what ``route`` needs for ``model`` (a name is resolved with the options' library)."""
    options = options or Options()
    return get(route).prepare(frontend.resolve(model, options.library_file), options)


def simulate(model: str | ModelSpec | Build, route: str = DEFAULT_ROUTE, options: Options | None = None, *,
             events: EventLog | None = None) -> Result:
    """Simulate ``model`` on ``route`` (a :class:`Build` of that route runs as it is, without a new prepare).

    ``events`` collects the located state events (fmu and cs routes).
    """
    options = options or Options()
    if isinstance(model, Build):
        if model.route != route:
            raise ValueError(f"a build of route {model.route!r} cannot run on route {route!r}")
        build = model
    else:
        build = prepare(model, route, options)
    return get(route).simulate(build, options, events)


__all__ = ["Build", "DEFAULT_ROUTE", "DESCRIPTIONS", "EventLog", "ModelSpec", "Options", "REGISTRY", "ROUTES", "Route",
           "get", "prepare", "simulate"]
