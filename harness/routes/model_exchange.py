"""Simulate Model Exchange FMUs with a solver the harness controls.

fmpy's ``simulate_fmu`` caps CVode's step at ``(stop - start)/50`` and offers no
way to change it; on the individual-roller wheel that cap was measured to skip
contact events that last a few milliseconds.  This module runs its own event
loop over fmpy's low-level FMI 2.0/3.0 API and fmpy's CVode binding, so that
the relative tolerance and the maximum step are set by the caller (from the
experiment annotation or the command line), state events are located through
the FMU's event indicators, and every event is recorded in the result.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import tempfile
from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field
from math import isclose
from pathlib import Path
from typing import Any

import numpy as np
from fmpy import extract, read_model_description
from fmpy.model_description import ModelDescription
from fmpy.simulation import apply_start_values, instantiate_fmu
from fmpy.validation import validate_fmu

from harness.compiler.cache import read_resource
from harness.errors import SimulationError, ValidationError
from harness.modelica.scan import Experiment
from harness.result import Result


@dataclass(frozen=True)
class SolverOptions:
    """How an FMU is integrated.

    ``max_step`` bounds CVode's internal step; ``None`` takes the output
    interval, which is what the experiment annotation promises a reader: no
    feature shorter than an output interval goes unseen by the error control.
    """

    start_time: float = 0.0
    stop_time: float = 1.0
    output_interval: float | None = None
    tolerance: float = 1e-6
    max_step: float | None = None
    max_num_steps: int = 100_000

    def interval(self) -> float:
        return self.output_interval or (self.stop_time - self.start_time) / 500.0


@dataclass
class EventLog:
    """Times of the state events the solver located, in order; on the cs route and with ``count_step_limits``,
    also how many of the solver's steps each state set (``step_limits``, from the FMU's ``logStepLimits``: the
    state whose estimated local error, weighted as the error test weighs it, was the largest in a step)."""

    times: list[float] = field(default_factory=list)
    count_step_limits: bool = False
    step_limits: dict[str, int] = field(default_factory=dict)


def warning_text(message: str) -> str:
    """A logged warning of an FMU built here, "<model>: warning at t = ...: <text>", from "warning" on."""
    return message.split(": ", 1)[1] if ": warning at t = " in message else message


class FmuLog:
    """What an FMU logs: its error messages, its warnings and the message of a terminate() that ended the run."""

    def __init__(self) -> None:
        self.errors: list[str] = []
        self.warnings: list[str] = []
        self.terminated: str | None = None

    def __call__(self, category: bytes | str | None, message: bytes | str | None, status: int) -> None:
        def text(v: bytes | str | None) -> str:
            return v.decode("utf-8", "replace") if isinstance(v, bytes) else (v or "")

        msg, cat = text(message).replace("%%", "%"), text(category)
        if cat == "logEvents" and msg.startswith("terminate() at t = "):
            self.terminated = msg
        elif cat == "logStatusWarning":
            self.warnings.append(warning_text(msg))
        elif status >= 2:
            self.errors.append(msg)

    def fmi3(self, env, status, category, message) -> None:  # noqa: ANN001 - ctypes callback
        self(category, message, status)

    def fmi2(self, env, name, status, category, message) -> None:  # noqa: ANN001 - ctypes callback
        self(category, message, status)


def _instantiate(unzipdir: str, md: ModelDescription, log: FmuLog):
    """A Model Exchange instance whose log messages go to ``log``."""
    if md.fmiVersion.startswith("3"):
        from fmpy.fmi3 import FMU3Model

        fmu = FMU3Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.modelExchange.modelIdentifier,
                        instanceName="omniwheels")
        fmu.instantiate(logMessage=log.fmi3)
        try:
            fmu.setDebugLogging(True, ["logEvents"])  # terminate() messages come in this category
        except Exception:  # noqa: BLE001 - CasADi's FMUs do not implement it; they never terminate
            pass
        return fmu
    return instantiate_fmu(unzipdir, md, fmi_type="ModelExchange", logger=log.fmi2)


def _not_finite(names: list[str], values: np.ndarray) -> list[str]:
    bad = [f"{n} = {v:g}" for n, v in zip(names, values, strict=False) if not np.isfinite(v)]
    return bad[:5] + (["..."] if len(bad) > 5 else [])


def validate(fmu: Path) -> list[str]:
    """Problems fmpy finds in the FMU's model description (empty when valid)."""
    problems = list(validate_fmu(str(fmu)))
    return problems


def experiment_of(fmu: Path) -> Experiment:
    """An FMU file's default experiment, as a model's experiment annotation (the Modelica defaults where absent)."""
    exp = read_model_description(str(fmu)).defaultExperiment

    def value(name: str) -> float | None:
        text = getattr(exp, name, None) if exp is not None else None
        return float(text) if text not in (None, "") else None

    start = value("startTime") or 0.0
    stop = value("stopTime")
    return Experiment(start, stop if stop is not None else start + 1.0, value("stepSize"), value("tolerance"))


def check_valid(fmu: Path) -> None:
    problems = validate(fmu)
    if problems:
        raise ValidationError(str(fmu), problems)


_NOT_RECORDED = ("parameter", "calculatedParameter", "independent")


def default_outputs(md: ModelDescription) -> list[str]:
    """Every variable but parameters, the harness's internal ones and the solver's counters (discrete ones too)."""
    return [v.name for v in md.modelVariables
            if v.type in ("Real", "Float64", "Integer", "Int32", "Boolean") and v.causality not in _NOT_RECORDED
            and not v.name.startswith(("__", "solver."))]


def checked_request(md: ModelDescription, fmu: Path, name: str, route: str, start_values: Mapping[str, float],
                    outputs: list[str] | None, states: Collection[str] = ()) -> tuple[dict[str, Any], list[str]]:
    """The FMU's variables by name and the outputs to record (default: :func:`default_outputs`), after checking
    what a run asks for: a :class:`SimulationError` for a start value or an output that names no variable, and
    for a start value of a variable that the FMU computes (a parameter bound to others, e.g. R0 = 0.75*R, or an
    algebraic variable: setting it would be silently ignored).  ``states`` may be set as well (an FMU whose
    model description does not mark their start values ``exact``)."""
    variables = {v.name: v for v in md.modelVariables}
    unknown = sorted(set(start_values) - set(variables))
    if unknown:
        raise SimulationError(name, route, f"no variables named {unknown} in {fmu.name}")
    fixed = sorted(n for n in start_values if variables[n].causality not in ("parameter", "input")
                   and variables[n].initial != "exact" and n not in states)
    if fixed:
        raise SimulationError(name, route, f"{fixed} cannot be set: computed from other parameters or the equations "
                              "(set the parameters they depend on)")
    outputs = default_outputs(md) if outputs is None else list(outputs)
    missing = sorted(set(outputs) - set(variables))
    if missing:
        raise SimulationError(name, route, f"no variables named {missing} in {fmu.name}")
    return variables, outputs


def simulate_fmu(
    fmu: Path,
    options: SolverOptions,
    *,
    start_values: Mapping[str, float] | None = None,
    outputs: list[str] | None = None,
    model: str = "",
    events: EventLog | None = None,
) -> Result:
    """Integrate a Model Exchange FMU and sample it on the output grid and at events.

    ``outputs`` selects the recorded variables (default: every Float64/Real
    variable that is not a parameter).  ``events`` receives the event times.
    Every event is recorded as two rows at its instant, as OpenModelica, Dymola
    and fmpy do: the left limit (every variable with the branches before the
    event) and the right limit (after the event iteration, the branches after
    it); see :class:`_OneSided` for how, with FMUs whose relations are not
    frozen between events.
    A failure raises :class:`SimulationError` naming the FMU, the time and the
    solver's message.
    """
    from fmpy.sundials import CVodeSolver

    md = read_model_description(str(fmu))
    side = read_resource(fmu) or {}
    if md.modelExchange is None:
        raise SimulationError(model or md.modelName, "fmu", f"{fmu} offers no Model Exchange interface")
    if events is not None and events.count_step_limits:
        raise SimulationError(model or md.modelName, "fmu", "the steps' limiting states are counted by the "
                              "Co-Simulation FMU's own CVODE (logStepLimits): run it on the cs route")
    variables, outputs = checked_request(md, fmu, model or md.modelName, "fmu", start_values or {}, outputs,
                                         side.get("states", []))
    # Float64 outputs are read with one call per sample; Integer and Boolean ones (discrete variables) apart.
    # (Integer ones first, then Boolean ones: the order in which each sample reads them)
    typed = ([n for n in outputs if variables[n].type in ("Integer", "Int32")]
             + [n for n in outputs if variables[n].type == "Boolean"])
    outputs = [n for n in outputs if n not in typed] + typed
    vrs = [variables[n].valueReference for n in outputs[:len(outputs) - len(typed)]]
    start_values = dict(start_values or {})

    unzipdir = tempfile.mkdtemp(prefix="omniwheels-fmu-")
    log = FmuLog()
    try:
        extract(str(fmu), unzipdir)
        instance = _instantiate(unzipdir, md, log)
        try:
            return _run(instance, md, options, start_values, outputs, vrs, model, events, CVodeSolver,
                        typed, variables, log)
        except SimulationError:
            raise
        except Exception as error:  # noqa: BLE001 - fmpy raises FMICallException on an FMI error status
            detail = "; ".join(log.errors) or f"{type(error).__name__}: {error}"
            raise SimulationError(model or md.modelName, "fmu", detail) from None
        finally:
            try:
                instance.terminate()
            except Exception:  # noqa: BLE001 - a failed run may leave the instance unterminable
                pass
            instance.freeInstance()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


class _ModelExchange:
    """The Model Exchange calls of the loop under one set of names, for FMI 3.0 and FMI 2.0 alike."""

    def __init__(self, instance, md: ModelDescription) -> None:
        self.instance = instance
        self.fmi3 = md.fmiVersion.startswith("3")
        self.get_derivatives = instance.getContinuousStateDerivatives if self.fmi3 else instance.getDerivatives
        self.get_int = instance.getInt32 if self.fmi3 else instance.getInteger
        self._update = instance.updateDiscreteStates if self.fmi3 else instance.newDiscreteStates

    def initialize(self, md: ModelDescription, start_values: dict[str, float], tolerance: float, t0: float,
                   t1: float) -> None:
        """Start values, then initialisation mode and its end (FMI 2.0 sets up the experiment first)."""
        if self.fmi3:
            apply_start_values(self.instance, md, start_values)
            self.instance.enterInitializationMode(tolerance=tolerance, startTime=t0, stopTime=t1)
        else:
            self.instance.setupExperiment(tolerance=tolerance, startTime=t0, stopTime=t1)
            apply_start_values(self.instance, md, start_values)
            self.instance.enterInitializationMode()
        self.instance.exitInitializationMode()

    def event_iteration(self) -> tuple[bool, float | None]:
        """Run the discrete-state update to a fixed point; return (terminate, next time event)."""
        needed = True
        terminate = False
        next_time: float | None = None
        while needed and not terminate:
            needed, terminate, _, _, defined, t_next = self._update()
            next_time = t_next if defined else None
        return terminate, next_time

    def reader(self, vrs: list[int]) -> Callable[[], np.ndarray]:
        """Reads a fixed list of Float64/Real variables with one FMI call into a buffer allocated once."""
        n = len(vrs)
        refs = (ctypes.c_uint32 * n)(*vrs)
        values = (ctypes.c_double * n)()
        component = self.instance.component
        if self.fmi3:
            call3 = self.instance.fmi3GetFloat64

            def read() -> np.ndarray:
                call3(component, refs, n, values, n)
                return np.frombuffer(values, dtype=np.float64, count=n).copy()
        else:
            call2 = self.instance.fmi2GetReal

            def read() -> np.ndarray:
                call2(component, refs, n, values)
                return np.frombuffer(values, dtype=np.float64, count=n).copy()
        return read


def _derivatives_not_finite(fmi: _ModelExchange, md: ModelDescription, nx: int) -> str:
    """Which derivatives are NaN or infinite at the point where the solver gave up ('' if none)."""
    if not nx:
        return ""
    try:
        dx = (ctypes.c_double * nx)()
        fmi.get_derivatives(dx, nx)
    except Exception:  # noqa: BLE001 - best effort, the solver's message is the essential part
        return ""
    names = [f"der({v.derivative.name})" for v in md.modelVariables if getattr(v, "derivative", None) is not None]
    bad = _not_finite(names if len(names) == nx else [f"der(x[{k}])" for k in range(nx)], np.frombuffer(dx, count=nx))
    return f" (not finite: {', '.join(bad)})" if bad else ""


class _Counters:
    """Solver statistics of the Python loop: model calls counted here, CVODE's own counters banked
    before each restart (CVodeReInit clears them)."""

    _CVODE = {"steps": "CVodeGetNumSteps", "newtonFailures": "CVodeGetNumNonlinSolvConvFails",
              "errorTestFailures": "CVodeGetNumErrTestFails", "jacobianEvaluations": "CVodeGetNumJacEvals",
              "rhsEvaluationsForJacobian": "CVodeGetNumLinRhsEvals"}

    def __init__(self) -> None:
        self.values: dict[str, float] = {}

    def wrap(self, key: str, fn):
        self.values[key] = 0.0

        def counted(*args):
            self.values[key] += 1
            return fn(*args)

        return counted

    def bank(self, solver) -> None:
        from fmpy.sundials.libraries import sundials_cvode

        for key, fname in self._CVODE.items():
            value = ctypes.c_long(0)
            try:
                getattr(sundials_cvode, fname)(ctypes.c_void_p(solver.cvode_mem), ctypes.byref(value))
            except AttributeError:
                continue
            self.values[key] = self.values.get(key, 0.0) + value.value
        self.values["restarts"] = self.values.get("restarts", -1.0) + 1


def _nominals_from(md, nx: int):
    """A ``get_nominals(array, n)`` that fills in the states' nominal values of the model description.

    The absolute tolerance of state i is the relative tolerance times its
    nominal; CasADi's FMUs report 1 for every state at run time, whatever
    their model description says, so the description is read instead.
    """
    nominals = []
    for derivative in md.derivatives[:nx]:
        try:
            value = abs(float(derivative.variable.derivative.nominal))
        except (AttributeError, TypeError, ValueError):
            value = 1.0
        nominals.append(value if value > 0 and math.isfinite(value) else 1.0)
    nominals += [1.0] * (nx - len(nominals))

    def fill(array, n: int) -> None:
        for k in range(n):
            array[k] = nominals[k]
    return fill


class _OneSided:
    """Puts an FMU at the state just before or just after an event, for its left and right limit rows.

    The FMUs evaluate their relations at whatever state they are given (CasADi's
    have no notion of freezing them between events, and the compiled ones
    freeze only the discrete part), and CVODE returns a root on its far side,
    within its root tolerance ``100*uround*(|tn| + |h|)``: at the returned
    instant a crossed relation already shows its new branch, and a second
    relation that crosses at the same instant in exact arithmetic (a roller
    handing the load over to the next one) may still show its old one, 1e-15 s
    early.  So the left limit is read at ``t - delta`` on the solver's own
    interpolant of the step just taken (``CVodeGetDky``), before any relation
    switched, and the right limit, after the event iteration, at ``t + delta``
    on the tangent of the solution after the event (the derivatives after a
    reinit, too), where every relation that switches at this instant has;
    ``delta`` is ten times the root tolerance, 1e-12 s at t = 5 s, far below
    any change of the values.  Both rows are recorded at ``t``; crossings that
    follow within ``delta`` are the same event (:meth:`same_event`), whose right
    limit is the one after the last of them (a ball reinitialised on the ground
    rises through it again 1e-14 s later; two rollers hand a load over).
    """

    def __init__(self, fmi: _ModelExchange, solver, nx: int) -> None:
        from fmpy.sundials.libraries import sundials_cvode
        from fmpy.sundials.nvector_serial import NV_DATA_S, N_VNew_Serial

        self.instance, self.nx, self.solver = fmi.instance, nx, solver
        self.get_dx = fmi.get_derivatives
        self.x = (ctypes.c_double * max(nx, 1))()
        self.moved = (ctypes.c_double * max(nx, 1))()
        self.dky = N_VNew_Serial(max(nx, 1), solver.sunctx) if nx else None
        self.dky_data = NV_DATA_S(self.dky) if nx else None
        self.cvode = sundials_cvode
        for name, args in (("CVodeGetDky", [ctypes.c_void_p, ctypes.c_double, ctypes.c_int, ctypes.c_void_p]),
                           ("CVodeGetLastStep", [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double)]),
                           ("CVodeGetCurrentTime", [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double)])):
            getattr(sundials_cvode, name).argtypes = args
            getattr(sundials_cvode, name).restype = ctypes.c_int
        self.last_event: float | None = None
        self.last_row = -1  # how many rows there were after the last right limit
        self.delta = 0.0

    def _set(self, t: float, x) -> None:
        self.instance.setTime(t)
        # with no states, setting none of them marks the new time (CasADi's FMUs, see _run)
        self.instance.setContinuousStates(x, self.nx)

    def _last_step(self) -> tuple[float, float]:
        """(end, length) of the step just taken."""
        tn, h = ctypes.c_double(0.0), ctypes.c_double(0.0)
        mem = ctypes.c_void_p(self.solver.cvode_mem)
        self.cvode.CVodeGetCurrentTime(mem, ctypes.byref(tn))
        self.cvode.CVodeGetLastStep(mem, ctypes.byref(h))
        return tn.value, abs(h.value)

    def same_event(self, t: float) -> bool:
        """Whether a crossing at t belongs to the event just recorded (within its delta)."""
        return self.last_event is not None and t - self.last_event <= self.delta

    def left(self, t: float, sample) -> None:
        """Record the left limit at t: the values at t - delta on the step's interpolant."""
        tn, h = self._last_step()
        self.delta = 1000 * np.finfo(float).eps * (abs(tn) + h)  # ten times CVODE's root tolerance
        self.last_event = t
        # not before the start of the step (a root found right after a restart): the interpolant ends there
        t_left = max(t - self.delta, tn - h)
        if self.nx:
            self.instance.getContinuousStates(self.x, self.nx)
            mem = ctypes.c_void_p(self.solver.cvode_mem)
            if t_left >= t or self.cvode.CVodeGetDky(mem, t_left, 0, self.dky) < 0:
                sample(t)  # the state at t
                return
            ctypes.memmove(self.moved, self.dky_data, ctypes.sizeof(ctypes.c_double) * self.nx)
        self._set(t_left, self.moved)
        sample(t)
        self._set(t, self.x)

    def right(self, t: float, sample) -> None:
        """Record the right limit: the values at t + delta on the tangent after the event, at the event's instant."""
        if self.nx:
            self.instance.getContinuousStates(self.x, self.nx)
            self.get_dx(self.moved, self.nx)
            for k in range(self.nx):
                self.moved[k] = self.x[k] + self.delta * self.moved[k]
        self._set(t + self.delta, self.moved)
        sample(self.last_event if self.last_event is not None else t)
        self._set(t, self.x)


def _run(instance, md, options, start_values, outputs, vrs, model, events, CVodeSolver,
         typed, variables, log) -> Result:
    name = model or md.modelName
    notes: list[str] = []

    def ended(t: float) -> bool:
        """The model asked to terminate at t: terminate() ends a run successfully, with a note."""
        notes.append(log.terminated or f"the model asked to terminate at t = {t:.9g}")
        return True

    t0, t1 = options.start_time, options.stop_time
    interval = options.interval()
    max_step = options.max_step if options.max_step is not None else interval
    fmi = _ModelExchange(instance, md)
    fmi.initialize(md, start_values, options.tolerance, t0, t1)
    terminate, next_time_event = fmi.event_iteration()
    stop = terminate and ended(t0)
    if not stop:
        instance.enterContinuousTimeMode()

    nx = md.numberOfContinuousStates
    nz = md.numberOfEventIndicators

    class _NoInput:
        def apply(self, *args, **kwargs):  # the harness drives no FMU inputs
            return None

    counters = _Counters()
    solver = CVodeSolver(
        nx=nx,
        nz=nz,
        get_x=instance.getContinuousStates,
        set_x=instance.setContinuousStates,
        get_dx=counters.wrap("rhsEvaluations", fmi.get_derivatives),
        get_z=counters.wrap("rootEvaluations", instance.getEventIndicators),
        get_nominals=_nominals_from(md, nx),
        set_time=instance.setTime,
        input=_NoInput(),
        startTime=t0,
        maxStep=max_step,
        relativeTolerance=options.tolerance,
        maxNumSteps=options.max_num_steps,
    )

    times: list[float] = []
    rows: list[np.ndarray] = []

    # One FMI call per sample reads the outputs, into a buffer allocated once.
    read = fmi.reader(list(vrs))
    n_out = len(vrs)
    int_vrs = [variables[n].valueReference for n in typed if variables[n].type in ("Integer", "Int32")]
    bool_vrs = [variables[n].valueReference for n in typed if variables[n].type == "Boolean"]
    get_int = fmi.get_int
    real_names = outputs[:n_out]

    def sample(t: float) -> None:
        row = read()
        times.append(t)
        if typed:
            row = np.concatenate([row, np.asarray(get_int(int_vrs) if int_vrs else [], dtype=float),
                                  np.asarray(instance.getBoolean(bool_vrs) if bool_vrs else [], dtype=float)])
        rows.append(row)
        if not np.all(np.isfinite(row)):
            raise SimulationError(name, "fmu", f"not finite at t = {t:.9g}: "
                                  f"{', '.join(_not_finite(real_names, row))} (an invalid argument of sqrt, log, "
                                  "asin, ..., a division by zero, or an unstable solution)")
    t = t0
    n_grid = 0
    sample(t)
    one_sided = _OneSided(fmi, solver, nx)
    states = (ctypes.c_double * max(nx, 1))()
    side_states = [v.derivative.name for v in md.modelVariables if getattr(v, "derivative", None) is not None]
    side_states = side_states if len(side_states) == nx else None
    while not stop and not (t > t1 or isclose(t, t1, rel_tol=0, abs_tol=1e-12 * max(1.0, abs(t1)))):
        next_grid = t0 + (n_grid + 1) * interval
        target = min(next_grid, t1)
        if next_time_event is not None and next_time_event < target:
            target = next_time_event
        try:
            state_event, _, t = solver.step(t, target)
        except RuntimeError as error:
            raise SimulationError(name, "fmu", f"CVode failed at t = {t:.9g}: {error}"
                                  + _derivatives_not_finite(fmi, md, nx)) from None
        instance.setTime(t)
        if nx == 0:
            # CasADi's FMU re-evaluates its equations when states are set, not when only
            # the time is: without states, setting none of them marks the new time.
            instance.setContinuousStates((ctypes.c_double * 1)(), 0)
        step_event = False
        if md.modelExchange.needsCompletedIntegratorStep:
            step_event, terminate = instance.completedIntegratorStep()
            if terminate and ended(t):
                sample(t)
                break
        time_event = next_time_event is not None and isclose(t, next_time_event, rel_tol=0, abs_tol=1e-12)
        on_grid = isclose(t, next_grid, rel_tol=0, abs_tol=1e-9 * interval)
        if on_grid:
            n_grid += 1
        if state_event or time_event or step_event:
            discontinuous = state_event or time_event
            if discontinuous:
                counters.values["events"] = counters.values.get("events", 0.0) + 1
                if events is not None:
                    events.times.append(t)
            # the second crossing of a simultaneous pair: the rows of the first show this one's too
            merged = discontinuous and one_sided.same_event(t) and one_sided.last_row == len(rows)
            if merged:
                times.pop()
                rows.pop()
            elif discontinuous:
                one_sided.left(t, sample)
            else:
                sample(t)
            instance.enterEventMode()
            terminate, next_time_event = fmi.event_iteration()
            if terminate and ended(t):
                sample(t)  # the values with which it ended
                break
            instance.enterContinuousTimeMode()
            counters.bank(solver)
            solver.reset(t)
            if discontinuous:
                one_sided.right(t, sample)
                one_sided.last_row = len(rows)
            else:
                sample(t)
        elif on_grid or isclose(t, t1):
            sample(t)
        if nx:
            instance.getContinuousStates(states, nx)
            if not np.all(np.isfinite(np.frombuffer(states, count=nx))):
                raise SimulationError(name, "fmu", f"a state is not finite at t = {t:.9g}: " + ", ".join(
                    _not_finite(side_states or [f"x[{k}]" for k in range(nx)], np.frombuffer(states, count=nx))))

    instance.terminate()  # the FMU checks its 'when terminal()' assertions here
    counters.bank(solver)
    data = np.asarray(rows, dtype=float)
    return Result(
        time=np.asarray(times, dtype=float),
        signals={n: data[:, i] for i, n in enumerate(outputs)},
        model=name,
        route="fmu",
        stats=dict(counters.values),
        warnings=log.warnings + notes,
    )
