"""The platform examples against their kinematic references.

A platform example (``OmniWheels.Examples.*`` with a component ``platform``)
names its commanded body velocity ``vxRef``, ``vyRef``, ``OmegaRef`` and its
platform's signals ``platform.x``, ``.y``, ``.psi``, ``.vx``, ``.vy``,
``.Omega``, ``.omega[i]``, ``.wRef[i]``, ``.Fz[i]``.  :func:`setup_of` reads
which platform it is from the parameters of its FMU (geometry, wheel type,
roller count, start pose); :func:`reference_of` integrates the body velocity
that the kinematic equations give for the commanded wheel speeds, with the
finite-roller factor k(n) for an individual-roller Mecanum platform
(``shared/DESIGN.md``); :func:`evaluate` compares a result with it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from harness.kinematics import (KiwiGeometry, MecanumGeometry, PlatformGeometry, Pose, TrackingMetrics,
                                finite_roller_factor, integrate_pose, tracking_metrics)
from harness.result import Result

__all__ = ["PlatformSetup", "evaluate", "is_platform_example", "parameters_of", "reference_of", "setup_of",
           "wheel_signals"]

PLATFORM = "platform"


@dataclass(frozen=True)
class PlatformSetup:
    """Which platform an example drives, and the kinematics its reference uses."""

    kind: str  # "mecanum" or "kiwi"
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
    """Start values of the FMU's parameters (what the model was built with)."""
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


def setup_of(parameters: Mapping[str, float]) -> PlatformSetup:
    """The setup of a platform example from its parameter values (see :func:`parameters_of`)."""
    p = parameters
    R = p[f"{PLATFORM}.R"]
    individual = f"{PLATFORM}.wheel[1].R0" in p or f"{PLATFORM}.wheel[1].profileRadius" in p
    n = int(round(p[f"{PLATFORM}.nRollers"])) if individual else None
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
