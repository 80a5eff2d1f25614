"""The applications of the platform models (OmniWheels.Applications), each against an oracle of its own.

- the brake-induced swerve: mirror symmetry (a load mirrored left/right mirrors the stop; a
  centred load stops straight), the friction limit of the lightest wheel (TireData, eq. 3) for
  which wheel slides;
- the brake assistant: the issue's thresholds (fivefold, 10 %), robustness over loads, load
  positions and floors, and its gain limits against the roots of the loop's polynomial;
- the slip indicator: a bound on the residual from the tire's slip stiffness while rolling, and
  the wheel the friction limit says must slide;
- the centre-of-gravity estimator: the combined centre of gravity of the reference forklift's
  masses, computed here, for load positions the estimator does not see;
- a user's own cart outside the library (a package in a temporary folder, ``library_file=``)
  with the slip indicator: the friction limit of the cut wheel and mirror symmetry.

All run on the compiled route; the examples through the session cache (tests/simulations.py),
four builds, and the user's cart one more.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness import routes
from harness.checks.tmeasy import FZ_NOM, X_2NOM, X_NOM, quadratic_through
from harness.errors import SimulationError
from harness.result import Result

APP = "OmniWheels.Applications.Examples."
SWERVE = APP + "BrakeSwerve"
ASSISTED = APP + "AssistedBraking"
COG = APP + "CentreOfGravityEstimation"

# The reference forklift (DESIGN.md): wheel layout, masses, drive limit of the braking examples.
L, W, R = 0.5, 0.4, 0.1
DELTA = math.pi / 4
WHEELS = np.array([[-L, W], [L, W], [L, -W], [-L, -W]])
M_BODY, R_BODY, M_WHEEL = 180.0, np.array([0.0, 0.0, 0.1]), 5.0
M_LOAD, R_LOAD = 150.0, np.array([0.35, 0.25, 0.4])  # the braking examples' defaults
TAU_MAX = 40.0
G = 9.81
BRAKE_TIME = 0.2


def combined_centre(m_load: float, r_load) -> np.ndarray:
    """Centre of mass {x, y, z} of chassis, wheels (point masses at the wheel centres) and load."""
    m = M_BODY + 4 * M_WHEEL + m_load
    wheels = M_WHEEL * np.sum(np.c_[WHEELS, np.zeros(4)], axis=0)
    return (M_BODY * R_BODY + wheels + m_load * np.asarray(r_load, dtype=float)) / m


def static_loads(m_load: float, r_load) -> np.ndarray:
    """Wheel loads of the rigid platform on four equal contact springs (moment balance + equal stiffness)."""
    m = M_BODY + 4 * M_WHEEL + m_load
    xc, yc, _ = combined_centre(m_load, r_load)
    return m * G * (0.25 + xc * WHEELS[:, 0] / (4 * L**2) + yc * WHEELS[:, 1] / (4 * W**2))


def brake_torque_limit(Fz, friction_scale=1.0):
    """Largest axle torque a single-roller wheel holds: FM(Fz) (eq. 3) along the roller, times R*cos(delta)."""
    return friction_scale * quadratic_through(Fz, FZ_NOM, X_NOM.FM, X_2NOM.FM) * R * math.cos(DELTA)


def stop(result: Result) -> dict[str, float]:
    """Heading change, lateral deviation and stopping distance from the start of braking."""
    i0 = int(np.searchsorted(result.time, BRAKE_TIME))
    psi, y, x = (result[f"platform.{n}"][i0:] for n in ("psi", "y", "x"))
    return {"heading": float(np.max(np.abs(psi - psi[0]))), "lateral": float(np.max(np.abs(y - y[0]))),
            "distance": float(np.max(x) - x[0])}


def braking(model: str, params: dict | None = None) -> dict[str, float]:
    return stop(simulations.run(model, params))


# --- the swerve -------------------------------------------------------------------------------


def test_off_centre_load_swerves_and_a_centred_one_stops_straight() -> None:
    off = braking(SWERVE)
    centred = braking(SWERVE, {"rLoad[1]": 0.0, "rLoad[2]": 0.0})
    # A centred load leaves the forklift mirror-symmetric about its x axis: no yaw, no drift.
    assert centred["heading"] < 1e-4 and centred["lateral"] < 1e-4
    # Off centre, wheel 4 cannot hold the drives' torque (its friction limit is below tauMax), so
    # the stop swerves: more than 1 degree and 2 cm where the centred load gives none.
    assert brake_torque_limit(static_loads(M_LOAD, R_LOAD))[3] < TAU_MAX
    assert off["heading"] > math.radians(1.0) and off["lateral"] > 0.02


def test_mirrored_load_mirrors_the_swerve() -> None:
    left = simulations.run(SWERVE)
    right = simulations.run(SWERVE, {"rLoad[2]": -R_LOAD[1]})
    for name in ("psi", "y"):
        scale = np.max(np.abs(left[f"platform.{name}"]))
        assert np.max(np.abs(left[f"platform.{name}"] + right[f"platform.{name}"])) < 1e-3 * scale
    assert np.max(np.abs(left["platform.x"] - right["platform.x"])) < 1e-4


# --- the brake assistant ----------------------------------------------------------------------


def test_assistant_cuts_the_swerve_fivefold_at_most_ten_percent_longer_stop() -> None:
    free, assisted = braking(SWERVE), braking(ASSISTED)
    assert assisted["heading"] < free["heading"] / 5
    assert assisted["lateral"] < free["lateral"] / 5
    assert assisted["distance"] < 1.10 * free["distance"]


ROBUSTNESS = {
    "rear-left-load": {"rLoad[1]": -0.35, "rLoad[2]": 0.25},
    "front-right-load": {"rLoad[1]": 0.4, "rLoad[2]": -0.3},
    "light-load-50kg": {"mLoad": 50.0},
    "floor-0.5": {f"frictionScale[{i}]": 0.5 for i in range(1, 5)},
    "right-side-0.5": {"frictionScale[3]": 0.5, "frictionScale[4]": 0.5},
    "left-side-0.7-centred": {"frictionScale[1]": 0.7, "frictionScale[2]": 0.7, "rLoad[1]": 0.0, "rLoad[2]": 0.0},
    # The README sweep's weakest stop (case 10): a light load at the rear barely swerves, so the
    # heading error the assistant needs while the drives are at their limit weighs most.
    "light-rear-load-floor-0.64": {"rLoad[1]": -0.43, "rLoad[2]": -0.11, "mLoad": 15.0,
                                   **{f"frictionScale[{i}]": 0.64 for i in range(1, 5)}},
}


@pytest.mark.parametrize("case", list(ROBUSTNESS))
def test_assistant_keeps_a_threefold_improvement_with_the_same_gains(case: str) -> None:
    free, assisted = braking(SWERVE, ROBUSTNESS[case]), braking(ASSISTED, ROBUSTNESS[case])
    assert free["heading"] > math.radians(0.5)  # a case that swerves
    assert assisted["heading"] < free["heading"] / 3
    assert assisted["lateral"] < free["lateral"] / 3


def test_assistant_does_not_disturb_a_straight_stop() -> None:
    # No load: the chassis is centred and symmetric, the stop straight; the assistant must keep it so.
    assisted = braking(ASSISTED, {"mLoad": 0.0})
    assert assisted["heading"] < 1e-4 and assisted["lateral"] < 1e-4


# The assistant's documented defaults: the loop's time constants and its yaw-rate gain.
DRIVE_TIME_CONSTANT, GYRO_TIME_CONSTANT, K_YAW_RATE, K_HEADING = 0.04, 0.01, 16.0, 200.0


def _unstable(k_heading: float) -> bool:
    """Has the heading loop (first-order drive, first-order gyro filter) a root in the right half-plane?"""
    td, tf = DRIVE_TIME_CONSTANT, GYRO_TIME_CONSTANT
    return bool(np.max(np.roots([td * tf, td + tf, 1 + K_YAW_RATE, k_heading]).real) > 0)


def test_heading_gain_limit_is_the_stability_boundary_of_the_loop() -> None:
    low, high = 0.0, 1e5  # bisect the boundary on the polynomial's roots
    for _ in range(60):
        low, high = (low, (low + high) / 2) if _unstable((low + high) / 2) else ((low + high) / 2, high)
    limit = low
    assert not _unstable(K_HEADING) and K_HEADING < limit / 10  # the defaults keep a margin
    routes.simulate(ASSISTED, simulations.ROUTE, routes.Options(params={"assistant.kHeading": 0.99 * limit},
                                                                stop_time=0.01))
    with pytest.raises(SimulationError) as info:
        routes.simulate(ASSISTED, simulations.ROUTE, routes.Options(params={"assistant.kHeading": 1.01 * limit},
                                                                    stop_time=0.01))
    assert "the loop is unstable for kHeading >=" in str(info.value)


BAD_GAINS = {
    "heading-above-limit": ({"assistant.kHeading": 3000.0}, "kHeading = 3000 1/s is invalid: the loop is unstable"),
    "path-above-limit": ({"assistant.kPath": 5000.0}, "kPath = 5000 1/s is invalid: the loop is unstable"),
    "negative-yaw-rate-gain": ({"assistant.kYawRate": -1.0}, "kYawRate = -1 is invalid"),
}


@pytest.mark.parametrize("case", list(BAD_GAINS))
def test_unstable_gains_stop_the_simulation_naming_the_gain(case: str) -> None:
    params, message = BAD_GAINS[case]
    with pytest.raises(SimulationError) as info:
        routes.simulate(ASSISTED, simulations.ROUTE, routes.Options(params=params, stop_time=0.01))
    assert message in str(info.value)


# --- the slip indicator -----------------------------------------------------------------------


def rolling_slip_bound(r: Result, window: np.ndarray, n: int, radius: float, delta: float) -> np.ndarray:
    """Largest length of the slip speeds of n rolling wheels: the linear tire (eq. 5) and the rolling radius.

    Each wheel's slip speed along its rolling direction is its roller force tau/(R cos delta) times
    (R|w| + vNum)/dF0(Fz), over cos delta, plus the rim's lead over the rolling radius R - Fz/(3 cz);
    the residual, a projection of the slip speeds, is no longer than their vector.
    """
    tau = np.array([r[f"platform.drive[{i}].tau"][window] for i in range(1, n + 1)])
    omega = np.array([r[f"platform.omega[{i}]"][window] for i in range(1, n + 1)])
    Fz = np.array([r[f"platform.Fz[{i}]"][window] for i in range(1, n + 1)])
    slope = quadratic_through(Fz, FZ_NOM, X_NOM.dF0, X_2NOM.dF0)
    slip = np.abs(tau) / (radius * math.cos(delta)) * (radius * np.abs(omega) + 0.01) / (math.cos(delta) * slope) \
        + Fz / (3 * 1e6) * np.abs(omega)
    return np.sqrt(np.sum(slip**2, axis=0))


def residual_length(r: Result, window: np.ndarray, n: int) -> np.ndarray:
    return np.sqrt(np.sum(np.array([r[f"slipIndicator.residual[{i}]"][window] for i in range(1, n + 1)])**2, axis=0))


def test_slip_indicator_is_near_zero_while_the_wheels_roll() -> None:
    r = simulations.run(SWERVE)
    cruise = (r.time > 0.1) & (r.time < BRAKE_TIME)
    assert np.all(residual_length(r, cruise, 4) <= rolling_slip_bound(r, cruise, 4, R, DELTA))
    # ... and it is small beside a sliding wheel's: under 2 % of the rim speed.
    rim = R * np.max(np.abs([r[f"platform.omega[{i}]"][cruise] for i in range(1, 5)]))
    assert np.max(residual_length(r, cruise, 4)) < 0.02 * rim


def test_slip_indicator_of_the_kiwi_layout_is_near_zero_through_the_zigzag() -> None:
    # Wheels turned by 120 degrees, omni-wheels: the layout's own Jacobian, not eq. (8)'s.
    r = simulations.run(APP + "KiwiSlipIndication")
    rolling = r.time > 0.5  # after the wheels have spun up to the platform's start velocity
    assert np.all(residual_length(r, rolling, 3) <= rolling_slip_bound(r, rolling, 3, 0.05, 0.0))
    rim = 0.05 * np.max(np.abs([r[f"platform.omega[{i}]"][rolling] for i in range(1, 4)]))
    assert np.max(residual_length(r, rolling, 3)) < 0.01 * rim


def _sliding_wheel(result: Result) -> int:
    braking_phase = result.time > BRAKE_TIME
    scores = [np.trapezoid(result[f"slipIndicator.slipScore[{i}]"][braking_phase], result.time[braking_phase])
              for i in range(1, 5)]
    return int(np.argmax(scores)) + 1


def test_slip_indicator_names_the_lightest_wheel_of_the_off_centre_stop() -> None:
    assert _sliding_wheel(simulations.run(SWERVE)) == int(np.argmin(static_loads(M_LOAD, R_LOAD))) + 1


@pytest.mark.parametrize("wheel", [1, 2, 3, 4])
def test_slip_indicator_names_the_wheel_whose_friction_is_cut(wheel: int) -> None:
    scale = 0.3
    loads = static_loads(M_LOAD, [0.0, 0.0, 0.4])
    # The cut wheel cannot hold the drives' torque; the others can (at their static loads).
    assert brake_torque_limit(loads[wheel - 1], scale) < 0.75 * TAU_MAX
    assert all(brake_torque_limit(loads[i]) > 1.4 * TAU_MAX for i in range(4) if i != wheel - 1)
    r = simulations.run(SWERVE, {"rLoad[1]": 0.0, "rLoad[2]": 0.0, f"frictionScale[{wheel}]": scale})
    assert _sliding_wheel(r) == wheel


# --- the centre-of-gravity estimator ------------------------------------------------------------

HIDDEN_LOADS = {
    "front-left": (150.0, (0.3, 0.2)),
    "rear-left": (150.0, (-0.3, 0.25)),
    "front-right": (150.0, (0.35, -0.25)),
    "rear-right": (150.0, (-0.35, -0.2)),
    "centre-right": (100.0, (0.05, -0.3)),
    "rear-centre-light": (50.0, (-0.4, 0.0)),
}


@pytest.mark.parametrize("case", list(HIDDEN_LOADS))
def test_centre_of_gravity_estimate_within_2cm(case: str) -> None:
    m_load, (x, y) = HIDDEN_LOADS[case]
    r = simulations.run(COG, {"mLoad": m_load, "rLoad[1]": x, "rLoad[2]": y})
    estimate = np.array([r["estimator.rCG[1]"][-1], r["estimator.rCG[2]"][-1]])
    truth = combined_centre(m_load, (x, y, 0.4))[:2]
    assert r["estimator.valid"][-1] == 1
    assert np.linalg.norm(estimate - truth) < 0.02


def test_too_weak_an_excitation_is_refused_not_estimated() -> None:
    with pytest.raises(SimulationError) as info:
        simulations.run(COG, {"command.deltaV": 0.005})
    assert "the excitation is too weak to estimate the centre of gravity from" in str(info.value)


LOAD_OFF_THE_CHASSIS = {
    "braking": (SWERVE, {"rLoad[1]": 0.8}, "rLoad = {0.8, 0.25, 0.4} m is invalid: the load must stand on the chassis"),
    "estimation": (COG, {"rLoad[2]": -0.6},
                   "rLoad = {0.2, -0.6, 0.4} m is invalid: the load must stand on the chassis"),
}


@pytest.mark.parametrize("case", list(LOAD_OFF_THE_CHASSIS))
def test_load_off_the_chassis_stops_the_simulation(case: str) -> None:
    model, params, message = LOAD_OFF_THE_CHASSIS[case]
    with pytest.raises(SimulationError) as info:
        routes.simulate(model, simulations.ROUTE, routes.Options(params=params, stop_time=0.01))
    assert message in str(info.value)


# --- the slip indicator on a user's own platform, outside the library -------------------------

USER_PACKAGE = {
    "package.mo": '''package MyCarts "A user's own carts, outside the OmniWheels library"
  annotation (Documentation(info="<html><p>Carts of a user's own.</p></html>"));
end MyCarts;
''',
    "package.order": "SlipCart\n",
    "SlipCart.mo": '''within MyCarts;
model SlipCart "My X-drive cart of four omni-wheels brakes from 1 m/s; the OmniWheels slip indicator watches its wheels"
  parameter Real frictionScale[4](each unit="1") = ones(4) "Friction under each wheel, share of the tire data's";
  OmniWheels.Applications.BrakingCommand command(vx0=1, brakeTime=0.2, rampTime=0.1) "Straight at 1 m/s, then a stop";
  OmniWheels.Platforms.Kinematics.LayoutInverse inverse(nWheels=4, wheelPositions=cart.wheelPositions,
    wheelYaws=cart.wheelYaws, rollerAngles=cart.rollerAngles, R=cart.R) "My cart's own wheel Jacobian";
  OmniWheels.Platforms.LayoutPlatform cart(r=0.3, mBody=60, rBody={0, 0, 0.1},
    IBody={{2, 0, 0}, {0, 2, 0}, {0, 0, 3}}, velocity0={1, 0},
    redeclare OmniWheels.Wheels.Drives.SpeedControlledMotor drive(each tauMax=4, each k=0.5),
    wheel(omega(start={1/0.05*cos(cart.wheelYaws[i]) for i in 1:4}), tire(data(xNom(FM=3000*frictionScale,
      FS=2800*frictionScale), x2Nom(FM=5800*frictionScale, FS=5000*frictionScale)))))
    "My cart: 62 kg on four omni-wheels at 45 deg, torque-limited drives";
  OmniWheels.Applications.SlipIndicator slipIndicator(nWheels=4, wheelPositions=cart.wheelPositions,
    wheelYaws=cart.wheelYaws, rollerAngles=cart.rollerAngles, R=cart.R) "Which wheel slides";
equation
  connect(command.vx, inverse.vx);
  connect(command.vy, inverse.vy);
  connect(command.Omega, inverse.Omega);
  connect(inverse.w, cart.wRef);
  connect(cart.omega, slipIndicator.w);
  connect(cart.Omega, slipIndicator.OmegaMeasured);
  slipIndicator.tau = cart.drive.tau;
  annotation (experiment(StopTime=1, Interval=0.002, Tolerance=1e-6));
end SlipCart;
''',
}
CART_MASS, CART_R, CART_TAU_MAX = 62.0, 0.05, 4.0  # 60 kg chassis + 4 x 0.5 kg wheels; omni-wheels (delta = 0)


@pytest.fixture(scope="module")
def user_cart(tmp_path_factory: pytest.TempPathFactory):
    folder = tmp_path_factory.mktemp("user") / "MyCarts"
    folder.mkdir()
    for name, text in USER_PACKAGE.items():
        (folder / name).write_text(text)

    @functools.cache
    def run(cut_wheel: int) -> Result:
        params = {f"frictionScale[{cut_wheel}]": 0.3} if cut_wheel else {}
        return routes.simulate("MyCarts.SlipCart", simulations.ROUTE,
                               routes.Options(params=params, library_file=Path(folder)))
    return run


def _cart_sliding_wheel(result: Result) -> tuple[int, list[float]]:
    braking_phase = result.time > BRAKE_TIME
    scores = [float(np.trapezoid(result[f"slipIndicator.slipScore[{i}]"][braking_phase], result.time[braking_phase]))
              for i in range(1, 5)]
    return int(np.argmax(scores)) + 1, scores


@pytest.mark.parametrize("wheel", [1, 2, 4])
def test_slip_indicator_on_a_users_own_cart_names_the_wheel_whose_friction_is_cut(user_cart, wheel: int) -> None:
    # The cart is centred and symmetric: every wheel carries a quarter of its weight. Only the cut
    # wheel's friction limit (eq. 3 along its roller, delta = 0) is below the drives' limit.
    Fz = CART_MASS * G / 4
    limit = quadratic_through(Fz, FZ_NOM, X_NOM.FM, X_2NOM.FM) * CART_R
    assert 0.3 * limit < 0.75 * CART_TAU_MAX and limit > 1.4 * CART_TAU_MAX
    intact, cut = user_cart(0), user_cart(wheel)
    sliding, scores = _cart_sliding_wheel(cut)
    assert sliding == wheel
    # ... by far: the cut wheel's score is ten times any wheel's of the intact cart.
    assert scores[wheel - 1] > 10 * max(_cart_sliding_wheel(intact)[1])
    # While cruising, before the brake, the residual is the tires' working slip, near zero.
    cruise = (cut.time > 0.1) & (cut.time < BRAKE_TIME)
    assert np.max(residual_length(cut, cruise, 4)) < 1e-3 * CART_R * np.max(np.abs(cut["cart.omega[1]"][cruise]))


def test_users_cart_mirrors_its_swerve_when_the_mirrored_wheel_is_cut(user_cart) -> None:
    # Wheels 1 and 4 lie mirrored about the cart's x axis (positions at 45 and 315 deg).
    left, right = user_cart(1), user_cart(4)
    scale = np.max(np.abs(left["cart.psi"]))
    assert scale > math.radians(1.0)  # the cut wheel turns the cart
    assert np.max(np.abs(left["cart.psi"] + right["cart.psi"])) < 1e-3 * scale
    assert np.max(np.abs(left["cart.y"] + right["cart.y"])) < 1e-3 * np.max(np.abs(left["cart.y"]))
