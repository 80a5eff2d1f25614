"""Event rows of the ME route: the left and the right limit of every variable (issue 16).

Each event is two rows at its instant: the values just before it, with the branches that held
before, and just after it, with the new branches (and a reinit's new states), as OpenModelica,
Dymola and fmpy record them.  The expected values on each side are computed here from the model's
equations in NumPy (the contact laws of the bouncing ball and of a user's ball with restitution,
the roller geometry, contact and tire of :mod:`roller_oracle`), from the states in the rows, which
are continuous across these events.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import simulations
from roller_oracle import IRW_RIG, RAMP, Case, Reference, handover_times

from harness.routes.model_exchange import EventLog

G = 9.81


def rows_at(r, t: float) -> np.ndarray:
    """Indices of the rows recorded at the instant t (exactly two for an event)."""
    return np.where(r.time == t)[0]


def test_bouncing_ball_touchdown_and_lift_off_rows() -> None:
    """F = if h < 0 then -c*h - d*v else 0: with damping it jumps at touch-down and at lift-off."""
    c, d, h0 = 1e5, 100.0, 1.0
    events = EventLog()
    r = simulations.simulate("OmniWheels.Verification.BouncingBall", params={"d": d, "c": c, "h0": h0},
                       tolerance=1e-9, events=events)
    law = lambda h, v, touching: np.where(touching, -c * h - d * v, 0.0)  # noqa: E731 - the model's equation
    assert len(events.times) >= 4
    for k, t in enumerate(events.times[:4]):
        left, right = rows_at(r, t)
        h, v = r["h"][[left, right]], r["v"][[left, right]]
        np.testing.assert_allclose(h, 0.0, atol=1e-9)  # the states are continuous: both rows at the ground
        assert v[0] == pytest.approx(v[1], rel=1e-9)
        touchdown = k % 2 == 0
        assert (v[0] < 0) == touchdown
        # before a touch-down the ball is free (F = 0), after it the damper pushes with -d*v; at a lift-off
        # the other way round
        expected = [law(h[0], v[0], not touchdown), law(h[1], v[1], touchdown)]
        np.testing.assert_allclose(r["F"][[left, right]], expected, rtol=1e-6, atol=1e-6)
    # the first touch-down in closed form: the ball arrives with v = -sqrt(2*g*h0)
    assert r["F"][rows_at(r, events.times[0])[1]] == pytest.approx(d * math.sqrt(2 * G * h0), rel=1e-6)


BALL = """package UserBall
  model Ball "a ball dropped from 1 m that bounces back with half its speed"
    parameter Real e(unit="1") = 0.5;
    Real h(unit="m", start=1, fixed=true);
    Real v(unit="m/s", start=0, fixed=true);
    Real rising(unit="1") "1 while the ball rises";
  equation
    der(h) = v;
    der(v) = -9.81;
    rising = if v > 0 then 1 else 0;
    when h < 0 then
      reinit(v, -e*pre(v));
    end when;
    annotation (experiment(StopTime=0.6, Interval=0.01, Tolerance=1e-9));
  end Ball;
end UserBall;
"""


def test_reinit_shows_in_the_right_limit_on_a_users_model(write_mo) -> None:
    """A model outside the library: at the bounce the left row has the falling ball, the right one the reinit."""
    events = EventLog()
    r = simulations.simulate("UserBall.Ball", library_file=write_mo("UserBall", BALL), events=events)
    t_bounce = math.sqrt(2 / G)
    assert events.times[0] == pytest.approx(t_bounce, abs=1e-6)
    left, right = rows_at(r, events.times[0])
    v_impact = -G * t_bounce
    assert r["v"][left] == pytest.approx(v_impact, rel=1e-6)
    assert r["v"][right] == pytest.approx(-0.5 * v_impact, rel=1e-6)
    assert (r["rising"][left], r["rising"][right]) == (0.0, 1.0)  # the relation after the reinit: the new branch
    np.testing.assert_allclose(r["h"][[left, right]], 0.0, atol=1e-9)


HANDOVER_CASE = Case()  # the rig's defaults: 8 Mecanum rollers, 11 rad/s after a 0.5 s ramp
HANDOVER_END = 0.75


@pytest.fixture(scope="module")
def handover_run():
    events = EventLog()
    r = simulations.simulate(IRW_RIG, params=HANDOVER_CASE.params(), stop_time=HANDOVER_END, interval=5e-4,
                       tolerance=1e-8, events=events)
    return r, events


def test_roller_handover_rows_hold_both_rollers(handover_run) -> None:
    """At a hand-over the left row has the leaving roller loaded, the right one the entering roller.

    The expected loads and tire forces on each side are the oracle's contact and tire equations at the
    instant just before and just after the hand-over, with the roller states of the rows; the entering
    roller's axial and rolling forces jump with its load (eq. 2: F = c*e + d*der(e), der(e) depends on
    the load), as FirstOrderDeflection documents.
    """
    r, events = handover_run
    case, n = HANDOVER_CASE, HANDOVER_CASE.n
    ref = Reference(case)
    expected_times = handover_times(n, case.spin, HANDOVER_END)
    expected_times = expected_times[expected_times > RAMP]
    assert expected_times.size >= 3
    names = ([f"wheel.w[{i}]" for i in range(1, n + 1)]
             + [f"wheel.axial[{i}].deflection.e" for i in range(1, n + 1)]
             + [f"wheel.rolling[{i}].deflection.e" for i in range(1, n + 1)])
    for t_expected in expected_times:
        t = min(events.times, key=lambda s: abs(s - t_expected))
        assert t == pytest.approx(t_expected, abs=1e-6)
        left, right = rows_at(r, t)
        sides = {}
        for row, offset in ((left, -1e-9), (right, 1e-9)):
            x = np.array([r[name][row] for name in names])
            sides[row] = ref.contact(t + offset, x), ref.geometry(t + offset)["fz"]
        (before, fz_before), (after, fz_after) = sides[left], sides[right]
        leaving, entering = int(np.argmax(fz_before)), int(np.argmax(fz_after))
        assert leaving != entering and fz_before[entering] == 0 and fz_after[leaving] == 0
        for row, (forces, fz) in sides.items():
            got_fz = np.array([r[f"wheel.axial[{i}].Fz"][row] for i in range(1, n + 1)])
            np.testing.assert_allclose(got_fz, fz, rtol=1e-6, atol=1e-3)
            for direction, key in (("axial", "f_ax"), ("rolling", "f_rl")):
                got = np.array([r[f"wheel.{direction}[{i}].F"][row] for i in range(1, n + 1)])
                np.testing.assert_allclose(got, forces[key], rtol=1e-4, atol=1e-3, err_msg=f"{direction} at t = {t}")
        # the load never drops to zero at the instant of a hand-over, and the entering roller's force jumps
        assert r["wheel.fGround[3]"][left] > 0.5 * r["wheel.fGround[3]"][left - 1]
        assert r["wheel.fGround[3]"][right] > 0.5 * r["wheel.fGround[3]"][right + 1]
        jump = after["f_ax"][entering] - before["f_ax"][entering]
        assert abs(jump) > 1.0


KINKS = """package UserKinks
  model Kinks "two slopes that switch: at a time event and at a state event"
    Real x(unit="m", start=0, fixed=true) "switches its rate at t = 0.5";
    Real y(unit="m", start=0, fixed=true) "switches its rate where it reaches 1";
  equation
    der(x) = if time < 0.5 then 1 else 1000;
    der(y) = if y < 1 then 2 else 500;
    annotation (experiment(StopTime=0.6, Interval=0.01, Tolerance=1e-6));
  end Kinks;
end UserKinks;
"""


@pytest.mark.parametrize("route", ["fmu", "cs"])
def test_a_relation_holds_its_branch_between_events(write_mo, route: str) -> None:
    """The branch of an if-expression changes at its event only, as in OpenModelica and Dymola.

    Between events the relation keeps the value of the last event iteration. Read live, a step
    that straddles the switch integrates the new slope before the switch, and the state at the
    event (interpolated back by the solver) carries it: here x(0.5) = 0.5 and the crossing of y = 1
    at t = 0.5 would be off by the large rate after them times a fraction of the step. Closed
    form: x = t, y = 2 t before; x = 0.5 + 1000 (t - 0.5), y = 1 + 500 (t - 0.5) after.
    """
    from harness import routes

    events = EventLog()
    r = routes.simulate("UserKinks.Kinks", route,
                        routes.Options(library_file=write_mo("UserKinks", KINKS)), events=events)
    assert events.times == pytest.approx([0.5, 0.5], abs=1e-9) or events.times == pytest.approx([0.5], abs=1e-9)
    rows = rows_at(r, r.time[np.argmin(np.abs(r.time - 0.5))])
    assert len(rows) == (2 if route == "fmu" else 1)  # the cs route samples the output grid only
    np.testing.assert_allclose(r["x"][rows], 0.5, rtol=1e-9)
    np.testing.assert_allclose(r["y"][rows], 1.0, rtol=1e-9)
    after = r.time > 0.5 + 1e-9
    np.testing.assert_allclose(r["x"][after], 0.5 + 1000 * (r.time[after] - 0.5), rtol=1e-7)
    np.testing.assert_allclose(r["y"][after], 1 + 500 * (r.time[after] - 0.5), rtol=1e-7)
