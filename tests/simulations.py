"""One simulation per model and settings for the whole test session, shared by the test modules.

The platform tests and the regression tests read the same examples; this
cache keeps ``make test`` from simulating them twice.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping

from harness.result import Result
from harness.simulate import simulate_model


def _frozen(values: Mapping[str, float] | None) -> tuple:
    return tuple(sorted((values or {}).items()))


@functools.lru_cache(maxsize=None)
def _run(model: str, params: tuple, modifiers: tuple, stop_time: float | None) -> Result:
    return simulate_model(model, params=dict(params) or None, modifiers=dict(modifiers) or None, stop_time=stop_time)


def run(model: str, params: Mapping[str, float] | None = None, modifiers: Mapping[str, float] | None = None,
        stop_time: float | None = None) -> Result:
    """The FMU-route result of ``model`` as its experiment says (with the given changes), simulated once."""
    return _run(model, _frozen(params), _frozen(modifiers), stop_time)
