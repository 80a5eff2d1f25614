"""Tests of the OpenModelica backend (need ``omc``; reported as skipped without it)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from harness import openmodelica
from harness.errors import UnknownModelError

pytestmark = pytest.mark.openmodelica
needs_omc = pytest.mark.skipif(not openmodelica.available(), reason=openmodelica.unavailable_reason())

MODEL = "OmniWheels.Verification.InertiaConstantTorque"
TAU, J = 3.0, 2.0  # the model's defaults


@pytest.fixture(scope="module")
def om_fmu(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The FMU of the model built once by omc for this module."""
    return openmodelica.build_fmu(MODEL, tmp_path_factory.mktemp("om-fmu"))


@needs_omc
def test_fmu_is_built_and_valid(om_fmu: Path) -> None:
    from fmpy.validation import validate_fmu

    assert om_fmu.is_file() and om_fmu.suffix == ".fmu"
    assert validate_fmu(str(om_fmu)) == []


@needs_omc
@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_fmu_matches_closed_form(om_fmu: Path, fmi_type: str) -> None:
    from fmpy import simulate_fmu

    res = simulate_fmu(
        str(om_fmu),
        fmi_type=fmi_type,
        stop_time=2.0,
        output_interval=1e-3,
        relative_tolerance=1e-8,
        output=["inertia.w"],
    )
    t, w = res["time"], res["inertia.w"]
    exact = TAU / J * t
    assert t[-1] == pytest.approx(2.0)
    assert np.max(np.abs(w - exact)) <= 1e-6 * np.max(np.abs(exact))


# Simulation through omc is checked against the closed forms in test_verification.py.


def test_availability_is_explained() -> None:
    assert openmodelica.available() == (openmodelica.unavailable_reason() == "")


def test_unknown_model_is_rejected_before_running_omc(tmp_path: Path) -> None:
    with pytest.raises(UnknownModelError):
        openmodelica.build_fmu(MODEL + "X", tmp_path)
    with pytest.raises(UnknownModelError):
        openmodelica.simulate(MODEL + "X")
