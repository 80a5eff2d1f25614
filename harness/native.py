"""The Rumoca native route: compile a model with Rumoca and run Rumoca's own simulator.

:func:`load` is the one place that calls ``rumoca.Session().load``; it checks
the model name against the library scan first (so a typo gives
:class:`~harness.errors.UnknownModelError` with suggestions rather than
Rumoca's "resolve/parse failed") and turns Rumoca's compile errors into
:class:`~harness.errors.CompileError` carrying Rumoca's diagnostics.
:func:`simulate` takes its time span and tolerance from the model's
``experiment`` annotation (Rumoca does not read it) and returns a
:class:`~harness.result.Result` with route ``"native"``.
"""

from __future__ import annotations

import difflib
import math
import re
import signal
import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path

import rumoca

from harness import library
from harness.errors import CompileError, HarnessError, SimulationError, UnknownModelError
from harness.mo_scan import Experiment, LibraryScanError, ModelicaClass, read_source, scan_source
from harness.result import Result

__all__ = ["ROUTE", "experiment_of", "load", "parameter_values", "simulate"]

ROUTE = "native"

_models: dict[tuple[str, str, str], rumoca.Model] = {}


def _source_key(library_file: Path) -> str:
    """A hash of the sources a Session loading *library_file* would see."""
    return library.source_hash(library_file.parent)


def _find(model: str, library_file: Path | None) -> ModelicaClass | None:
    """The scanned class of *model*; raises UnknownModelError when it surely is absent.

    For a file outside the library the scan is best effort: when the file
    cannot be scanned, None is returned and Rumoca reports the problem.
    """
    if library_file is None:
        return library.get_class(model)
    library_file = Path(library_file)
    skipped: list[LibraryScanError] = []
    try:
        if library_file.name == "package.mo":
            classes = library.find_classes(library_file.parent, skipped=skipped)
        else:
            classes = scan_source(read_source(library_file), library_file)
    except (LibraryScanError, ValueError, OSError):
        return None
    by_name = {c.name: c for c in classes}
    if model in by_name:
        return by_name[model]
    if skipped:
        return None  # it may be in a file the scanner could not read: Rumoca will say
    suggestions = difflib.get_close_matches(model, list(by_name), n=3, cutoff=0.6)
    raise UnknownModelError(model, suggestions, where=str(library_file))


def _diagnostics(exc: Exception, library_file: Path, model: str) -> str:
    """Rumoca's message, plus its located diagnostics (file:line) when it has them."""
    text = str(exc)
    try:
        diags = rumoca.validate(str(library_file), model=model)
    except Exception:  # noqa: BLE001 - best effort only; the message above is the essential part
        diags = []
    located = [str(d).strip() for d in diags if getattr(d, "level", "") == "error"][:5]
    if located:
        text += "\n\nLocated diagnostics:\n" + "\n\n".join(located)
    elif not re.search(r"\.mo:\d+", text):
        mentions = _mentions(text, model, library_file)
        if mentions:
            text += ("\n\n(Rumoca gives no position; where the model first mentions what it names: "
                     + "; ".join(mentions) + ")")
    if "\ufeff" in text:
        text += ("\n(a file starts with a UTF-8 byte-order mark, which rumoca 0.10.2 does not accept; "
                 "OpenModelica and Dymola do: save the file without it)")
    return text


def _mentions(text: str, model: str, library_file: Path) -> list[str]:
    """``name: file:line`` of the first whole-word use, in the model's own class, of the names a message quotes."""
    try:
        cls = _find(model, None if Path(library_file).resolve() == library.LIBRARY_FILE.resolve() else library_file)
    except HarnessError:
        return []
    if cls is None:
        return []
    names = []
    for name in re.findall(r"[`'](\w+)[`']", text):
        if name not in names and name not in model.split("."):
            names.append(name)
    source = read_source(cls.path)
    out = []
    for name in names[:3]:
        m = re.search(rf"(?<![\w.]){re.escape(name)}\b", cls.body)
        if m:
            out.append(f"{name}: {cls.path}:{source.count(chr(10), 0, cls.offset + m.start()) + 1}")
    return out


def load(model: str, *, library_file: Path | None = None) -> rumoca.Model:
    """Compile *model* with Rumoca and return the ``rumoca.Model`` handle.

    *library_file* defaults to the OmniWheels ``package.mo``; compiled models
    are cached until a source file changes. Raises UnknownModelError or
    CompileError.
    """
    cls = _find(model, library_file)
    if cls is not None and cls.partial:
        raise CompileError(model, f"{model} is declared partial ({cls.path}): a partial class is incomplete and "
                           "cannot be simulated (Modelica 3.4, section 4.4.2); extend it in a model of its own",
                           compiler="harness")
    path = Path(library_file or library.LIBRARY_FILE).resolve()
    key = (str(path), model, _source_key(path))
    cached = _models.get(key)
    if cached is not None:
        return cached
    risky = _crash_risk(path)
    if risky:
        probe_load(path, model, risky)
    try:
        handle = rumoca.Session().load(str(path), model=model)
    except rumoca.RumocaError as exc:
        raise CompileError(model, _diagnostics(exc, path, model), compiler="rumoca") from exc
    _models[key] = handle
    return handle


def _crash_risk(path: Path) -> str:
    """Where the sources a Session reads hold a construct rumoca 0.10.2 is known to crash on ('' if none).

    ``model extends B`` (a class-extends) makes its compiler die with a
    segmentation fault, which would end the harness without a word.
    """
    try:
        classes = (library.find_classes(path.parent, skipped=[]) if path.name == "package.mo"
                   else scan_source(read_source(path), path))
    except (LibraryScanError, ValueError, OSError):
        return ""
    for cls in classes:
        if cls.extends_class:
            line = read_source(cls.path).count("\n", 0, cls.offset) + 1
            return f"the class-extends 'extends {cls.short_name}' at {cls.path}:{line}"
    return ""


PROBE_TIMEOUT = 300.0


def probe_load(path: Path, model: str, risk: str) -> None:
    """Compile ``model`` once in a child process; if the compiler crashes there, raise CompileError.

    Rumoca's crash is a signal to the whole process, which no Python
    handler survives, so the risky compile runs first where a crash costs
    only the child (about the time of one load, and only for sources that
    hold a risky construct, see :func:`_crash_risk`).  A compile error in
    the child is left to the in-process load, which reports it as usual.
    """
    script = ("import sys, rumoca\n"
              "try:\n    rumoca.Session().load(sys.argv[1], model=sys.argv[2])\n"
              "except rumoca.RumocaError:\n    pass\n")
    try:
        proc = subprocess.run([sys.executable, "-c", script, str(path), model], capture_output=True, text=True,
                              timeout=PROBE_TIMEOUT)
    except subprocess.TimeoutExpired:
        raise CompileError(model, f"Rumoca did not finish compiling the model within {PROBE_TIMEOUT:g} s "
                           f"(the sources hold {risk})", compiler="rumoca") from None
    if proc.returncode < 0:
        try:
            name = signal.Signals(-proc.returncode).name
        except ValueError:
            name = f"signal {-proc.returncode}"
        raise CompileError(model, f"the compiler crashed ({name}) while compiling the model: rumoca 0.10.2 fails "
                           f"on {risk}; OpenModelica or Dymola compile such models", compiler="rumoca")


def experiment_of(model: str, *, library_file: Path | None = None) -> Experiment:
    """The experiment annotation of *model*, or the Modelica defaults when it has none."""
    cls = _find(model, library_file)
    return (cls.experiment if cls is not None else None) or Experiment()


def parameter_values(model: str, *, library_file: Path | None = None) -> dict[str, float]:
    """The default values of the model's parameters as Rumoca evaluated them."""
    handle = load(model, library_file=library_file)
    return {p.name: float(p.value) for p in handle.parameters if p.value is not None}


def _with_params(handle: rumoca.Model, model: str, params: Mapping[str, float]) -> rumoca.Model:
    """Apply parameter overrides, recompiling when a structural parameter changes."""
    values = {k: float(v) for k, v in params.items()}
    known = set(handle.parameters.names)
    unknown = sorted(set(values) - known)
    if unknown:
        hints = [m for u in unknown for m in difflib.get_close_matches(u, sorted(known), n=2)]
        hint = f" (close matches: {', '.join(hints)})" if hints else ""
        raise SimulationError(model, ROUTE, f"unknown parameter(s) {', '.join(unknown)}{hint}")
    try:
        return handle.with_params(**values)
    except rumoca.StructuralParamError:
        # Rumoca's recompile type-checks the value: 3.0 is rejected for an
        # Integer parameter, while 3 is accepted for a Real one.
        exact = {k: int(v) if float(v).is_integer() else v for k, v in values.items()}
        try:
            return handle.with_params(recompile=True, **exact)
        except rumoca.RumocaError as exc:
            raise CompileError(model, str(exc), compiler="rumoca") from exc


def simulate(
    model: str,
    *,
    stop_time: float | None = None,
    start_time: float | None = None,
    interval: float | None = None,
    tolerance: float | None = None,
    params: dict[str, float] | None = None,
    library_file: Path | None = None,
) -> Result:
    """Simulate *model* with Rumoca's simulator and return its Result (route "native").

    ``None`` arguments are taken from the model's experiment annotation (see
    :class:`~harness.mo_scan.Experiment` for the defaults); when the stop or
    start time is overridden and the annotation has no Interval, the output
    interval is (stop - start)/500. The absolute tolerance equals the
    relative one. Raises UnknownModelError, CompileError or SimulationError.
    """
    try:
        t0, t1, dt, rtol = experiment_of(model, library_file=library_file).resolve(
            start_time, stop_time, interval, tolerance)
    except ValueError as exc:
        raise SimulationError(model, ROUTE, str(exc)) from None
    handle = load(model, library_file=library_file)
    if params:
        handle = _with_params(handle, model, params)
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

