"""The cs route (compiled FMU, CVODE inside) against the ME route on every example.

Both routes integrate the same equations (one ExplicitModel) with CVODE at
the same tolerance but along different step sequences, so their results must
agree within a tube of 1e-4 of each signal's range, and they must find the
same state events.  The cs result (output grid only) is the reference: the ME
result, which also holds the samples at events, is interpolated onto its grid.
"""

from __future__ import annotations

import numpy as np
import pytest
import simulations

from harness import routes
from harness.compiler.cache import read_resource
from harness.modelica import library
from harness.result import compare
from harness.routes.model_exchange import EventLog

# The roller models are compared over their first roller hand-overs only: at the comparison's
# tolerance the ME route (fmpy's loop, Python in every right-hand side) takes about 25 s per 0.1 s
# of the platform with roller inertia (88 states) and seconds per 0.1 s of the others. Their whole
# runs are checked against the kinematics and independent integrations on the cs route
# (tests/test_platforms.py, tests/test_individual_roller_wheel.py). The strafe on rollers has the
# zigzag's wheels and equations, so the zigzag stands for it here.
ROLLER_WINDOWS = {"OmniWheels.Examples.MecanumZigzagRollers": 0.15,  # 3 hand-overs
                  "OmniWheels.Examples.MecanumZigzagRollerInertia": 0.06,  # 1
                  "OmniWheels.Examples.KiwiZigzagRollers": 0.15,  # 3
                  "OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig": 0.5,  # 6 at 12.7 Hz
                  "OmniWheels.Wheels.Examples.MasslessRollerWheelOnRig": 0.5,  # 6
                  "OmniWheels.Wheels.Examples.CoastingComparison": 0.5}  # 6, the rollers slowing down
# Examples whose components, equations and events another compared example has (only their commands,
# loads or parameters differ): the routes are compared on the one that stands for them, and each of
# them is still simulated on the cs route against its reference (tests/test_regress.py) and, for the
# platforms, against the kinematics (tests/test_platforms.py).
STANDS_FOR = {
    "OmniWheels.Examples.MecanumStrafeRollers": "OmniWheels.Examples.MecanumZigzagRollers",
    # the rollers as on the zigzag, the ground's functions as on the step and the ramp (its first joint
    # is 0.55 s in, some 10 minutes of the ME route's Python loop at the comparison's tolerance)
    "OmniWheels.Grounds.Examples.MecanumRollersOverJoints": "OmniWheels.Examples.MecanumZigzagRollers",
    "OmniWheels.Examples.MecanumDiagonal": "OmniWheels.Examples.MecanumZigzag",
    "OmniWheels.Examples.MecanumSpin": "OmniWheels.Examples.MecanumZigzag",
    "OmniWheels.Examples.MecanumStrafe": "OmniWheels.Examples.MecanumZigzag",
    "OmniWheels.Examples.MecanumStraight": "OmniWheels.Examples.MecanumZigzag",
    "OmniWheels.Examples.MecanumIncompatible": "OmniWheels.Examples.MecanumZigzag",
    "OmniWheels.Examples.MecanumOffCentreLoad": "OmniWheels.Examples.MecanumPayload",
    "OmniWheels.Examples.KiwiDiagonal": "OmniWheels.Examples.KiwiZigzag",
    "OmniWheels.Examples.KiwiSpin": "OmniWheels.Examples.KiwiZigzag",
    "OmniWheels.Examples.KiwiStrafe": "OmniWheels.Examples.KiwiZigzag",
    "OmniWheels.Examples.KiwiStraight": "OmniWheels.Examples.KiwiZigzag",
    "OmniWheels.Examples.KiwiOffCentreLoad": "OmniWheels.Examples.KiwiZigzag",
    "OmniWheels.Examples.SixMecanumZigzag": "OmniWheels.Examples.XDriveZigzag",
    "OmniWheels.Examples.Cosimulation.KiwiPlatformFMU": "OmniWheels.Examples.Cosimulation.MecanumPlatformFMU",
    "OmniWheels.Grounds.Examples.MecanumUpRamp": "OmniWheels.Grounds.Examples.MecanumOnRamp",
    "OmniWheels.Grounds.Examples.MecanumAcrossRamp": "OmniWheels.Grounds.Examples.MecanumOnRamp",
    "OmniWheels.Applications.Examples.BrakeSwerve": "OmniWheels.Applications.Examples.AssistedBraking",
    "OmniWheels.Applications.Examples.BrakeSwerveCentredLoad": "OmniWheels.Applications.Examples.AssistedBraking",
    "OmniWheels.Applications.Examples.CentreOfGravityEstimationRollers":
        "OmniWheels.Applications.Examples.CentreOfGravityEstimation",
}
EXAMPLES = [c.name for c in library.simulatable_models()
            if ".Examples." in c.name and c.name not in ROLLER_WINDOWS and c.name not in STANDS_FOR]
TUBE = 1e-4
# The value tube is floored at 1e-3 of each signal's magnitude (times TUBE): a wheel load
# constant to 1e-7 N of 147 N is otherwise held to 1e-7 N, below the solvers' noise.
MAGNITUDE_FLOOR = 1e-3
# A signal whose whole range is below 0.01 (SI units) is a balance of much larger terms, e.g. the roll
# moment of the symmetric X-drive's wheels about its centre of mass, 1e-5 N.m out of wheel moments of
# 10 N.m: it carries the solvers' state errors times the contact stiffness (2e-7 N.m between the routes
# after a restart). Held to TUBE*0.01 = 1e-6 absolute instead of csv-compare's TUBE*0.001.
RANGE_FLOOR = 0.01
# Both solvers run far tighter than the examples' 1e-6, so that the comparison measures
# the routes and not their step sequences: at 1e-8 the ME route (fmpy's loop) was seen
# 0.08% off in the drive torque 9 ms after the first roller hand-over, where the cs route
# agreed with both routes run at a maximum step of 1e-4 s.
TOLERANCE = 1e-10
EVENT_TIME = 1e-6
# Relations that cross at the same instant in exact arithmetic (the mirrored wheels of a
# symmetric platform, a roller handing over to the next) cross about 1e-15 s apart in floating
# point; one solver may locate them as one root and the other as two: they are one event instant.
SIMULTANEOUS = 1e-9


def _instants(times: list[float]) -> list[float]:
    """The event instants: crossings within SIMULTANEOUS of the one before are the same instant."""
    out: list[float] = []
    for t in times:
        if not out or t - out[-1] > SIMULTANEOUS:
            out.append(t)
    return out


def test_examples_are_found() -> None:
    assert len(EXAMPLES) >= 10
    every = {c.name for c in library.simulatable_models() if ".Examples." in c.name}
    assert set(STANDS_FOR) <= every  # a renamed example is not silently left out
    assert set(STANDS_FOR.values()) <= set(EXAMPLES) | set(ROLLER_WINDOWS)  # its stand-in is compared


def _assert_routes_agree(model: str, stop_time: float | None = None) -> None:
    me_events, cs_events = EventLog(), EventLog()
    me = simulations.simulate(model, tolerance=TOLERANCE, events=me_events, stop_time=stop_time)
    cs = simulations.simulate(model, "cs", tolerance=TOLERANCE, events=cs_events, stop_time=stop_time)
    # Calculated parameters are declared as such in the compiled FMUs (CasADi's FMU calls them outputs):
    # every signal of the cs route must be on the ME route.
    assert set(cs.names) <= set(me.names), sorted(set(cs.names) - set(me.names))[:10]
    failures = compare(me, cs, tol=TUBE, magnitude_floor=MAGNITUDE_FLOOR, range_floor=RANGE_FLOOR)
    assert not failures, f"{model}: cs and ME routes differ:\n" + "\n".join(failures[:10])
    cs_instants, me_instants = _instants(cs_events.times), _instants(me_events.times)
    assert len(cs_instants) == len(me_instants), (cs_instants, me_instants)
    np.testing.assert_allclose(cs_instants, me_instants, atol=EVENT_TIME, rtol=0)


def _short(model: str) -> str:
    return model.rsplit(".", 2)[-2] + "." + model.rsplit(".", 1)[-1]


@pytest.mark.parametrize("model", EXAMPLES, ids=_short)
def test_cs_route_matches_the_me_route(model: str) -> None:
    _assert_routes_agree(model)


@pytest.mark.parametrize("model", sorted(ROLLER_WINDOWS), ids=_short)
def test_cs_route_matches_the_me_route_over_the_first_roller_hand_overs(model: str) -> None:
    _assert_routes_agree(model, ROLLER_WINDOWS[model])


def test_cs_route_reports_the_solver_counters() -> None:
    r = simulations.simulate("OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig", "cs", stop_time=0.6)
    for key in ("steps", "rhsEvaluations", "jacobianEvaluations", "rootEvaluations", "events", "newtonFailures",
                "errorTestFailures", "restarts", "odeSeconds", "rootSeconds", "jacobianSeconds",
                "linearSolverSeconds", "outputSeconds", "integration_seconds"):
        assert key in r.stats
    assert r.stats["events"] >= 1 and r.stats["restarts"] == r.stats["events"]
    assert 0 < r.stats["jacobianEvaluations"] < r.stats["rhsEvaluations"]
    # a Jacobian is factored at least once; each Newton iteration evaluates the right-hand side once
    assert r.stats["jacobianEvaluations"] <= r.stats["linearSolverSetups"] <= r.stats["newtonIterations"]
    assert r.stats["newtonIterations"] <= r.stats["rhsEvaluations"]
    clocks = ("odeSeconds", "rootSeconds", "jacobianSeconds", "linearSolverSeconds", "outputSeconds")
    assert all(r.stats[c] > 0 for c in clocks)  # a run with events, Newton iterations and outputs uses each
    assert sum(r.stats[c] for c in clocks) <= r.stats["integration_seconds"]  # parts of the run, not more


def test_outputs_are_evaluated_only_when_read() -> None:
    """A run that records the states only never evaluates the other variables; the same run recording them
    gives the same states bit for bit (the outputs are evaluated after the step, not inside it)."""
    model = "OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig"
    states = read_resource(routes.prepare(model, "cs", routes.Options()).fmu)["states"]
    full = simulations.simulate(model, "cs", stop_time=0.3)
    quiet = simulations.simulate(model, "cs", stop_time=0.3, outputs=states)
    assert full.stats["events"] >= 1  # at events too, nothing is evaluated that is not read
    assert quiet.stats["outputEvaluations"] == 1  # the check of the initial values only
    assert full.stats["outputEvaluations"] == len(full.time)  # once per output point, the first one at start
    assert quiet.stats["steps"] == full.stats["steps"]
    for name in states:
        np.testing.assert_array_equal(quiet[name], full[name], err_msg=name)
