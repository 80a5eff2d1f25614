"""The compiler: Rumoca front end (:mod:`~harness.compiler.frontend`) -> DAE -> causalisation -> C -> FMUs.

``build_compiled(model)`` gives the FMI 2.0 and 3.0 FMUs with Model Exchange
and Co-Simulation and CVODE inside (:mod:`harness.compiler.compiled`): the
``cs`` route runs their Co-Simulation interface (:mod:`harness.routes.co_simulation`), the
``fmu`` route the Model Exchange interface of the FMI 3.0 one under the
harness's own CVode loop (:mod:`harness.routes.model_exchange`), which ``build_fmu``
returns.  One artefact serves every route and every importer; both are cached
while neither the library sources, the options nor the tools changed, and
found again after an edit of the sources that leaves the flattened model as it
was (:func:`harness.compiler.cache.dae_hash`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import time
from pathlib import Path

from harness import locks
from harness.compiler import frontend, sundials
from harness.compiler.cache import DEFAULT_CACHE, BuildInfo, ExportOptions, dae_hash, read_resource
from harness.compiler.compiled import (
    CompiledInfo,
    compiled_cache_key,
    cvode_tag,
    export_compiled,
    paths_for,
    read_counts,
)

__all__ = ["build_fmu", "build_compiled", "CompiledInfo", "BuildInfo", "ExportOptions", "read_resource",
           "DEFAULT_CACHE", "Modifiers"]

Modifiers = frontend.Modifiers
FLAT_CACHE = "by-flat-model"  # the FMUs again (hard links), under their flattened model's key (cache.dae_hash)


def _modifier_tag(modifiers: Modifiers | None) -> str:
    """The part of an FMU's file name and cache key that its modifiers make."""
    if not modifiers:
        return ""
    text = json.dumps({k: float(v) for k, v in sorted(modifiers.items())})
    return "-m" + hashlib.sha256(text.encode()).hexdigest()[:10]


def build_fmu(
    model: str | frontend.ModelSpec,
    *,
    library_file: frontend.LibraryPaths = None,
    cache_dir: Path | None = None,
    force: bool = False,
    modifiers: Modifiers | None = None,
) -> BuildInfo:
    """The FMI 3.0 FMU of ``model`` for the harness's Model Exchange loop (built or fetched from the cache).

    The experiment annotation becomes the FMU's default experiment.
    ``modifiers`` fix structural parameters (``{"nRollers": 8}``): the model is
    recompiled with them, and the FMU is cached under its own name; a modifier
    of a parameter with a binding (``{"platform.wheel[1].R0": 0.04}``) replaces
    the binding. Errors are
    :class:`~harness.errors.HarnessError` subclasses naming the model.
    """
    return _as_me(build_compiled(model, library_file=library_file, cache_dir=cache_dir, force=force,
                                 modifiers=modifiers))


def _as_me(info: CompiledInfo) -> BuildInfo:
    """The FMI 3.0 FMU as the ME route's build (its Model Exchange interface)."""
    c = info.counts
    return BuildInfo(info.fmu("3.0"), info.cached, float(c.get("build_seconds", info.seconds)),
                     int(c.get("states", -1)), int(c.get("event_indicators", -1)), int(c.get("nonlinear_blocks", -1)))


def build_compiled(
    model: str | frontend.ModelSpec,
    *,
    library_file: frontend.LibraryPaths = None,
    cache_dir: Path | None = None,
    force: bool = False,
    modifiers: Modifiers | None = None,
) -> CompiledInfo:
    """Build (or fetch from the cache) the compiled FMI 2.0 and 3.0 FMUs (ME + CS) of ``model`` (see build_fmu).

    ``model`` is a name (in OmniWheels or ``library_file``) or a resolved
    :class:`~harness.compiler.frontend.ModelSpec`, whose library it takes.
    """
    t0 = time.perf_counter()
    spec = frontend.resolve(model, library_file)
    model, library_file, exp = spec.name, spec.library_file, spec.experiment
    options = ExportOptions(exp.start_time, exp.stop_time, exp.tolerance or 1e-6, exp.interval)
    cvode = cvode_tag(sundials.ensure())  # built once; the key says which CVODE the FMUs link
    key = (compiled_cache_key(model, frontend.source_key(model, library_file), options, cvode)
           + _modifier_tag(modifiers))
    cache = cache_dir or DEFAULT_CACHE
    out = paths_for(cache, file_stem(model), key)
    with locks.exclusive(out["3.0"]):
        if all(p.exists() for p in out.values()) and not force:
            counts = read_counts(out["3.0"])
            return CompiledInfo(out, True, counts.get("build_seconds", time.perf_counter() - t0), counts)
        dae = frontend.dae(model, library_file=library_file, modifiers=modifiers)
        description = frontend.class_description(model, library_file=library_file)
        # The sources changed (or were never built): the same flattened model may have been built before.
        flat = paths_for(cache / FLAT_CACHE, file_stem(model),
                         compiled_cache_key(model, dae_hash(dae) + description, options, cvode)
                         + _modifier_tag(modifiers))
        with locks.exclusive(flat["3.0"]):
            if all(p.exists() for p in flat.values()) and not force:
                for version, path in flat.items():
                    _share(path, out[version])
                return CompiledInfo(out, True, time.perf_counter() - t0, read_counts(out["3.0"]))
            info = export_compiled(model, dae, out, options, modifiers=modifiers, description=description)
            for version, path in out.items():
                _share(path, flat[version])
            return info


def _share(source: Path, target: Path) -> None:
    """``target`` as a hard link to ``source`` (a copy where the file system has none), replaced atomically."""
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = locks.private_temporary(target)
    tmp.unlink(missing_ok=True)
    try:
        os.link(source, tmp)
    except OSError:
        shutil.copyfile(source, tmp)
    os.replace(tmp, target)


def file_stem(model: str) -> str:
    """The model's name as a file name: quoted identifiers may hold '/', quotes, spaces and backslashes."""
    if re.fullmatch(r"[A-Za-z0-9_.]+", model):
        return model
    return re.sub(r"[^A-Za-z0-9_.]", "_", model) + "-" + hashlib.sha256(model.encode()).hexdigest()[:8]
