"""The compiled route: the Co-Simulation FMU's own CVODE steps, Python only between output points.

:func:`simulate_cs` instantiates a compiled FMU (:mod:`harness.compiler.compiled`)
as a Co-Simulation slave through fmpy's low-level API, sets the parameters
and the solver settings (``solver.tolerance``, ``solver.maxStep``), and calls
``doStep`` once per output interval, from a small C loop
(:mod:`harness.compiler.driver`) that reads the outputs into one table, so that no
Python runs between output points (from Python where no C compiler is at hand).  Event times come from the FMU's
``logEvents`` log category, the solver's counters from its ``solver.*``
variables (``Result.stats``).  Any failure inside the FMU (an assertion, a
CVODE error, invalid settings) is logged by the FMU with the model, the time
and the cause, and raised here as :class:`~harness.errors.SimulationError`.
"""

from __future__ import annotations

import ctypes
import shutil
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.model_description import ModelDescription

from harness.compiler import driver
from harness.compiler.cache import read_resource
from harness.compiler.codegen import SOLVER_MAX_STEP, SOLVER_SECONDS, SOLVER_TOLERANCE, STATISTICS
from harness.errors import SimulationError
from harness.result import Result
from harness.routes.model_exchange import EventLog, SolverOptions, checked_request, warning_text

ROUTE = "cs"


class _Log:
    """Collects what the FMU logs: event times and error messages."""

    def __init__(self) -> None:
        self.events: list[float] = []
        self.errors: list[str] = []
        self.warnings: list[str] = []
        self.terminated: str | None = None  # "terminate() at t = ...: message"
        self.step_limits: dict[str, int] = {}

    def __call__(self, category: bytes | None, message: bytes | None, status: int) -> None:
        text = (message or b"").decode("utf-8", "replace").replace("%%", "%")
        cat = (category or b"").decode("utf-8", "replace")
        if cat == "logEvents" and "event at t = " in text:
            self.events.append(float(text.rsplit("=", 1)[1]))
        elif cat == "logEvents" and text.startswith("terminate() at t = "):
            self.terminated = text
        elif cat == "logStepLimits" and " steps set by " in text:
            count, state = text.split(" steps set by ", 1)
            self.step_limits[state] = int(count)
        elif cat == "logStatusWarning":
            self.warnings.append(warning_text(text))
        elif status >= 2:
            self.errors.append(text)


def _slave(md, unzipdir: str, log: _Log, categories: list[str]):
    """An instantiated Co-Simulation slave whose log goes to ``log``, with the FMU's log ``categories`` on."""
    if md.fmiVersion.startswith("3"):
        from fmpy.fmi3 import FMU3Slave

        fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName="omniwheels")

        def log3(env, status, category, message):  # noqa: ANN001 - ctypes callback
            log(category, message, status)

        fmu.instantiate(logMessage=log3)
        fmu.setDebugLogging(True, categories)
        return fmu
    from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="omniwheels")
    callbacks = fmi2CallbackFunctions()

    def log2(env, name, status, category, message):  # noqa: ANN001 - ctypes callback
        log(category, message, status)

    callbacks.logger = fmi2CallbackLoggerTYPE(log2)
    fmu._omniwheels_callbacks = callbacks  # keep the callback alive as long as the instance
    fmu.instantiate(callbacks=callbacks)
    fmu.setDebugLogging(True, categories)
    return fmu


def simulate_cs(
    fmu: Path,
    options: SolverOptions,
    *,
    start_values: Mapping[str, float] | None = None,
    outputs: list[str] | None = None,
    model: str = "",
    events: EventLog | None = None,
) -> Result:
    """Run a compiled FMU's Co-Simulation interface on the output grid of ``options``."""
    md = read_model_description(str(fmu))
    name = model or md.modelName
    if md.coSimulation is None:
        raise SimulationError(name, ROUTE, f"{fmu} offers no Co-Simulation interface")
    values = dict(start_values or {})
    variables, outputs = checked_request(md, fmu, name, ROUTE, values, outputs)
    # Settings given as parameters win over the options (the FMU checks both).
    values.setdefault(SOLVER_TOLERANCE, options.tolerance)
    values.setdefault(SOLVER_MAX_STEP, options.max_step if options.max_step is not None else options.interval())
    vrs = [variables[n].valueReference for n in outputs]
    types = [variables[n].type for n in outputs]
    log = _Log()
    unzipdir = tempfile.mkdtemp(prefix="omniwheels-cs-")
    try:
        extract(str(fmu), unzipdir)
        counting = events is not None and events.count_step_limits
        slave = _slave(md, unzipdir, log, ["logEvents"] + (["logStepLimits"] if counting else []))
        try:
            # the C loop knows no terminate(): a model that has one steps from Python
            terminates = bool((read_resource(fmu) or {}).get("terminate_messages"))
            return _run(_CoSimulation(slave, md), variables, values, outputs, vrs, types, options, name, log,
                        events, use_driver=not terminates)
        finally:
            try:
                slave.terminate()  # a run that ended before its stop time logs its step limits here
            except Exception:  # noqa: BLE001 - a failed instance may refuse to terminate
                pass
            slave.freeInstance()
            if events is not None:
                events.step_limits.update(log.step_limits)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


class _CoSimulation:
    """The Co-Simulation calls of the loop under one set of names, for FMI 3.0 and FMI 2.0 alike."""

    def __init__(self, slave, md: ModelDescription) -> None:
        self.slave = slave
        self.fmi3 = md.fmiVersion.startswith("3")
        self.prefix = "fmi3" if self.fmi3 else "fmi2"
        self.get_float = slave.getFloat64 if self.fmi3 else slave.getReal
        self.set_float = slave.setFloat64 if self.fmi3 else slave.setReal
        self.get_int = slave.getInt32 if self.fmi3 else slave.getInteger
        self.get_float_c_name = "fmi3GetFloat64" if self.fmi3 else "fmi2GetReal"

    def initialize(self, tolerance: float, t0: float, t1: float) -> None:
        if self.fmi3:
            self.slave.enterInitializationMode(tolerance=tolerance, startTime=t0, stopTime=t1)
        else:
            self.slave.setupExperiment(tolerance=tolerance, startTime=t0, stopTime=t1)
            self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def float_reader(self, refs, values, n: int) -> Callable[[], None]:
        """Reads n Float64/Real values by reference into ``values`` with one FMI call."""
        call, component = getattr(self.slave, self.get_float_c_name), self.slave.component
        if self.fmi3:
            return lambda: call(component, refs, n, values, n)
        return lambda: call(component, refs, n, values)

    def terminated_in_step(self, error: Exception | None, result: object, log: _Log) -> bool:
        """terminate() ended the simulation inside a step (FMI 3: a flag; FMI 2: fmi2Discard)."""
        if self.fmi3:
            return bool(result[1]) if isinstance(result, tuple) else False
        return error is not None and getattr(error, "status", None) == 2 and log.terminated is not None


def _run(fmi: _CoSimulation, variables, values, outputs, vrs, types, options, name, log, events,
         use_driver=True) -> Result:
    slave = fmi.slave
    t0, t1 = options.start_time, options.stop_time
    interval = options.interval()
    real = [k for k, ty in enumerate(types) if ty in ("Real", "Float64")]
    integer = [k for k, ty in enumerate(types) if ty in ("Integer", "Int32")]
    boolean = [k for k, ty in enumerate(types) if ty == "Boolean"]
    n_real, n_out = len(real), len(vrs)
    buffer = (ctypes.c_uint32 * n_real)(*[vrs[k] for k in real])
    data = (ctypes.c_double * n_real)()
    read_floats = fmi.float_reader(buffer, data, n_real)
    # The C output loop reads Float64 values and knows no terminate(): a model with discrete outputs
    # or a terminate() steps from Python.
    use_driver = use_driver and n_real == n_out

    def read() -> np.ndarray:
        if n_real:
            read_floats()
        row = np.empty(n_out)
        row[real] = np.frombuffer(data, dtype=np.float64, count=n_real)
        if integer:
            row[integer] = fmi.get_int([vrs[k] for k in integer])
        if boolean:
            row[boolean] = [float(b) for b in slave.getBoolean([vrs[k] for k in boolean])]
        return row

    def failure(what: str, t: float) -> SimulationError:
        detail = "; ".join(log.errors) or f"{what} failed at t = {t:.9g}"
        return SimulationError(name, ROUTE, detail)

    times: list[float] = []
    rows: list[np.ndarray] = []
    t = t0
    started = time.perf_counter()
    try:
        for key, value in values.items():
            fmi.set_float([variables[key].valueReference], [float(value)])
        fmi.initialize(options.tolerance, t0, t1)
        n_steps = int(np.ceil((t1 - t0) / interval - 1e-9)) if t1 > t0 else 0
        table = _drive(fmi, t0, t1, interval, n_steps, buffer, n_out) if use_driver else None
        if table is not None:
            times = [min(t0 + k * interval, t1) for k in range(n_steps + 1)]
            rows = list(table)
            t = t1
        else:
            times.append(t)
            rows.append(read())
            stopped = log.terminated is not None
            for k in range(1, n_steps + 1):
                if stopped:
                    break
                t_next = min(t0 + k * interval, t1)
                try:
                    outcome, failed = slave.doStep(t, t_next - t), None
                except Exception as error:  # noqa: BLE001 - fmpy's FMICallException
                    outcome, failed = None, error
                if fmi.terminated_in_step(failed, outcome, log):
                    t_next, stopped = float(fmi.get_float([0])[0]), True  # the time at which it fired
                elif failed is not None:
                    raise failed
                t = t_next
                times.append(t)
                rows.append(read())
        integration = time.perf_counter() - started
        stats = _statistics(fmi, variables)
        stats["integration_seconds"] = integration
    except SimulationError:
        raise
    except _StepFailed as error:
        raise failure(str(error), error.t) from None
    except Exception as error:  # noqa: BLE001 - fmpy raises a generic exception on an FMI error status
        raise failure(str(error), t) from None
    if events is not None:
        events.times.extend(log.events)
    table = np.asarray(rows, dtype=float).reshape(len(times), n_out)
    notes = list(log.warnings) + ([log.terminated] if log.terminated else [])
    return Result(np.asarray(times), {n: table[:, i] for i, n in enumerate(outputs)}, model=name, route=ROUTE,
                  stats=stats, warnings=notes)


class _StepFailed(Exception):
    """The C output loop stopped on an error status at ``t``."""

    def __init__(self, t: float) -> None:
        super().__init__(f"doStep failed at t = {t:.9g}")
        self.t = t


def _drive(fmi: _CoSimulation, t0: float, t1: float, interval: float, n_steps: int, buffer, n_out: int):
    """The whole output loop in C (:mod:`harness.compiler.driver`): the table of outputs, or None without the driver."""
    lib = driver.load()
    if lib is None:
        return None
    table = np.zeros((n_steps + 1, n_out))
    done = ctypes.c_long(0)
    slave = fmi.slave
    do_step = ctypes.cast(getattr(slave.dll, f"{fmi.prefix}DoStep"), ctypes.c_void_p)
    get = ctypes.cast(getattr(slave.dll, fmi.get_float_c_name), ctypes.c_void_p)
    run = lib.ow_drive_fmi3 if fmi.fmi3 else lib.ow_drive_fmi2
    status = run(slave.component, do_step, get, t0, t1, interval, n_steps, ctypes.cast(buffer, ctypes.c_void_p),
                 n_out, table.ctypes.data_as(ctypes.c_void_p), ctypes.byref(done))
    if status:
        raise _StepFailed(min(t0 + max(done.value - 1, 0) * interval, t1))
    return table


def _statistics(fmi: _CoSimulation, variables) -> dict[str, float]:
    ints = [variables[n].valueReference for n in STATISTICS if n in variables]
    counts = fmi.get_int(ints)
    reals = [variables[n].valueReference for n in SOLVER_SECONDS]
    seconds = fmi.get_float(reals)
    stats = {n.split(".", 1)[1]: float(c) for n, c in zip(STATISTICS, counts, strict=False)}
    stats.update({n.split(".", 1)[1]: float(s) for n, s in zip(SOLVER_SECONDS, seconds, strict=False)})
    return stats
