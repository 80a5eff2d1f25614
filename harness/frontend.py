"""The Rumoca front end that every route uses: load, validate, diagnostics, experiment annotation, DAE.

:func:`load` is the one place that calls ``rumoca.Session().load``; it checks
the model name against the library scan first (so a typo gives
:class:`~harness.errors.UnknownModelError` with suggestions rather than
Rumoca's "resolve/parse failed") and turns Rumoca's compile errors into
:class:`~harness.errors.CompileError` carrying Rumoca's located diagnostics.
:func:`experiment_of` reads a model's ``experiment`` annotation (Rumoca does
not), :func:`dae` gives the flattened DAE that the FMU routes translate, with
structural modifiers applied.  The native route (:mod:`harness.native`), the
FMU routes (:mod:`harness.fmu`, :mod:`harness.simulate`, :mod:`harness.cosim`)
and the route interface (:mod:`harness.routes`) all come through here.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from pathlib import Path

import rumoca

from harness import library
from harness.errors import CompileError, UnknownModelError
from harness.mo_scan import Experiment, LibraryScanError, ModelicaClass, scan_source

__all__ = ["dae", "experiment_of", "load", "parameter_values"]

Modifiers = Mapping[str, float]
"""Values of structural parameters (array sizes such as nRollers), fixed when a model is compiled."""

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
    try:
        if library_file.name == "package.mo":
            classes = library.find_classes(library_file.parent)
        else:
            classes = scan_source(library_file.read_text(encoding="utf-8"), library_file)
    except (LibraryScanError, ValueError, OSError):
        return None
    by_name = {c.name: c for c in classes}
    if model in by_name:
        return by_name[model]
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
    return text


def load(model: str, *, library_file: Path | None = None) -> rumoca.Model:
    """Compile *model* with Rumoca and return the ``rumoca.Model`` handle.

    *library_file* defaults to the OmniWheels ``package.mo``; compiled models
    are cached until a source file changes. Raises UnknownModelError or
    CompileError.
    """
    _find(model, library_file)
    path = Path(library_file or library.LIBRARY_FILE).resolve()
    key = (str(path), model, _source_key(path))
    cached = _models.get(key)
    if cached is not None:
        return cached
    try:
        handle = rumoca.Session().load(str(path), model=model)
    except rumoca.RumocaError as exc:
        raise CompileError(model, _diagnostics(exc, path, model), compiler="rumoca") from exc
    _models[key] = handle
    return handle


def experiment_of(model: str, *, library_file: Path | None = None) -> Experiment:
    """The experiment annotation of *model*, or the Modelica defaults when it has none."""
    cls = _find(model, library_file)
    return (cls.experiment if cls is not None else None) or Experiment()


def parameter_values(model: str, *, library_file: Path | None = None) -> dict[str, float]:
    """The default values of the model's parameters as Rumoca evaluated them."""
    handle = load(model, library_file=library_file)
    return {p.name: float(p.value) for p in handle.parameters if p.value is not None}


def dae(model: str, *, library_file: Path | None = None, modifiers: Modifiers | None = None) -> dict:
    """Rumoca's flattened DAE of ``model`` (its JSON as a dict), recompiled with ``modifiers`` when there are any."""
    handle = load(model, library_file=library_file)
    if modifiers:
        known = set(handle.parameters.names)
        unknown = sorted(set(modifiers) - known)
        if unknown:
            raise CompileError(model, f"no parameter(s) {', '.join(unknown)} to modify", compiler="rumoca")
        # Rumoca type-checks a recompile: an Integer parameter wants an int.
        values = {k: int(v) if float(v).is_integer() else float(v) for k, v in modifiers.items()}
        try:
            handle = handle.with_params(recompile=True, **values)
        except rumoca.RumocaError as exc:
            raise CompileError(model, f"with {values}: {exc}", compiler="rumoca") from exc
    return handle.to_dict("dae")
