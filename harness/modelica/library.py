"""The OmniWheels Modelica library as the harness sees it.

Where it is (:data:`LIBRARY_ROOT`, :data:`LIBRARY_FILE`), which classes it
defines (:func:`find_classes`, :func:`get_class`), which models can be
simulated (:func:`simulatable_models`: non-partial models with an
``experiment`` annotation, which the harness reads itself because Rumoca does
not), whether its connectors are balanced (:func:`connector_balance`) and a
hash of its sources for caching built FMUs (:func:`source_hash`).

Every function takes an optional ``root`` so that tests can point it at a
temporary library.
"""

from __future__ import annotations

import difflib
import hashlib
from pathlib import Path

from harness.errors import UnknownModelError
from harness.modelica.connectors import Balance
from harness.modelica.connectors import connector_balance as _connector_balance
from harness.modelica.scan import (
    Experiment,
    LibraryScanError,
    ModelicaClass,
    parse_experiment,
    read_source,
    scan_source,
)

__all__ = [
    "LIBRARY_FILE",
    "LIBRARY_ROOT",
    "REPO_ROOT",
    "Balance",
    "Experiment",
    "LibraryScanError",
    "ModelicaClass",
    "connector_balance",
    "find_classes",
    "get_class",
    "parse_experiment",
    "simulatable",
    "simulatable_models",
    "source_files",
    "source_hash",
]

REPO_ROOT: Path = Path(__file__).resolve().parents[2]
LIBRARY_ROOT: Path = REPO_ROOT / "OmniWheels"
LIBRARY_FILE: Path = LIBRARY_ROOT / "package.mo"

# root -> (signature of its .mo files, scanned classes)
_cache: dict[Path, tuple[tuple[tuple[str, int, int], ...], list[ModelicaClass], list[LibraryScanError]]] = {}


def source_files(root: Path | None = None) -> list[Path]:
    """All ``*.mo`` and ``package.order`` files of the library, sorted by relative path."""
    root = Path(root or LIBRARY_ROOT)
    files = [p for p in root.rglob("*") if p.is_file() and (p.suffix == ".mo" or p.name == "package.order")]
    return sorted(files, key=lambda p: p.relative_to(root).as_posix())


def find_classes(root: Path | None = None, *, skipped: list[LibraryScanError] | None = None) -> list[ModelicaClass]:
    """Every class defined in the library (nested ones too), sorted by full name.

    A file the scanner cannot read raises :class:`LibraryScanError`; with a
    ``skipped`` list it is left out instead and its error appended, so that
    one such file does not hide the classes (and experiment annotations) of
    the others.  The scan is cached until a source file changes (size or
    modification time).
    """
    root = Path(root or LIBRARY_ROOT).resolve()
    mo_files = [p for p in source_files(root) if p.suffix == ".mo"]
    signature = tuple((p.as_posix(), p.stat().st_mtime_ns, p.stat().st_size) for p in mo_files)
    cached = _cache.get(root)
    if cached is not None and cached[0] == signature and (skipped is not None or not cached[2]):
        if skipped is not None:
            skipped.extend(cached[2])
        return list(cached[1])
    classes: dict[str, ModelicaClass] = {}
    errors: list[LibraryScanError] = []
    for path in mo_files:
        try:
            found = scan_source(read_source(path), path)
        except (LibraryScanError, ValueError, UnicodeDecodeError) as exc:
            error = exc if isinstance(exc, LibraryScanError) else LibraryScanError(path, str(exc))
            if skipped is None:
                raise error from None
            errors.append(error)
            continue
        for cls in found:
            if cls.name in classes:
                raise LibraryScanError(path, f"class {cls.name} is also defined in {classes[cls.name].path}")
            classes[cls.name] = cls
    result = sorted(classes.values(), key=lambda c: c.name)
    _cache[root] = (signature, result, errors)
    if skipped is not None:
        skipped.extend(errors)
    return list(result)


def get_class(name: str, root: Path | None = None) -> ModelicaClass:
    """The class with full dotted name *name*.

    Raises :class:`~harness.errors.UnknownModelError` with close matches
    (also trying the name under ``OmniWheels.``) when it does not exist.
    """
    classes = {c.name: c for c in find_classes(root)}
    if name in classes:
        return classes[name]
    names = list(classes)
    suggestions = difflib.get_close_matches(name, names, n=3, cutoff=0.6)
    # A bare or partly qualified name: offer the classes it is the tail of.
    tail = [n for n in names if n.endswith("." + name) and n not in suggestions]
    raise UnknownModelError(name, (tail + suggestions)[:5])


def simulatable_models(root: Path | None = None) -> list[ModelicaClass]:
    """Non-partial models (and blocks) with an ``experiment`` annotation, sorted by name."""
    return simulatable(find_classes(root))


def simulatable(classes: list[ModelicaClass]) -> list[ModelicaClass]:
    """Those of *classes* that are non-partial models (and blocks) with an ``experiment`` annotation."""
    return [c for c in classes if c.kind in ("model", "block") and not c.partial and c.experiment is not None]


def connector_balance(root: Path | None = None) -> dict[str, Balance]:
    """``{connector: (flows, potentials)}`` for every connector class of the library.

    The values are :class:`~harness.modelica.connectors.Balance` tuples; causal
    (input/output) and expandable connectors have ``.causal`` set and are
    exempt from the balance rule.
    """
    return _connector_balance({c.name: c for c in find_classes(root)})


def source_hash(root: Path | None = None) -> str:
    """SHA-256 (hex) over the relative paths and contents of all library source files."""
    root = Path(root or LIBRARY_ROOT)
    h = hashlib.sha256()
    for path in source_files(root):
        rel = path.relative_to(root).as_posix().encode()
        data = path.read_bytes()
        h.update(len(rel).to_bytes(8, "big") + rel)
        h.update(len(data).to_bytes(8, "big") + data)
    return h.hexdigest()
