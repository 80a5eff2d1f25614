"""OmniWheels harness: build, simulate, compare and plot the OmniWheels Modelica library.

Five sub-packages, each importing only those below it:

- :mod:`harness.modelica`: the library's classes and sources read without a
  compiler (scan, index, lint, diagrams);
- :mod:`harness.compiler`: Rumoca's front end, the DAE translation,
  causalisation and code generation into FMI 2.0/3.0 FMUs with CVODE inside;
- :mod:`harness.routes`: one :class:`~harness.routes.Route` interface over
  Rumoca's own simulator, the FMU's Model Exchange and Co-Simulation
  interfaces, and OpenModelica;
- :mod:`harness.checks`: oracles, the kinematic equations, reference results,
  the OpenModelica and compliance checks;
- :mod:`harness.outputs`: the demo's report, plots, animations, bench, sweeps.

Beside them: :mod:`harness.result` (the one result type), :mod:`harness.errors`,
:mod:`harness.locks`, and :mod:`harness.cli` (``python -m harness --help``).
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__", "sweep"]


def __getattr__(name: str):
    # harness.sweep(...) runs a parameter study (harness/outputs/sweep.py, a callable module); imported on first use,
    # so that the rest of the harness does not load Dask.
    if name == "sweep":
        import importlib

        return importlib.import_module("harness.outputs.sweep")
    raise AttributeError(f"module 'harness' has no attribute {name!r}")
