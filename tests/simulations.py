"""One simulation per model and settings for the whole test session, shared by the test modules.

The platform tests and the regression tests read the same examples; this
cache keeps ``make test`` from simulating them twice.  They run on the
compiled route (CVODE inside the FMU): the ME route's Python loop would take
minutes on the individual-roller platforms, and tests/test_cs_route.py checks
that both routes agree.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

from harness import routes
from harness.result import Result
from harness.routes.model_exchange import EventLog

ROUTE = "cs"


def _frozen(values: Mapping[str, float] | None) -> tuple:
    return tuple(sorted((values or {}).items()))


@functools.cache
def _run(model: str, params: tuple, modifiers: tuple, stop_time: float | None) -> Result:
    options = routes.Options(stop_time=stop_time, params=dict(params), modifiers=dict(modifiers))
    return routes.simulate(model, ROUTE, options)


def run(model: str, params: Mapping[str, float] | None = None, modifiers: Mapping[str, float] | None = None,
        stop_time: float | None = None) -> Result:
    """The result of ``model`` as its experiment says (with the given changes), simulated once per session."""
    return _run(model, _frozen(params), _frozen(modifiers), stop_time)


def simulate(model: str, route: str = "fmu", *, events: EventLog | None = None, **options: object) -> Result:
    """One run of ``model`` on ``route``, not shared: ``routes.Options(**options)``, ``None`` for the experiment's."""
    given = {name: value for name, value in options.items() if value is not None}
    return routes.simulate(model, route, routes.Options(**given), events=events)  # type: ignore[arg-type]
