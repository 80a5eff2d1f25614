"""The FMU routes: Rumoca front end -> our causalisation -> FMUs.

``build_fmu(model)`` gives the CasADi FMI 3.0 Model Exchange FMU (integrated
by :mod:`harness.simulate`); ``build_compiled(model)`` the FMI 2.0 and 3.0
FMUs with Model Exchange and Co-Simulation and CVODE inside
(:mod:`harness.fmu.compiled`, run by :mod:`harness.cosim`).  Both are cached
while neither the library sources, the options nor the tools changed.
"""

from __future__ import annotations

import hashlib
import json
import time
from pathlib import Path

from harness import frontend, library
from harness.fmu.compiled import CompiledInfo, compiled_cache_key, export_compiled, paths_for, read_counts
from harness.fmu.export import DEFAULT_CACHE, BuildInfo, ExportOptions, cache_key, export_model, read_resource

__all__ = ["build_fmu", "build_compiled", "CompiledInfo", "BuildInfo", "ExportOptions", "read_resource", "DEFAULT_CACHE",
           "Modifiers"]

Modifiers = frontend.Modifiers


def _modifier_tag(modifiers: Modifiers | None) -> str:
    """The part of an FMU's file name and cache key that its modifiers make."""
    if not modifiers:
        return ""
    text = json.dumps({k: float(v) for k, v in sorted(modifiers.items())})
    return "-m" + hashlib.sha256(text.encode()).hexdigest()[:10]


def _dae_of(model: str, library_file: Path | None, modifiers: Modifiers | None) -> dict:
    return frontend.dae(model, library_file=library_file, modifiers=modifiers)


def build_fmu(
    model: str,
    *,
    library_file: Path | None = None,
    cache_dir: Path | None = None,
    force: bool = False,
    modifiers: Modifiers | None = None,
) -> BuildInfo:
    """Build (or fetch from the cache) the FMU of ``model``.

    The experiment annotation becomes the FMU's default experiment.
    ``modifiers`` fix structural parameters (``{"nRollers": 8}``): the model is
    recompiled with them, and the FMU is cached under its own name; a modifier
    of a parameter with a binding (``{"platform.wheel[1].R0": 0.04}``) replaces
    the binding. Errors are
    :class:`~harness.errors.HarnessError` subclasses naming the model.
    """
    t0 = time.perf_counter()
    exp = frontend.experiment_of(model, library_file=library_file)
    options = ExportOptions(exp.start_time, exp.stop_time, exp.tolerance or 1e-6, exp.interval)
    root = Path(library_file).parent if library_file else library.LIBRARY_ROOT
    key = cache_key(model, library.source_hash(root), options) + _modifier_tag(modifiers)
    out = (cache_dir or DEFAULT_CACHE) / f"{model}-{key}.fmu"
    if out.exists() and not force:
        counts = (read_resource(out) or {}).get("counts", {})
        return BuildInfo(out, True, counts.get("build_seconds", time.perf_counter() - t0), counts.get("states", -1),
                         counts.get("event_indicators", -1), counts.get("nonlinear_blocks", -1))
    return export_model(model, _dae_of(model, library_file, modifiers), out, options, modifiers=modifiers)


def build_compiled(
    model: str,
    *,
    library_file: Path | None = None,
    cache_dir: Path | None = None,
    force: bool = False,
    modifiers: Modifiers | None = None,
) -> CompiledInfo:
    """Build (or fetch from the cache) the compiled FMI 2.0 and 3.0 FMUs (ME + CS) of ``model`` (see build_fmu)."""
    t0 = time.perf_counter()
    exp = frontend.experiment_of(model, library_file=library_file)
    options = ExportOptions(exp.start_time, exp.stop_time, exp.tolerance or 1e-6, exp.interval)
    root = Path(library_file).parent if library_file else library.LIBRARY_ROOT
    key = compiled_cache_key(model, library.source_hash(root), options) + _modifier_tag(modifiers)
    out = paths_for(cache_dir or DEFAULT_CACHE, model, key)
    if all(p.exists() for p in out.values()) and not force:
        counts = read_counts(out["3.0"])
        return CompiledInfo(out, True, counts.get("build_seconds", time.perf_counter() - t0), counts)
    return export_compiled(model, _dae_of(model, library_file, modifiers), out, options, modifiers=modifiers)
