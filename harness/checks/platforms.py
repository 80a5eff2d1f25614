"""The platform examples against their kinematic references.

A platform example (``OmniWheels.Examples.*`` with a component ``platform``)
names its commanded body velocity ``vxRef``, ``vyRef``, ``OmegaRef`` and its
platform's signals ``platform.x``, ``.y``, ``.psi``, ``.vx``, ``.vy``,
``.Omega``, ``.omega[i]``, ``.wRef[i]``, ``.Fz[i]``.  :func:`setup_of` reads
which platform it is from its FMU (geometry and start pose from the
parameters, wheel type and roller count from the states); :func:`reference_of` integrates the body velocity
that the kinematic equations give for the commanded wheel speeds, with the
finite-roller factor k(n) for an individual-roller Mecanum platform
(``shared/DESIGN.md``); :func:`evaluate` compares a result with it.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from harness.checks.kinematics import (
    KiwiGeometry,
    LayoutGeometry,
    MecanumGeometry,
    PlatformGeometry,
    Pose,
    TrackingMetrics,
    finite_roller_factor,
    integrate_pose,
    tracking_metrics,
)
from harness.result import Result

__all__ = ["PlatformSetup", "evaluate", "is_platform_example", "parameters_of", "reference_of", "roller_count",
           "setup_of", "wheel_signals"]

PLATFORM = "platform"


@dataclass(frozen=True)
class PlatformSetup:
    """Which platform an example drives, and the kinematics its reference uses."""

    kind: str  # "mecanum", "kiwi" or "layout" (LayoutPlatform's X-drive)
    geometry: PlatformGeometry  # eq. (8) or (9) as printed, with the example's geometry
    reference: PlatformGeometry  # the kinematics the platform follows (k(n) for individual-roller Mecanum wheels)
    n_rollers: int | None  # None for single-roller wheels
    start: tuple[float, float, float]  # x, y, psi of the platform centre at the start
    wheel_positions: np.ndarray  # (n_wheels, 2), platform axes

    @property
    def n_wheels(self) -> int:
        return self.geometry.n_wheels

    @property
    def wheel_model(self) -> str:
        return "single-roller" if self.n_rollers is None else f"individual-roller, {self.n_rollers} rollers"


def parameters_of(fmu: Path) -> dict[str, float]:
    """Values of the FMU's parameters (what the model was built with), from its model description.

    The FMUs built here write every start value to the last digit (pi/4 as
    0.7853981633974483), as an oracle needs; calculated parameters are not listed.
    """
    md = read_model_description(str(fmu))
    out: dict[str, float] = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and v.start is not None:
            try:
                out[v.name] = float(v.start)
            except ValueError:
                continue
    return out


def is_platform_example(parameters: Mapping[str, float]) -> bool:
    return f"{PLATFORM}.R" in parameters and (f"{PLATFORM}.L" in parameters or f"{PLATFORM}.r" in parameters)


_ROLLER_SPIN = re.compile(rf"^{PLATFORM}\.wheel\[1\]\.w\[(\d+)\]$")


def roller_count(fmu: Path) -> int | None:
    """Rollers per wheel of an individual-roller platform (its roller spins ``wheel[1].w[j]``), else None.

    The count is structural (an array size), so the FMU has it as the size of
    that array, not as a parameter.
    """
    found = [int(m.group(1)) for v in read_model_description(str(fmu)).modelVariables
             if (m := _ROLLER_SPIN.match(v.name))]
    return max(found) if found else None


def setup_of(fmu: Path, parameters: Mapping[str, float] | None = None) -> PlatformSetup:
    """The setup of a platform example from its FMU: geometry from the parameters, the roller count from the states.

    ``parameters`` override the FMU's own values (as a run with changed parameters has them).
    """
    p = parameters_of(fmu) | dict(parameters or {})
    R = p[f"{PLATFORM}.R"]
    n = roller_count(fmu)
    start = (p.get(f"{PLATFORM}.position0[1]", 0.0), p.get(f"{PLATFORM}.position0[2]", 0.0),
             p.get(f"{PLATFORM}.psi0", 0.0))
    if f"{PLATFORM}.L" in p:
        L, W = p[f"{PLATFORM}.L"], p[f"{PLATFORM}.W"]
        delta = p.get(f"{PLATFORM}.rollerAngle", math.pi / 4)
        plain = MecanumGeometry(L, W, R, delta)
        reference = MecanumGeometry(L, W, R, delta, finite_roller_factor(n)) if n is not None else plain
        positions = np.array([[-L, W], [L, W], [L, -W], [-L, -W]])
        return PlatformSetup("mecanum", plain, reference, n, start, positions)
    r = p[f"{PLATFORM}.r"]
    if f"{PLATFORM}.rollerAngles[4]" in p:
        if f"{PLATFORM}.wheelPositions[1,1]" in p:
            # a LayoutPlatform given its tables as numbers (they are then parameters of the FMU)
            count = sum(1 for name in p if name.startswith(f"{PLATFORM}.rollerAngles["))
            positions = np.array([[p[f"{PLATFORM}.wheelPositions[{i},{k}]"] for k in (1, 2)]
                                  for i in range(1, count + 1)])
            yaws = np.array([p[f"{PLATFORM}.wheelYaws[{i}]"] for i in range(1, count + 1)])
        else:
            # LayoutPlatform's X-drive: four wheels at 45, 135, 225, 315 deg, rolling counter-clockwise.
            count = 4
            angles = np.radians([45.0, 135.0, 225.0, 315.0])
            positions = r * np.column_stack([np.cos(angles), np.sin(angles)])
            yaws = np.array([p.get(f"{PLATFORM}.wheelYaws[{i}]", a + math.pi / 2) for i, a in enumerate(angles, 1)])
        deltas = np.array([p[f"{PLATFORM}.rollerAngles[{i}]"] for i in range(1, count + 1)])
        layout = LayoutGeometry(positions, yaws, deltas, R)
        return PlatformSetup("layout", layout, layout, n, start, positions)
    kiwi = KiwiGeometry(r, R)
    angles = np.radians([30.0, 150.0, 270.0])
    positions = r * np.column_stack([np.cos(angles), np.sin(angles)])
    # Omni-wheels keep their roller axes along the wheel: no finite-roller factor.
    return PlatformSetup("kiwi", kiwi, kiwi, n, start, positions)


def wheel_signals(result: Result, name: str, n_wheels: int) -> np.ndarray:
    """``platform.<name>[1..n]`` of a result as an array of shape (n_wheels, len(time))."""
    return np.vstack([result[f"{PLATFORM}.{name}[{i}]"] for i in range(1, n_wheels + 1)])


def reference_of(result: Result, setup: PlatformSetup) -> Pose:
    """The pose that the kinematics of ``setup.reference`` give for the commanded wheel speeds."""
    vx, vy, omega = setup.reference.forward(wheel_signals(result, "wRef", setup.n_wheels))
    x0, y0, psi0 = setup.start
    return integrate_pose(result.time, vx, vy, omega, x0=x0, y0=y0, psi0=psi0)


def evaluate(result: Result, setup: PlatformSetup) -> tuple[Pose, TrackingMetrics]:
    """Reference pose and tracking metrics of a platform example's result."""
    reference = reference_of(result, setup)
    body = (result[f"{PLATFORM}.vx"], result[f"{PLATFORM}.vy"], result[f"{PLATFORM}.Omega"])
    metrics = tracking_metrics(reference, result.time, result[f"{PLATFORM}.x"], result[f"{PLATFORM}.y"],
                               result[f"{PLATFORM}.psi"], wheel_signals(result, "omega", setup.n_wheels), body,
                               setup.reference)
    return reference, metrics
