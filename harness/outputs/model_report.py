"""What the demo measured of one model, and the pieces of a model's run that the demo's parts share.

:mod:`harness.outputs.report` (verification models and examples) and
:mod:`harness.outputs.platform_report` (the platform examples) both fill a
:class:`ModelReport`: the FMU is built into it with :func:`build_into` and a
run is animated into it with :func:`animate_into`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from harness import routes
from harness.compiler.frontend import ModelSpec
from harness.errors import HarnessError
from harness.outputs.animation_gif import write_animations
from harness.result import Result

if TYPE_CHECKING:
    from harness.checks.kinematics import TrackingMetrics
    from harness.checks.platforms import PlatformSetup

__all__ = ["FMU_ROUTE", "LIBRARY_PREFIX", "VERIFICATION_PACKAGE", "ModelReport", "SignalError", "animate_into",
           "animation_lines", "build_into", "short_name"]

VERIFICATION_PACKAGE = "OmniWheels.Verification"
LIBRARY_PREFIX = "OmniWheels."
# The FMU column of the demo: the compiled FMU's Co-Simulation interface (harness.routes "cs"), its own
# CVODE in C; the tests check the Model Exchange interface in the harness's loop ("fmu") against it.
FMU_ROUTE = "cs"


@dataclass
class SignalError:
    """Largest deviation of one signal: absolute, relative to the signal's peak, and where."""

    signal: str
    max_abs: float
    max_rel: float
    t_worst: float


@dataclass
class ModelReport:
    """Everything the demo measured for one model (``kind`` "verification", "example" or "platform").

    ``notes`` are remarks that are no failure (a route that cannot run the model).
    """

    model: str
    kind: str = "verification"
    states: int | None = None
    event_indicators: int | None = None
    nonlinear_blocks: int | None = None
    build_seconds: float | None = None
    cached: bool | None = None
    sim_seconds: dict[str, float] = field(default_factory=dict)
    results: dict[str, Result] = field(default_factory=dict)
    vs_oracle: dict[str, list[SignalError]] = field(default_factory=dict)
    vs_routes: list[SignalError] = field(default_factory=list)
    event_errors: dict[str, str] = field(default_factory=dict)
    failures: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    model_time: float | None = None
    plot: Path | None = None
    diagram: Path | None = None
    # platform examples (harness.outputs.platform_report)
    events: int | None = None
    integration_seconds: float | None = None  # the solver loop alone (its stats), where the route reports it
    setup: PlatformSetup | None = None
    metrics: TrackingMetrics | None = None
    figures: list[Path] = field(default_factory=list)
    animation: tuple[Path, Path] | None = None  # page and GIF of a platform or rig run (harness.outputs.animation_gif)

    @property
    def ok(self) -> bool:
        """True when nothing failed."""
        return not self.failures


def build_into(rep: ModelReport, model: ModelSpec) -> routes.Build | None:
    """Build (or fetch) the FMU of ``model`` into the report; what routes.prepare made, or None on failure."""
    try:
        t = time.perf_counter()
        info = routes.prepare(model, FMU_ROUTE)
    except HarnessError as exc:
        rep.failures.append(f"build: {exc}")
        return None
    rep.build_seconds = info.seconds if info.cached else time.perf_counter() - t
    rep.cached, rep.states = info.cached, info.states
    rep.event_indicators, rep.nonlinear_blocks = info.event_indicators, info.nonlinear_blocks
    return info


def animate_into(rep: ModelReport, fmu: Path, result: Result, out_dir: Path) -> None:
    """The animation (page and GIF) of a platform or rig run into the report; a note where it cannot be drawn."""
    try:
        rep.animation = write_animations(rep.model, fmu, result, out_dir / "animations")
    except HarnessError as exc:
        rep.notes.append(f"animation: {exc}")


def animation_lines(rep: ModelReport) -> list[str]:
    """The report's lines of an animation: the GIF (a Markdown viewer plays it) and the link to its page."""
    if rep.animation is None:
        return []
    page, gif = (path.relative_to(path.parents[1]).as_posix() for path in rep.animation)
    return [f"![animation of {short_name(rep.model)}]({gif})", "",
            f"- animation: [`{page}`]({page}) (play, pause, time slider, speed; opens from disk)"]


def short_name(model: str) -> str:
    """The model name without the Verification package (or the library) prefix."""
    return model.removeprefix(VERIFICATION_PACKAGE + ".").removeprefix(LIBRARY_PREFIX)
