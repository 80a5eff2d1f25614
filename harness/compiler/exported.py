"""``python -m harness export``: one compiled FMU (Model Exchange and Co-Simulation) where the user wants it.

:func:`export_fmu` builds (or takes from the cache in ``build/fmu-cache``) the
compiled FMUs of a model and copies the one of the FMI version asked for to
the user's path; :func:`describe` lists what the FMU holds, from its model
description: interfaces, default experiment, inputs, outputs, parameters.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import fmpy

from harness.compiler import Modifiers, build_compiled, file_stem
from harness.modelica.userlib import LibraryPaths

DEFAULT_FOLDER = Path("build") / "fmu"


def export_fmu(model: str, version: str, out: Path | None = None, *, library_file: LibraryPaths = None,
               modifiers: Modifiers | None = None) -> Path:
    """Write the FMI ``version`` FMU of ``model`` to ``out`` (default ``build/fmu/<model>.fmu``); its path."""
    info = build_compiled(model, library_file=library_file, modifiers=modifiers)
    target = Path(out) if out is not None else DEFAULT_FOLDER / f"{file_stem(model)}.fmu"
    if target.is_dir():
        target = target / f"{file_stem(model)}.fmu"
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(info.fmu(version), target)
    return target


def _line(v: fmpy.model_description.ModelVariable, with_start: bool) -> str:
    unit = f" [{v.unit}]" if getattr(v, "unit", None) else ""
    start = f" = {v.start}" if with_start and v.start is not None else ""
    text = f" \"{v.description}\"" if v.description else ""
    return f"    {v.name}{start}{unit}{text}"


def describe(fmu: Path) -> list[str]:
    """What a master sees of ``fmu``: one line per interface, input, output and parameter."""
    md = fmpy.read_model_description(str(fmu))
    lines = [f"{fmu}: FMI {md.fmiVersion} {md.modelName}" + (f" \"{md.description}\"" if md.description else ""),
             f"  interfaces: Model Exchange ({md.modelExchange.modelIdentifier}), "
             f"Co-Simulation ({md.coSimulation.modelIdentifier}, CVODE inside)",
             f"  {md.numberOfContinuousStates} states, {md.numberOfEventIndicators} event indicators, "
             f"default experiment {md.defaultExperiment.startTime} .. {md.defaultExperiment.stopTime} s"]
    for title, causality, with_start in (("inputs", "input", True), ("outputs", "output", False),
                                          ("parameters", "parameter", True)):
        chosen = [v for v in md.modelVariables if v.causality == causality]
        lines.append(f"  {title} ({len(chosen)}):")
        lines += [_line(v, with_start) for v in chosen]
    return lines


__all__ = ["DEFAULT_FOLDER", "describe", "export_fmu"]
