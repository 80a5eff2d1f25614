"""MuJoCo models of the same platforms, with roller bodies, for the bench's side-by-side (``make bench``).

:func:`mjcf` writes the MJCF of a platform from the parameters of one of our
platform examples (:func:`harness.checks.platforms.parameters_of` of its FMU): the
same wheel positions and yaws, wheel radius, spoke length, roller angle and
count, chassis mass, inertia and centre of mass, point load and wheel masses
(80 % hub, 20 % rollers, as the reference forklift's 4 kg + 1 kg).  Each wheel
is a body on a hinge driven by a velocity servo; each roller an ellipsoid body
on a hinge about its own axis, which lies in the rim's tangent plane at the
roller angle, as in eq. (3)-(4).  :func:`run` drives it with the wheel speeds
that eqs. (8)/(9) give for the paper's turn-while-translate command (as our
examples do) through velocity servos, with MuJoCo's own contact (soft,
elliptic friction cones), one thread, ``mujoco.rollout`` (the open-loop
controls of every step precomputed), and returns the pose on the output grid
and the wall time of the rollout alone.  The hubs carry the geared drives'
reflected rotor inertia as joint armature (ARMATURE_SHARE), as a MuJoCo user
modelling a geared wheel drive would.

:func:`choose_timestep` picks MuJoCo's step as its users would: the largest
of STEP_CANDIDATES (2 ms or more) at which the run is stable and within
STEP_PATH_TOLERANCE of path of its own run at a quarter of that step.

MuJoCo (PyPI ``mujoco``) is a bench-only dependency (``pip install .[bench]``,
``requirements-bench.txt``); nothing else of the harness imports this module.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from harness.checks.kinematics import turn_while_translate
from harness.checks.platforms import PLATFORM, PlatformSetup

HUB_SHARE = 0.8  # of a wheel's mass; the rollers share the rest
FRICTION = 0.9  # sliding friction of the rollers on the ground (our tables: FM/Fz about 0.9 to 1)
# Velocity servo gain, N.m.s/rad per kg of platform mass (kv = SERVO_GAIN*m/nWheels*R). Our
# IdealSpeedDrive imposes the speed exactly; a servo can only approach it.  The earlier 200 (kv
# about 125 N.m.s/rad, i.e. 12500 N.s/m at the rim, behind MuJoCo's soft contact) made the
# rollers slide sideways whenever the wheel speeds changed: on the zigzag 32 % off eq. (8) at
# 2 ms and still 8 % at 0.25 ms.  With 20 the wheels track within 0.15 rad/s (2-3 %) and the result converges
# with the step: 7.9 / 6.6 / 6.0 % off eq. (8) at 2 / 1 / 0.5 ms (finite rollers predict 4.7 %).
SERVO_GAIN = 20.0
# The geared drive's rotor inertia reflected to the wheel (J_rotor*ratio^2), as a share of
# (m/nWheels)*R^2, the platform's translational inertia per wheel seen at the rim: 0.05 is, on the
# 300 kg forklift (R = 0.1 m), a 400 W servomotor with its gearbox input (4e-5 kg.m^2) behind a
# 30:1 gearbox, 0.036 kg.m^2, three times the hub's own inertia.  Our IdealSpeedDrive imposes the
# speed, i.e. stands for a drive whose inertia does not matter; MuJoCo's servo needs the inertia
# to stay stable and accurate at millisecond steps.
ARMATURE_SHARE = 0.05
# MuJoCo's step before choose_timestep (and where it is not called).
TIMESTEP = 2e-3
# choose_timestep: from the largest down; those below 2 ms only where none of 2 ms or more passes.
STEP_CANDIDATES = (10e-3, 5e-3, 4e-3, 2.5e-3, 2e-3, 1e-3, 0.5e-3)  # each one's quarter divides 10 ms
STEP_PATH_TOLERANCE = 0.01  # of the path length: a step's run against its run at a quarter of it
STABLE_HEIGHT = 0.5  # of R: a run whose chassis leaves its start height by more is unstable


@dataclass
class MujocoRun:
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    wheel_speeds: np.ndarray  # (n_wheels, len(t))
    body_velocity: tuple[np.ndarray, np.ndarray, np.ndarray]  # platform axes
    seconds: float  # wall time of the rollout alone
    steps: int
    timestep: float = TIMESTEP
    stable: bool = True  # finite throughout, the chassis within STABLE_HEIGHT*R of its start height


@dataclass
class StepChoice:
    """What :func:`choose_timestep` found: the step, its run, and each step tried with its path deviation."""

    timestep: float
    run: MujocoRun
    tried: list[tuple[float, float | None]]  # (step, deviation from its quarter-step run / path; None: unstable)

    @property
    def below_floor(self) -> bool:
        """No step of 2 ms or more passed: the choice fell to a smaller one."""
        return self.timestep < 2e-3


def _p(p: Mapping[str, float], name: str, default: float | None = None) -> float:
    key = f"{PLATFORM}.{name}"
    if key in p:
        return float(p[key])
    if default is None:
        raise KeyError(f"the platform example has no parameter {key}")
    return default


def _vec(p: Mapping[str, float], name: str, n: int, default: float = 0.0) -> np.ndarray:
    return np.array([_p(p, f"{name}[{i}]", default) for i in range(1, n + 1)])


def _fmt(v) -> str:
    return " ".join(f"{float(x):.10g}" for x in np.ravel(v))


def reflected_inertia(parameters: Mapping[str, float], n_wheels: int) -> float:
    """The armature of each hub joint: the geared drive's rotor inertia seen at the wheel (ARMATURE_SHARE)."""
    m_total = _p(parameters, "mBody") + _p(parameters, "mLoad", 0.0) + n_wheels * _p(parameters, "mWheel")
    return ARMATURE_SHARE * m_total / n_wheels * _p(parameters, "R") ** 2


def mjcf(parameters: Mapping[str, float], setup: PlatformSetup, n_rollers: int, timestep: float = TIMESTEP) -> str:
    """The MJCF text of the platform of ``setup`` with ``n_rollers`` ellipsoid rollers per wheel."""
    import mujoco

    p = parameters
    R = _p(p, "R")
    R0 = _p(p, "wheel[1].R0", 0.75 * R)
    b = R - R0
    nw = setup.n_wheels
    # The wheels' yaws: the kiwi platform binds them to its wheelAngles (wheelYaws = wheelAngles - 90 deg:
    # each wheel rolls along the tangent of its circle), which makes them calculated parameters of the FMU
    # that parameters_of does not list; reading them as 0 had all three kiwi wheels roll along x.
    if f"{PLATFORM}.wheelYaws[1]" in p:
        yaws = _vec(p, "wheelYaws", nw)
    elif f"{PLATFORM}.wheelAngles[1]" in p:
        yaws = _vec(p, "wheelAngles", nw) - math.pi / 2
    else:
        yaws = np.zeros(nw)
    # The Mecanum platform binds rollerAngles to rollerAngle*mirror (eq. 7); the kiwi's are 0.
    if f"{PLATFORM}.rollerAngles[1]" in p:
        deltas = _vec(p, "rollerAngles", nw)
    elif f"{PLATFORM}.mirror[1]" in p:
        deltas = _p(p, "rollerAngle") * _vec(p, "mirror", nw)
    else:
        deltas = np.zeros(nw)
    m_body, m_load, m_wheel = _p(p, "mBody"), _p(p, "mLoad", 0.0), _p(p, "mWheel")
    r_body, r_load = _vec(p, "rBody", 3), _vec(p, "rLoad", 3)
    inertia = np.array([[_p(p, f"IBody[{i},{j}]", 0.0) for j in (1, 2, 3)] for i in (1, 2, 3)])
    if not inertia.any():
        inertia = np.array([[_p(p, f"IBody[{i}, {j}]", 0.0) for j in (1, 2, 3)] for i in (1, 2, 3)])
    # Chassis and point load as one body: mass, centre of mass and inertia about it.
    m = m_body + m_load
    cm = (m_body * r_body + m_load * r_load) / m
    inertia_cm = inertia.copy()
    for mass, r in ((m_body, r_body - cm), (m_load, r_load - cm)):
        inertia_cm += mass * (np.dot(r, r) * np.eye(3) - np.outer(r, r))
    full = [inertia_cm[0, 0], inertia_cm[1, 1], inertia_cm[2, 2], inertia_cm[0, 1], inertia_cm[0, 2], inertia_cm[1, 2]]
    m_total = m + nw * m_wheel
    kv = SERVO_GAIN * m_total / nw * R
    armature = reflected_inertia(p, nw)
    hub, roller_mass = HUB_SHARE * m_wheel, (1 - HUB_SHARE) * m_wheel / n_rollers
    wheels = []
    for i in range(nw):
        x, y = setup.wheel_positions[i]
        half_yaw = yaws[i] / 2
        rollers = []
        for j in range(1, n_rollers + 1):
            alpha = 2 * math.pi * j / n_rollers
            u = np.array([math.sin(alpha), 0.0, math.cos(alpha)])
            tangent = np.array([-math.cos(alpha), 0.0, math.sin(alpha)])
            axis = math.cos(deltas[i]) * tangent + math.sin(deltas[i]) * np.array([0.0, 1.0, 0.0])
            frame = np.column_stack([axis, np.cross(u, axis), u])  # x: roller axis, z: spoke
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, frame.flatten())
            # Half length: the roller covers its sector of the rim, |beta| <= pi/n, seen in the wheel plane.
            half = R * math.sin(math.pi / n_rollers) / max(math.cos(deltas[i]), 1e-3) * 1.05
            j_axis = 0.4 * roller_mass * b * b
            rollers.append(
                f'<body pos="{_fmt(R0 * u)}" quat="{_fmt(quat)}"><joint type="hinge" axis="1 0 0" damping="1e-5"/>'
                f'<inertial pos="0 0 0" mass="{roller_mass:.6g}" diaginertia="{j_axis:.6g} {j_axis:.6g} {j_axis:.6g}"/>'
                f'<geom type="ellipsoid" size="{half:.6g} {b:.6g} {b:.6g}" contype="1" conaffinity="0"/></body>')
        j_hub = 0.5 * hub * R0 * R0
        wheels.append(
            f'<body name="wheel{i + 1}" pos="{x:.6g} {y:.6g} 0" '
            f'quat="{math.cos(half_yaw):.10g} 0 0 {math.sin(half_yaw):.10g}">'
            f'<joint name="hub{i + 1}" type="hinge" axis="0 1 0" armature="{armature:.6g}"/>'
            f'<inertial pos="0 0 0" mass="{hub:.6g}" diaginertia="{j_hub:.6g} {2 * j_hub:.6g} {j_hub:.6g}"/>'
            + "".join(rollers) + "</body>")
    actuators = "".join(f'<velocity joint="hub{i + 1}" kv="{kv:.6g}"/>' for i in range(nw))
    return (f'<mujoco model="omniwheels_{setup.kind}">'
            f'<option timestep="{timestep:.10g}" integrator="implicitfast" cone="elliptic"/>'
            f'<default><geom friction="{FRICTION} 0.005 0.0001" condim="3"/></default>'
            '<worldbody><geom name="ground" type="plane" size="100 100 0.1" contype="0" conaffinity="1"/>'
            f'<body name="chassis" pos="0 0 {R + 0.002:.6g}"><freejoint/>'
            f'<inertial pos="{_fmt(cm)}" mass="{m:.6g}" fullinertia="{_fmt(full)}"/>'
            + "".join(wheels) + f"</body></worldbody><actuator>{actuators}</actuator></mujoco>")


def run(parameters: Mapping[str, float], setup: PlatformSetup, n_rollers: int, stop_time: float,
        interval: float, timestep: float = TIMESTEP) -> MujocoRun:
    """Drive the MuJoCo platform with eqs. (8)/(9) of the turn-while-translate command; pose every ``interval``.

    One ``mujoco.rollout`` of the whole manoeuvre, one thread, the servo's set-point of each step the
    wheel speeds at its start time.
    """
    import mujoco
    from mujoco import rollout

    model = mujoco.MjModel.from_xml_string(mjcf(parameters, setup, n_rollers, timestep))
    data = mujoco.MjData(model)
    nw = setup.n_wheels
    hub_v = [model.joint(f"hub{i + 1}").dofadr[0] for i in range(nw)]
    vx0, vy0, om0 = (float(v[0]) for v in turn_while_translate(np.zeros(1)))
    data.qvel[0:3] = [vx0, vy0, 0.0]  # free joint: world linear velocity, then angular (body axes)
    data.qvel[5] = om0
    w0 = setup.geometry.inverse(vx0, vy0, om0)[:, 0]
    for k in range(nw):
        data.qvel[hub_v[k]] = w0[k]
    per_output = max(1, int(round(interval / timestep)))
    n_out = int(round(stop_time / (per_output * timestep)))
    n_steps = n_out * per_output
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    initial = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, initial, spec)
    t_steps = np.arange(n_steps) * timestep
    control = setup.geometry.inverse(*turn_while_translate(t_steps)).T[None]  # (1, nstep, nu)
    t0 = time.perf_counter()
    states, _ = rollout.rollout(model, data, initial, control)
    seconds = time.perf_counter() - t0
    full = np.vstack([initial[None], states[0, per_output - 1::per_output]])  # the output grid
    qpos, qvel = full[:, 1:1 + model.nq], full[:, 1 + model.nq:1 + model.nq + model.nv]
    qw, qx, qy, qz = qpos[:, 3], qpos[:, 4], qpos[:, 5], qpos[:, 6]
    psi = np.unwrap(np.arctan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))
    c, s = np.cos(psi), np.sin(psi)
    vwx, vwy = qvel[:, 0], qvel[:, 1]
    R = _p(parameters, "R")
    stable = bool(np.isfinite(states).all()) and bool(
        np.all(np.abs(states[0, :, 3] - initial[3]) < STABLE_HEIGHT * R))  # state: time, then qpos (z third)
    t = np.arange(n_out + 1) * per_output * timestep
    return MujocoRun(t, qpos[:, 0] - qpos[0, 0], qpos[:, 1] - qpos[0, 1], psi - psi[0], qvel[:, hub_v].T,
                     (c * vwx + s * vwy, -s * vwx + c * vwy, qvel[:, 5]), seconds, n_steps, timestep, stable)


def path_deviation(run_a: MujocoRun, run_b: MujocoRun) -> float:
    """Largest distance between two runs' positions (``run_a`` interpolated onto ``run_b``'s output times),
    over ``run_b``'s path length; both must cover the same time span."""
    if abs(run_a.t[-1] - run_b.t[-1]) > 1e-9 + 1e-6 * abs(run_b.t[-1]):
        raise ValueError(f"the two runs end at {run_a.t[-1]:g} s and {run_b.t[-1]:g} s")
    x, y = np.interp(run_b.t, run_a.t, run_a.x), np.interp(run_b.t, run_a.t, run_a.y)
    path = float(np.sum(np.hypot(np.diff(run_b.x), np.diff(run_b.y))))
    return float(np.max(np.hypot(x - run_b.x, y - run_b.y))) / max(path, 1e-12)


def largest_accurate_step(run_at: Callable[[float], MujocoRun], candidates: Sequence[float] = STEP_CANDIDATES,
                          tolerance: float = STEP_PATH_TOLERANCE) -> StepChoice:
    """The largest of ``candidates`` whose run is stable and within ``tolerance`` of path of its run at a
    quarter of the step (the candidates are tried from the largest down); ValueError if none is."""
    tried: list[tuple[float, float | None]] = []
    for step in sorted(candidates, reverse=True):
        coarse = run_at(step)
        fine = run_at(step / 4) if coarse.stable else None
        if fine is None or not fine.stable:
            tried.append((step, None))
            continue
        deviation = path_deviation(coarse, fine)
        tried.append((step, deviation))
        if deviation <= tolerance:
            return StepChoice(step, coarse, tried)
    raise ValueError("no step is stable and within {:.3g} of path of its quarter-step run: {}".format(
        tolerance, ", ".join(f"{h * 1e3:g} ms: " + ("unstable" if d is None else f"{100 * d:.2f} %")
                             for h, d in tried)))


def choose_timestep(parameters: Mapping[str, float], setup: PlatformSetup, n_rollers: int, stop_time: float,
                    interval: float) -> StepChoice:
    """MuJoCo's step for this platform and manoeuvre, as its users would choose it (see the module docstring)."""
    return largest_accurate_step(lambda h: run(parameters, setup, n_rollers, stop_time, interval, h))
