"""Exceptions raised by the harness.

Every exception derives from :class:`HarnessError`, and ``str(exc)`` is a full
human-readable message that names the model (or FMU) and the problem, so the
command line can print it as it is.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence


class HarnessError(Exception):
    """Base class of all harness errors; ``str()`` is the complete message."""


class UnknownModelError(HarnessError):
    """A class name that does not exist in the library."""

    def __init__(self, model: str, suggestions: Sequence[str] = (), where: str = "the OmniWheels library") -> None:
        self.model = model
        self.suggestions = list(suggestions)
        self.where = where
        message = f"unknown model {model!r}: no such class in {where}"
        if self.suggestions:
            message += "; did you mean " + ", ".join(repr(s) for s in self.suggestions) + "?"
        super().__init__(message)


class CompileError(HarnessError):
    """The compiler (Rumoca or omc) rejected a model; carries its diagnostics text."""

    def __init__(self, model: str, diagnostics: str, compiler: str = "") -> None:
        self.model = model
        self.diagnostics = diagnostics
        self.compiler = compiler
        by = f" by {compiler}" if compiler else ""
        text = diagnostics.strip() or "(the compiler gave no diagnostics)"
        super().__init__(f"model {model!r} could not be compiled{by}:\n{text}")


class UnsupportedConstructError(HarnessError):
    """A model uses a construct that a route (e.g. the FMU exporter) cannot handle."""

    def __init__(self, model: str, construct: str, variables: Iterable[str] = ()) -> None:
        self.model = model
        self.construct = construct
        self.variables = list(variables)
        message = f"model {model!r} uses an unsupported construct: {construct}"
        if self.variables:
            shown = ", ".join(self.variables[:10])
            more = f" and {len(self.variables) - 10} more" if len(self.variables) > 10 else ""
            message += f" (variables: {shown}{more})"
        super().__init__(message)


class SimulationError(HarnessError):
    """A simulation failed on a given route ("native", "fmu", "openmodelica")."""

    def __init__(self, model: str, route: str, detail: str) -> None:
        self.model = model
        self.route = route
        self.detail = detail
        super().__init__(f"simulation of model {model!r} failed on route {route!r}: {detail}")


class ValidationError(HarnessError):
    """An FMU failed validation; ``problems`` lists what is wrong with it."""

    def __init__(self, fmu: str, problems: Iterable[str]) -> None:
        self.fmu = str(fmu)
        self.problems = [str(p) for p in problems]
        lines = "\n".join(f"- {p}" for p in self.problems) or "- (no details)"
        super().__init__(f"FMU {self.fmu!r} failed validation:\n{lines}")
