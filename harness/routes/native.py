"""The Rumoca native route: Rumoca's own simulator.

The model comes from the front end (:mod:`harness.compiler.frontend`: load,
diagnostics, experiment annotation; ``load``, ``experiment_of`` and
``parameter_values`` are re-exported here).  :func:`simulate` takes its
time span and tolerance from the model's ``experiment`` annotation (Rumoca does not read it) and returns a
:class:`~harness.result.Result` with route ``"native"``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import rumoca

from harness.compiler.frontend import (
    LibraryPaths,
    ModelSpec,
    experiment_of,
    load,
    load_modified,
    parameter_values,
    resolve,
    structural_parameters,
    unknown_parameters,
)
from harness.errors import SimulationError
from harness.result import Result

__all__ = ["ROUTE", "experiment_of", "load", "parameter_values", "simulate"]

ROUTE = "native"


def _with_params(handle: rumoca.Model, model: str, params: Mapping[str, float],
                 library_file: LibraryPaths) -> rumoca.Model:
    """Apply parameter overrides; a structural parameter (an array size) gets a compile of its own."""
    values = {k: float(v) for k, v in params.items()}
    unknown = unknown_parameters(handle, values)
    if unknown:
        raise SimulationError(model, ROUTE, f"unknown {unknown}")
    try:
        return handle.with_params(**values)
    except rumoca.StructuralParamError:
        structural = structural_parameters(handle, values)
        modified = load_modified(model, structural, library_file=library_file)
        tunable = {k: v for k, v in values.items() if k not in structural}
        return modified.with_params(**tunable) if tunable else modified


def simulate(
    model: str | ModelSpec,
    *,
    stop_time: float | None = None,
    start_time: float | None = None,
    interval: float | None = None,
    tolerance: float | None = None,
    params: dict[str, float] | None = None,
    library_file: LibraryPaths = None,
) -> Result:
    """Simulate *model* (a name or a :class:`~harness.compiler.frontend.ModelSpec`) with Rumoca's own simulator.

    ``None`` arguments are taken from the model's experiment annotation (see
    :class:`~harness.modelica.scan.Experiment` for the defaults); when the stop or
    start time is overridden and the annotation has no Interval, the output
    interval is (stop - start)/500. The absolute tolerance equals the
    relative one. Raises UnknownModelError, CompileError or SimulationError.
    """
    spec = resolve(model, library_file)
    model, library_file = spec.name, spec.library_file
    t0, t1, dt, rtol = spec.window(ROUTE, start_time, stop_time, interval, tolerance)
    handle = load(model, library_file=library_file)
    if params:
        handle = _with_params(handle, model, params, library_file)
    config = rumoca.SimConfig(rtol=rtol, atol=rtol)
    try:
        r = handle.simulate(t=(t0, t1), dt=dt, config=config)
    except rumoca.RumocaError as exc:
        detail = str(exc)
        if "structurally singular" in detail:
            detail += (" (Rumoca's simulator does not reduce the DAE index, which a wheel that differentiates"
                       " its carrier position needs: use the FMU route, --route fmu)")
        raise SimulationError(model, ROUTE, detail) from exc
    except (ValueError, RuntimeError) as exc:
        raise SimulationError(model, ROUTE, f"{type(exc).__name__}: {exc}") from exc
    time = r.time
    notes: list[str] = []
    if len(time) == 0 or not math.isclose(float(time[-1]), t1, rel_tol=1e-9, abs_tol=1e-9 * max(1.0, abs(t1))):
        end = f"{float(time[-1]):g}" if len(time) else "the start"
        if len(time) and r.termination and _has_terminate(handle):
            # terminate() ends a simulation successfully (Modelica 3.4, section 8.3.8)
            notes.append(f"terminate() at t = {end}: {r.termination}")
        else:
            detail = f"stopped at t={end} instead of {t1:g}"
            if r.termination:
                detail += f" ({r.termination})"
            raise SimulationError(model, ROUTE, detail)
    return Result(time, {name: r[name] for name in r.names}, model=model, route=ROUTE, warnings=notes)


def _has_terminate(handle: rumoca.Model) -> bool:
    """Whether the model holds a terminate() (Rumoca reports its message as the termination reason)."""
    try:
        actions = handle.to_dict("dae")["storage"].get("event_actions", [])
    except Exception:  # noqa: BLE001 - without the DAE the early stop stays an error
        return False
    return any("terminate" in (a.get("kind") or {}) for a in actions)


