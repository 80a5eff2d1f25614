"""The OpenModelica backend: build FMUs and simulate through ``omc`` scripts.

Used where the OpenModelica compiler is installed: ``omc`` on PATH, or the
path in the environment variable ``OMC``. Each call writes a ``.mos`` script
into a working directory, runs ``omc`` on it, and reads back what every
statement printed between markers, so the return values (``loadFile``'s
Boolean, ``buildModelFMU``'s file name, ``simulate``'s result record) and
``getErrorString()`` can be checked one by one. A compiler error raises
:class:`~harness.errors.CompileError` with omc's own messages.

OpenModelica scripting functions used (OpenModelica User's Guide, "Scripting
API"): ``loadFile(fileName) -> Boolean``, ``buildModelFMU(className,
version, fmuType, fileNamePrefix) -> String`` (the generated ``.fmu``, or
``""``), ``simulate(className, startTime, stopTime, numberOfIntervals,
tolerance, fileNamePrefix, outputFormat, simflags) -> SimulationResult``
and ``getErrorString() -> String``.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from harness.errors import CompileError, HarnessError, SimulationError
from harness.modelica import library
from harness.modelica.scan import Experiment
from harness.result import Result

__all__ = ["ROUTE", "OmcTimeout", "available", "build_fmu", "omc_path", "run_script", "simulate", "unavailable_reason"]

ROUTE = "openmodelica"
_NAME = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*$")
_MARK = "@@OMNIWHEELS"


def omc_path() -> str | None:
    """The omc executable: ``$OMC`` if set and executable, else ``omc`` on PATH."""
    env = os.environ.get("OMC")
    if env and shutil.which(env):
        return shutil.which(env)
    return shutil.which("omc")


def available() -> bool:
    """True when the OpenModelica compiler can be run."""
    return omc_path() is not None


def unavailable_reason() -> str:
    """Why the backend cannot be used ('' when it can)."""
    if available():
        return ""
    return (
        "OpenModelica is not installed: no 'omc' on PATH (and $OMC not set); "
        "install OpenModelica (or build it: docs/openmodelica.md) or set OMC=/path/to/omc to run the "
        "OpenModelica backend"
    )


def _mo_string(text: str) -> str:
    """A Modelica string literal for *text*."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _unquote(value: str) -> str:
    """The contents of a Modelica string literal printed by omc (or the text itself)."""
    value = value.strip()
    if len(value) >= 2 and value[0] == value[-1] == '"':
        value = value[1:-1]
        value = re.sub(r'\\(["\\])', r"\1", value)
    return value


class OmcTimeout(HarnessError):
    """omc ran longer than its time limit (and was stopped)."""


@dataclass
class ScriptOutput:
    """What omc printed for each marked statement, plus the whole log."""

    sections: dict[str, str]
    log: str
    returncode: int

    def value(self, key: str) -> str:
        """The printed result of statement *key* ('' when it printed nothing)."""
        return self.sections.get(key, "").strip()

    def errors(self, key: str) -> str:
        """The getErrorString() text recorded after statement *key*."""
        return _unquote(self.sections.get(f"{key}:errors", ""))


def run_script(statements: list[tuple[str, str]], workdir: Path, timeout: float = 1800.0) -> ScriptOutput:
    """Run ``(key, statement)`` pairs as one .mos script in *workdir*.

    After each statement ``getErrorString()`` is recorded under
    ``"<key>:errors"``. Raises HarnessError when omc cannot be started.
    """
    omc = omc_path()
    if omc is None:
        raise HarnessError(unavailable_reason())
    lines = []
    for key, stmt in statements:
        for k, s in ((key, stmt), (f"{key}:errors", "getErrorString();")):
            lines.append(f'print("{_MARK} BEGIN {k}\\n");')
            lines.append(s)
            lines.append(f'print("\\n{_MARK} END {k}\\n");')
    script = workdir / "omniwheels.mos"
    script.write_text("\n".join(lines) + "\n", encoding="utf-8")
    try:
        # a session of its own, so that a timeout stops the simulation executable omc started too
        # (RUST_LIB_BACKTRACE=0: the Rust omc captures a backtrace at every internal failure otherwise, ~3x slower)
        env = {**os.environ, "RUST_LIB_BACKTRACE": os.environ.get("RUST_LIB_BACKTRACE", "0")}
        proc = subprocess.Popen([omc, script.name], cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, start_new_session=True, env=env)
    except OSError as exc:
        raise HarnessError(f"running {omc} on {script} failed: {exc}") from exc
    try:
        stdout, stderr = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        raise OmcTimeout(f"{omc} did not finish {script.name} within {timeout:g} s (stopped)") from None
    log = stdout + (("\n" + stderr) if stderr else "")
    pattern = re.compile(rf"{_MARK} BEGIN (\S+)\n(.*?)\n{_MARK} END \1\n", re.DOTALL)
    sections = {m.group(1): m.group(2) for m in pattern.finditer(stdout)}
    return ScriptOutput(sections, log, proc.returncode)


def _check_model(model: str) -> None:
    """Make sure *model* is a class of the library and a plain dotted name."""
    library.get_class(model)
    if not _NAME.match(model):
        raise HarnessError(f"model name {model!r} is not a plain dotted Modelica name")


def _load_statements() -> list[tuple[str, str]]:
    """Statements that load the library."""
    return [("loadFile", f"loadFile({_mo_string(library.LIBRARY_FILE.resolve().as_posix())});")]


def _check_load(model: str, out: ScriptOutput) -> None:
    """Raise CompileError when loadFile failed."""
    if out.value("loadFile") != "true":
        detail = out.errors("loadFile") or out.log
        raise CompileError(model, f"loadFile of {library.LIBRARY_FILE} failed:\n{detail}", compiler="omc")


def _has_error(messages: str) -> bool:
    """True when omc's messages contain an error (not only warnings/notifications)."""
    return re.search(r"^\s*(\[[^\]]*\]\s*)?Error:", messages, re.MULTILINE) is not None


def build_fmu(model: str, out_dir: Path, version: str = "2.0", fmu_type: str = "me_cs") -> Path:
    """Build an FMU of *model* with ``buildModelFMU`` and return its path in *out_dir*.

    The FMU is called ``<model with dots as underscores>.fmu``. Raises
    UnknownModelError, CompileError (with omc's diagnostics) or HarnessError.
    """
    _check_model(model)
    if version not in ("1.0", "2.0", "3.0") or fmu_type not in ("me", "cs", "me_cs"):
        raise HarnessError(f"unsupported FMU kind for {model}: version {version!r}, type {fmu_type!r}")
    out_dir = Path(out_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    prefix = model.replace(".", "_")
    with tempfile.TemporaryDirectory(prefix="omc-fmu-") as tmp:
        work = Path(tmp)
        stmts = _load_statements() + [
            (
                "buildModelFMU",
                f"buildModelFMU({model}, version={_mo_string(version)}, fmuType={_mo_string(fmu_type)}, "
                f"fileNamePrefix={_mo_string(prefix)});",
            )
        ]
        out = run_script(stmts, work)
        _check_load(model, out)
        reported = _unquote(out.value("buildModelFMU"))
        errors = out.errors("buildModelFMU")
        built = Path(reported) if reported else work / f"{prefix}.fmu"
        if not built.is_absolute():
            built = work / built
        if not reported or not built.is_file() or _has_error(errors):
            raise CompileError(model, errors or out.log, compiler="omc")
        target = out_dir / f"{prefix}.fmu"
        shutil.copyfile(built, target)
    return target


def simulate(
    model: str,
    *,
    stop_time: float | None = None,
    start_time: float | None = None,
    interval: float | None = None,
    tolerance: float | None = None,
    params: dict[str, float] | None = None,
    out_dir: Path | None = None,
    timeout: float = 1800.0,
) -> Result:
    """Simulate *model* with omc's ``simulate`` (CSV output) and return a Result.

    Defaults come from the experiment annotation as in
    :func:`harness.routes.native.simulate`; parameters are overridden with the
    simulation flag ``-override``; every other setting is OpenModelica's
    default. The CSV file is kept in *out_dir* when given. omc is stopped
    after *timeout* seconds (:class:`OmcTimeout`). ``Result.stats`` holds
    omc's ``timeTotal`` and ``timeSimulation`` (seconds). Raises
    UnknownModelError, CompileError or SimulationError.
    """
    _check_model(model)
    exp = library.get_class(model).experiment or Experiment()
    try:
        t0, t1, dt, rtol = exp.resolve(start_time, stop_time, interval, tolerance)
    except ValueError as exc:
        raise SimulationError(model, ROUTE, str(exc)) from None
    n = max(1, round((t1 - t0) / dt))
    prefix = model.replace(".", "_")
    simflags = ""
    if params:
        for k in params:
            if not re.match(r"^[A-Za-z_][\w.\[\],]*$", k):
                raise SimulationError(model, ROUTE, f"bad parameter name {k!r}")
        simflags = "-override=" + ",".join(f"{k}={float(v)!r}" for k, v in params.items())
    with tempfile.TemporaryDirectory(prefix="omc-sim-") as tmp:
        work = Path(tmp)
        call = (
            f"simulate({model}, startTime={t0!r}, stopTime={t1!r}, numberOfIntervals={n}, "
            f"tolerance={rtol!r}, fileNamePrefix={_mo_string(prefix)}, outputFormat=\"csv\""
            + (f", simflags={_mo_string(simflags)}" if simflags else "")
            + ");"
        )
        try:
            out = run_script(_load_statements() + [("simulate", call)], work, timeout=timeout)
        except OmcTimeout as exc:
            raise SimulationError(model, ROUTE, str(exc)) from None
        _check_load(model, out)
        record = out.value("simulate")
        errors = out.errors("simulate")
        m = re.search(r'resultFile\s*=\s*"((?:[^"\\]|\\.)*)"', record)
        messages = re.search(r'messages\s*=\s*"((?:[^"\\]|\\.)*)"', record, re.DOTALL)
        msg = _unquote(f'"{messages.group(1)}"') if messages else ""
        csv_path = Path(_unquote(f'"{m.group(1)}"')) if m and m.group(1) else None
        if csv_path is None or not csv_path.is_file():
            detail = "\n".join(x for x in (errors, msg) if x) or out.log
            if _has_error(errors) and ("translat" in (errors + msg).lower() or "build" in msg.lower()):
                raise CompileError(model, detail, compiler="omc")
            raise SimulationError(model, ROUTE, detail)
        if out_dir is not None:
            Path(out_dir).mkdir(parents=True, exist_ok=True)
            shutil.copyfile(csv_path, Path(out_dir) / csv_path.name)
        result = Result.from_csv(csv_path, model=model, route=ROUTE)
        for key in ("timeTotal", "timeSimulation"):
            found = re.search(rf"\b{key}\s*=\s*([-+0-9.eE]+)", record)
            if found:
                result.stats[key] = float(found.group(1))
    if result.time[-1] < t1 - 1e-9 * max(1.0, abs(t1)):
        raise SimulationError(model, ROUTE, f"stopped at t={result.time[-1]:g} instead of {t1:g}\n{msg}")
    return result
