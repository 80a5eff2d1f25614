"""Kinematic references of the platforms: eqs. (8) and (9), the finite-roller factor, poses, metrics.

Everything here is written from the paper and ``shared/DESIGN.md``, not from
the Modelica library, so that it can judge the library's platforms:

* :class:`MecanumGeometry` and :class:`KiwiGeometry` give the inverse
  kinematics (body velocity -> wheel speeds, eqs. 8 and 9) and the forward
  kinematics (wheel speeds -> body velocity; least squares for the Mecanum
  platform, with the residual of its compatibility condition);
* :class:`LayoutGeometry` is the same for any layout of single-roller wheels:
  the wheel Jacobian from the velocity of each contact point (3D cross
  products), its least-squares inverse and the residual of the fit;
* :func:`finite_roller_factor` is k(n) of an individual-roller Mecanum wheel;
* :func:`integrate_pose` integrates a body velocity (platform axes) to the
  pose of the platform centre (world axes), independently of any solver the
  model was run with;
* :func:`tracking_metrics` compares a simulated platform with such a
  reference: position error relative to the path length, heading error, and
  the RMS of the wheel speeds against the kinematic equations of the motion
  the platform really made (the slip of the wheels).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from scipy.integrate import cumulative_simpson

__all__ = [
    "KiwiGeometry",
    "LayoutGeometry",
    "MecanumGeometry",
    "PlatformGeometry",
    "Pose",
    "TrackingMetrics",
    "finite_roller_factor",
    "integrate_pose",
    "tracking_metrics",
    "triangle_wave",
    "turn_while_translate",
]

SQRT3_2 = math.sqrt(3.0) / 2.0


def finite_roller_factor(n_rollers: int) -> float:
    """k(n) = (n/pi)*ln(tan(pi/4 + pi/(2n))): the mean of 1/cos(beta) over a roller pitch."""
    if n_rollers < 3:
        raise ValueError(f"a wheel needs at least 3 rollers, got {n_rollers}")
    return n_rollers / math.pi * math.log(math.tan(math.pi / 4 + math.pi / (2 * n_rollers)))


class PlatformGeometry(Protocol):
    """What a reference needs of a platform: its kinematics both ways."""

    n_wheels: int

    def inverse(self, vx: np.ndarray, vy: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """Wheel speeds, shape (n_wheels, len(t)), of a body velocity."""
        ...

    def forward(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Body velocity (vx, vy, Omega) of wheel speeds of shape (n_wheels, len(t))."""
        ...


class _LeastSquaresKinematics:
    """Inverse kinematics by a wheel Jacobian ``matrix()``, forward kinematics by its least-squares inverse."""

    def matrix(self) -> np.ndarray:
        raise NotImplementedError

    def inverse(self, vx, vy, omega) -> np.ndarray:
        return self.matrix() @ np.vstack(np.broadcast_arrays(vx, vy, omega)).astype(float)

    def forward(self, w) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # Least squares, written from the normal equations rather than from the
        # orthogonality the Mecanum block uses, so that the two are independent.
        body, *_ = np.linalg.lstsq(self.matrix(), np.asarray(w, dtype=float), rcond=None)
        return body[0], body[1], body[2]


@dataclass(frozen=True)
class MecanumGeometry(_LeastSquaresKinematics):
    """The four-wheel Mecanum platform of eq. (8), wheels numbered as in DESIGN.md.

    Wheel 1 at (-L, +W) with +delta, 2 at (+L, +W) with -delta, 3 at (+L, -W)
    with +delta, 4 at (-L, -W) with -delta.  ``k`` is the finite-roller factor
    (1 for the single-roller wheel and for eq. 8 as printed): it replaces
    tan(delta) by k*tan(delta).
    """

    L: float = 0.5
    W: float = 0.4
    R: float = 0.1
    roller_angle: float = math.pi / 4
    k: float = 1.0
    n_wheels: int = 4

    @property
    def q(self) -> float:
        """The lateral coefficient k*tan(delta) (1 in eq. 8 as printed)."""
        return self.k * math.tan(self.roller_angle)

    def matrix(self) -> np.ndarray:
        """The 4x3 matrix A of eq. (8): w = A @ (vx, vy, Omega)."""
        q, yaw = self.q, self.W + self.q * self.L
        return np.array([[1, q, -yaw], [1, -q, -yaw], [1, q, yaw], [1, -q, yaw]], dtype=float) / self.R

    def residual(self, w) -> np.ndarray:
        """R*(w1 - w2 - w3 + w4)/4: zero for wheel speeds that a rigid-body motion fits."""
        w = np.asarray(w, dtype=float)
        return self.R * (w[0] - w[1] - w[2] + w[3]) / 4


@dataclass(frozen=True)
class KiwiGeometry:
    """The three-wheel kiwi platform of eq. (9): omni-wheels at 30, 150, 270 deg, radius r."""

    r: float = 0.3
    R: float = 0.05
    n_wheels: int = 3

    def matrix(self) -> np.ndarray:
        """The 3x3 matrix of eq. (9)."""
        return np.array([[0.5, -SQRT3_2, -self.r], [0.5, SQRT3_2, -self.r], [-1.0, 0.0, -self.r]]) / self.R

    def inverse(self, vx, vy, omega) -> np.ndarray:
        return self.matrix() @ np.vstack(np.broadcast_arrays(vx, vy, omega)).astype(float)

    def forward(self, w) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        body = np.linalg.solve(self.matrix(), np.asarray(w, dtype=float))
        return body[0], body[1], body[2]


@dataclass(frozen=True)
class LayoutGeometry(_LeastSquaresKinematics):
    """Any layout of single-roller wheels: wheel i at ``positions[i]`` (platform axes), rolling forward along
    yaw ``yaws[i]``, its roller axis turned by ``roller_angles[i]`` from that direction.

    The contact point of a wheel spinning at w about its axle a = z x d lies R below its centre and moves at
    v + Omega z x p + w a x (-R z) = v(p) - R*w*d; the roller passes force only along its axis u, so rolling
    without slip means (v(p) - R*w*d).u = 0: w = v(p).u / (R*d.u).
    """

    positions: np.ndarray  # (n, 2)
    yaws: np.ndarray  # (n,)
    roller_angles: np.ndarray  # (n,)
    R: float

    @property
    def n_wheels(self) -> int:
        return len(self.yaws)

    def matrix(self) -> np.ndarray:
        """The wheel Jacobian A (n x 3): w = A @ (vx, vy, Omega)."""
        z = np.array([0.0, 0.0, 1.0])
        rows = []
        for (x, y), yaw, delta in zip(np.asarray(self.positions, float), self.yaws, self.roller_angles, strict=False):
            d = np.array([math.cos(yaw), math.sin(yaw), 0.0])
            u = np.array([math.cos(yaw + delta), math.sin(yaw + delta), 0.0])
            p = np.array([x, y, 0.0])
            # v(p) = v + Omega*(z x p): the coefficients of vx, vy, Omega in v(p).u
            rows.append([u[0], u[1], np.cross(z, p) @ u])
            rows[-1] = [c / (self.R * (d @ u)) for c in rows[-1]]
        return np.array(rows)

    def rank(self) -> int:
        return int(np.linalg.matrix_rank(self.matrix()))

    def residual(self, w) -> np.ndarray:
        """R times the RMS over the wheels of the wheel speeds that the least-squares fit leaves."""
        w = np.asarray(w, dtype=float)
        left = w - self.matrix() @ np.vstack(self.forward(w))
        return self.R * np.sqrt(np.mean(left ** 2, axis=0))


def triangle_wave(t: np.ndarray | float, period: float) -> np.ndarray:
    """Unit triangle wave: 0 at t = 0, 1 at period/4, 0 at period/2, -1 at 3*period/4."""
    phase = np.mod(np.asarray(t, dtype=float) / period + 0.25, 1.0)
    return 1.0 - 4.0 * np.abs(phase - 0.5)


def turn_while_translate(t: np.ndarray, *, velocity: float = 0.5, amplitude: float = 0.3, period: float = 4.0,
                         yaw_rate: float = 0.3, psi0: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Body velocity (platform axes) of the paper's manoeuvre: world velocity (v, a*tri(t)), yaw rate Omega."""
    t = np.asarray(t, dtype=float)
    psi = psi0 + yaw_rate * t
    vwx, vwy = np.full_like(t, velocity), amplitude * triangle_wave(t, period)
    return np.cos(psi) * vwx + np.sin(psi) * vwy, -np.sin(psi) * vwx + np.cos(psi) * vwy, np.full_like(t, yaw_rate)


@dataclass(frozen=True)
class Pose:
    """Pose of the platform centre in world axes over time."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray

    @property
    def path_length(self) -> float:
        return float(np.sum(np.hypot(np.diff(self.x), np.diff(self.y))))


def _strictly_increasing(t: np.ndarray, *signals: np.ndarray) -> tuple[np.ndarray, ...]:
    """Drop repeated time points (a result samples every event twice)."""
    t = np.asarray(t, dtype=float)
    keep = np.concatenate([[True], np.diff(t) > 0])
    return (t[keep],) + tuple(np.asarray(s, dtype=float)[keep] for s in signals)


def integrate_pose(t: np.ndarray, vx: np.ndarray, vy: np.ndarray, omega: np.ndarray, *,
                   x0: float = 0.0, y0: float = 0.0, psi0: float = 0.0) -> Pose:
    """Integrate a body velocity (platform axes) to the pose of the platform centre.

    ``der(psi) = Omega``, ``der(x, y) = Rz(psi)*(vx, vy)``, by Simpson's rule on
    the given samples: exact for the heading of a piecewise linear yaw rate,
    and fourth order for the position of smooth velocities.
    """
    t, vx, vy, omega = _strictly_increasing(t, vx, vy, omega)
    psi = psi0 + cumulative_simpson(omega, x=t, initial=0.0)
    x = x0 + cumulative_simpson(np.cos(psi) * vx - np.sin(psi) * vy, x=t, initial=0.0)
    y = y0 + cumulative_simpson(np.sin(psi) * vx + np.cos(psi) * vy, x=t, initial=0.0)
    return Pose(t, x, y, psi)


@dataclass(frozen=True)
class TrackingMetrics:
    """How a simulated platform follows its kinematic reference."""

    path_length: float  # m, of the reference
    max_position_error: float  # m
    final_position_error: float  # m
    max_heading_error: float  # rad
    rms_wheel_speed_error: float  # rad/s, simulated wheel speeds against eqs. (8)/(9) of the simulated motion

    @property
    def relative_position_error(self) -> float:
        """Maximum position error as a share of the path length."""
        return self.max_position_error / self.path_length if self.path_length > 0 else math.inf

    @property
    def max_heading_error_deg(self) -> float:
        return math.degrees(self.max_heading_error)


def tracking_metrics(reference: Pose, t: np.ndarray, x: np.ndarray, y: np.ndarray, psi: np.ndarray,
                     wheel_speeds: np.ndarray, body_velocity: tuple[np.ndarray, np.ndarray, np.ndarray],
                     geometry: PlatformGeometry) -> TrackingMetrics:
    """Compare a simulated pose (on its own time grid) and wheel speeds with a reference.

    ``wheel_speeds`` has shape (n_wheels, len(t)); ``body_velocity`` is the
    simulated (vx, vy, Omega) of the platform centre in platform axes, on the
    same grid. The wheel-speed error is the RMS over time and wheels of the
    simulated wheel speeds against eqs. (8)/(9) of the simulated body velocity:
    how fast the wheels slip.
    """
    tt, xs, ys, psis = _strictly_increasing(t, x, y, psi)
    error = np.hypot(xs - np.interp(tt, reference.t, reference.x), ys - np.interp(tt, reference.t, reference.y))
    heading = np.abs(psis - np.interp(tt, reference.t, reference.psi))
    vx, vy, omega = (np.asarray(v, dtype=float) for v in body_velocity)
    slip = np.asarray(wheel_speeds, dtype=float) - geometry.inverse(vx, vy, omega)
    return TrackingMetrics(reference.path_length, float(np.max(error)), float(error[-1]),
                           float(np.max(heading)), float(np.sqrt(np.mean(slip ** 2))))
