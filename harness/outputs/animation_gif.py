"""An animated GIF of a :class:`harness.outputs.animate.Scene`, for Markdown pages (the demo report, the README).

A Markdown viewer plays a GIF but no script, so this draws a lighter version
of the HTML page's frames with matplotlib and writes them with Pillow: the
platform from above (reference and simulated path, chassis, wheels coloured by
their load, the velocity arrow) or the rig's wheel from the side (rollers on
their spokes, the one in contact red, the ground force).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib import animation
from matplotlib.collections import LineCollection
from matplotlib.patches import Circle, FancyArrow, Polygon
from scipy.spatial import ConvexHull

from harness.outputs.animate import NotAnimatableError, Scene, kind_of, scene_of, write_page
from harness.outputs.plots import plt
from harness.result import Result

__all__ = ["write_animations", "write_gif"]

WHEEL_WIDTH = 0.6  # of the wheel radius, as the page draws it
LOAD_MAP = "viridis"
ROLLER_SPAN = 0.85  # of a roller's sector that its drawing covers, as on the page: neighbours do not overlap


def _rotation(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def _frames(scene: Scene, count: int) -> np.ndarray:
    return np.unique(np.linspace(0, len(scene.time) - 1, min(count, len(scene.time))).round().astype(int))


def _wheel_corners(g: dict, i: int) -> np.ndarray:
    R, half = g["R"], WHEEL_WIDTH * g["R"] / 2
    box = np.array([[-R, -half], [R, -half], [R, half], [-R, half]])
    return np.asarray(g["positions"][i]) + box @ _rotation(g["yaws"][i]).T


def _platform(scene: Scene, fig, frames: np.ndarray):
    g, s = scene.geometry, scene.series
    n = len(g["positions"])
    corners = np.vstack([_wheel_corners(g, i) for i in range(n)])
    outline = corners[ConvexHull(corners).vertices]
    ax = fig.add_axes((0.09, 0.13, 0.72, 0.8))
    bars = fig.add_axes((0.86, 0.13, 0.11, 0.8))
    ax.plot(s["refx"], s["refy"], "--", color="0.5", lw=1, label="kinematic reference")
    ax.plot(s["x"], s["y"], color="tab:blue", lw=0.8, alpha=0.3)
    travelled, = ax.plot([], [], color="tab:blue", lw=1.6, label="simulated")
    chassis = ax.add_patch(Polygon(outline, closed=True, fc="0.85", ec="0.1", lw=1))
    cmap = plt.get_cmap(LOAD_MAP)
    wheels = [ax.add_patch(Polygon(_wheel_corners(g, i), closed=True, ec="0.1", lw=0.6)) for i in range(n)]
    heading = ax.annotate("", xy=(0, 0), xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": "0.1", "lw": 1.2})
    velocity = ax.annotate("", xy=(0, 0), xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": "tab:green",
                                                                     "lw": 1.8})
    clock = ax.text(1.0, 1.02, "", transform=ax.transAxes, fontsize=9, ha="right")
    v = g["view"]
    ax.set_xlim(v[0], v[1])
    ax.set_ylim(v[2], v[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=2, fontsize=7, frameon=False)
    top = g["loadMax"] * 1.1
    rects = bars.bar(np.arange(1, n + 1), np.zeros(n), color=cmap(0.5))
    bars.set_ylim(0, top)
    bars.set_xticks(np.arange(1, n + 1))
    bars.set_xlabel("wheel", fontsize=8)
    bars.set_title("Fz [N]", fontsize=8)
    bars.tick_params(labelsize=7)
    nose = float(outline[:, 0].max())

    def draw(f: int):
        x, y, psi = s["x"][f], s["y"][f], s["psi"][f]
        rot, centre = _rotation(psi), np.array([x, y])
        travelled.set_data(s["x"][:f + 1], s["y"][:f + 1])
        chassis.set_xy(centre + outline @ rot.T)
        for i, patch in enumerate(wheels):
            load = s[f"Fz{i + 1}"][f]
            patch.set_xy(centre + _wheel_corners(g, i) @ rot.T)
            patch.set_facecolor(cmap(load / top))
            rects[i].set_height(load)
            rects[i].set_color(cmap(load / top))
        heading.xy, heading.xyann = tuple(centre + rot @ (nose, 0.0)), (x, y)
        world = rot @ (s["vx"][f], s["vy"][f])
        velocity.xy, velocity.xyann = (x + world[0], y + world[1]), (x, y)
        clock.set_text(f"t = {scene.time[f]:.1f} s")

    return draw


def _rig(scene: Scene, fig, frames: np.ndarray):
    g, s = scene.geometry, scene.series
    R, n = g["R"], g["nRollers"]
    ax = fig.add_axes((0.05, 0.05, 0.9, 0.88))
    ax.set_aspect("equal")
    ax.set_xlim(-1.8 * R, 1.8 * R)
    ax.set_ylim(-1.3 * R, 1.3 * R)
    ax.axis("off")
    ground, = ax.plot([-2 * R, 2 * R], [0, 0], color="#8a7a5a", lw=2)
    ticks = LineCollection([], colors="#8a7a5a", lw=1)
    ax.add_collection(ticks)
    ax.add_patch(Circle((0, 0), R, fill=False, ls="--", ec="0.7"))
    count = n or 6
    spokes = LineCollection([], colors="0.4", lw=2.5)
    ax.add_collection(spokes)
    rollers = [ax.add_patch(Polygon(np.zeros((3, 2)), closed=True, fc="0.85", ec="0.1", lw=0.8))
               for _ in range(n or 0)]
    if not n:
        ax.add_patch(Circle((0, 0), R, fc="0.85", ec="0.1", zorder=0))
    ax.add_patch(Circle((0, 0), 0.18 * R, fc="0.55", ec="none", zorder=3))
    contact = ax.add_patch(Circle((0, 0), 0.04 * R, fc="red", ec="none", zorder=5))
    force: list[FancyArrow] = []
    clock = ax.text(-1.75 * R, 1.2 * R, "", fontsize=9, va="top")
    fscale = 1.2 * R / g["forceMax"]
    e, rho = R - g["profileRadius"], g["profileRadius"]

    def outline(a: float) -> np.ndarray:
        u = np.array([math.sin(a), math.cos(a)])
        b = np.linspace(-1, 1, 13) * ROLLER_SPAN * math.pi / n
        outer = e * u + rho * np.column_stack([np.sin(a + b), np.cos(a + b)])
        d = (outer - g["R0"] * u) @ u
        inner = outer - 2 * d[:, None] * u
        return np.vstack([outer, inner[::-1]])

    def draw(f: int):
        phi, h, yaw = s["phi"][f], s["h"][f], s["yaw"][f]
        ex = np.array([math.cos(yaw), math.sin(yaw)])
        ground.set_ydata([-h, -h])
        spacing, travelled = 0.5 * R, s["px"][f] * ex[0] + s["py"][f] * ex[1]
        marks = np.arange(-2 * R, 2 * R, spacing) - travelled % spacing
        ticks.set_segments([[(m, -h), (m - 0.08 * R, -h - 0.1 * R)] for m in marks])
        alphas = phi + 2 * np.pi * np.arange(1, count + 1) / count
        reach = g["R0"] if n else 0.8 * R
        spokes.set_segments([[(0, 0), (reach * math.sin(a), reach * math.cos(a))] for a in alphas])
        active = int(scene.contact[0][f]) if n else 0
        for j, patch in enumerate(rollers, start=1):
            patch.set_xy(outline(alphas[j - 1]))
            patch.set_facecolor("#e04040" if j == active else "0.85")
        q = (np.array([s["qx"][f], s["qy"][f]]) @ ex, s["qz"][f]) if n else (0.0, -h)
        contact.center = q
        for old in force:
            old.remove()
        force.clear()
        fx, fz = (s["fx"][f] * ex[0] + s["fy"][f] * ex[1]) * fscale, s["fz"][f] * fscale
        force.append(ax.add_patch(FancyArrow(q[0], q[1], fx, fz, width=0.015 * R, head_width=0.08 * R,
                                             length_includes_head=True, color="#c05000", zorder=6)))
        clock.set_text(f"t = {scene.time[f]:.2f} s   Fz = {s['fz'][f]:.0f} N"
                       + (f"   roller {active} in contact" if n else ""))

    return draw


def write_gif(scene: Scene, path: Path, *, frames: int = 50, fps: float = 10.0, size: tuple[float, float] = (6.4, 3.4),
              dpi: int = 72) -> Path:
    """``frames`` frames of the scene, evenly over the run, as a looping GIF at ``fps``."""
    chosen = _frames(scene, frames)
    fig = plt.figure(figsize=size if scene.kind == "platform" else (4.0, 3.2), dpi=dpi)
    draw = (_platform if scene.kind == "platform" else _rig)(scene, fig, chosen)
    movie = animation.FuncAnimation(fig, lambda k: draw(int(chosen[k])), frames=len(chosen), blit=False)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    movie.save(str(path), writer=animation.PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    return path


def write_animations(model: str, fmu: Path, result: Result, folder: Path) -> tuple[Path, Path] | None:
    """The page and the GIF of a platform or rig run (``folder/<model>.html``, ``.gif``); None for another model.

    A result without a signal the drawing needs raises NotAnimatableError (a HarnessError) naming it.
    """
    try:
        kind_of(fmu, model)
    except NotAnimatableError:
        return None
    scene = scene_of(fmu, result, model=model)
    return write_page(scene, folder / f"{model}.html"), write_gif(scene, folder / f"{model}.gif", frames=50)
