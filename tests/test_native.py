"""Tests of the Rumoca native route: error reporting and the verification models.

The verification models are checked against their closed-form (or independent
SciPy) solutions, written here from the physics, never from model output.
"""

from __future__ import annotations

import math

import pytest

from harness.errors import CompileError, HarnessError, SimulationError, UnknownModelError
from harness.routes import native

V = "OmniWheels.Verification."

# --- errors -----------------------------------------------------------------------------


def test_unknown_library_model_is_named_and_suggested() -> None:
    with pytest.raises(UnknownModelError) as info:
        native.simulate(V + "InertiaConstantTorqe")
    message = str(info.value)
    assert V + "InertiaConstantTorqe" in message
    assert V + "InertiaConstantTorque" in message


def test_unknown_model_in_other_file(write_mo) -> None:
    path = write_mo("Other", "package Other\n  model Good\n    Real x = time;\n  end Good;\nend Other;\n")
    with pytest.raises(UnknownModelError) as info:
        native.load("Other.Goood", library_file=path)
    assert "Other.Goood" in str(info.value) and "Other.Good" in str(info.value)


def test_syntax_error_reports_model_and_rumoca_diagnostics(write_mo) -> None:
    path = write_mo(
        "Broken",
        "package Broken\n  model M\n    Real w(start=0, fixed=true)\n  equation\n    der(w) = 1;\n"
        "  end M;\nend Broken;\n",
    )
    with pytest.raises(CompileError) as info:
        native.simulate("Broken.M", library_file=path)
    message = str(info.value)
    assert isinstance(info.value, HarnessError)
    assert "Broken.M" in message
    assert "unexpected `equation`" in message  # Rumoca's own diagnostic text
    assert "unexpected `equation`" in info.value.diagnostics


def test_unbalanced_model_is_a_compile_error(write_mo) -> None:
    path = write_mo(
        "Unbal",
        "package Unbal\n  model M\n    Real w(start=0, fixed=true);\n    Real y;\n  equation\n"
        "    der(w) = 1;\n  end M;\nend Unbal;\n",
    )
    with pytest.raises(CompileError) as info:
        native.simulate("Unbal.M", library_file=path)
    assert "Unbal.M" in str(info.value) and "unbalanced" in str(info.value)


def test_failing_assert_is_a_simulation_error(write_mo) -> None:
    path = write_mo(
        "Decay",
        "package Decay\n  model M\n    Real x(start=1, fixed=true);\n  equation\n    der(x) = -x;\n"
        '    assert(x > 0.5, "x fell below 0.5");\n    annotation(experiment(StopTime=2));\n  end M;\nend Decay;\n',
    )
    with pytest.raises(SimulationError) as info:
        native.simulate("Decay.M", library_file=path)
    assert info.value.route == "native"
    assert "Decay.M" in str(info.value) and "x fell below 0.5" in str(info.value)


def test_unknown_parameter_is_reported_with_suggestion() -> None:
    with pytest.raises(SimulationError) as info:
        native.simulate(V + "InertiaConstantTorque", params={"JJ": 1.0})
    assert "JJ" in str(info.value) and "J" in str(info.value)


def test_structural_parameter_recompiles(write_mo) -> None:
    path = write_mo(
        "Arr",
        "package Arr\n  model M\n    parameter Integer n = 2;\n    parameter Real k = 1;\n"
        "    Real x[n](each start=1, each fixed=true);\n  equation\n    der(x) = -k*x;\n"
        "    annotation(experiment(StopTime=1));\n  end M;\nend Arr;\n",
    )
    r = native.simulate("Arr.M", library_file=path, params={"n": 3, "k": 2.0})
    assert r.names == ["x[1]", "x[2]", "x[3]"]
    assert r.final("x[3]") == pytest.approx(math.exp(-2.0), rel=1e-4)


def test_time_span_from_annotation_and_overrides() -> None:
    r = native.simulate(V + "InertiaConstantTorque")
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(2.0)  # experiment(StopTime=2, Interval=0.001)
    assert len(r) == 2001 and r.model == V + "InertiaConstantTorque" and r.route == "native"
    r = native.simulate(V + "InertiaConstantTorque", start_time=0.5, stop_time=1.0, interval=0.01)
    assert r.time[0] == pytest.approx(0.5) and r.time[-1] == pytest.approx(1.0) and len(r) == 51
