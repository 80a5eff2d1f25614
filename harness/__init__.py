"""OmniWheels harness: build, simulate, compare and plot the OmniWheels Modelica library.

The harness finds classes in the ``OmniWheels`` package (:mod:`harness.library`),
simulates them with Rumoca's own simulator (:mod:`harness.native`), with an
FMU built by the Rumoca + CasADi route (:mod:`harness.fmu`) or by OpenModelica
(:mod:`harness.openmodelica`), and returns one result type
(:class:`harness.result.Result`) that can be compared against references.

Run ``python -m harness --help`` for the command line.
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["__version__"]
