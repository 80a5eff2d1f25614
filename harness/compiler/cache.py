"""What every FMU built here shares: its cache key, its identifier, its build record.

The FMUs (:mod:`harness.compiler.compiled`) are cached under ``build/fmu-cache``
by a hash of the library sources, the model name, the options, the code of
the translation and the versions of the tools.  Where the sources changed, a
second key, of the flattened model itself (:func:`dae_hash`), finds the FMUs of
a build whose model came out the same: an edit elsewhere in the library costs
a flattening, not a build.  Each carries a small record
``resources/omniwheels.json`` (build counts, the names of its states, the
messages of its ``terminate`` calls) that the harness reads for its reports;
nothing an importer needs is in it: the FMU is complete without it.
"""

from __future__ import annotations

import bisect
import hashlib
import json
import re
import zipfile
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from harness.modelica import library

RESOURCE = "resources/omniwheels.json"
DEFAULT_CACHE = library.REPO_ROOT / "build" / "fmu-cache"


@dataclass(frozen=True)
class ExportOptions:
    """What changes the generated FMU (and therefore its cache key)."""

    start_time: float = 0.0
    stop_time: float = 1.0
    tolerance: float = 1e-6
    interval: float | None = None


@dataclass
class BuildInfo:
    """An FMU and how it came about; ``seconds`` is the time its generation took, also when cached."""

    fmu: Path
    cached: bool
    seconds: float
    states: int
    event_indicators: int
    nonlinear_blocks: int


def model_identifier(model: str) -> str:
    """The FMU's modelIdentifier (a C name: a letter first, no '__').

    ``A.B.C`` becomes ``A_B_C``; a name that needs more than that (quoted
    identifiers such as ``'x y'``, underscores that would run together) is
    cleaned up and gets a hash of the full name, so that two models never
    share an identifier.
    """
    plain = model.replace(".", "_")
    if re.fullmatch(r"[A-Za-z](?:_?[A-Za-z0-9])*", plain):
        return plain
    cleaned = re.sub(r"_+", "_", re.sub(r"[^A-Za-z0-9]", "_", model)).strip("_")
    if not cleaned or not cleaned[0].isalpha():
        cleaned = "m_" + cleaned if cleaned else "m"
    return f"{cleaned}_{hashlib.sha256(model.encode()).hexdigest()[:8]}"


def _versions() -> str:
    """The versions of the tools an FMU depends on (part of its cache key)."""
    return ";".join(f"{name}={metadata.version(name)}" for name in ("rumoca", "casadi", "fmpy"))


# The modules of the translation; the compiled FMUs add the code generator and the runtime to their key.
_TRANSLATION_MODULES = ("__init__.py", "cache.py", "flat.py", "dae.py", "declarations.py", "expressions.py",
                        "events.py", "values.py", "builtins.py", "hybrid.py", "causalize.py")


def _translation_hash() -> str:
    """The translation's own code is part of the cache key: a fix to it rebuilds every FMU."""
    digest = hashlib.sha256()
    for name in _TRANSLATION_MODULES:
        digest.update((Path(__file__).parent / name).read_bytes())
    return digest.hexdigest()


def cache_key(model: str, source_hash: str, options: ExportOptions) -> str:
    text = json.dumps([_translation_hash(), model, source_hash, options.__dict__, _versions()], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def dae_hash(dae: dict) -> str:
    """A hash of what a build reads from Rumoca's DAE: the DAE without its source map (the text of every file
    of the library), each source span as the file and line it names (what the messages cite).

    An edit elsewhere in the library (another class, a comment or a line below the model's, documentation
    that the flattening leaves out) leaves it as it was; one that changes the model, or moves a line that a
    message cites, changes it.
    """
    files = {}
    for source, path, text in dae.get("source_map", {}).get("files", []):
        files[source] = (path, [k for k, c in enumerate(text) if c == "\n"])

    def where(span: object) -> object:
        if not isinstance(span, dict) or span.get("source") not in files:
            return span
        path, newlines = files[span["source"]]
        return f"{path}:{bisect.bisect_left(newlines, span.get('start', 0)) + 1}"

    def canonical(node: object) -> object:
        if isinstance(node, dict):
            return {k: where(v) if k == "span" else canonical(v) for k, v in node.items() if k != "source_map"}
        if isinstance(node, list):
            return [canonical(x) for x in node]
        return node

    return hashlib.sha256(json.dumps(canonical(dae), sort_keys=True).encode()).hexdigest()[:20]


def read_resource(fmu: Path) -> dict | None:
    """The build record stored in an FMU built here (None for foreign FMUs)."""
    with zipfile.ZipFile(fmu) as z:
        if RESOURCE not in z.namelist():
            return None
        return json.loads(z.read(RESOURCE))


__all__ = ["BuildInfo", "DEFAULT_CACHE", "ExportOptions", "RESOURCE", "cache_key", "dae_hash", "model_identifier",
           "read_resource"]
