"""Every verification model, through every route, against its closed form.

At a tight tolerance each route must reproduce the oracle of
:mod:`harness.checks.oracles` to 1e-6 of each signal's range, also after parameters
were changed (``start_values`` on the FMU route, ``with_params`` natively),
and the routes must agree with each other.  The OpenModelica route is of
the ``openmodelica`` tier (``make test-openmodelica``, where ``omc`` is).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import simulations

from harness.checks import oracles
from harness.result import Result
from harness.routes import native, openmodelica

TIGHT = 1e-10
# The bouncing ball's third contact starts after two flights whose timing errors
# add up; the contact force then turns a 3.5e-8 s delay (at 1e-10) into 1e-5 of v.
TOLERANCE = {"OmniWheels.Verification.BouncingBall": 1e-12}
RELATIVE = 1e-6
# Around a contact instant the signals are steep: an event located 1e-9 s off
# moves the force by c*v*1e-9.  Points this close to an oracle event are not compared.
EVENT_GUARD = 1e-6

PARAMETER_SETS: dict[str, list[dict[str, float]]] = {
    "OmniWheels.Verification.InertiaConstantTorque": [{}, {"J": 4.0, "tau": 1.0}],
    "OmniWheels.Verification.PlanarSpringDamper": [{}, {"c": 400.0, "x0": 0.3, "phi0": -0.1}],
    "OmniWheels.Verification.NonlinearAlgebraicLoop": [{}, {"d": 5.0, "v0": 1.0}],
    "OmniWheels.Verification.BouncingBall": [{}, {"h0": 0.5, "c": 2e5}],
    "OmniWheels.Verification.ShortContact": [{}, {"v0": 2.0, "c": 4e6}],
}

RouteFn = Callable[[str, dict[str, float]], Result]


def _fmu(model: str, params: dict[str, float]) -> Result:
    return simulations.simulate(model, tolerance=TOLERANCE.get(model, TIGHT), params=params)


def _native(model: str, params: dict[str, float]) -> Result:
    return native.simulate(model, tolerance=TOLERANCE.get(model, TIGHT), params=params)


def _openmodelica(model: str, params: dict[str, float]) -> Result:
    return openmodelica.simulate(model, tolerance=TOLERANCE.get(model, TIGHT), params=params)


needs_omc = pytest.mark.openmodelica  # make test-openmodelica (tests/conftest.py)
ROUTES = [pytest.param(_fmu, id="fmu"), pytest.param(_native, id="native"),
          pytest.param(_openmodelica, id="openmodelica", marks=needs_omc)]
CASES = [pytest.param(model, params, id=f"{model.rsplit('.', 1)[-1]}-{'defaults' if not params else 'changed'}")
         for model, sets in PARAMETER_SETS.items() for params in sets]


def _away_from_events(model: str, time: np.ndarray, stop: float, params: dict[str, float]) -> np.ndarray:
    keep = np.ones_like(time, dtype=bool)
    if model in oracles.CONTACTS:
        for start, end in oracles.CONTACTS[model](stop, **params):
            for instant in (start, end):
                keep &= np.abs(time - instant) > EVENT_GUARD
    return keep


def test_every_verification_model_has_an_oracle_and_parameter_sets() -> None:
    from harness.modelica import library

    verification = {c.name for c in library.simulatable_models() if ".Verification." in c.name}
    assert verification == set(oracles.ORACLES) == set(PARAMETER_SETS)


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("model, params", CASES)
def test_route_matches_closed_form(route: RouteFn, model: str, params: dict[str, float]) -> None:
    result = route(model, params)
    expected = oracles.ORACLES[model](result.time, **params)
    keep = _away_from_events(model, result.time, result.time[-1], params)
    for name in oracles.SIGNALS_TO_COMPARE[model]:
        exact = expected[name][keep]
        scale = max(float(np.max(np.abs(exact))), 1e-12)
        error = float(np.max(np.abs(result[name][keep] - exact))) / scale
        assert error < RELATIVE, f"{name}: {error:.2e} of its peak away from the closed form"


@pytest.mark.parametrize("model", list(PARAMETER_SETS), ids=lambda m: m.rsplit(".", 1)[-1])
def test_fmu_and_native_routes_agree(model: str) -> None:
    fmu, nat = _fmu(model, {}), _native(model, {})
    keep = _away_from_events(model, nat.time, nat.time[-1], {})
    for name in oracles.SIGNALS_TO_COMPARE[model]:
        mine = np.interp(nat.time[keep], fmu.time, fmu[name])
        scale = max(float(np.ptp(nat[name])), 1e-12)
        assert float(np.max(np.abs(mine - nat[name][keep]))) / scale < 1e-5, name
