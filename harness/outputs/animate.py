"""Animations of a run: a platform seen from above, or one wheel of a rig after the paper's Figure 8a.

:func:`scene_of` samples a result on an even grid of frames and takes the
geometry from the model itself (its parameters and calculated parameters, read
from the FMU), so that a user's own platform or rig animates as the library's
do:

* a **platform** (a component ``platform`` that extends
  ``OmniWheels.Platforms.Interfaces.PartialPlatform``): the layout tables
  ``platform.wheelPositions``, ``wheelYaws``, ``rollerAngles`` and ``R``; the
  pose ``platform.x``, ``y``, ``psi``, the body velocity ``vx``, ``vy``,
  ``Omega``, the wheel loads ``Fz[i]`` and, for individual-roller wheels, each
  wheel's hub angle and which roller holds the contact (``contact[j].share``).
  The reference path integrates the body velocity that the layout's kinematics
  give for the commanded wheel speeds ``wRef[i]`` (:func:`layout_matrix`,
  eq. 8/9 for the paper's platforms, with the finite-roller factor k(n) for
  individual-roller wheels as :mod:`harness.checks.platforms` has it);
* a **rig** (a component ``wheel`` of the library, on a carrier): the hub angle,
  the carrier's position and heading, the ground force and, for
  individual-roller wheels, the roller in contact and its contact point.

:func:`write_page` writes one self-contained HTML page (the player of
``harness/animation``, the frames embedded as base64 Float32 arrays);
:func:`animate` does build, simulate and write for ``python -m harness animate``.
"""

from __future__ import annotations

import base64
import json
import math
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

from harness import routes
from harness.checks.kinematics import finite_roller_factor, integrate_pose
from harness.errors import HarnessError
from harness.modelica.userlib import LibraryPaths
from harness.result import Result

__all__ = ["Animation", "NotAnimatableError", "Scene", "animate", "kind_of", "layout_matrix", "scene_of",
           "write_page"]

PLATFORM = "platform"
WHEEL = "wheel"
DEFAULT_FPS = 100.0
PLAYER = Path(__file__).with_name("animation")
_SHARE = re.compile(r"^(?P<wheel>.*)\.contact\[(?P<j>\d+)\]\.share$")


class NotAnimatableError(HarnessError):
    """A model that is neither a platform nor a wheel rig, or a result without a signal the drawing needs."""


@dataclass
class Scene:
    """What one animation draws: frame times, sampled series, per-frame roller contacts, the geometry."""

    kind: str  # "platform" or "rig"
    model: str
    time: np.ndarray  # frame times, evenly spaced
    series: dict[str, np.ndarray]  # name -> values at the frame times
    contact: list[np.ndarray] = field(default_factory=list)  # per wheel: roller in contact per frame (1..n, 0: none)
    geometry: dict = field(default_factory=dict)  # JSON-able: layout, radii, roller counts, scales


@dataclass(frozen=True)
class Animation:
    """A written page: where, what it shows, its size, and the wall time of the whole ``animate`` call."""

    path: Path
    kind: str
    frames: int
    bytes: int
    seconds: float


def _variables(fmu: Path) -> list[str]:
    return [v.name for v in read_model_description(str(fmu)).modelVariables]


def kind_of(fmu: Path, model: str = "") -> str:
    """``"platform"`` or ``"rig"`` from the FMU's variables; a clear error for anything else."""
    names = set(_variables(fmu))
    if f"{PLATFORM}.wheelPositions[1,1]" in names and f"{PLATFORM}.psi" in names:
        return "platform"
    if f"{WHEEL}.phi" in names and f"{WHEEL}.fGround[3]" in names:
        return "rig"
    raise NotAnimatableError(
        f"{model or fmu} cannot be animated: animate draws a platform run (a component 'platform' extending "
        "OmniWheels.Platforms.Interfaces.PartialPlatform, as in OmniWheels.Examples.*) or a wheel rig (a component "
        "'wheel', an OmniWheels wheel on a carrier, as in OmniWheels.Wheels.Examples.*OnRig); "
        "it has neither 'platform.wheelPositions' nor 'wheel.phi' and 'wheel.fGround'")


def _start_values(fmu: Path, names: list[str], params: dict[str, float] | None) -> dict[str, float]:
    """Values of (calculated) parameters after the FMU's initialisation: what the run was built with."""
    md = read_model_description(str(fmu))
    known = {v.name for v in md.modelVariables}
    wanted = [n for n in names if n in known]
    if not wanted:
        return {}
    start = float(md.defaultExperiment.startTime or 0.0) if md.defaultExperiment else 0.0
    step = 1e-6
    row = simulate_fmu(str(fmu), start_time=start, stop_time=start + step, output_interval=step, output=wanted,
                       start_values=dict(params or {}))[0]
    return {n: float(row[n]) for n in wanted}


def _require(result: Result, names: list[str], model: str) -> None:
    missing = [n for n in names if n not in result]
    if missing:
        raise NotAnimatableError(f"the result of {model or result.model} lacks the signal(s) the animation needs: "
                                 + ", ".join(repr(n) for n in missing))


def _frame_times(result: Result, fps: float) -> np.ndarray:
    t0, t1 = float(result.time[0]), float(result.time[-1])
    n = int(math.floor((t1 - t0) * fps + 1e-9)) + 1
    return t0 + np.arange(n) / fps


def _sample(result: Result, name: str, t: np.ndarray) -> np.ndarray:
    """A signal at the frame times (linear between output points; after an event its right limit)."""
    time, values = result.time, result[name]
    keep = np.concatenate([np.diff(time) > 0, [True]])  # of a repeated time point, the last (right limit)
    return np.interp(t, time[keep], values[keep])


def _held(result: Result, name: str, t: np.ndarray) -> np.ndarray:
    """A piecewise-constant signal at the frame times: the value of the last output point at or before each."""
    index = np.searchsorted(result.time, t, side="right") - 1
    return result[name][np.clip(index, 0, len(result.time) - 1)]


def _contacts(result: Result, wheel: str, t: np.ndarray) -> tuple[int, np.ndarray] | None:
    """(roller count, roller in contact per frame: 1..n or 0) of an individual-roller wheel, None for another wheel."""
    shares = sorted((int(m.group("j")), name) for name in result.names
                    if (m := _SHARE.match(name)) and m.group("wheel") == wheel)
    if not shares:
        return None
    held = np.vstack([_held(result, name, t) for _, name in shares])  # (n, frames)
    index = np.where(held.max(axis=0) > 0.5, held.argmax(axis=0) + 1, 0)
    return len(shares), index.astype(np.int8)


def layout_matrix(positions: np.ndarray, yaws: np.ndarray, roller_angles: np.ndarray, R: float,
                  k: float = 1.0) -> np.ndarray:
    """Wheel speeds of a body velocity, w = A @ (vx, vy, Omega), for any layout of omnidirectional wheels.

    A wheel at (x_i, y_i) rolling forward along yaw_i, with its roller axis at
    delta_i from that direction, takes up only the velocity of its centre along
    the roller axis: omega_i*R = (e_i + k*tan(delta_i)*n_i) . v_i, e_i the
    rolling direction, n_i its left normal, v_i = (vx - Omega*y_i, vy + Omega*x_i).
    For the paper's layouts this is eq. (8) (k(n) for individual rollers) and eq. (9).
    """
    positions = np.asarray(positions, dtype=float)
    yaws, roller_angles = np.asarray(yaws, dtype=float), np.asarray(roller_angles, dtype=float)
    d = (np.column_stack([np.cos(yaws), np.sin(yaws)])
         + (k * np.tan(roller_angles))[:, None] * np.column_stack([-np.sin(yaws), np.cos(yaws)]))
    moment = -d[:, 0] * positions[:, 1] + d[:, 1] * positions[:, 0]
    return np.column_stack([d, moment]) / R


def _platform_scene(fmu: Path, result: Result, model: str, params: dict[str, float] | None,
                    fps: float) -> Scene:
    names = _variables(fmu)
    n = sum(1 for name in names if re.fullmatch(rf"{PLATFORM}\.wheelYaws\[\d+\]", name))
    table = ([f"{PLATFORM}.wheelPositions[{i},{j}]" for i in range(1, n + 1) for j in (1, 2)]
             + [f"{PLATFORM}.wheelYaws[{i}]" for i in range(1, n + 1)]
             + [f"{PLATFORM}.rollerAngles[{i}]" for i in range(1, n + 1)] + [f"{PLATFORM}.R"]
             + [f"{PLATFORM}.wheel[{i}].R0" for i in range(1, n + 1)])
    values = _start_values(fmu, table, params)
    for name in table[:4 * n + 1]:  # the layout tables and R; R0 only where the wheels have rollers
        if name not in values:
            raise NotAnimatableError(f"{model}: the model has no parameter {name!r} that the animation needs")
    pose = [f"{PLATFORM}.{s}" for s in ("x", "y", "psi", "vx", "vy", "Omega")]
    loads = [f"{PLATFORM}.Fz[{i}]" for i in range(1, n + 1)]
    commands = [f"{PLATFORM}.wRef[{i}]" for i in range(1, n + 1)]
    _require(result, pose + loads + commands, model)

    positions = np.array([[values[f"{PLATFORM}.wheelPositions[{i},{j}]"] for j in (1, 2)] for i in range(1, n + 1)])
    yaws = np.array([values[f"{PLATFORM}.wheelYaws[{i}]"] for i in range(1, n + 1)])
    deltas = np.array([values[f"{PLATFORM}.rollerAngles[{i}]"] for i in range(1, n + 1)])
    R = values[f"{PLATFORM}.R"]
    t = _frame_times(result, fps)
    rollers = [_contacts(result, f"{PLATFORM}.wheel[{i}]", t) for i in range(1, n + 1)]
    n_rollers = rollers[0][0] if all(rollers) else None
    if n_rollers is not None:
        _require(result, [f"{PLATFORM}.wheel[{i}].phi" for i in range(1, n + 1)], model)

    # The reference: the layout's kinematics for the commanded wheel speeds, integrated from the start pose.
    k = finite_roller_factor(n_rollers) if n_rollers is not None else 1.0
    body, *_ = np.linalg.lstsq(layout_matrix(positions, yaws, deltas, R, k),
                               np.vstack([result[c] for c in commands]), rcond=None)
    x, y, psi = (result[p] for p in pose[:3])
    reference = integrate_pose(result.time, *body, x0=float(x[0]), y0=float(y[0]), psi0=float(psi[0]))

    series = {key: _sample(result, f"{PLATFORM}.{key}", t) for key in ("x", "y", "psi", "vx", "vy", "Omega")}
    series["refx"] = np.interp(t, reference.t, reference.x)
    series["refy"] = np.interp(t, reference.t, reference.y)
    series["refpsi"] = np.interp(t, reference.t, reference.psi)
    for i in range(1, n + 1):
        series[f"Fz{i}"] = _sample(result, f"{PLATFORM}.Fz[{i}]", t)
        if n_rollers is not None:
            series[f"phi{i}"] = _sample(result, f"{PLATFORM}.wheel[{i}].phi", t)
    reach = float(np.max(np.hypot(*positions.T))) + R
    xs = np.concatenate([series["x"], series["refx"]])
    ys = np.concatenate([series["y"], series["refy"]])
    loads_max = max(float(np.max([series[f"Fz{i}"] for i in range(1, n + 1)])), 1e-9)
    geometry = {
        "positions": positions.tolist(), "yaws": yaws.tolist(), "rollerAngles": deltas.tolist(), "R": R,
        "nRollers": n_rollers,
        "R0": [values.get(f"{PLATFORM}.wheel[{i}].R0", 0.75 * R) for i in range(1, n + 1)],
        "view": [float(xs.min()) - reach, float(xs.max()) + reach, float(ys.min()) - reach, float(ys.max()) + reach],
        "loadMax": loads_max,
        "rollerFactor": k,
    }
    return Scene("platform", model, t, series, [r[1] for r in rollers] if n_rollers is not None else [], geometry)


def _rig_scene(fmu: Path, result: Result, model: str, params: dict[str, float] | None, fps: float) -> Scene:
    w = WHEEL
    needed = ([f"{w}.phi", f"{w}.h"] + [f"{w}.carrier.r_0[{k}]" for k in (1, 2)]
              + [f"{w}.Ce_x[{k}]" for k in (1, 2)] + [f"{w}.fGround[{k}]" for k in (1, 2, 3)])
    _require(result, needed, model)
    values = _start_values(fmu, [f"{w}.{p}" for p in ("R", "R0", "rRoller", "profileRadius", "rollerAngle")], params)
    if f"{w}.R" not in values:
        raise NotAnimatableError(f"{model}: the model has no parameter '{w}.R' (the wheel radius) to draw the wheel")
    t = _frame_times(result, fps)
    rollers = _contacts(result, w, t)
    series = {"phi": _sample(result, f"{w}.phi", t), "h": _sample(result, f"{w}.h", t),
              "px": _sample(result, f"{w}.carrier.r_0[1]", t), "py": _sample(result, f"{w}.carrier.r_0[2]", t),
              "yaw": np.arctan2(_sample(result, f"{w}.Ce_x[2]", t), _sample(result, f"{w}.Ce_x[1]", t))}
    for k, axis in enumerate("xyz", start=1):
        series[f"f{axis}"] = _sample(result, f"{w}.fGround[{k}]", t)
    contact: list[np.ndarray] = []
    if rollers is not None:
        n, index = rollers
        contact = [index]
        q = [f"{w}.q[{j},{k}]" for j in range(1, n + 1) for k in (1, 2, 3)]
        _require(result, q, model)
        for k, axis in enumerate("xyz", start=1):
            table = np.vstack([np.zeros_like(t)] + [_held(result, f"{w}.q[{j},{k}]", t) for j in range(1, n + 1)])
            series[f"q{axis}"] = table[index.astype(int), np.arange(len(t))]
    R = values[f"{w}.R"]
    force = np.sqrt(series["fx"] ** 2 + series["fy"] ** 2 + series["fz"] ** 2)
    geometry = {"R": R, "nRollers": rollers[0] if rollers else None,
                "R0": values.get(f"{w}.R0", 0.75 * R), "rRoller": values.get(f"{w}.rRoller", 0.25 * R),
                "profileRadius": values.get(f"{w}.profileRadius", R),
                "rollerAngle": values.get(f"{w}.rollerAngle"),  # None: a regular wheel, no rollers
                "forceMax": max(float(force.max()), 1e-9)}
    return Scene("rig", model, t, series, contact, geometry)


def scene_of(fmu: Path, result: Result, *, model: str = "", params: dict[str, float] | None = None,
             fps: float = DEFAULT_FPS) -> Scene:
    """The frames of a platform or rig result; ``fmu`` is the model's (its geometry), ``params`` the run's changes."""
    model = model or result.model
    kind = kind_of(fmu, model)
    build = _platform_scene if kind == "platform" else _rig_scene
    return build(fmu, result, model, params, fps)


def _b64(values: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(values, dtype=dtype).tobytes()).decode("ascii")


def page_data(scene: Scene) -> dict:
    """The JSON the player reads: frames as little-endian base64 Float32 (Int8 for the contacts)."""
    dt = float(scene.time[1] - scene.time[0]) if len(scene.time) > 1 else 1.0
    return {"kind": scene.kind, "model": scene.model, "t0": float(scene.time[0]), "dt": dt,
            "frames": len(scene.time), "geometry": scene.geometry,
            "series": {k: _b64(v, "<f4") for k, v in scene.series.items()},
            "contact": [_b64(c, "i1") for c in scene.contact]}


def write_page(scene: Scene, path: Path, title: str = "") -> Path:
    """One self-contained HTML page that plays ``scene`` (no network, no other file)."""
    css = (PLAYER / "player.css").read_text(encoding="utf-8")
    js = (PLAYER / "player.js").read_text(encoding="utf-8")
    data = json.dumps(page_data(scene), separators=(",", ":")).replace("</", "<\\/")
    heading = title or scene.model
    html = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{_escape(heading)}</title><link rel=\"icon\" href=\"data:,\"><style>{css}</style></head>\n<body>"
            f"<h1>{_escape(heading)}</h1><div id=\"views\"></div><div id=\"controls\"></div>"
            f"<script type=\"application/json\" id=\"scene\">{data}</script>\n<script>{js}</script></body></html>\n")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(html, encoding="utf-8")
    return path


def _escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def animate(model: str, out_dir: Path, *, route: str = "cs", library_file: LibraryPaths = None,
            stop_time: float | None = None, fps: float = DEFAULT_FPS,
            params: dict[str, float] | None = None) -> Animation:
    """Build and simulate ``model`` on ``route`` and write ``out_dir/<model>.html``."""
    if route not in ("cs", "fmu"):
        raise NotAnimatableError(f"animate runs the cs or the fmu route (it reads the geometry from the FMU), "
                                 f"not {route!r}")
    t0 = time.perf_counter()
    options = routes.Options(stop_time=stop_time, library_file=library_file, params=dict(params or {}))
    build = routes.prepare(model, route, options)
    assert build.fmu is not None
    kind_of(build.fmu, model)  # before the simulation: a model that cannot be drawn is told at once
    result = routes.simulate(build, route, options)
    scene = scene_of(build.fmu, result, model=model, params=params, fps=fps)
    path = write_page(scene, Path(out_dir) / f"{model}.html")
    return Animation(path, scene.kind, len(scene.time), path.stat().st_size, time.perf_counter() - t0)
