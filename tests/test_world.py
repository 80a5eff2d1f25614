"""The world and its grounds (issue 17): statics on a ramp, torques up it, a wheel over a step, bad grounds.

Oracles: the statics of a rigid body with its combined centre of mass on an
incline (closed form); the transpose of eq. (8), which resolves the wheels'
axle torques into the body's force and yaw moment; an independent SciPy
integration of the one-wheel rig over the step's profile; the energy balance
of that rig (conservation); the rolling losses measured on the flat for the
torques up the ramp.  The model's own outputs are never the expectation.

Which checks assume the drive reactions of issue 15 (the stator of each drive
mounted on the chassis): only the axle loads at rest on the ramp.  Without the
reaction the chassis misses the moment of the holding torques, sum(tau) =
m*g*sin(alpha)*R about the axles, and the load moves from the rear axle to the
front one by sum(tau)/(2*L); the test checks that this is what happens and
reports it as the expected failure it then is.  Every other check holds with
or without the reaction.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import simulations
from scipy.integrate import solve_ivp

from harness.checks.tmeasy import X_2NOM, X_NOM, table_at
from harness.errors import SimulationError
from harness.result import Result

EX = "OmniWheels.Grounds.Examples."
SLOPE = math.radians(10)
G = 9.81
# The reference forklift (DESIGN.md): 200 kg with its wheels, 180 kg of it the chassis with its centre of mass
# 0.1 m above the platform centre, 4 wheels of 5 kg at (+-L, +-W, 0), a 100 kg point load at (0.1, 0.05, 0.3) m.
M_BODY, R_BODY, M_WHEEL, M_LOAD, R_LOAD = 180.0, (0.0, 0.0, 0.1), 5.0, 100.0, (0.1, 0.05, 0.3)
L, W, R = 0.5, 0.4, 0.1
M = M_BODY + 4 * M_WHEEL + M_LOAD
CM = np.array([(M_BODY * R_BODY[k] + M_LOAD * R_LOAD[k]) / M for k in range(3)])  # the wheels' terms cancel
# Wheel i at (x_i, y_i), roller angle delta_i (DESIGN.md, eq. 8).
X_WHEEL = np.array([-L, L, L, -L])
Y_WHEEL = np.array([W, W, -W, -W])
DELTA = np.radians([45.0, -45.0, 45.0, -45.0])
FRONT, REAR, LEFT, RIGHT = [1, 2], [0, 3], [0, 1], [2, 3]


def series(r: Result, name: str) -> np.ndarray:
    return np.asarray(r[name], dtype=float)


def at(r: Result, name: str, t: float) -> float:
    return float(np.interp(t, r.time, series(r, name)))


def normal_loads(r: Result, t: float) -> np.ndarray:
    return np.array([at(r, f"platform.wheel[{i}].fN", t) for i in range(1, 5)])


def axle_torques(r: Result, t0: float, t1: float) -> np.ndarray:
    """Mean torque driving each hub over [t0, t1]."""
    keep = (r.time >= t0) & (r.time <= t1)
    return np.array([series(r, f"platform.wheel[{i}].axle.tau")[keep].mean() for i in range(1, 5)])


def body_wrench(tau: np.ndarray, radius: float) -> np.ndarray:
    """(Fx, Fy, Mz) on the body from the axle torques: the transpose of eq. (8), from the power balance.

    A single-roller wheel pushes only along its roller axis (cos delta, sin delta), with the
    component tau/radius along its forward axis, and at (x_i, y_i) that force has the moment
    x_i*Fy - y_i*Fx about the platform centre.
    """
    fx = tau / radius
    fy = fx * np.tan(DELTA)
    return np.array([fx.sum(), fy.sum(), (X_WHEEL * fy - Y_WHEEL * fx).sum()])


def incline_statics(alpha: float, contact_depth: float) -> tuple[float, float, float]:
    """Total normal load, front-minus-rear and left-minus-right load of a rigid body facing up an incline.

    Platform axes on the ramp: gravity has -m*g*sin(alpha) along x, -m*g*cos(alpha) along z; the wheels
    touch the ground contact_depth below the platform centre, so the centre of mass is CM[2] + contact_depth
    above the contact plane.  Moments about the platform's y and x axes through the contact plane.
    """
    total = M * G * math.cos(alpha)
    height = CM[2] + contact_depth
    front_minus_rear = M * G * (CM[0] * math.cos(alpha) - height * math.sin(alpha)) / L
    left_minus_right = M * G * CM[1] * math.cos(alpha) / W
    return total, front_minus_rear, left_minus_right


@pytest.fixture(scope="module")
def on_ramp() -> Result:
    return simulations.run(EX + "MecanumOnRamp")


def test_the_forklift_starts_standing_on_the_ramp(on_ramp: Result) -> None:
    """Pitch from the ground where it stands, the wheel centres R minus the static deflection above the ramp."""
    assert at(on_ramp, "platform.chassis.angles[2]", 0.0) == pytest.approx(-SLOPE, abs=1e-9)
    assert at(on_ramp, "platform.chassis.angles[3]", 0.0) == pytest.approx(0.0, abs=1e-12)
    heights = [at(on_ramp, f"platform.wheel[{i}].h", 0.0) for i in range(1, 5)]
    deflection = M * G * math.cos(SLOPE) / (4 * 1e6)
    assert heights == pytest.approx([R - deflection] * 4, abs=1e-9)


def test_on_the_ramp_the_normal_loads_follow_rigid_body_statics(on_ramp: Result) -> None:
    fn = normal_loads(on_ramp, 2.5)
    total, front_minus_rear, left_minus_right = incline_statics(SLOPE, R)
    assert fn.sum() == pytest.approx(total, rel=0.02)
    assert fn[LEFT].sum() - fn[RIGHT].sum() == pytest.approx(left_minus_right, abs=0.02 * total / 4)
    # The holding torques react on the chassis through the drives' supports (issue 15): statics as for any body.
    assert fn[FRONT].sum() - fn[REAR].sum() == pytest.approx(front_minus_rear, abs=0.02 * total / 4)


def test_on_the_ramp_the_wheels_hold_the_platform(on_ramp: Result) -> None:
    """Settled after 0.5 s, it creeps less than 1 mm in 2 s (eq. (8) of zero wheel speeds has full rank)."""
    for name in ("platform.x", "platform.y"):
        assert abs(at(on_ramp, name, 2.5) - at(on_ramp, name, 0.5)) < 1e-3, name
    assert abs(at(on_ramp, "platform.psi", 2.5) - at(on_ramp, "platform.psi", 0.5)) < 1e-3


def test_the_holding_torques_resolve_through_eq8_into_the_weight_down_the_ramp(on_ramp: Result) -> None:
    """J^T tau / R: m*g*sin(alpha) up the ramp, no side force, and the yaw moment of the weight's offset."""
    fx, fy, mz = body_wrench(axle_torques(on_ramp, 2.0, 2.5), R)
    downhill = M * G * math.sin(SLOPE)
    assert fx == pytest.approx(downhill, rel=0.02)
    assert fy == pytest.approx(0.0, abs=0.02 * downhill)
    # The weight's component -downhill along x acts at the centre of mass's offset CM[1]: its moment CM[1]*downhill.
    assert mz == pytest.approx(-CM[1] * downhill, abs=0.02 * downhill * W)


def test_past_what_friction_holds_the_platform_slides() -> None:
    """A Mecanum wheel pushes only along its roller axis, at 45 deg to the ramp: it holds while
    tan(alpha) <= mu*cos(45 deg), mu the largest ratio FM/Fz its tire reaches (0.96 at a quarter of the
    weight, from the TMeasy tables, harness.checks.tmeasy): about 34 deg.  At 45 deg it slides."""
    mu = table_at(M * G / 4, X_NOM, X_2NOM).FM / (M * G / 4)
    steep = math.radians(45.0)
    assert math.tan(steep) > 1.2 * mu * math.cos(math.radians(45.0))
    r = simulations.simulate(EX + "MecanumOnRamp", modifiers={"world.ground.slope": steep}, stop_time=1.5)
    assert at(r, "platform.x", 1.5) < -0.1  # down the ramp, and faster than any creep
    assert at(r, "platform.vx", 1.5) < at(r, "platform.vx", 1.0) < 0.0


def test_driving_up_the_ramp_costs_the_weight_times_the_radius_plus_the_flat_losses() -> None:
    up = simulations.run(EX + "MecanumUpRamp")
    flat = simulations.run("OmniWheels.Examples.MecanumStraight")
    tau_up = axle_torques(up, 3.0, 4.0).sum()
    tau_flat = axle_torques(flat, 3.0, 4.0).sum()
    # Constant speed over the window: the tires' slip under the weight's pull costs some of the commanded 0.5 m/s.
    assert abs(at(up, "platform.vx", 4.0) - at(up, "platform.vx", 3.0)) < 0.005
    assert at(up, "platform.vx", 4.0) == pytest.approx(0.5, rel=0.05)
    assert tau_up == pytest.approx(M * G * math.sin(SLOPE) * R + tau_flat, rel=0.02)


def test_across_the_ramp_the_uphill_wheels_carry_less_as_statics_says() -> None:
    """Rolling at constant speed across a ramp that rises to the left: the weight's component down the ramp,
    m*g*sin(alpha) along -y at the centre of mass's height above the contact plane, shifts load to the right."""
    across = simulations.run(EX + "MecanumAcrossRamp")
    fn = np.mean([normal_loads(across, t) for t in np.linspace(3.0, 4.0, 11)], axis=0)
    total = M * G * math.cos(SLOPE)
    left_minus_right = M * G * (CM[1] * math.cos(SLOPE) - (CM[2] + R) * math.sin(SLOPE)) / W
    assert left_minus_right < -0.05 * total  # a clear shift to the downhill side
    assert fn.sum() == pytest.approx(total, rel=0.02)
    assert fn[LEFT].sum() - fn[RIGHT].sum() == pytest.approx(left_minus_right, abs=0.02 * total / 4)
    # Every wheel's ground normal is the ramp's: tilted about world x, towards -y.
    for i in range(1, 5):
        normal = [at(across, f"platform.wheel[{i}].We_z[{k}]", 4.0) for k in (1, 2, 3)]
        assert normal == pytest.approx([0.0, -math.sin(SLOPE), math.cos(SLOPE)], abs=1e-9)


def test_across_the_ramp_the_heading_holds() -> None:
    across = simulations.run(EX + "MecanumAcrossRamp")
    assert abs(at(across, "platform.psi", 4.0)) < math.radians(1.0)
    assert at(across, "platform.x", 4.0) == pytest.approx(0.5 * (4.0 - 0.25), rel=0.02)
    # It drifts downhill (to -y): the rollers' axial slip under the weight's pull, a few % of the path.
    assert -0.05 * 0.5 * 3.75 < at(across, "platform.y", 4.0) < 0.0


# --- one wheel over a step ------------------------------------------------------------------------

STEP_H, STEP_LENGTH, STEP_X = 0.01, 0.04, 0.1
RIG_M, RIG_SPEED, C_Z, D_Z = 50.0, 0.5, 1e6, 3000.0


def step_profile(x: float) -> tuple[float, float, float]:
    """Height, slope and curvature of the raised-cosine step (Grounds.Functions.profile, written again here)."""
    u = (x - STEP_X) / STEP_LENGTH
    if u <= 0:
        return 0.0, 0.0, 0.0
    if u >= 1:
        return STEP_H, 0.0, 0.0
    k = math.pi / STEP_LENGTH
    return STEP_H * (1 - math.cos(math.pi * u)) / 2, STEP_H * k / 2 * math.sin(math.pi * u), \
        STEP_H * k**2 / 2 * math.cos(math.pi * u)


def rig_load(t: float, z: float, vz: float) -> tuple[float, float]:
    """Normal load of the spring-damper contact and the vertical share of it, at the wheel centre (x(t), z)."""
    zg, slope, curvature = step_profile(RIG_SPEED * t)
    nz = 1 / math.sqrt(1 + slope**2)
    h = (z - zg) * nz  # distance to the tangent plane below the centre
    h_rate = (vz - slope * RIG_SPEED) * nz - h * slope * curvature * RIG_SPEED * nz**2
    p = R - h
    load = max(C_Z * p - D_Z * h_rate, 0.0) if p > 0 else 0.0
    return load, load * nz


@pytest.fixture(scope="module")
def over_step() -> Result:
    return simulations.run(EX + "OmniWheelOverStep")


def test_a_wheel_over_a_step_loads_as_an_independent_integration_says(over_step: Result) -> None:
    z0 = R - RIG_M * G / C_Z
    sol = solve_ivp(lambda t, y: [y[1], rig_load(t, y[0], y[1])[1] / RIG_M - G], (0.0, 0.5), [z0, 0.0],
                    method="LSODA", rtol=1e-10, atol=1e-12, max_step=2e-4, dense_output=True)
    t = np.linspace(0.0, 0.5, 2501)
    z_ref = sol.sol(t)
    load_ref = np.array([rig_load(ti, *zi)[0] for ti, zi in zip(t, z_ref.T, strict=False)])
    load = np.interp(t, over_step.time, series(over_step, "wheel.tire.fz"))
    assert load.max() == pytest.approx(load_ref.max(), rel=0.02)
    assert load.min() == pytest.approx(load_ref.min(), rel=0.02, abs=0.02 * load_ref.max())
    assert np.abs(np.interp(t, over_step.time, series(over_step, "carrier.z")) - z_ref[0]).max() < 2e-5
    assert load_ref.max() > 1.5 * RIG_M * G  # the step does load the wheel
    assert at(over_step, "carrier.z", 0.5) == pytest.approx(z0 + STEP_H, abs=1e-3)  # it got over (still settling)


def test_over_the_step_the_drive_work_balances_the_energy(over_step: Result) -> None:
    """Work of the prescribed motion = heave kinetic + potential + contact spring energy + damper losses."""
    t = over_step.time
    drive_work = np.trapezoid(series(over_step, "carrier.fDrive") * RIG_SPEED, t)
    p = series(over_step, "wheel.tire.p")
    fz = series(over_step, "wheel.tire.fz")
    p_rate = series(over_step, "wheel.tire.contact.pDot")
    spring = C_Z * np.maximum(p, 0.0) ** 2 / 2
    losses = np.trapezoid((fz - C_Z * np.maximum(p, 0.0)) * p_rate, t)
    kinetic = series(over_step, "carrier.kineticEnergy")
    potential = series(over_step, "carrier.potentialEnergy")
    stored = (kinetic[-1] - kinetic[0]) + (potential[-1] - potential[0]) + (spring[-1] - spring[0])
    assert drive_work > 0.9 * RIG_M * G * STEP_H
    assert stored + losses == pytest.approx(drive_work, rel=0.01)


# --- bad grounds: an assert that names them ---------------------------------------------------------
# A ground's parameters shape its functions' branches, so the tools evaluate them when they translate
# the model: they are changed as modifiers (a build of their own), not at run time.

BAD = {
    "step-higher-than-the-wheel": ({"world.ground.height": 0.12},
                                   "a step of height 0.12 m is invalid under a wheel of radius R = 0.1 m"),
    "negative-length": ({"world.ground.length": -0.01},
                        "profileLength = -0.01 m is invalid: the length of a step's rise or of a bump must be > 0"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_ground_stops_the_simulation_with_its_name(case: str) -> None:
    params, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        simulations.simulate(EX + "OmniWheelOverStep", modifiers=params, stop_time=0.01)
    assert message in str(info.value)


def test_a_ramp_of_90_degrees_or_more_is_refused() -> None:
    with pytest.raises(SimulationError) as info:
        simulations.simulate(EX + "KiwiOnSlope", modifiers={"world.ground.slope": math.pi / 2}, stop_time=0.01)
    assert "slope = 90 deg is invalid: the inclination of a ground must lie in (-90, 90) deg" in str(info.value)


JOINTS = """package UserJoints
  model RollersOverJoints "the individual-roller wheel of the rig over grooves placed off the ground's class defaults"
    extends OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig;
    inner OmniWheels.World world(redeclare OmniWheels.Grounds.Periodic ground(height=-0.002, length=0.05,
      period=0.25, position=0.33)) "Grooves 2 mm deep, 5 cm wide, every 25 cm from x = 0.33 m"
      annotation (Placement(transformation(extent={{-90,70},{-70,90}})));
    annotation (experiment(StopTime=1, Interval=0.001, Tolerance=1e-8));
  end RollersOverJoints;
end UserJoints;
"""


def test_every_roller_meets_the_ground_that_the_world_redeclares(write_mo) -> None:
    """Each roller's ground height is the redeclared ground's profile at the point where the roller asks.

    Oracle: the raised-cosine groove z = H (1 - cos 2 pi u)/2, u = ((s - position) mod period)/length
    for 0 < u < 1, evaluated here at each roller's query point. Rumoca 0.10.2 compiled a reference
    through the outer world inside the rollers' for-equation with the ground class's defaults (grooves
    at x = 0.1 + 0.3 k, 3 mm deep) while the hub and the platform saw the example's; the wheel now
    takes the ground's parameters into its own (lint's outer-in-array rule flags the pattern).
    """
    r = simulations.simulate("UserJoints.RollersOverJoints", library_file=write_mo("UserJoints", JOINTS))
    height, length, period, position = -0.002, 0.05, 0.25, 0.33
    crossed = 0
    for i in range(1, 9):
        s = r["wheel.carrier.r_0[1]"] + r[f"wheel.rG[{i},1]"]
        u = np.mod(s - position, period) / length
        expected = np.where((u > 0) & (u < 1), height * (1 - np.cos(2 * np.pi * u)) / 2, 0.0)
        np.testing.assert_allclose(r[f"wheel.zG[{i}]"], expected, atol=1e-12)
        crossed += int(np.any(expected < 0.5 * height))
    assert crossed == 8  # every roller went over a groove's bottom half
    hub = np.mod(r["wheel.carrier.r_0[1]"] - position, period) / length
    dip = (hub > 0) & (hub < 1)
    assert dip.any() and r["wheel.zGround"][dip].min() == pytest.approx(height, rel=1e-3)
