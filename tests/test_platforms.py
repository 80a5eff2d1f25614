"""The platforms (issue 7) through the FMU route, against the kinematic equations and rigid-body statics.

Oracles: eqs. (8) and (9) and the finite-roller factor k(n) of DESIGN.md, in
NumPy (:mod:`harness.checks.kinematics`); the paper's manoeuvre in closed form; the
statics of a rigid body on three supports (determinate) and on four equal
springs (the contact stiffness resolves the indeterminacy: a rigid chassis
on equal linear springs loads them linearly in their positions).  The model's
own outputs are never the expectation.
"""

from __future__ import annotations

import functools
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness import routes
from harness.checks.kinematics import (
    KiwiGeometry,
    LayoutGeometry,
    MecanumGeometry,
    finite_roller_factor,
    turn_while_translate,
)
from harness.checks.platforms import PLATFORM, evaluate, parameters_of, setup_of, wheel_signals
from harness.errors import CompileError, SimulationError
from harness.modelica import library

EX = "OmniWheels.Examples."
G = 9.81
SINGLE_ROLLER = ["MecanumZigzag", "KiwiZigzag", "XDriveZigzag", "SixMecanumZigzag", "MecanumStraight", "MecanumStrafe",
                 "MecanumDiagonal", "KiwiStraight",
                 "KiwiStrafe", "KiwiDiagonal", "MecanumOffCentreLoad", "KiwiOffCentreLoad"]
SPINS = ["MecanumSpin", "KiwiSpin"]
INDIVIDUAL_ROLLER = ["MecanumZigzagRollers", "KiwiZigzagRollers", "MecanumZigzagRollerInertia"]
# Targets of issue 7: position error relative to the path length, heading error.
SRW_POSITION, SRW_HEADING_DEG = 0.01, 1.0
IRW_POSITION, IRW_HEADING_DEG = 0.015, 1.5


def _key(params: dict | None) -> tuple:
    return tuple(sorted((params or {}).items()))


def run(model: str, params: dict | None = None, modifiers: dict | None = None, stop_time: float | None = None):
    """Simulate an example once per test session (results are shared with the regression tests)."""
    return simulations.run(EX + model, params, modifiers, stop_time)


@functools.cache
def _setup(model: str, modifiers: tuple = ()):
    build = routes.prepare(EX + model, simulations.ROUTE, routes.Options(modifiers=dict(modifiers)))
    return setup_of(build.fmu)


def setup(model: str, modifiers: dict | None = None):
    return _setup(model, _key(modifiers))


# --- following the kinematic equations ------------------------------------------------------------


@pytest.mark.parametrize("model", SINGLE_ROLLER)
def test_single_roller_platform_follows_its_kinematic_reference(model: str) -> None:
    _, m = evaluate(run(model), setup(model))
    assert m.path_length > 1.0
    assert m.relative_position_error < SRW_POSITION, f"{100 * m.relative_position_error:.3f}% of the path"
    assert m.max_heading_error_deg < SRW_HEADING_DEG


@pytest.mark.parametrize("model", INDIVIDUAL_ROLLER)
def test_individual_roller_platform_follows_the_finite_roller_reference(model: str) -> None:
    s = setup(model)
    assert s.n_rollers == 6
    _, m = evaluate(run(model), s)
    assert m.relative_position_error < IRW_POSITION, f"{100 * m.relative_position_error:.3f}% of the path"
    assert m.max_heading_error_deg < IRW_HEADING_DEG


def test_individual_roller_mecanum_platform_is_off_plain_eq8_by_the_finite_roller_effect() -> None:
    """Against plain eq. (8) the same run is off by much more than against the k(n) reference: the effect is real."""
    s = setup("MecanumZigzagRollers")
    r = run("MecanumZigzagRollers")
    _, with_k = evaluate(r, s)
    plain = type(s)(s.kind, s.geometry, s.geometry, s.n_rollers, s.start, s.wheel_positions)
    _, without_k = evaluate(r, plain)
    assert without_k.relative_position_error > 2 * with_k.relative_position_error


@pytest.mark.parametrize("n", [6, 12])
def test_strafe_shortfall_of_individual_rollers_is_one_minus_one_over_k(n: int) -> None:
    """Commanded with plain eq. (8), a pure strafe reaches only 1/k(n) of the commanded speed."""
    r = run("MecanumStrafeRollers", modifiers={"nRollers": n})
    t, vy = r.time, r[f"{PLATFORM}.vy"]
    window = t >= 1.0  # after the 0.5 s ramp and its transient: over many roller pitches
    mean = np.trapezoid(vy[window], t[window]) / (t[window][-1] - t[window][0])
    shortfall = 1 - mean / 0.5
    assert shortfall == pytest.approx(1 - 1 / finite_roller_factor(n), abs=0.005)


def test_rollers_without_inertia_give_the_trajectory_of_rollers_with_inertia() -> None:
    """The MasslessRollerWheel (rollers rolling without spin inertia, one axial tire deflection per
    wheel) against the IndividualRollerWheel (roller spins, a tire per roller) on the forklift's
    zigzag: the trajectories agree to well within the finite-roller model's own error against k(n)
    (0.7% of the path), so the rollers' inertia does not shape the platform's motion."""
    massless, inertia = run("MecanumZigzagRollers"), run("MecanumZigzagRollerInertia")
    t = inertia.time
    x = np.interp(t, massless.time, massless[f"{PLATFORM}.x"])
    y = np.interp(t, massless.time, massless[f"{PLATFORM}.y"])
    psi = np.interp(t, massless.time, massless[f"{PLATFORM}.psi"])
    path = np.sum(np.hypot(np.diff(inertia[f"{PLATFORM}.x"]), np.diff(inertia[f"{PLATFORM}.y"])))
    assert path > 1.5
    gap = np.hypot(x - inertia[f"{PLATFORM}.x"], y - inertia[f"{PLATFORM}.y"])
    assert np.max(gap) < 1e-3 * path, f"{1e3 * np.max(gap):.2f} mm over {path:.2f} m"
    assert np.degrees(np.max(np.abs(psi - inertia[f"{PLATFORM}.psi"]))) < 0.05
    # the wheel loads agree on average (their hand-over bumps are the same geometry)
    for i in range(1, 5):
        mean_massless = np.mean(np.interp(t, massless.time, massless[f"{PLATFORM}.Fz[{i}]"]))
        assert mean_massless == pytest.approx(np.mean(inertia[f"{PLATFORM}.Fz[{i}]"]), rel=1e-3)


# --- commands and odometry ---------------------------------------------------------------------------


@pytest.mark.parametrize("model", SINGLE_ROLLER + SPINS + ["MecanumZigzagRollers"])
def test_wheel_commands_are_eqs_8_9_of_the_commanded_body_velocity(model: str) -> None:
    r, s = run(model), setup(model)
    expected = s.geometry.inverse(r["vxRef"], r["vyRef"], r["OmegaRef"])
    np.testing.assert_allclose(wheel_signals(r, "wRef", s.n_wheels), expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("model, changed", [("MecanumZigzag", {"platform.L": 0.6, "platform.W": 0.45}),
                                            ("KiwiZigzag", {"platform.r": 0.25, "platform.R": 0.06})],
                         ids=["MecanumZigzag", "KiwiZigzag"])
def test_geometry_set_once_on_the_platform_reaches_its_kinematics_block(model: str, changed: dict) -> None:
    """The inverse takes the platform's geometry record whole: a geometry changed on the platform alone (run
    parameters, as a script sets them) gives the commands of eqs. (8)/(9) of the changed geometry."""
    r = run(model, changed)
    s = setup_of(routes.prepare(EX + model, simulations.ROUTE, routes.Options()).fmu, changed)
    expected = s.geometry.inverse(r["vxRef"], r["vyRef"], r["OmegaRef"])
    np.testing.assert_allclose(wheel_signals(r, "wRef", s.n_wheels), expected, rtol=1e-9, atol=1e-9)
    unchanged = setup(model).geometry.inverse(r["vxRef"], r["vyRef"], r["OmegaRef"])
    assert np.max(np.abs(expected - unchanged)) > 0.1  # the change matters (for eq. 8: L + W changed)


@pytest.mark.parametrize("model", ["MecanumZigzag", "KiwiZigzag"])
def test_commanded_body_velocity_is_the_papers_manoeuvre(model: str) -> None:
    r = run(model)
    vx, vy, om = turn_while_translate(r.time)
    for name, expected in (("vxRef", vx), ("vyRef", vy), ("OmegaRef", om)):
        np.testing.assert_allclose(r[name], expected, atol=1e-9)


@pytest.mark.parametrize("model", ["MecanumZigzag", "KiwiZigzag", "MecanumDiagonal", "KiwiSpin"])
def test_forward_kinematics_of_the_wheel_speeds_is_the_body_velocity(model: str) -> None:
    """Up to the wheels' slip: RMS within 1% of the largest speed once the start ramps are over."""
    r, s = run(model), setup(model)
    steady = r.time >= 1.0  # after the start ramps, whose accelerations the wheels slip for
    vx, vy, om = (v[steady] for v in s.geometry.forward(wheel_signals(r, "omega", s.n_wheels)))
    sim = {n: r[f"{PLATFORM}.{n}"][steady] for n in ("vx", "vy", "Omega")}
    arm = np.max(np.abs(s.wheel_positions))
    scale = max(np.max(np.hypot(sim["vx"], sim["vy"])), arm * np.max(np.abs(sim["Omega"])))
    for got, want, lever in ((vx, sim["vx"], 1.0), (vy, sim["vy"], 1.0), (om, sim["Omega"], arm)):
        error = np.abs(got - want) * lever
        assert np.sqrt(np.mean(error ** 2)) < 0.01 * scale
        assert np.max(error) < 0.05 * scale  # at the zigzag's corners the acceleration steps: slip builds up


def test_odometry_block_is_the_least_squares_inverse_of_eq8() -> None:
    r = run("MecanumIncompatible")
    g = setup("MecanumIncompatible").geometry
    measured = wheel_signals(r, "omega", 4)
    vx, vy, om = g.forward(measured)
    np.testing.assert_allclose(r["odometry.vx"], vx, atol=1e-9)
    np.testing.assert_allclose(r["odometry.vy"], vy, atol=1e-9)
    np.testing.assert_allclose(r["odometry.Omega"], om, atol=1e-9)
    np.testing.assert_allclose(r["odometry.residual"], g.residual(measured), atol=1e-9)


def test_pure_strafe_moves_sideways_with_the_sign_of_eq8() -> None:
    r = run("MecanumStrafe")
    w = wheel_signals(r, "wRef", 4)[:, -1]
    assert w[0] > 0 and w[2] > 0 and w[1] < 0 and w[3] < 0  # wheels 1, 3 forward; 2, 4 backward
    assert r.final(f"{PLATFORM}.y") > 2.0  # 0.5 m/s to the left for 4.75 s
    assert abs(r.final(f"{PLATFORM}.x")) < 0.01 * r.final(f"{PLATFORM}.y")


@pytest.mark.parametrize("model", SPINS)
def test_spin_in_place_stays_in_place(model: str) -> None:
    r = run(model)
    assert r.time[-1] == pytest.approx(10.0)
    drift = np.hypot(r[f"{PLATFORM}.x"], r[f"{PLATFORM}.y"])
    assert np.max(drift) < 0.01
    _, m = evaluate(r, setup(model))
    assert m.max_heading_error_deg < SRW_HEADING_DEG
    assert r.final(f"{PLATFORM}.psi") > 4.0  # it did spin


# --- statics -------------------------------------------------------------------------------------


def _centre_of_mass(p: dict[str, float], positions: np.ndarray) -> tuple[float, np.ndarray]:
    """Total mass and centre of mass (x, y) from the parameters: chassis, wheels at their centres, the load."""
    m_body, m_wheel, m_load = p[f"{PLATFORM}.mBody"], p[f"{PLATFORM}.mWheel"], p[f"{PLATFORM}.mLoad"]
    r_body = np.array([p[f"{PLATFORM}.rBody[{k}]"] for k in (1, 2)])
    r_load = np.array([p[f"{PLATFORM}.rLoad[{k}]"] for k in (1, 2)])
    total = m_body + len(positions) * m_wheel + m_load
    return total, (m_body * r_body + m_wheel * positions.sum(axis=0) + m_load * r_load) / total


def expected_wheel_loads(total: float, com: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Wheel loads of a rigid body at rest on supports of equal stiffness.

    Force and moment balance: sum F = m*g, sum F*x = m*g*xc, sum F*y = m*g*yc.
    Three supports determine the loads; four do not, and equal linear contact
    springs under a rigid chassis resolve it: the deflections, hence the
    loads, are linear in the support positions, F_i = a + b*x_i + c*y_i.
    """
    basis = np.column_stack([np.ones(len(positions)), positions])
    coefficients = np.linalg.solve(basis.T @ basis, np.array([1.0, com[0], com[1]]) * total * G)
    return basis @ coefficients


STATICS = {
    "mecanum-default-load": ("MecanumOffCentreLoad", {}),
    "mecanum-other-load": ("MecanumOffCentreLoad", {"platform.mLoad": 80.0, "platform.rLoad[1]": -0.3,
                                                    "platform.rLoad[2]": 0.1}),
    "kiwi-default-load": ("KiwiOffCentreLoad", {}),
    "kiwi-other-load": ("KiwiOffCentreLoad", {"platform.mLoad": 3.0, "platform.rLoad[1]": -0.05,
                                              "platform.rLoad[2]": -0.1}),
}


@pytest.mark.parametrize("case", list(STATICS))
def test_wheel_loads_at_rest(case: str) -> None:
    model, params = STATICS[case]
    r = run(model, params | {"command.vx0": 0.0}, stop_time=3.0)
    s = setup(model)
    p = parameters_of(routes.prepare(EX + model, simulations.ROUTE).fmu) | params
    total, com = _centre_of_mass(p, s.wheel_positions)
    loads = np.array([r.final(f"{PLATFORM}.Fz[{i}]") for i in range(1, s.n_wheels + 1)])
    assert loads.sum() == pytest.approx(total * G, rel=0.005)
    np.testing.assert_allclose(loads, expected_wheel_loads(total, com, s.wheel_positions), rtol=0.02)
    assert np.ptp(loads) > 0.05 * loads.mean()  # the load is off centre: the loads differ


# --- load transfer: the drives' reactions on the chassis ------------------------------------------

ACCELERATION = 0.5  # m/s2, the ramp of the command: 1 m/s in 2 s
TRANSFER = {  # example, commanded (vx, vy) at the end of the 2 s ramp
    "mecanum-longitudinal": ("MecanumStraight", (1.0, 0.0)),
    "mecanum-lateral": ("MecanumStrafe", (0.0, 1.0)),
    "kiwi-longitudinal": ("KiwiStraight", (1.0, 0.0)),
    "kiwi-lateral": ("KiwiStrafe", (0.0, 1.0)),
}


def drive_directions(kind: str, geometry) -> np.ndarray:
    """Direction in which each wheel rolls forward, platform axes (DESIGN.md): x for the Mecanum wheels,
    the rows of eq. (9) for the kiwi's omni-wheels."""
    if kind == "mecanum":
        return np.tile([1.0, 0.0], (4, 1))
    return geometry.R * geometry.matrix()[:, :2]


@pytest.mark.parametrize("case", list(TRANSFER))
def test_load_transfer_under_constant_acceleration_is_the_momentum_balance(case: str) -> None:
    """Angular momentum about the combined centre of mass, horizontal components, with the ground forces
    at the contacts (a height h below it) and the wheels' spins J*omega_i along their axles a_i:

        sum_i x_i*dFz_i = -h*m*ax - sum_i J*der(omega_i)*a_iy
        sum_i y_i*dFz_i = -h*m*ay + sum_i J*der(omega_i)*a_ix

    dFz the change of the wheel loads from rest.  Drives whose housing is fixed to the world (the
    reaction lost) are 40% short of this on the forklift's axles and 53% on the kiwi."""
    model, (vx, vy) = TRANSFER[case]
    command = {"command.vx0": vx, "command.vy0": vy, "command.rampTime": 2.0}
    accelerating = run(model, command, stop_time=1.6)
    at_rest = run(model, {"command.vx0": 0.0, "command.vy0": 0.0}, stop_time=1.6)
    s = setup(model)
    p = parameters_of(routes.prepare(EX + model, simulations.ROUTE).fmu)
    n = s.n_wheels
    window = (accelerating.time > 1.0) & (accelerating.time <= 1.5)  # the start's settling is over
    t = accelerating.time

    def mean_rate(signal: np.ndarray) -> np.ndarray:
        return np.mean(np.gradient(signal, t, axis=-1)[..., window], axis=-1)

    loads = wheel_signals(accelerating, "Fz", n)[:, window].mean(axis=1)
    rest_loads = wheel_signals(at_rest, "Fz", n)[:, at_rest.time > 1.0].mean(axis=1)
    change = loads - rest_loads
    total, _ = _centre_of_mass(p, s.wheel_positions)
    height = float(np.mean(accelerating[f"{PLATFORM}.chassis.r[3]"][window]))  # of the centre of mass
    ax, ay = mean_rate(accelerating[f"{PLATFORM}.vx"]), mean_rate(accelerating[f"{PLATFORM}.vy"])
    assert math.hypot(ax, ay) == pytest.approx(ACCELERATION, rel=0.01)  # the platform follows the ramp
    spin_up = p[f"{PLATFORM}.J"] * mean_rate(wheel_signals(accelerating, "omega", n))
    directions = drive_directions(s.kind, s.geometry)
    axles = np.column_stack([-directions[:, 1], directions[:, 0]])  # z x d: positive spin rolls along d
    pitch = -height * total * ax - np.sum(spin_up * axles[:, 1])
    roll = -height * total * ay + np.sum(spin_up * axles[:, 0])
    moment = np.array([s.wheel_positions[:, 0] @ change, s.wheel_positions[:, 1] @ change])
    expected = np.array([pitch, roll])
    along = int(np.argmax(np.abs(expected)))
    assert moment[along] == pytest.approx(expected[along], rel=0.02)
    assert abs(moment[1 - along]) < 0.02 * abs(expected[along])
    assert abs(change.sum()) < 0.005 * total * G  # the weight stays on the wheels


# --- the chassis port: a payload body, a push --------------------------------------------------


def test_payload_body_on_the_port_moves_and_loads_the_wheels_as_the_point_load() -> None:
    """The forklift's 100 kg load as a Payload body on the port (MecanumPayload) against the same mass given
    as the point-load parameters (MecanumZigzag): the same rigid body, up to the payload's stiff mount."""
    body, point = run("MecanumPayload"), run("MecanumZigzag")
    t = point.time
    settled = t > 0.5
    path = np.sum(np.hypot(np.diff(point[f"{PLATFORM}.x"]), np.diff(point[f"{PLATFORM}.y"])))
    gap = np.hypot(np.interp(t, body.time, body[f"{PLATFORM}.x"]) - point[f"{PLATFORM}.x"],
                   np.interp(t, body.time, body[f"{PLATFORM}.y"]) - point[f"{PLATFORM}.y"])
    assert np.max(gap) < 1e-5 * path
    assert np.max(np.abs(np.interp(t, body.time, body[f"{PLATFORM}.psi"]) - point[f"{PLATFORM}.psi"])) < 1e-5
    for i in range(1, 5):
        loads = point[f"{PLATFORM}.Fz[{i}]"]
        other = np.interp(t, body.time, body[f"{PLATFORM}.Fz[{i}]"])
        assert np.max(np.abs(other - loads)[settled]) < 1e-3 * np.mean(loads[settled])
        assert np.ptp(loads[settled]) > 50.0  # the loads do move in the zigzag: the comparison means something


def _push(params: dict):
    r = run("MecanumPush", params)
    p = parameters_of(routes.prepare(EX + "MecanumPush", simulations.ROUTE).fmu) | params
    total, _ = _centre_of_mass(p, setup("MecanumPush").wheel_positions)
    return r, p, total


def test_push_on_freely_turning_wheels_gives_the_closed_form_acceleration() -> None:
    """Motors without torque: the rollers pass the push only along their axes, the wheels roll freely, and
    the push F at the centre of mass accelerates the platform at F/(m + 4*J/R^2) (the wheels spin up at a/R)."""
    r, p, total = _push({"tauMax": 1e-6, "push": 100.0})
    R, J = p[f"{PLATFORM}.R"], p[f"{PLATFORM}.J"]
    t = r.time
    pushed = (t > 1.0) & (t < 3.9)
    acceleration = np.polyfit(t[pushed], r[f"{PLATFORM}.vx"][pushed], 1)[0]
    assert acceleration == pytest.approx(100.0 / (total + 4 * J / R ** 2), rel=0.01)
    assert np.max(np.abs(r[f"{PLATFORM}.psi"])) < 0.01  # pushed at the centre of mass: it does not turn


def test_push_within_the_grip_is_held_by_the_motors() -> None:
    """Speed-controlled motors told to stand: in the end the platform stands, and the drives pass the whole
    push to the ground (the sum of the drive torques is -F*R).  It has given way by at least the PI loop's
    position compliance F*R^2*Ti/(4*k) (the integral of the speed error is the wheels' angle; the tires'
    deflection adds to it)."""
    push = 1000.0
    r, p, _ = _push({"push": push})
    R, k, Ti = p[f"{PLATFORM}.R"], p[f"{PLATFORM}.drive[1].k"], p[f"{PLATFORM}.drive[1].Ti"]
    torques = sum(r.final(f"{PLATFORM}.drive[{i}].tau") for i in range(1, 5))
    assert torques == pytest.approx(-push * R, rel=0.01)
    assert abs(r.final(f"{PLATFORM}.vx")) < 1e-3
    x = r[f"{PLATFORM}.x"]
    assert abs(x[-1] - np.interp(r.time[-1] - 0.5, r.time, x)) < 1e-3  # it stands
    assert push * R ** 2 * Ti / (4 * k) < x[-1] < 0.1


def test_push_beyond_the_grip_slides_the_platform() -> None:
    """3000 N asks each roller for about F/(4*cos(45 deg)) = 1060 N along its axis, beyond what a wheel load
    of about 740 N gives: the motors hold the wheels, the tires slide, less than the push reaches the
    ground and the platform runs away."""
    push = 3000.0
    r, p, _ = _push({"push": push})
    torques = sum(r[f"{PLATFORM}.drive[{i}].tau"] for i in range(1, 5))
    assert np.max(np.abs(torques)) < 0.8 * push * p[f"{PLATFORM}.R"]
    assert np.max(np.abs(r[f"{PLATFORM}.drive[1].tau"])) < p["tauMax"]  # not the motors' limit: the grip's
    assert r.final(f"{PLATFORM}.x") > 1.0


# --- any layout: the wheel Jacobian ---------------------------------------------------------------

FORKLIFT_LAYOUT = (np.array([[-0.5, 0.4], [0.5, 0.4], [0.5, -0.4], [-0.5, -0.4]]), np.zeros(4),
                   np.array([1, -1, 1, -1]) * math.pi / 4, 0.1)
KIWI_ANGLES = np.radians([30.0, 150.0, 270.0])
KIWI_LAYOUT = (0.3 * np.column_stack([np.cos(KIWI_ANGLES), np.sin(KIWI_ANGLES)]), KIWI_ANGLES - math.pi / 2,
               np.zeros(3), 0.05)


@pytest.mark.parametrize("layout, special", [(FORKLIFT_LAYOUT, MecanumGeometry(0.5, 0.4, 0.1)),
                                             (KIWI_LAYOUT, KiwiGeometry(0.3, 0.05))], ids=["eq8", "eq9"])
def test_wheel_jacobian_of_the_papers_layouts_is_eq8_and_eq9(layout, special) -> None:
    """The general Jacobian (contact-point velocities) against the paper's matrices as printed."""
    np.testing.assert_allclose(LayoutGeometry(*layout).matrix(), special.matrix(), rtol=0, atol=1e-12)


def test_layout_blocks_equal_eqs_8_and_9_to_rounding(variants: Path) -> None:
    """LayoutInverse/LayoutForward given the forklift's and the kiwi's tables against MecanumInverse/Forward
    and KiwiInverse (eqs. 8 and 9 written out) on the same body velocity."""
    r = simulations.simulate(EX + "LayoutKinematicsCheck", library_file=variants)
    for i in range(1, 5):
        np.testing.assert_allclose(r[f"layoutMecanum.w[{i}]"], r[f"mecanum.w[{i}]"], rtol=1e-12, atol=1e-12)
    for i in range(1, 4):
        np.testing.assert_allclose(r[f"layoutKiwi.w[{i}]"], r[f"kiwi.w[{i}]"], rtol=1e-12, atol=1e-12)
    for name in ("vx", "vy", "Omega"):
        np.testing.assert_allclose(r[f"layoutOdometry.{name}"], r[f"odometry.{name}"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(r["layoutOdometry.residual"], np.abs(r["odometry.residual"]), atol=1e-12)
    assert np.max(np.abs(r["odometry.residual"])) > 0.1  # the check's wheel speeds are incompatible


def test_x_drive_follows_the_numpy_jacobian_and_its_residual_stays_near_zero() -> None:
    r, s = run("XDriveZigzag"), setup("XDriveZigzag")
    assert s.kind == "layout" and s.n_wheels == 4
    expected = s.geometry.inverse(r["vxRef"], r["vyRef"], r["OmegaRef"])
    np.testing.assert_allclose(wheel_signals(r, "wRef", 4), expected, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(r["odometry.residual"], s.geometry.residual(wheel_signals(r, "omega", 4)), atol=1e-9)
    # four wheels rolling, their motors following: little left unexplained (a rim speed, m/s)
    assert np.max(r["odometry.residual"][r.time > 0.5]) < 1e-3


def test_x_drive_residual_rises_when_one_wheel_loses_its_grip() -> None:
    """Motors too weak for the zigzag (tauMax = 0.03 N.m) lag behind the command: the platform is 7% of the
    path off, yet the four wheels roll together and the residual stays near zero.  Cut wheel 1's grip to a
    thousandth: it alone follows its command, and the residual (a rim speed) rises."""
    weak = {"tauMax": 0.03}
    slippery = {f"{PLATFORM}.wheel[1].tire.data.{table}.{name}": scale * value
                for table, scale in (("xNom", 1.0), ("x2Nom", 2.0))
                for name, value in (("dF0", 500.0), ("FM", 3.0), ("FS", 2.8))}
    lagging, slipping = run("XDriveZigzag", weak), run("XDriveZigzag", weak | slippery)
    _, m = evaluate(lagging, setup("XDriveZigzag"))
    assert m.relative_position_error > 0.03  # the motors do lag
    settled = lagging.time > 0.5
    assert np.max(lagging["odometry.residual"][settled]) < 1e-3
    assert np.mean(slipping["odometry.residual"][slipping.time > 0.5]) > 0.01


def test_layout_of_rank_below_three_is_refused(variants: Path) -> None:
    with pytest.raises(SimulationError) as info:
        simulations.simulate(EX + "XDriveRankTwo", library_file=variants)
    assert "the layout's wheel Jacobian has rank < 3" in str(info.value)


# --- slip, lock, lift-off -------------------------------------------------------------------------


def test_incompatible_command_slips_and_simulates() -> None:
    r = run("MecanumIncompatible")
    assert r.time[-1] == pytest.approx(5.0)
    assert r.final("commanded.residual") == pytest.approx(-0.25, abs=1e-9)  # R*(5 - 5 - 5 - 5)/4
    s = setup("MecanumIncompatible")
    slip = wheel_signals(r, "omega", 4) - s.geometry.inverse(r[f"{PLATFORM}.vx"], r[f"{PLATFORM}.vy"],
                                                             r[f"{PLATFORM}.Omega"])
    assert np.min(np.max(np.abs(slip[:, r.time > 1.0]), axis=1)) > 0.5  # every wheel slips (rad/s)
    for name in r.names:
        assert np.all(np.isfinite(r[name])), name


def test_locked_wheel_simulates() -> None:
    r = run("MecanumIncompatible", {"commandedSpeeds.w0[1]": 5.0, "commandedSpeeds.w0[2]": 5.0,
                                    "commandedSpeeds.w0[3]": 5.0, "commandedSpeeds.w0[4]": 0.0})
    assert r.time[-1] == pytest.approx(5.0)
    assert np.max(np.abs(r[f"{PLATFORM}.omega[4]"])) < 1e-12
    assert r.final(f"{PLATFORM}.x") > 0.5  # the others still push it forward


def test_one_wheel_lifts_off_and_the_platform_rests_on_three() -> None:
    """A heavy load far towards the front left (still inside the wheels' rectangle) unloads wheel 4 completely."""
    params = {"platform.mLoad": 150.0, "platform.rLoad[1]": 1.05, "platform.rLoad[2]": 0.6}
    r = run("MecanumOffCentreLoad", params)
    assert r.time[-1] == pytest.approx(5.0)
    assert not r.warnings  # the centre of mass is inside the support polygon
    assert np.max(r[f"{PLATFORM}.Fz[4]"][r.time > 1.0]) == 0.0
    at_rest = run("MecanumOffCentreLoad", params | {"command.vx0": 0.0}, stop_time=3.0)
    loads = np.array([at_rest.final(f"{PLATFORM}.Fz[{i}]") for i in range(1, 5)])
    s = setup("MecanumOffCentreLoad")
    total, com = _centre_of_mass(parameters_of(routes.prepare(EX + "MecanumOffCentreLoad", simulations.ROUTE).fmu)
                                 | params, s.wheel_positions)
    assert loads[3] == 0.0
    np.testing.assert_allclose(loads[:3], expected_wheel_loads(total, com, s.wheel_positions[:3]), rtol=0.02)


# --- swapping the wheels --------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["Mecanum", "Kiwi"])
def test_swapping_the_wheel_type_changes_the_wheels(kind: str) -> None:
    """The roller examples redeclare the platform's wheel: their wheels have the rollers' spin states
    and no single-roller tire, the single-roller examples the other way round."""
    rollers = run(f"{kind}ZigzagRollers", stop_time=0.05)
    single = run(f"{kind}Zigzag", stop_time=0.05)
    n_wheels = 4 if kind == "Mecanum" else 3
    for i in range(1, n_wheels + 1):
        assert all(f"{PLATFORM}.wheel[{i}].w[{j}]" in rollers for j in range(1, 7))  # the rollers' spins
        assert f"{PLATFORM}.wheel[{i}].w[1]" not in single
        assert f"{PLATFORM}.wheel[{i}].tire.fz" in single


# --- bad input: an assert naming the parameter and its range -------------------------------------

BAD = {
    "L": ("MecanumStraight", {"platform.L": -0.5}, "L = -0.5 m is invalid: the half wheelbase must be > 0"),
    "W": ("MecanumStraight", {"platform.W": 0.0}, "W = 0 m is invalid: the half track must be > 0"),
    "R": ("MecanumStraight", {"platform.R": -0.1}, "R = -0.1 m is invalid: the wheel radius must be > 0"),
    "r": ("KiwiStraight", {"platform.r": 0.0},
          "r = 0 m is invalid: the distance of the wheels from the centre must be > 0"),
    "rollerAngle": ("MecanumStraight", {"platform.rollerAngle": 0.0},
                    "rollerAngle = 0 rad is invalid: a Mecanum platform needs 0 < rollerAngle < pi/2"),
    "mBody": ("MecanumStraight", {"platform.mBody": 0.0}, "mBody = 0 kg is invalid: the chassis mass must be > 0"),
    "mWheel": ("KiwiStraight", {"platform.mWheel": -1.0}, "mWheel = -1 kg is invalid: the wheel mass must be >= 0"),
    "mLoad": ("MecanumStraight", {"platform.mLoad": -5.0}, "mLoad = -5 kg is invalid: the load mass must be >= 0"),
    "J": ("KiwiStraight", {"platform.J": 0.0}, "J = 0 kg.m2 is invalid: the wheel inertia must be > 0"),
    "IBody-not-positive-definite": ("MecanumStraight", {"platform.IBody[1,1]": -1.0},
                                    "IBody is invalid: the inertia tensor must be positive definite"),
    "IBody-not-symmetric": ("KiwiStraight", {"platform.IBody[1,2]": 0.1},
                            "IBody is invalid: the inertia tensor must be symmetric"),
    "rPort": ("MecanumStraight", {"platform.rPort[1]": 0.7},
              "rPort = {0.7, 0, 0} m is invalid: the port must be on the chassis, within 0.64"),
    "kiwi-mount-table": ("KiwiStraight", {"platform.wheelAngles[1]": 0.6},
                         "wheelAngles[1] = 0.6 rad does not match the layout of eq. (9)"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_parameter_stops_the_simulation_with_its_name_and_range(case: str) -> None:
    model, params, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        simulations.simulate(EX + model, params=params, stop_time=0.01)
    assert "assertion failed at t = 0" in str(info.value)
    assert message in str(info.value)


def test_load_outside_the_support_polygon_warns_and_goes_on() -> None:
    r = simulations.simulate(EX + "KiwiStraight", params={"platform.mLoad": 20.0, "platform.rLoad[1]": -0.6},
                             stop_time=0.05)
    assert r.time[-1] == pytest.approx(0.05)
    assert len(r.warnings) == 1
    assert "outside the support polygon of the wheels: the platform may tip" in r.warnings[0]
    assert "warning at t = 0" in r.warnings[0]


@pytest.fixture(scope="module")
def variants(tmp_path_factory) -> Path:
    """A copy of the library with platform variants that no run-time parameter can express."""
    root = tmp_path_factory.mktemp("platform-variants") / "OmniWheels"
    shutil.copytree(library.LIBRARY_ROOT, root)
    examples = root / "Examples"
    sources = {
        "MecanumBadTable": (
            "extends OmniWheels.Examples.MecanumStraight(platform(wheelPositions="
            "{{-0.5, 0.4}, {0.6, 0.4}, {0.5, -0.4}, {-0.5, -0.4}}));"),
        "KiwiFourWheels": "extends OmniWheels.Examples.KiwiStraight(platform(nWheels=4));",
        # every wheel rolling along x: nothing can move the platform sideways
        "XDriveRankTwo": "extends OmniWheels.Examples.XDriveZigzag(platform(wheelYaws=zeros(4)));",
        "LayoutKinematicsCheck": (
            "OmniWheels.Platforms.Sources.WheelSpeeds speeds(w0={5, -5, 5, 5}, rampTime=0);\n"
            "  OmniWheels.Platforms.Sources.BodyVelocity command(vx0=0.4, vy0=-0.3, Omega0=0.7, rampTime=0);\n"
            "  OmniWheels.Platforms.Kinematics.MecanumInverse mecanum;\n"
            "  OmniWheels.Platforms.Kinematics.LayoutInverse layoutMecanum(nWheels=4, R=0.1,\n"
            "    wheelPositions={{-0.5, 0.4}, {0.5, 0.4}, {0.5, -0.4}, {-0.5, -0.4}}, wheelYaws=zeros(4),\n"
            "    rollerAngles={1, -1, 1, -1}*0.78539816339744830962);\n"
            "  OmniWheels.Platforms.Kinematics.KiwiInverse kiwi;\n"
            "  OmniWheels.Platforms.Kinematics.LayoutInverse layoutKiwi(nWheels=3, R=0.05,\n"
            "    wheelPositions={{0.3*cos((4*i - 3)*0.52359877559829887), 0.3*sin((4*i - 3)*0.52359877559829887)}\n"
            "      for i in 1:3},\n"
            "    wheelYaws={(4*i - 3)*0.52359877559829887 - 1.5707963267948966 for i in 1:3}, rollerAngles=zeros(3));\n"
            "  OmniWheels.Platforms.Kinematics.MecanumForward odometry;\n"
            "  OmniWheels.Platforms.Kinematics.LayoutForward layoutOdometry(nWheels=4, R=0.1,\n"
            "    wheelPositions={{-0.5, 0.4}, {0.5, 0.4}, {0.5, -0.4}, {-0.5, -0.4}}, wheelYaws=zeros(4),\n"
            "    rollerAngles={1, -1, 1, -1}*0.78539816339744830962);\n"
            "equation\n"
            "  connect(command.vx, mecanum.vx); connect(command.vy, mecanum.vy);\n"
            "  connect(command.Omega, mecanum.Omega);\n"
            "  connect(command.vx, layoutMecanum.vx); connect(command.vy, layoutMecanum.vy);\n"
            "  connect(command.Omega, layoutMecanum.Omega);\n"
            "  connect(command.vx, kiwi.vx); connect(command.vy, kiwi.vy); connect(command.Omega, kiwi.Omega);\n"
            "  connect(command.vx, layoutKiwi.vx); connect(command.vy, layoutKiwi.vy);\n"
            "  connect(command.Omega, layoutKiwi.Omega);\n"
            "  connect(speeds.w, odometry.w); connect(speeds.w, layoutOdometry.w);"),
    }
    for name, body in sources.items():
        (examples / f"{name}.mo").write_text(
            f'within OmniWheels.Examples;\nmodel {name} "A variant of a platform example for a bad-input test"\n'
            f"  {body}\n  annotation (experiment(StopTime=0.01));\nend {name};\n", encoding="utf-8")
        with (examples / "package.order").open("a", encoding="utf-8") as order:
            order.write(name + "\n")
    return root / "package.mo"


def test_mecanum_mount_table_that_breaks_eq8_stops_the_simulation(variants: Path) -> None:
    with pytest.raises(SimulationError) as info:
        simulations.simulate(EX + "MecanumBadTable", library_file=variants)
    assert "wheelPositions[2, :] = {0.6, 0.4} m" in str(info.value)
    assert "do not match the Mecanum layout of eq. (8): wheel 2 must be at {0.5, 0.4} m" in str(info.value)


def test_kiwi_wheel_count_other_than_three_is_refused(variants: Path) -> None:
    with pytest.raises(CompileError) as info:
        simulations.simulate(EX + "KiwiFourWheels", library_file=variants)
    assert "nWheels" in str(info.value)
