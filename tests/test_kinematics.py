"""The kinematic oracle (harness.checks.kinematics) against the paper and against derivations of its own.

Eqs. (8) and (9) are checked as printed, and against a derivation from the
wheel layout of DESIGN.md (rolling without slip along each roller axis); the
finite-roller factor against its defining average; the pose integration
against a closed-form circle.  No model is run here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from harness.checks.kinematics import (
    KiwiGeometry,
    LayoutGeometry,
    MecanumGeometry,
    finite_roller_factor,
    integrate_pose,
    triangle_wave,
    turn_while_translate,
)

L, W, R = 0.5, 0.4, 0.1
RNG = np.random.default_rng(20261215)


def no_slip_wheel_speeds(positions, roller_angles, drive_yaws, R, vx, vy, omega) -> np.ndarray:
    """Wheel speeds from rolling without slip: the contact point moves along the roller axis as the rim does.

    Wheel i at (x_i, y_i), rolling forward along yaw_i, roller axis at yaw_i + delta_i:
    v_c . e_fw = R*w*cos(delta), with v_c = (vx - omega*y_i, vy + omega*x_i).
    """
    out = []
    for (x, y), delta, yaw in zip(positions, roller_angles, drive_yaws, strict=False):
        vc = np.array([vx - omega * y, vy + omega * x])
        e_fw = np.array([math.cos(yaw + delta), math.sin(yaw + delta)])
        out.append(vc @ e_fw / (R * math.cos(delta)))
    return np.array(out)


def test_eq8_as_printed() -> None:
    printed = np.array([[1, 1, -(L + W)], [1, -1, -(L + W)], [1, 1, L + W], [1, -1, L + W]]) / R
    np.testing.assert_allclose(MecanumGeometry(L, W, R).matrix(), printed, rtol=1e-15, atol=1e-14)


def test_eq9_as_printed() -> None:
    r, Rk = 0.3, 0.05
    printed = np.array([[0.5, -math.sqrt(3) / 2, -r], [0.5, math.sqrt(3) / 2, -r], [-1, 0, -r]]) / Rk
    np.testing.assert_allclose(KiwiGeometry(r, Rk).matrix(), printed, rtol=1e-15)


@pytest.mark.parametrize("delta", [math.pi / 4, 0.5, 1.0])
def test_eq8_follows_from_the_layout_of_design_md(delta: float) -> None:
    """Wheel 1 at (-L, W) with +delta, 2 at (L, W) -delta, 3 at (L, -W) +delta, 4 at (-L, -W) -delta."""
    positions = [(-L, W), (L, W), (L, -W), (-L, -W)]
    geometry = MecanumGeometry(L, W, R, delta)
    for vx, vy, om in RNG.normal(size=(5, 3)):
        derived = no_slip_wheel_speeds(positions, [delta, -delta, delta, -delta], [0, 0, 0, 0], R, vx, vy, om)
        np.testing.assert_allclose(geometry.inverse(vx, vy, om)[:, 0], derived, rtol=1e-12)


def test_eq9_follows_from_the_kiwi_layout() -> None:
    """Omni-wheels (delta 0) at 30, 150, 270 deg, each rolling forward clockwise (yaw = angle - 90 deg)."""
    r = 0.3
    angles = np.radians([30, 150, 270])
    positions = [(r * math.cos(a), r * math.sin(a)) for a in angles]
    geometry = KiwiGeometry(r, 0.05)
    for vx, vy, om in RNG.normal(size=(5, 3)):
        derived = no_slip_wheel_speeds(positions, [0, 0, 0], angles - math.pi / 2, 0.05, vx, vy, om)
        np.testing.assert_allclose(geometry.inverse(vx, vy, om)[:, 0], derived, rtol=1e-12)


@pytest.mark.parametrize("geometry", [MecanumGeometry(L, W, R), MecanumGeometry(L, W, R, k=1.049),
                                      KiwiGeometry(0.3, 0.05)], ids=["mecanum", "mecanum-k", "kiwi"])
def test_forward_inverts_inverse(geometry) -> None:
    body = RNG.normal(size=(3, 7))
    back = geometry.forward(geometry.inverse(*body))
    np.testing.assert_allclose(np.vstack(back), body, rtol=1e-12, atol=1e-12)


def test_mecanum_compatibility_residual() -> None:
    g = MecanumGeometry(L, W, R)
    assert np.max(np.abs(g.residual(g.inverse(*RNG.normal(size=(3, 9)))))) < 1e-14
    # the one direction no rigid-body motion reaches: R*(1 + 1 + 1 + 1)/4
    assert g.residual(np.array([1.0, -1.0, -1.0, 1.0])) == pytest.approx(R)


@pytest.mark.parametrize("n, expected", [(6, 1.049), (8, 1.027), (12, 1.012)])
def test_finite_roller_factor_values_of_design_md(n: int, expected: float) -> None:
    assert finite_roller_factor(n) == pytest.approx(expected, abs=5e-4)


@pytest.mark.parametrize("n", [3, 6, 8, 12, 16])
def test_finite_roller_factor_is_the_pitch_average_of_one_over_cos(n: int) -> None:
    mean, _ = quad(lambda b: 1 / math.cos(b), -math.pi / n, math.pi / n)
    assert finite_roller_factor(n) == pytest.approx(mean * n / (2 * math.pi), rel=1e-12)


def test_finite_roller_factor_tends_to_one() -> None:
    assert finite_roller_factor(1000) == pytest.approx(1.0, abs=1e-5)
    with pytest.raises(ValueError):
        finite_roller_factor(2)


def test_integrate_pose_on_a_circle() -> None:
    """Constant body velocity (v, 0) and yaw rate w: a circle of radius v/w about (0, v/w)."""
    v, w = 0.5, 0.3
    t = np.linspace(0, 10, 1001)
    pose = integrate_pose(t, np.full_like(t, v), np.zeros_like(t), np.full_like(t, w))
    rho = v / w
    np.testing.assert_allclose(pose.x, rho * np.sin(w * t), atol=1e-9)
    np.testing.assert_allclose(pose.y, rho * (1 - np.cos(w * t)), atol=1e-9)
    np.testing.assert_allclose(pose.psi, w * t, atol=1e-12)
    assert pose.path_length == pytest.approx(v * 10, rel=1e-5)


def test_triangle_wave() -> None:
    t = np.array([0.0, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0])
    np.testing.assert_allclose(triangle_wave(t, 4.0), [0, 0.5, 1, 0, -1, 0, 1], atol=1e-15)


def test_turn_while_translate_is_the_world_velocity_of_design_md() -> None:
    t = np.linspace(0, 10, 101)
    vx, vy, om = turn_while_translate(t)
    psi = 0.3 * t
    world_x, world_y = np.cos(psi) * vx - np.sin(psi) * vy, np.sin(psi) * vx + np.cos(psi) * vy
    np.testing.assert_allclose(world_x, 0.5, atol=1e-14)
    np.testing.assert_allclose(world_y, 0.3 * triangle_wave(t, 4.0), atol=1e-14)
    np.testing.assert_allclose(om, 0.3)


def _forklift_layout() -> LayoutGeometry:
    return LayoutGeometry(np.array([[-0.5, 0.4], [0.5, 0.4], [0.5, -0.4], [-0.5, -0.4]]), np.zeros(4),
                          np.array([1, -1, 1, -1]) * math.pi / 4, 0.1)


def test_layout_residual_is_the_magnitude_of_the_mecanum_compatibility_residual() -> None:
    w = np.array([[5.0, 1.0], [-5.0, 2.0], [5.0, 3.0], [5.0, -4.0]])
    np.testing.assert_allclose(_forklift_layout().residual(w), np.abs(MecanumGeometry().residual(w)), atol=1e-12)


def test_layout_with_every_wheel_rolling_along_x_has_rank_two() -> None:
    parallel = LayoutGeometry(np.array([[-0.5, 0.4], [0.5, 0.4], [0.5, -0.4], [-0.5, -0.4]]), np.zeros(4),
                              np.zeros(4), 0.1)
    assert parallel.rank() == 2
    assert _forklift_layout().rank() == 3
