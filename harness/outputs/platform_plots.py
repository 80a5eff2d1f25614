"""Figures of a platform example in the style of the paper's Figures 12 and 13.

:func:`plot_trajectory` (Figure 12): the trajectory of the platform centre
over the kinematic reference, with snapshots of the chassis outline, its
wheels and the velocity of the centre.  :func:`plot_wheel_speeds`
(Figure 13): the wheel speed commands against time, with the simulated wheel
speeds where they differ from the commands (motor drives).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from harness.checks.kinematics import Pose  # noqa: E402
from harness.checks.platforms import PLATFORM, PlatformSetup, wheel_signals  # noqa: E402
from harness.outputs.plots import save_figure  # noqa: E402
from harness.result import Result  # noqa: E402

__all__ = ["plot_trajectory", "plot_wheel_speeds"]

# Snapshots of the chassis drawn along the trajectory.
SNAPSHOTS = 6
# The outline is the polygon of the wheel centres, enlarged by this factor.
OUTLINE_SCALE = 1.25
# Seconds of motion an arrow of the centre's velocity stands for.
ARROW_SECONDS = 0.6


def _rotate(points: np.ndarray, psi: float) -> np.ndarray:
    c, s = np.cos(psi), np.sin(psi)
    return points @ np.array([[c, s], [-s, c]])


def _wheel_outline(setup: PlatformSetup, i: int) -> np.ndarray:
    """A wheel seen from above, in platform axes: a rectangle along its rolling direction."""
    radius, half_width = setup.geometry.R, 0.35 * setup.geometry.R
    if setup.kind == "mecanum":
        yaw = 0.0
    else:
        angle = np.arctan2(setup.wheel_positions[i, 1], setup.wheel_positions[i, 0])
        yaw = angle - np.pi / 2
    box = np.array([[radius, half_width], [-radius, half_width], [-radius, -half_width], [radius, -half_width]])
    return setup.wheel_positions[i] + _rotate(box, yaw)



def plot_trajectory(result: Result, setup: PlatformSetup, reference: Pose, path: Path, title: str = "") -> Path:
    """Figure 12: trajectory, reference, chassis snapshots with wheels, velocity arrows."""
    t = result.time
    x, y, psi = (np.asarray(result[f"{PLATFORM}.{n}"]) for n in ("x", "y", "psi"))
    vx, vy = np.asarray(result[f"{PLATFORM}.vx"]), np.asarray(result[f"{PLATFORM}.vy"])
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot(reference.x, reference.y, "k--", lw=1, label="kinematic reference")
    ax.plot(x, y, color="tab:blue", lw=1.6, label="platform centre (simulated)")
    hull = setup.wheel_positions * OUTLINE_SCALE
    for k, ts in enumerate(np.linspace(t[0], t[-1], SNAPSHOTS)):
        j = int(np.searchsorted(t, ts))
        j = min(j, len(t) - 1)
        centre, heading = np.array([x[j], y[j]]), psi[j]
        ax.add_patch(Polygon(centre + _rotate(hull, heading), closed=True, fill=False, ec="tab:orange",
                             lw=1.2, label="chassis" if k == 0 else None))
        for i in range(setup.n_wheels):
            ax.add_patch(Polygon(centre + _rotate(_wheel_outline(setup, i), heading), closed=True, fc="0.3",
                                 ec="0.1", lw=0.5, label="wheels" if k == 0 and i == 0 else None))
        world = _rotate(np.array([[vx[j], vy[j]]]), heading)[0] * ARROW_SECONDS
        ax.annotate("", xy=centre + world, xytext=centre,
                    arrowprops={"arrowstyle": "->", "color": "tab:green", "lw": 1.8})
        ax.text(*(centre + 0.05), f"{t[j]:.1f} s", fontsize=7, color="0.3")
    ax.plot([], [], color="tab:green", lw=1.8, label=f"velocity of the centre (x {ARROW_SECONDS} s)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (world)")
    ax.set_ylabel("y [m] (world)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title or f"{result.model}: trajectory ({setup.kind}, {setup.wheel_model} wheels)", fontsize=9)
    return save_figure(fig, path, dpi=110)


def plot_wheel_speeds(result: Result, setup: PlatformSetup, path: Path, title: str = "") -> Path:
    """Figure 13: the wheel speed commands against time (and the simulated speeds where they differ)."""
    t = result.time
    commands = wheel_signals(result, "wRef", setup.n_wheels)
    speeds = wheel_signals(result, "omega", setup.n_wheels)
    fig, ax = plt.subplots(figsize=(8, 4))
    for i in range(setup.n_wheels):
        line, = ax.plot(t, commands[i], lw=1.4, label=f"wheel {i + 1}: command")
        if np.max(np.abs(speeds[i] - commands[i])) > 1e-6 * max(1.0, float(np.max(np.abs(commands[i])))):
            ax.plot(t, speeds[i], ls=":", color=line.get_color(), lw=1.2, label=f"wheel {i + 1}: simulated")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("wheel angular velocity [rad/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, ncol=2)
    ax.set_title(title or f"{result.model}: wheel speed commands", fontsize=9)
    return save_figure(fig, path, dpi=110)
