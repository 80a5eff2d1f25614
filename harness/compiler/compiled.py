"""Compiled FMUs: FMI 2.0 and FMI 3.0, each Model Exchange and Co-Simulation, with CVODE inside.

The :class:`~harness.compiler.causalize.ExplicitModel` of a model
becomes C code (:mod:`harness.compiler.codegen`), is compiled once and linked twice
with the runtime in ``runtime/`` (one API layer per FMI version) and with
SUNDIALS' static ``libsundials_cvode.a`` (:mod:`harness.compiler.sundials`), so the
binaries need only libc and libm.  The model description is written here.

Both FMUs are cached in ``build/fmu-cache`` under a key of the sources, the
options and the translation (:mod:`harness.compiler.cache`), extended by the
runtime's sources.
"""

from __future__ import annotations

import datetime
import functools
import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import time
import uuid
import zipfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import fmpy

from harness import __version__, locks
from harness.compiler import sundials
from harness.compiler.cache import DEFAULT_CACHE, RESOURCE, ExportOptions, cache_key, model_identifier
from harness.compiler.causalize import causalize
from harness.compiler.codegen import ModelCode, Variable, generate
from harness.compiler.dae import translate
from harness.errors import CompileError
from harness.modelica import library

RUNTIME = Path(__file__).parent / "runtime"
REPOSITORY_LICENSE = library.REPO_ROOT / "LICENSE"
AUTHOR = "The OmniWheels developers"
LICENSE = "BSD-3-Clause (OmniWheels and its generated code); CVODE inside: BSD-3-Clause (SUNDIALS, LLNS)"
VERSIONS = ("2.0", "3.0")
_PLATFORM_DIR = {"2.0": "linux64", "3.0": "x86_64-linux"}
# -O1 compiles the large generated files about twice as fast as -O2 and runs them within a few per cent;
# a generated file below SMALL_SOURCE characters (those of the single-roller platforms, whose FMUs run
# about 8% faster at -O2) compiles in seconds either way and gets -O2.
MODEL_CFLAGS = ["-fPIC", "-fvisibility=hidden", "-DCASADI_SYMBOL_EXPORT=", "-w"]
SMALL_SOURCE = 600_000
RUNTIME_CFLAGS = ["-O2", "-fPIC", "-fvisibility=hidden", "-std=c99", "-Wall", "-Wextra", "-Wno-unused-parameter"]
RUNTIME_SOURCES = ("ow_core", "ow_sparse", "ow_kernels", "ow_fmi2", "ow_fmi3")
# The runtime's objects, compiled once for every FMU (they hold nothing of a model: build/runtime/<key>/).
RUNTIME_OBJECTS = DEFAULT_CACHE.parent / "runtime"


@dataclass
class CompiledInfo:
    """The compiled FMUs of a model, by FMI version, and how they came about."""

    fmus: dict[str, Path]
    cached: bool
    seconds: float
    counts: dict[str, float]

    def fmu(self, version: str = "3.0") -> Path:
        return self.fmus[version]


def runtime_hash() -> str:
    """The code generator, the packer and the C runtime: part of the compiled FMUs' cache key (read again only
    when one of their files changed)."""
    here = Path(__file__).parent
    modules = [here / name for name in ("codegen.py", "update.py", "compiled.py", "sundials.py")]
    files = [*modules, *sorted(RUNTIME.glob("*.[ch]"))]
    return _digest(tuple((path, path.stat().st_mtime_ns, path.stat().st_size) for path in files))


@functools.lru_cache(maxsize=8)
def _digest(stamped: tuple[tuple[Path, int, int], ...]) -> str:
    digest = hashlib.sha256()
    for path, _, _ in stamped:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    digest.update(sundials.VERSION.encode())
    return digest.hexdigest()[:16]


def paths_for(cache_dir: Path, model: str, key: str) -> dict[str, Path]:
    return {v: cache_dir / f"{model}-{key}.fmi{v[0]}.fmu" for v in VERSIONS}


def export_compiled(model: str, dae_json: dict, out: dict[str, Path], options: ExportOptions, *,
                    modifiers: Mapping[str, float] | None = None, description: str = "") -> CompiledInfo:
    """Translate, causalize, generate, compile and pack ``model`` into the FMUs ``out[version]``
    (``modifiers``: see :func:`harness.compiler.dae.translate`; ``description``: the model's, for the FMUs)."""
    t0 = time.perf_counter()
    flat = translate(dae_json, model, modifiers)
    em = causalize(flat)
    identifier = model_identifier(model)
    token = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"omniwheels:{model}:{out['3.0'].name}")) + "}"
    interval = options.interval or (options.stop_time - options.start_time) / 500
    code = generate(em, identifier, token=token, tolerance=options.tolerance, max_step=interval,
                    start_time=options.start_time, stop_time=options.stop_time)
    t_generated = time.perf_counter()
    sun = sundials.ensure()
    with tempfile.TemporaryDirectory(prefix="omniwheels-cs-") as tmp:
        work = Path(tmp)
        binaries = _compile(model, code, work, sun)
        t_compiled = time.perf_counter()
        counts: dict[str, float] = dict(code.counts)
        counts["generate_seconds"] = round(t_generated - t0, 3)
        counts["compile_seconds"] = round(t_compiled - t_generated, 3)
        counts["build_seconds"] = round(time.perf_counter() - t0, 3)
        resource = {"model": model, "counts": counts, "statistics": [n for n, _ in code.integers],
                    "states": [v.name for v in code.of_kind("state")],
                    "terminate_messages": [t.message for t in flat.terminates]}
        licences = {"OmniWheels.txt": REPOSITORY_LICENSE, "SUNDIALS.txt": sun.license}
        for version in VERSIONS:
            xml = model_description(code, model, token, version, options, interval, description)
            _pack(out[version], identifier, version, xml, binaries[version], resource, licences)
    return CompiledInfo(dict(out), False, time.perf_counter() - t0, counts)


def _run(cmd: list[str], cwd: Path) -> str:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"$ {' '.join(cmd)}\n{proc.stdout}{proc.stderr}"[-8000:])
    return proc.stdout + proc.stderr


def _includes(sun: sundials.Sundials) -> list[str]:
    return ["-I", str(RUNTIME), "-I", str(sun.include), "-I", str(Path(fmpy.__file__).parent / "c-code")]


def runtime_objects(sun: sundials.Sundials, folder: Path = RUNTIME_OBJECTS) -> dict[str, Path]:
    """The runtime's object files (``ow_core.o``, ...), compiled at the first build and shared by every later one.

    Their key: the runtime's sources (:func:`runtime_hash`), the compiler flags, the CVODE and fmpy's FMI
    headers they are compiled against.
    """
    text = "\n".join([runtime_hash(), str(sun.include), str(sun.cvode_library), fmpy.__version__, *RUNTIME_CFLAGS])
    built = folder / hashlib.sha256(text.encode()).hexdigest()[:16]
    objects = {src: built / f"{src}.o" for src in RUNTIME_SOURCES}
    with locks.exclusive(built):
        if not all(p.is_file() for p in objects.values()):
            work = locks.private_temporary(built)
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir(parents=True)
            for src in RUNTIME_SOURCES:
                _run(["gcc", *RUNTIME_CFLAGS, *_includes(sun), "-c", str(RUNTIME / f"{src}.c"), "-o", f"{src}.o"],
                     work)
            built.mkdir(parents=True, exist_ok=True)
            for src in RUNTIME_SOURCES:
                os.replace(work / f"{src}.o", objects[src])
            shutil.rmtree(work, ignore_errors=True)
    return objects


def _compile(model: str, code: ModelCode, work: Path, sun: sundials.Sundials) -> dict[str, Path]:
    (work / "model.c").write_text(code.c_source, encoding="utf-8")
    (work / "jac.c").write_text(code.jac_source, encoding="utf-8")
    includes = _includes(sun)
    try:
        # The generated Jacobian and the rest of the model (the long parts) side by side; the runtime is
        # compiled once for all models.
        sizes = {"jac": len(code.jac_source), "model": len(code.c_source)}
        jobs = [subprocess.Popen(["gcc", "-O2" if sizes[unit] < SMALL_SOURCE else "-O1", *MODEL_CFLAGS, *includes,
                                  "-c", f"{unit}.c", "-o", f"{unit}.o"], cwd=work,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                for unit in ("jac", "model")]
        runtime = runtime_objects(sun)
        for unit, job in zip(("jac", "model"), jobs, strict=False):
            output, _ = job.communicate()
            if job.returncode != 0:
                raise RuntimeError(f"$ gcc {unit}.c\n{output}"[-8000:])
        binaries = {}
        for version in VERSIONS:
            so = work / f"fmi{version[0]}" / f"{code.identifier}.so"
            so.parent.mkdir()
            # --exclude-libs keeps CVODE's symbols out of the dynamic table, so they cannot clash
            # with another SUNDIALS in the importing process (fmpy loads its own); -z defs makes
            # a missing symbol a link error instead of a load-time failure.
            _run(["gcc", "-shared", "-o", str(so), "model.o", "jac.o",
                  *[str(runtime[src]) for src in ("ow_core", "ow_sparse", "ow_kernels", f"ow_fmi{version[0]}")],
                  str(sun.cvode_library), "-lm", "-Wl,--exclude-libs,ALL", "-Wl,-Bsymbolic",
                  "-Wl,-z,defs", "-static-libgcc"], work)
            binaries[version] = so
    except RuntimeError as error:
        raise CompileError(model, str(error), compiler="gcc (compiled FMU)") from None
    return binaries


def _pack(path: Path, identifier: str, version: str, xml: str, binary: Path, resource: dict,
          licences: Mapping[str, Path | None]) -> None:
    """Zip the FMU; the licences of what is inside go to ``documentation/licenses/`` (FMI 3.0, section 2.5),
    the binary carrying CVODE's code, whose BSD licence asks for its text beside it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = locks.private_temporary(path)
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", xml)
        z.write(binary, f"binaries/{_PLATFORM_DIR[version]}/{identifier}.so")
        z.writestr(RESOURCE, json.dumps(resource))
        for name, text in licences.items():
            if text is not None and text.is_file():
                z.write(text, f"documentation/licenses/{name}")
    tmp.replace(path)


# ----------------------------------------------------------- model description

def _attr(name: str, value: object) -> str:
    return f" {name}={quoteattr(str(value))}"


def _number(v: float) -> str:
    return repr(float(v)) if v == v and abs(v) != float("inf") else ("INF" if v > 0 else "-INF")


_DISCRETE = ("local", "discrete", None)  # discrete variables and the event update's memory


def _roles(v: Variable) -> tuple[str, str, str | None]:
    """(causality, variability, initial) of a variable, as both FMI versions name them."""
    return {
        "discrete": _DISCRETE, "internal": _DISCRETE,
        "time": ("independent", "continuous", None),
        "parameter": ("parameter", "fixed", "exact"),
        "solver": ("parameter", "fixed", "exact"),
        "state": ("local", "continuous", "exact"),
        "calculated": ("calculatedParameter", "fixed", None),
        "output": ("output", "continuous", None),
        "input": ("input", "continuous" if v.type == "Real" else "discrete", None),
    }.get(v.kind, ("local", "continuous", None))


def _variable_fmi2(v: Variable, index_of: dict[int, int]) -> str:
    causality, variability, initial = _roles(v)
    head = f"<ScalarVariable{_attr('name', v.name)}{_attr('valueReference', v.vr)}"
    if v.description:
        head += _attr("description", v.description)
    head += _attr("causality", causality) + _attr("variability", variability)
    if initial:
        head += _attr("initial", initial)
    if v.type != "Real":
        start = _attr("start", int(round(v.start or 0))) if v.kind == "input" else ""
        if v.type == "Boolean" and start:
            start = _attr("start", "true" if v.start else "false")
        return f"    {head}><{v.type}{start}/></ScalarVariable>"
    real = "<Real"
    if v.unit:
        real += _attr("unit", v.unit)
    if v.state_of is not None:
        real += _attr("derivative", index_of[v.state_of])
    if initial == "exact" or v.kind == "input":
        real += _attr("start", _number(v.start or 0.0))
    if v.nominal is not None and v.nominal != 1.0:
        real += _attr("nominal", _number(v.nominal))
    return f"    {head}>{real}/></ScalarVariable>"


def _variable_fmi3(v: Variable) -> str:
    causality, variability, initial = _roles(v)
    tag = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}[v.type]
    text = f"<{tag}{_attr('name', v.name)}{_attr('valueReference', v.vr)}"
    if v.description:
        text += _attr("description", v.description)
    text += _attr("causality", causality) + _attr("variability", variability)
    if initial:
        text += _attr("initial", initial)
    if v.unit and v.type == "Real":
        text += _attr("unit", v.unit)
    if v.state_of is not None:
        text += _attr("derivative", v.state_of)
    if v.kind == "input" and v.type != "Real":
        text += _attr("start", ("true" if v.start else "false") if v.type == "Boolean" else int(round(v.start or 0)))
    elif initial == "exact" or v.kind == "input":
        text += _attr("start", _number(v.start or 0.0))
    if v.nominal is not None and v.nominal != 1.0:
        text += _attr("nominal", _number(v.nominal))
    return f"    {text}/>"


def _metadata(description: str) -> str:
    """description, version, author, copyright, license and generationDateAndTime, as attributes."""
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    return ((_attr("description", description) if description else "") + _attr("version", __version__)
            + _attr("author", AUTHOR) + _attr("copyright", f"Copyright (c) 2026, {AUTHOR}")
            + _attr("license", LICENSE) + _attr("generationDateAndTime", stamp))


def model_description(code: ModelCode, model: str, token: str, version: str, options: ExportOptions,
                      interval: float, description: str = "") -> str:
    ident = code.identifier
    units = sorted({v.unit for v in code.variables if v.unit})
    unit_xml = ("  <UnitDefinitions>" + "".join(f"<Unit{_attr('name', u)}/>" for u in units)
                + "</UnitDefinitions>\n") if units else ""
    categories = ("  <LogCategories>\n"
                  '    <Category name="logEvents" description="time of every state event"/>\n'
                  '    <Category name="logStepLimits" description="Co-Simulation: how many of the solver\'s steps '
                  'each state set (its weighted local error the largest), when the run ends"/>\n'
                  '    <Category name="logStatusWarning" description="warning-level assertions, once each"/>\n'
                  '    <Category name="logStatusError" description="errors: solver failures, assertions"/>\n'
                  "  </LogCategories>\n")
    experiment = (f"  <DefaultExperiment{_attr('startTime', _number(options.start_time))}"
                  f"{_attr('stopTime', _number(options.stop_time))}{_attr('tolerance', _number(options.tolerance))}"
                  f"{_attr('stepSize', _number(interval))}/>\n")
    # The runtime's helpers (__assert_k, __residual_k, the event iteration's memory, ...) stay out of the
    # variable list a master shows; FMI 3.0 lists the event indicators, as its ModelStructure requires.
    shown = [v for v in code.variables if not v.name.startswith("__") or (version == "3.0" and v.kind == "indicator")]
    outputs = [v for v in code.variables if v.kind == "output"]
    derivatives = code.of_kind("derivative")
    initial_unknowns = sorted(outputs + derivatives + code.of_kind("calculated"), key=lambda v: v.vr)
    indicators = code.of_kind("indicator")
    if version == "2.0":
        index_of = {v.vr: k + 1 for k, v in enumerate(shown)}
        variables = [_variable_fmi2(v, index_of) for v in shown]
        variables += [f"    <ScalarVariable{_attr('name', n)}{_attr('valueReference', vr)} causality=\"local\" "
                      f"variability=\"discrete\"><Integer/></ScalarVariable>" for n, vr in code.integers]

        def unknowns(items: list[Variable], with_dependencies: bool = True) -> str:
            def deps(v: Variable) -> str:
                if not with_dependencies or v.depends is None:
                    return ""
                return _attr("dependencies", " ".join(str(index_of[d]) for d in v.depends))
            return "".join(f"      <Unknown{_attr('index', index_of[v.vr])}{deps(v)}/>\n" for v in items)

        structure = ("  <ModelStructure>\n"
                     + (f"    <Outputs>\n{unknowns(outputs)}    </Outputs>\n" if outputs else "")
                     + (f"    <Derivatives>\n{unknowns(derivatives)}    </Derivatives>\n" if derivatives else "")
                     + (f"    <InitialUnknowns>\n{unknowns(initial_unknowns, False)}    </InitialUnknowns>\n"
                        if initial_unknowns else "")
                     + "  </ModelStructure>\n")
        common = (' canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true"'
                  ' canSerializeFMUstate="true" providesDirectionalDerivative="false"')
        return ('<?xml version="1.0" encoding="UTF-8"?>\n'
                f'<fmiModelDescription fmiVersion="2.0"{_attr("modelName", model)}{_attr("guid", token)}'
                f'{_metadata(description)}'
                ' generationTool="OmniWheels harness (CasADi code, own FMI runtime, CVODE 6.4.1)"'
                f' variableNamingConvention="flat"{_attr("numberOfEventIndicators", code.n_event_indicators)}>\n'
                f'  <ModelExchange{_attr("modelIdentifier", ident)} completedIntegratorStepNotNeeded="false"'
                f'{common}/>\n'
                f'  <CoSimulation{_attr("modelIdentifier", ident)} canHandleVariableCommunicationStepSize="true"'
                f' canInterpolateInputs="false" maxOutputDerivativeOrder="0"{common}/>\n'
                + unit_xml + categories + experiment
                + "  <ModelVariables>\n" + "\n".join(variables) + "\n  </ModelVariables>\n"
                + structure + "</fmiModelDescription>\n")
    variables = [_variable_fmi3(v) for v in shown]
    variables += [f"    <Int32{_attr('name', n)}{_attr('valueReference', vr)} causality=\"local\" "
                  'variability="discrete"/>' for n, vr in code.integers]

    def elements(tag: str, items: list[Variable], with_dependencies: bool = False) -> str:
        def deps(v: Variable) -> str:
            if not with_dependencies or v.depends is None:
                return ""
            return _attr("dependencies", " ".join(str(d) for d in v.depends))
        return "".join(f"    <{tag}{_attr('valueReference', v.vr)}{deps(v)}/>\n" for v in items)

    structure = ("  <ModelStructure>\n" + elements("Output", outputs, True)
                 + elements("ContinuousStateDerivative", derivatives, True)
                 + elements("InitialUnknown", initial_unknowns) + elements("EventIndicator", indicators)
                 + "  </ModelStructure>\n")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<fmiModelDescription fmiVersion="3.0"{_attr("modelName", model)}{_attr("instantiationToken", token)}'
            f'{_metadata(description)}'
            ' generationTool="OmniWheels harness (CasADi code, own FMI runtime, CVODE 6.4.1)"'
            ' variableNamingConvention="flat">\n'
            f'  <ModelExchange{_attr("modelIdentifier", ident)} needsCompletedIntegratorStep="true"'
            ' canGetAndSetFMUState="true" canSerializeFMUState="true"/>\n'
            f'  <CoSimulation{_attr("modelIdentifier", ident)} canHandleVariableCommunicationStepSize="true"'
            ' hasEventMode="false" canGetAndSetFMUState="true" canSerializeFMUState="true"/>\n'
            + unit_xml + categories + experiment
            + "  <ModelVariables>\n" + "\n".join(variables) + "\n  </ModelVariables>\n"
            + structure + "</fmiModelDescription>\n")


def compiled_cache_key(model: str, source_hash: str, options: ExportOptions, cvode: str = "") -> str:
    """The cache key of the compiled FMUs; ``cvode`` says which CVODE they link (see :func:`cvode_tag`)."""
    return hashlib.sha256((cache_key(model, source_hash, options) + runtime_hash() + cvode).encode()).hexdigest()[:20]


def cvode_tag(sun: sundials.Sundials) -> str:
    """Which CVODE an FMU links: the -O2 build or Debian's -O0 archive (an FMU of one is not one of the other)."""
    return f"cvode-{sun.version}-{'O2' if sun.optimised else 'debian-O0'}"


def read_counts(fmu: Path) -> dict:
    with zipfile.ZipFile(fmu) as z:
        return json.loads(z.read(RESOURCE)).get("counts", {})


__all__ = ["CompiledInfo", "export_compiled", "compiled_cache_key", "cvode_tag", "paths_for", "read_counts",
           "VERSIONS", "model_description", "runtime_hash"]
