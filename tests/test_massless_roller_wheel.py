"""The individual-roller wheel with massless rollers (MasslessRollerWheel) on the test rig.

Oracles: an independent NumPy/SciPy integration of the wheel's documented equations
(:class:`roller_oracle.MasslessReference`), the closed-form hand-over instants, the
SingleRollerWheel for the revolution-averaged force, energy conservation of a coasting wheel,
and the IndividualRollerWheel, whose rollers' spins the massless rollers' must be (the massless
roller is the limit of a roller whose spin settles within a fraction of a millisecond).
"""

from __future__ import annotations

import numpy as np
import pytest
import simulations
from roller_oracle import (
    CX,
    CZ,
    DZ,
    HEIGHT,
    IRW_RIG,
    MECANUM,
    RAMP,
    SRW_RIG,
    Case,
    MasslessReference,
    R,
    energy_account,
    handover_times,
    revolution_mean,
)

from harness.errors import SimulationError
from harness.routes.model_exchange import EventLog

MASSLESS_RIG = "OmniWheels.Wheels.Examples.MasslessRollerWheelOnRig"
INTERVAL = 5e-4  # output interval and maximum step of the rig runs
_cache: dict[tuple, tuple] = {}


def rig(model: str, case: Case, stop_time: float = 2.0):
    """A rig result on the FMU route (tolerance 1e-8) with its event instants, cached per case."""
    key = (model, case, stop_time)
    if key not in _cache:
        log = EventLog()
        params = case.params() if model != SRW_RIG else case.srw_params()
        r = simulations.simulate(model, params=params, stop_time=stop_time, interval=INTERVAL, tolerance=1e-8,
                                 events=log)
        _cache[key] = (r, np.asarray(log.times))
    return _cache[key]


def around_events(model: str, case: Case, name: str, stop_time: float = 1.2,
                  interval: float = 2e-5) -> tuple[np.ndarray, np.ndarray]:
    """A signal at the output points just before and just after each hand-over event in steady spin.

    The cs route (compiled FMU) on a fine grid: what the signal does in the 2e-5 s between two
    output points is negligible against a jump.
    """
    log = EventLog()
    r = simulations.simulate(model, "cs", params=case.params(), stop_time=stop_time, interval=interval, tolerance=1e-8,
                          events=log, outputs=[name])
    t, y = np.asarray(r.time), np.asarray(r[name])
    events = np.asarray(log.times)
    events = events[(events > RAMP) & (events < stop_time - interval)]
    k = np.searchsorted(t, events, side="right")  # first output point after each event
    return y[k - 1], y[k]


REFERENCE_CASES = {
    "omni_straight": Case(n=8, delta=0.0),
    "mecanum": Case(n=8, delta=MECANUM),
    "mecanum_sideways": Case(n=8, delta=MECANUM, travel=0.3, spin=10.0),
    "mecanum_braking": Case(n=8, delta=MECANUM, spin=9.2),
}


@pytest.mark.parametrize("case", list(REFERENCE_CASES.values()), ids=list(REFERENCE_CASES))
def test_rig_matches_independent_scipy_integration(case: Case) -> None:
    """From rest through the ramp and the hand-overs: the wheel's forces on the FMU route against the
    NumPy/SciPy integration of its documented equations (Radau, rtol 1e-9, max_step 2e-4 s)."""
    stop = 1.2
    r, _ = rig(MASSLESS_RIG, case, stop_time=stop)
    t = np.asarray(r.time)
    far = np.abs(t[:, None] - handover_times(case.n, case.spin, stop)[None, :]).min(axis=1) > 1e-5
    samples = t[far][::4]
    ref = MasslessReference(case).run(stop, samples)
    got = {k: np.interp(samples, t[far], np.asarray(r[f"wheel.fGround[{i}]"])[far])
           for i, k in ((1, "fx"), (2, "fy"), (3, "fz"))}
    scale = np.max(np.abs(ref["fx"])) + np.max(np.abs(ref["fy"]))
    assert scale > 100.0
    np.testing.assert_allclose(got["fz"], ref["fz"], rtol=0, atol=1e-6 * CZ * (R - HEIGHT))
    np.testing.assert_allclose(got["fx"], ref["fx"], rtol=0, atol=1e-3 * scale)
    np.testing.assert_allclose(got["fy"], ref["fy"], rtol=0, atol=1e-3 * scale)


def test_handovers_are_state_events_one_per_roller_pitch() -> None:
    """One event per roller pitch, at the closed-form instants |beta| = pi/n (the ramp's end aside)."""
    case = Case(n=8)
    _, events = rig(MASSLESS_RIG, case)
    events = events[np.abs(events - RAMP) > 1e-9]
    expected = handover_times(case.n, case.spin, 2.0)
    assert events.size == expected.size
    np.testing.assert_allclose(events, expected, rtol=0, atol=1e-6)


def test_axial_force_is_passed_on_at_a_handover() -> None:
    """The entering roller takes the leaving roller's axial tire deflection over: across a hand-over
    the wheel's force along the roller axis keeps its value, where the IndividualRollerWheel's
    entering roller starts undeflected and its force falls to the damping share d/(k + d) of the
    tire's (about a tenth) before building up again."""
    case = Case(n=8, rho=R)  # a round rim: the load has no jump at the hand-over
    before, after = around_events(MASSLESS_RIG, case, "wheel.fFw")
    assert before.size >= 5 and np.min(np.abs(before)) > 100.0
    np.testing.assert_allclose(after, before, rtol=2e-3)
    before, after = around_events(IRW_RIG, case, "wheel.fFw")
    assert before.size >= 5 and np.min(np.abs(before)) > 100.0
    assert np.max(np.abs(after / before)) < 0.2


AGREEMENT_CASES = {
    # id: (case, relative tolerance of the mean force along We_fw)
    "mecanum": (Case(n=8, rho=R), 0.015),
    "omni": (Case(n=8, delta=0.0, rho=R), 0.015),
    "mecanum_braking": (Case(n=8, rho=R, spin=9.2), 0.015),
    # the profile's ripple of the rolling radius changes the slip itself: a real difference
    "mecanum_profile": (Case(n=8, rho=0.095), 0.05),
}


@pytest.mark.parametrize("case, rel", list(AGREEMENT_CASES.values()), ids=list(AGREEMENT_CASES))
def test_revolution_average_matches_single_roller_wheel(case: Case, rel: float) -> None:
    """Moderate slip: on a round rim the revolution-averaged force along We_fw is the
    SingleRollerWheel's within 1.5% (the IndividualRollerWheel's falls several per cent short, by
    its hand-over transients), the force along We_r below 2% of it."""
    r, _ = rig(MASSLESS_RIG, case)
    single, _ = rig(SRW_RIG, case)
    f_fw = revolution_mean(r, "wheel.fFw", case)
    f_r = revolution_mean(r, "wheel.fR", case)
    f_srw = float(single["wheel.fFw"][-1])
    assert abs(f_srw) > 100.0
    assert f_fw == pytest.approx(f_srw, rel=rel)
    assert abs(f_r) < 0.02 * abs(f_srw)


def test_roller_spin_is_the_one_a_roller_with_inertia_settles_on() -> None:
    """The IndividualRollerWheel's roller in contact, once its touch-down transient is over, spins as
    the massless roller does (its rolling speed): the massless roller is that roller's limit."""
    case = Case(n=8)
    massless, _ = rig(MASSLESS_RIG, case)
    inertia, events = rig(IRW_RIG, case)
    t = np.asarray(inertia.time)
    checked = 0
    for i in range(1, case.n + 1):
        fz = np.asarray(inertia[f"wheel.fz[{i}]"])
        # in contact, at full spin, and 5 ms or more after the latest event
        since = t - events[np.searchsorted(events, t, side="right") - 1].clip(min=0) if events.size else t
        sel = (fz > 0) & (t > 1.0) & (since > 5e-3)
        if not sel.any():
            continue
        w_inertia = np.asarray(inertia[f"wheel.w[{i}]"])[sel]
        w_massless = np.interp(t[sel], np.asarray(massless.time), np.asarray(massless[f"wheel.w[{i}]"]))
        np.testing.assert_allclose(w_inertia, w_massless, rtol=0.01, atol=0.05)
        checked += int(sel.sum())
    assert checked > 100


def test_coasting_wheel_loses_energy_only_by_friction() -> None:
    """The MasslessRollerWheel coasting on the free mass of CoastingComparison: what the mass, the hub,
    the contact springs and the axial tire lose is what the tire at the contact, the rollers'
    bearings and rolling resistance, the contact damping and the hub bearing dissipate (within 1%)."""
    n, prefix = 8, "masslessRollers."
    per_roller = ("w[{i}]", "fz[{i}]", "p[{i}]", "pDot[{i}]", "vSy[{i}]", "fAxial[{i}]", "tauRoller[{i}]")
    names = [prefix + "kineticEnergy", prefix + "wheel.omega", prefix + "wheel.axial.deflection.e"] + [
        prefix + "wheel." + pattern.format(i=i) for i in range(1, n + 1) for pattern in per_roller]
    events = EventLog()
    r = simulations.simulate("OmniWheels.Wheels.Examples.CoastingComparison", tolerance=1e-9, stop_time=0.5,
                       interval=2e-5, outputs=names, events=events)

    def g(name: str) -> np.ndarray:
        return np.asarray(r[prefix + "wheel." + name])

    stored = np.asarray(r[prefix + "kineticEnergy"]).copy() + 0.5 * CX * g("axial.deflection.e") ** 2
    loss = 0.01 * g("omega") ** 2
    for i in range(1, n + 1):
        in_contact = g(f"fz[{i}]") > 0
        stored += np.where(in_contact, 0.5 * CZ * np.maximum(g(f"p[{i}]"), 0) ** 2, 0)
        # the tire at the contact (slip and carcass), the roller's bearing and rolling resistance
        loss += -g(f"fAxial[{i}]") * g(f"vSy[{i}]") + g(f"tauRoller[{i}]") * g(f"w[{i}]")
        loss += np.where(in_contact, DZ * g(f"pDot[{i}]") ** 2, 0)
    lost, dissipated = energy_account(r.time, stored, loss, events.times)
    assert len(events.times) >= 5 and lost[-1] > 0.05 * stored[0]
    assert abs(lost[-1] - dissipated[-1]) <= 0.01 * lost[-1]


BAD = {
    "profile_above_wheel_radius": (
        "profileRadius", 0.11, "profileRadius = 0.11 m is invalid: it must lie in [R - R0, R] = [0.025, 0.1] m"),
    "rollingResistance_negative": (
        "wheel.rollingResistance", -0.01,
        "rollingResistance = -0.01 is invalid: the rolling resistance coefficient must be >= 0"),
    "rollerFriction_negative": (
        "wheel.rollerFriction", -0.001,
        "rollerFriction = -0.001 N.m.s/rad is invalid: the roller bearing friction must be >= 0"),
    "roller_table_invalid": (
        "wheel.rollerData.xNom.sS", 0.1, "rollerData.xNom.sS = 0.1 is invalid: the sliding slip sS must be > sM"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_bad_input_stops_with_the_parameter_named(case: str) -> None:
    name, value, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        simulations.simulate(MASSLESS_RIG, stop_time=0.01, params={name: value})
    assert "assertion failed at t = 0" in str(info.value)
    assert message in str(info.value)
