"""The Rumoca front end that every route uses: load, validate, diagnostics, experiment annotation, DAE.

:func:`load` is the one place that calls ``rumoca.Session().load``; it checks
the model name against the library scan first (so a typo gives
:class:`~harness.errors.UnknownModelError` with suggestions rather than
Rumoca's "resolve/parse failed") and turns Rumoca's compile errors into
:class:`~harness.errors.CompileError` carrying Rumoca's located diagnostics.
:func:`experiment_of` reads a model's ``experiment`` annotation (Rumoca does
not), :func:`dae` gives the flattened DAE that the FMU routes translate, with
structural modifiers applied.  The native route (:mod:`harness.routes.native`), the
FMU routes (:mod:`harness.compiler`, :mod:`harness.routes.model_exchange`, :mod:`harness.routes.co_simulation`)
and the route interface (:mod:`harness.routes`) all come through here.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import rumoca

from harness.errors import CompileError, HarnessError, SimulationError, UnknownModelError
from harness.modelica import library, userlib
from harness.modelica.scan import Experiment, LibraryScanError, ModelicaClass, read_source
from harness.modelica.userlib import LibraryPaths, Sources

__all__ = ["LibraryPaths", "ModelSpec", "class_description", "crash_risk", "dae", "experiment_of", "load",
           "parameter_values", "resolve", "source_key"]

Modifiers = Mapping[str, float]
"""Values of structural parameters (array sizes such as nRollers), fixed when a model is compiled."""

_models: dict[tuple[str, str, tuple[Path, ...], str], rumoca.Model] = {}


def source_key(model: str, library_file: LibraryPaths = None) -> str:
    """A hash of the sources a Session loading *model* reads (the OmniWheels sources, and the user's it names)."""
    return _key(userlib.resolve(model, library_file))


def _key(sources: Sources) -> str:
    return sources.key() if sources.user else library.source_hash(library.LIBRARY_ROOT)


def _find(model: str, library_file: LibraryPaths) -> ModelicaClass | None:
    """The scanned class of *model*; raises UnknownModelError when it surely is absent.

    For a user library the scan is best effort: when a file cannot be
    scanned, None is returned and Rumoca reports the problem.
    """
    lib = userlib.owner(model, library_file)
    if lib is None:
        try:
            return library.get_class(model)
        except UnknownModelError as error:
            top = model.split(".", 1)[0]
            if top == library.LIBRARY_ROOT.name:
                raise
            searched = ", ".join(["the OmniWheels library", *map(str, userlib.paths(library_file))])
            raise UnknownModelError(model, error.suggestions, where=f"{searched} or the MODELICAPATH "
                                    f"(no library defines {top!r})") from None
    skipped: list[LibraryScanError] = []
    try:
        classes = userlib.classes(lib, skipped=skipped)
    except (LibraryScanError, ValueError, OSError):
        return None
    by_name = {c.name: c for c in classes}
    if model in by_name:
        return by_name[model]
    if skipped:
        return None  # it may be in a file the scanner could not read: Rumoca will say
    suggestions = difflib.get_close_matches(model, list(by_name), n=3, cutoff=0.6)
    raise UnknownModelError(model, suggestions, where=str(lib.path))


def _diagnostics(exc: Exception, sources: Sources, model: str, library_file: LibraryPaths) -> str:
    """Rumoca's message, plus its located diagnostics (file:line) when it has them, naming the user's files."""
    text = str(exc)
    try:
        with userlib.compiler_environment():
            diags = rumoca.validate(str(sources.load_file), model=model)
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
    return sources.original(text)


def _mentions(text: str, model: str, library_file: LibraryPaths) -> list[str]:
    """``name: file:line`` of the first whole-word use, in the model's own class, of the names a message quotes."""
    try:
        cls = _find(model, library_file)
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


def load(model: str, *, library_file: LibraryPaths = None) -> rumoca.Model:
    """Compile *model* with Rumoca and return the ``rumoca.Model`` handle.

    *library_file*: the user's libraries (files or package folders) beside
    OmniWheels (see :mod:`harness.modelica.userlib`; the MODELICAPATH is searched
    too); compiled models are cached until a source file changes. Raises
    UnknownModelError, LibraryPathError or CompileError.
    """
    cls = _find(model, library_file)
    if cls is not None and cls.partial:
        raise CompileError(model, f"{model} is declared partial ({cls.path}): a partial class is incomplete and "
                           "cannot be simulated (Modelica 3.4, section 4.4.2); extend it in a model of its own",
                           compiler="harness")
    sources = userlib.resolve(model, library_file)
    key = (str(sources.load_file), model, sources.roots, _key(sources))
    cached = _models.get(key)
    if cached is not None:
        return cached
    risky = crash_risk(sources)
    if risky:
        probe_load(sources, model, risky)
    try:
        with userlib.compiler_environment():
            handle = rumoca.Session(roots=sources.session_roots()).load(str(sources.load_file), model=model)
    except rumoca.RumocaError as exc:
        raise CompileError(model, _diagnostics(exc, sources, model, library_file), compiler="rumoca") from exc
    _models[key] = handle
    return handle


STRUCTURAL_PREFIX = "OmniWheelsModified_"


def load_modified(model: str, modifiers: Modifiers | None, *, library_file: LibraryPaths = None) -> rumoca.Model:
    """*model* compiled with ``modifiers``: the structural parameters among them (array sizes) in source.

    Rumoca 0.10.2's ``with_params(recompile=True)`` is documented as not yet
    available and returns a model with a structural parameter unchanged
    (``nRollers`` of a platform stayed 6), so the harness writes what a
    Modelica user would: ``model M_ extends M(platform(nRollers=8)); end M_;``,
    compiled beside the model's libraries.  A subscripted name
    (``platform.wheel[1].R0``) cannot be an extends modifier; it is left to
    the DAE translation, which replaces the binding (and only it is, where
    it is not structural).  Tunable values go through Rumoca's recompile.
    """
    handle = load(model, library_file=library_file)
    if not modifiers:
        return handle
    unknown = unknown_parameters(handle, modifiers)
    if unknown:
        raise CompileError(model, f"no {unknown} to modify", compiler="rumoca")
    # Rumoca type-checks values: an Integer parameter wants an int.
    values = {k: int(v) if float(v).is_integer() else float(v) for k, v in modifiers.items()}
    structural = structural_parameters(handle, values)
    if structural:
        in_source = {k: v for k, v in structural.items() if "[" not in k}
        if len(in_source) < len(structural):
            raise CompileError(model, "a structural parameter with a subscript cannot be modified "
                               f"({', '.join(sorted(set(structural) - set(in_source)))}): modify the array's "
                               "owner in the Modelica source", compiler="harness")
        wrapper, libraries = _modified_source(model, in_source, library_file)
        handle = load(wrapper, library_file=libraries)
        kept = [f"{k} = {v:g} (compiled: {handle.parameters[k].value})" for k, v in structural.items()
                if not _same(handle.parameters[k].value, v)]
        if kept:
            raise CompileError(model, "the compiler did not apply the structural parameter(s) " + ", ".join(kept),
                               compiler="rumoca")
    tunable = {k: v for k, v in values.items() if k not in structural}
    if tunable:  # a recompile with tunable values works (and puts them into the DAE)
        try:
            with userlib.compiler_environment():
                handle = handle.with_params(recompile=True, **tunable)
        except rumoca.RumocaError as exc:
            raise CompileError(model, f"with {tunable}: {exc}", compiler="rumoca") from exc
    return handle


def unknown_parameters(handle: rumoca.Model, names: Iterable[str]) -> str:
    """'parameter(s) a, b (close matches: ...)' for the names the model has no parameter of ('' if none)."""
    known = set(handle.parameters.names)
    unknown = sorted(set(names) - known)
    if not unknown:
        return ""
    hints = [m for u in unknown for m in difflib.get_close_matches(u, sorted(known), n=2)]
    return f"parameter(s) {', '.join(unknown)}" + (f" (close matches: {', '.join(hints)})" if hints else "")


def structural_parameters(handle: rumoca.Model, values: Mapping[str, float]) -> dict[str, float]:
    """Those of ``values`` that Rumoca calls structural (array sizes): a compile of their own."""
    return {k: v for k, v in values.items() if getattr(handle.parameters[k], "kind", "") == "structural"}


def _same(value: object, wanted: float) -> bool:
    return isinstance(value, (int, float)) and abs(float(value) - float(wanted)) <= 1e-12 * max(1.0, abs(wanted))


def _modified_source(model: str, values: Modifiers, library_file: LibraryPaths) -> tuple[str, list[Path]]:
    """A one-class file ``extends model(<values as nested modifiers>)``, and the libraries to compile it with."""
    tree: dict = {}
    for name, value in sorted(values.items()):
        node = tree
        *owners, leaf = name.split(".")
        for part in owners:
            node = node.setdefault(part, {})
        node[leaf] = value

    def text(node: dict) -> str:
        return ", ".join(f"{k}({text(v)})" if isinstance(v, dict) else f"{k}={v!r}" for k, v in node.items())

    modifier = text(tree)
    digest = hashlib.sha256(f"{model}({modifier})".encode()).hexdigest()[:12]
    name = STRUCTURAL_PREFIX + digest
    folder = Path(tempfile.gettempdir()) / "omniwheels-modified" / digest
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.mo"
    source = (f'model {name} "{model} with {modifier} (written by the harness)"\n'
              f"  extends {model}({modifier});\nend {name};\n")
    if not path.is_file() or path.read_text(encoding="utf-8") != source:
        path.write_text(source, encoding="utf-8")
    return name, [*userlib.paths(library_file), path]


def crash_risk(sources: Sources) -> str:
    """Where the user's sources hold a construct rumoca 0.10.2 is known to crash on ('' if none).

    ``model extends B`` (a class-extends) makes its compiler die with a
    segmentation fault, which would end the harness without a word.  (The
    OmniWheels sources have none: the lint refuses it.)
    """
    libraries = sources.user or (userlib.UserLibrary(library.LIBRARY_ROOT, (), library.LIBRARY_ROOT),)
    for lib in libraries:
        try:
            classes = userlib.classes(lib, skipped=[])
        except (LibraryScanError, ValueError, OSError):
            continue
        for cls in classes:
            if cls.extends_class:
                line = read_source(cls.path).count("\n", 0, cls.offset) + 1
                return f"the class-extends 'extends {cls.short_name}' at {cls.path}:{line}"
    return ""


PROBE_TIMEOUT = 300.0


def probe_load(sources: Sources, model: str, risk: str) -> None:
    """Compile ``model`` once in a child process; if the compiler crashes there, raise CompileError.

    Rumoca's crash is a signal to the whole process, which no Python
    handler survives, so the risky compile runs first where a crash costs
    only the child (about the time of one load, and only for sources that
    hold a risky construct, see :func:`crash_risk`).  A compile error in
    the child is left to the in-process load, which reports it as usual.
    """
    script = ("import sys, rumoca\n"
              "try:\n    rumoca.Session(roots=sys.argv[3:]).load(sys.argv[1], model=sys.argv[2])\n"
              "except rumoca.RumocaError:\n    pass\n")
    try:
        env = {k: v for k, v in os.environ.items() if k != "MODELICAPATH"}  # see userlib.compiler_environment
        proc = subprocess.run([sys.executable, "-c", script, str(sources.load_file), model,
                               *sources.session_roots()], capture_output=True, text=True, timeout=PROBE_TIMEOUT,
                              env=env)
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


def class_description(model: str, *, library_file: LibraryPaths = None) -> str:
    """The description string of *model*'s class ('' where the scan does not find it)."""
    cls = _find(model, library_file)
    return cls.description if cls is not None else ""


def experiment_of(model: str, *, library_file: LibraryPaths = None) -> Experiment:
    """The experiment annotation of *model*, or the Modelica defaults when it has none."""
    cls = _find(model, library_file)
    return (cls.experiment if cls is not None else None) or Experiment()


@dataclass(frozen=True)
class ModelSpec:
    """A model resolved once: its name, the library that holds it, and its experiment annotation.

    Every route takes one (:func:`harness.routes.prepare`): the experiment is
    read here and nowhere else on the way to a result.
    """

    name: str
    experiment: Experiment
    library_file: LibraryPaths = None
    annotated: bool = True  # the model has an experiment annotation (else ``experiment`` holds the defaults)

    def window(self, route: str, start_time: float | None = None, stop_time: float | None = None,
               interval: float | None = None, tolerance: float | None = None) -> tuple[float, float, float, float]:
        """(start, stop, output interval, tolerance): the overrides given, else the experiment's.

        Raises :class:`~harness.errors.SimulationError` on ``route`` for an
        empty span or a non-positive interval or tolerance.
        """
        try:
            return self.experiment.resolve(start_time, stop_time, interval, tolerance)
        except ValueError as exc:
            raise SimulationError(self.name, route, str(exc)) from None


def resolve(model: str | ModelSpec, library_file: LibraryPaths = None) -> ModelSpec:
    """*model* as a :class:`ModelSpec` (a spec as it is); UnknownModelError for a name that no library defines."""
    if isinstance(model, ModelSpec):
        return model
    cls = _find(model, library_file)
    experiment = cls.experiment if cls is not None else None
    return ModelSpec(model, experiment or Experiment(), library_file, annotated=experiment is not None)


def parameter_values(model: str, *, library_file: LibraryPaths = None) -> dict[str, float]:
    """The default values of the model's parameters as Rumoca evaluated them."""
    handle = load(model, library_file=library_file)
    return {p.name: float(p.value) for p in handle.parameters if p.value is not None}


def dae(model: str, *, library_file: LibraryPaths = None, modifiers: Modifiers | None = None) -> dict:
    """Rumoca's flattened DAE of ``model`` (its JSON as a dict), compiled with ``modifiers`` when there are any."""
    handle = load_modified(model, modifiers, library_file=library_file)
    sources = userlib.resolve(model, library_file)
    if sources.copies:  # the equations' source positions name the user's file, not its copy
        return json.loads(sources.original(handle.to_json("dae")))
    return handle.to_dict("dae")
