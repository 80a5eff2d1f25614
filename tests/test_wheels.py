"""Regular and single-roller wheels (issue 4) against geometry and the TMeasy closed forms.

The rigs differentiate the prescribed carrier position, a DAE of index above
one that Rumoca's own simulator does not reduce; they run on the FMU route,
whose exporter reduces it.  Expected values come from :mod:`harness.checks.tmeasy`
and the slip definitions of the paper (eqs. 5 and 6), never from a simulation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import simulations
from roller_oracle import energy_account

from harness.checks.tmeasy import CZ, V_NUM, X_2NOM, X_NOM, combined_force, table_at, tmeasy_force
from harness.routes.model_exchange import EventLog

SRW_RIG = "OmniWheels.Wheels.Examples.SingleRollerWheelOnRig"
REGULAR_RIG = "OmniWheels.Wheels.Examples.RegularWheelOnRig"
COASTING = "OmniWheels.Wheels.Examples.CoastingOmniWheel"
R, HEIGHT = 0.1, 0.095  # the rigs' defaults
MECANUM = math.pi / 4


def steady(result, name: str) -> float:
    return float(result[name][-1])


def contact_state(height: float = HEIGHT) -> tuple[float, float]:
    """Static load and Rill rolling radius rD = R - p/3 for a wheel centre at ``height``."""
    penetration = R - height
    return CZ * penetration, R - penetration / 3


RIG_CASES = {
    "braking": {"speed": 1.0, "spin": 9.0},
    "driving": {"speed": 1.0, "spin": 11.0},
    "sideways": {"speed": 0.5, "spin": 5.0, "travelAngle": 0.4},
    "mirrored": {"speed": 1.0, "spin": 9.0, "travelAngle": -0.2, "rollerAngle": -MECANUM},
    "omni": {"speed": 0.8, "spin": 6.0, "travelAngle": 0.3, "rollerAngle": 0.0},
}


@pytest.fixture(scope="module", params=sorted(RIG_CASES))
def srw_case(request):
    params = RIG_CASES[request.param]
    return params, simulations.simulate(SRW_RIG, params=params, tolerance=1e-8)


def test_srw_force_is_perpendicular_to_the_free_rolling_direction(srw_case) -> None:
    """The ground force on the carrier, in world axes, has no part along the rollers' free rolling
    direction: with the wheel's forward axis world x (the rig), the roller axis on the ground is
    (cos delta, sin delta) and the direction it rolls freely (-sin delta, cos delta)."""
    params, r = srw_case
    delta = params.get("rollerAngle", MECANUM)
    fx, fy = np.asarray(r["wheel.fGround[1]"]), np.asarray(r["wheel.fGround[2]"])
    along_free = -math.sin(delta) * fx + math.cos(delta) * fy
    along_axis = math.cos(delta) * fx + math.sin(delta) * fy
    assert np.max(np.abs(along_axis)) > 1.0
    assert np.max(np.abs(along_free)) <= 1e-6 * np.max(np.abs(along_axis))


def test_srw_follows_the_tire_curve_with_the_slip_of_eq6(srw_case) -> None:
    params, r = srw_case
    delta = params.get("rollerAngle", MECANUM)
    theta = params.get("travelAngle", 0.0)
    load, rD = contact_state()
    omega = params["spin"]
    vx, vy = params["speed"] * math.cos(theta), params["speed"] * math.sin(theta)
    slip_velocity = math.cos(delta) * (vx - rD * omega) + math.sin(delta) * vy  # eq. (6)
    slip = -slip_velocity / (rD * abs(omega) + V_NUM)  # eq. (5)
    expected = float(tmeasy_force(slip, table_at(load, X_NOM, X_2NOM)))
    assert steady(r, "wheel.tire.fz") == pytest.approx(load, rel=1e-6)
    assert steady(r, "wheel.fFw") == pytest.approx(expected, rel=1e-4)


def test_srw_no_force_when_moving_along_the_free_rolling_direction() -> None:
    r = simulations.simulate(SRW_RIG, params={"travelAngle": MECANUM + math.pi / 2, "spin": 0.0}, tolerance=1e-8)
    assert np.max(np.abs(r["wheel.fFw"])) < 1e-6
    assert np.max(np.abs(r["wheel.tire.fx"])) < 1e-6 and np.max(np.abs(r["wheel.tire.fy"])) < 1e-6


def test_mirrored_wheel_gives_the_mirrored_force() -> None:
    case = {"speed": 1.0, "spin": 8.0, "travelAngle": 0.35}
    right = simulations.simulate(SRW_RIG, params=case | {"rollerAngle": MECANUM}, tolerance=1e-8)
    left = simulations.simulate(SRW_RIG, params=case | {"rollerAngle": -MECANUM, "travelAngle": -0.35}, tolerance=1e-8)
    scale = np.max(np.abs(right["wheel.tire.fx"]))
    np.testing.assert_allclose(left["wheel.tire.fx"], right["wheel.tire.fx"], atol=1e-8 * scale)
    np.testing.assert_allclose(left["wheel.tire.fy"], -right["wheel.tire.fy"], atol=1e-8 * scale)
    np.testing.assert_allclose(left["drive.tau"], right["drive.tau"], atol=1e-8 * scale)


@pytest.mark.parametrize("case", [{"speed": 1.0, "spin": 9.0}, {"speed": 1.0, "spin": 10.5, "travelAngle": 0.1}],
                         ids=["longitudinal", "combined"])
def test_regular_wheel_force_is_the_combined_tmeasy_force(case: dict[str, float]) -> None:
    r = simulations.simulate(REGULAR_RIG, params=case, tolerance=1e-8)
    load, rD = contact_state()
    theta = case.get("travelAngle", 0.0)
    v_roll = rD * case["spin"] + V_NUM
    sx = -(case["speed"] * math.cos(theta) - rD * case["spin"]) / v_roll
    sy = -(case["speed"] * math.sin(theta)) / v_roll
    fx, fy = combined_force(sx, sy, load)
    assert steady(r, "wheel.tire.fx") == pytest.approx(fx, rel=1e-4)
    assert steady(r, "wheel.tire.fy") == pytest.approx(fy, rel=1e-4, abs=1e-6)
    # the carrier takes the ground force
    assert steady(r, "carrier.carrier.f[1]") == pytest.approx(fx, rel=1e-6)


def test_drive_torque_balances_the_tire_force_in_steady_state() -> None:
    r = simulations.simulate(SRW_RIG, params={"speed": 1.0, "spin": 9.0}, tolerance=1e-8)
    _, rD = contact_state()
    # steady spin: the drive holds the moment of the ground force about the axle
    assert steady(r, "drive.tau") == pytest.approx(rD * steady(r, "wheel.tire.fx"), rel=1e-6)



def test_the_carrier_feels_the_drive_reaction_about_the_axle() -> None:
    """Angular momentum of wheel and drive housing about the wheel centre, along the axle (PartialWheel): the
    carrier takes the moment of the ground force less the hub's spin-up, -rD*fx - J*der(omega); with the spin
    equation J*der(omega) = tau - rD*fx - dBearing*omega that is -tau + dBearing*omega, the reaction of the
    drive on its housing.  Checked through the spin-up (der(omega) = spin/rampTime, the ideal drive's ramp) and
    at steady spin; a drive whose reaction reached nothing would leave the carrier -rD*fx - J*der(omega) + tau."""
    J, d, spin, ramp = 0.01, 0.05, 11.0, 0.5  # PartialWheel's J, a bearing friction, the rig's ramp
    r = simulations.simulate(REGULAR_RIG, params={"speed": 1.0, "spin": spin, "wheel.dBearing": d}, tolerance=1e-8)
    _, rD = contact_state()
    felt = r["carrier.carrier.t[2]"]  # the cut-torque into the rig's carrier, world y = the axle
    spin_up = np.where(r.time < ramp, spin / ramp, 0.0)
    away = np.abs(r.time - ramp) > 0.02  # the kink of the ramp, where der(omega) jumps
    np.testing.assert_allclose(felt[away], (-rD * r["wheel.tire.fx"] - J * spin_up)[away], rtol=1e-4, atol=1e-4)
    np.testing.assert_allclose(felt, -r["drive.tau"] + d * r["wheel.omega"], rtol=1e-6, atol=1e-6)
    assert abs(felt[-1]) > 50 and abs(J * spin / ramp) > 0.2  # both terms matter

def test_coasting_wheel_loses_energy_only_by_slip_and_bearing_friction() -> None:
    r = simulations.simulate(COASTING, tolerance=1e-9)
    t = r.time
    bearing = 0.01 * r["wheel.omega"] ** 2
    slip = -r["wheel.tire.force.F"] * r["wheel.tire.vSfw"]  # power into the tire at the contact
    deflection = 0.5 * 1e5 * r["wheel.tire.force.deflection.e"] ** 2
    energy = r["kineticEnergy"] + deflection
    lost = energy[0] - energy
    dissipated = np.concatenate([[0.0], np.cumsum(np.diff(t) * 0.5 * ((bearing + slip)[1:] + (bearing + slip)[:-1]))])
    assert lost[-1] > 0.1 * energy[0]  # it does coast down
    assert abs(lost[-1] - dissipated[-1]) <= 0.01 * lost[-1]
    np.testing.assert_allclose(lost, dissipated, atol=0.01 * lost[-1])


BAD_INPUT = {
    "R_zero": (SRW_RIG, {"R": 0.0}, "R = 0 m is invalid: the wheel radius must be > 0"),
    "J_zero": (SRW_RIG, {"wheel.J": 0.0}, "J = 0 kg.m2 is invalid: the hub inertia must be > 0"),
    "dBearing_negative": (SRW_RIG, {"wheel.dBearing": -0.1}, "dBearing = -0.1 N.m.s/rad is invalid"),
    "rollerAngle_90deg": (SRW_RIG, {"rollerAngle": math.pi / 2}, "rollerAngle = 1.5708 rad is invalid"),
    "rollerAngle_minus_100deg": (SRW_RIG, {"rollerAngle": -1.75}, "rollerAngle = -1.75 rad is invalid"),
    "mass_zero": (COASTING, {"body.m": 0.0}, "m = 0 kg is invalid: the carried mass must be > 0"),
    "rampTime_negative": (SRW_RIG, {"rampTime": -1.0}, "rampTime = -1 s is invalid"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUT))
def test_bad_wheel_input_stops_with_the_parameter_named(case: str) -> None:
    from harness.errors import SimulationError

    model, params, message = BAD_INPUT[case]
    with pytest.raises(SimulationError, match="assertion failed at t = 0") as info:
        simulations.simulate(model, params=params)
    assert message in str(info.value)


def test_swapping_the_wheel_type_takes_one_redeclare() -> None:
    """CoastingComparison holds the coasting rig twice, the second with the IndividualRollerWheel redeclared."""
    both = simulations.simulate("OmniWheels.Wheels.Examples.CoastingComparison", tolerance=1e-8)
    alone = simulations.simulate(COASTING, tolerance=1e-8)
    # the untouched copy behaves exactly as the rig on its own
    np.testing.assert_allclose(np.interp(alone.time, both.time, both["singleRoller.kineticEnergy"]),
                               alone["kineticEnergy"], rtol=1e-6)
    # the redeclared copy really carries rollers, and coasts down from the same start
    spins = [n for n in both.names if n.startswith("individualRollers.wheel.w[")]
    assert len(spins) == 8  # one spin state per roller
    energy = both["individualRollers.kineticEnergy"]
    assert energy[0] == pytest.approx(alone["kineticEnergy"][0], rel=1e-12)
    assert energy[-1] < 0.9 * energy[0]


@pytest.mark.parametrize("torque", [0.5, -0.2], ids=["forward", "backward"])
def test_torque_drive_spins_a_lifted_wheel_against_bearing_friction(torque: float) -> None:
    r = simulations.simulate("OmniWheels.Wheels.Examples.LiftedWheelSpinUp", params={"torque": torque}, tolerance=1e-9)
    J, d = 0.02, 0.05
    np.testing.assert_allclose(r["wheel.omega"], torque / d * (1 - np.exp(-d * r.time / J)), atol=1e-7)
    assert np.max(np.abs(r["wheel.fGround[3]"])) == 0.0  # clear of the ground


def test_coasting_individual_roller_wheel_energy_balance() -> None:
    """The redeclared IndividualRollerWheel of CoastingComparison loses kinetic energy only by friction.

    Stored: the mass and hub (kineticEnergy), the rollers' spins and the springs of
    the roller contacts. Lost: hub bearing, roller bearings, rolling resistance,
    the power into the roller tires at the contacts and the contact damping.
    A hand-over starts a short transient in the entering roller's tire, so the
    output interval is fine (2e-5 s) and an interval that ends at an event is
    integrated with its left (pre-event) value.
    """
    n, cz, dz, Jr, friction, rolling_resistance, v_num = 8, 2e5, 500.0, 1.5e-5, 1e-5, 0.005, 0.01
    prefix = "individualRollers."
    per_roller = ("w[{i}]", "fz[{i}]", "p[{i}]", "pDot[{i}]", "rRoll[{i}]", "vSy[{i}]", "vSx[{i}]",
                  "axial[{i}].F", "rolling[{i}].F")
    names = [prefix + "kineticEnergy", prefix + "wheel.omega"] + [
        prefix + "wheel." + pattern.format(i=i) for i in range(1, n + 1) for pattern in per_roller]
    events = EventLog()
    r = simulations.simulate("OmniWheels.Wheels.Examples.CoastingComparison", tolerance=1e-9, stop_time=0.5,
                       interval=2e-5, outputs=names, events=events)

    def g(name: str) -> np.ndarray:
        return r[prefix + "wheel." + name]

    stored = r[prefix + "kineticEnergy"].copy()
    loss = 0.01 * g("omega") ** 2
    for i in range(1, n + 1):
        w, fz, p, p_dot, r_roll = g(f"w[{i}]"), g(f"fz[{i}]"), g(f"p[{i}]"), g(f"pDot[{i}]"), g(f"rRoll[{i}]")
        in_contact = fz > 0
        stored += 0.5 * Jr * w**2 + np.where(in_contact, 0.5 * cz * np.maximum(p, 0) ** 2, 0)
        loss += friction * w**2 + rolling_resistance * fz * r_roll * (r_roll * w) / (np.abs(r_roll * w) + v_num) * w
        loss += -g(f"axial[{i}].F") * g(f"vSy[{i}]") - g(f"rolling[{i}].F") * g(f"vSx[{i}]")
        loss += np.where(in_contact, dz * p_dot**2, 0)
    lost, dissipated = energy_account(r.time, stored, loss, events.times)
    assert len(events.times) >= 5 and lost[-1] > 0.05 * stored[0]
    assert abs(lost[-1] - dissipated[-1]) <= 0.01 * lost[-1]


@pytest.mark.parametrize("table", ["xNom", "x2Nom"])
def test_srw_tire_data_changes_reach_the_force_and_its_asserts(table: str) -> None:
    from harness.errors import SimulationError

    with pytest.raises(SimulationError, match=rf"data\.{table}\.FM = -1 N is invalid"):
        simulations.simulate(SRW_RIG, params={f"wheel.tire.data.{table}.FM": -1.0})
    # a valid change moves the steady force as the closed form says
    changed = {"wheel.tire.data.x2Nom.dF0": 60000.0}
    r = simulations.simulate(SRW_RIG, params={"speed": 1.0, "spin": 9.0} | changed, tolerance=1e-8)
    load, rD = contact_state()
    slip_velocity = math.cos(MECANUM) * (1.0 - rD * 9.0)
    slip = -slip_velocity / (rD * 9.0 + V_NUM)
    x2 = type(X_2NOM)(60000.0, X_2NOM.sM, X_2NOM.FM, X_2NOM.sS, X_2NOM.FS)
    assert steady(r, "wheel.fFw") == pytest.approx(float(tmeasy_force(slip, table_at(load, X_NOM, x2))), rel=1e-4)


@pytest.mark.parametrize("params, message", [
    ({"wheel.J": 0.0}, "J = 0 kg.m2 is invalid: the hub inertia must be > 0"),
    ({"wheel.rollerAngle": 2.0}, "rollerAngle = 2 rad is invalid"),
    ({"body.m": -1.0}, "m = -1 kg is invalid"),
], ids=["J_zero", "rollerAngle_out_of_range", "mass_negative"])
def test_bad_wheel_input_stops_the_native_route_too(params: dict[str, float], message: str) -> None:
    from harness.errors import SimulationError
    from harness.routes import native

    with pytest.raises(SimulationError, match="assert failed at t=0") as info:
        native.simulate(COASTING, params=params, stop_time=0.1)
    assert message in str(info.value)


@pytest.mark.parametrize("rig, tol", [(SRW_RIG, 1e-6), (REGULAR_RIG, 1e-6),
                                      # hand-over events are located a few ns apart in the two runs
                                      ("OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig", 1e-4)],
                         ids=["single_roller", "regular", "individual_roller"])
def test_a_yawed_rig_gives_the_same_wheel_forces_rotated(rig: str, tol: float) -> None:
    """Turning carrier and travel direction together about z changes nothing but the world axes."""
    yaw, travel = 0.7, 0.25
    base = simulations.simulate(rig, params={"travelAngle": travel}, tolerance=1e-9)
    turned = simulations.simulate(rig, params={"travelAngle": travel + yaw, "carrier.yaw": yaw}, tolerance=1e-9)
    scale = np.max(np.abs(base["wheel.fGround[1]"])) + np.max(np.abs(base["wheel.fGround[2]"]))
    for name in ("wheel.fGround[3]", "drive.tau", "wheel.vx", "wheel.vy"):
        np.testing.assert_allclose(turned[name], base[name], atol=tol * max(scale, 1.0), err_msg=name)
    c, s = math.cos(yaw), math.sin(yaw)
    fx, fy = base["wheel.fGround[1]"], base["wheel.fGround[2]"]
    np.testing.assert_allclose(turned["wheel.fGround[1]"], c * fx - s * fy, atol=tol * scale)
    np.testing.assert_allclose(turned["wheel.fGround[2]"], s * fx + c * fy, atol=tol * scale)
