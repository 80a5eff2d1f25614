"""The platform part of the demo: each example of ``OmniWheels.Examples`` against its kinematic reference.

:func:`run_platform` builds and simulates a platform example, compares it
with the reference of :mod:`harness.checks.platforms` and draws the Figure-12 and
Figure-13 style plots; :func:`platform_table` and :func:`platform_details`
write its part of ``report.md``.  The native route is not tried: a wheel
differentiates its carrier's position, a DAE of index above one that
Rumoca's own simulator does not reduce.
"""

from __future__ import annotations

import time
from pathlib import Path

from harness import routes
from harness.checks.platforms import PlatformSetup, evaluate, setup_of
from harness.compiler import frontend
from harness.errors import HarnessError
from harness.modelica import library
from harness.outputs.model_report import FMU_ROUTE, ModelReport, animate_into, animation_lines, build_into
from harness.outputs.platform_plots import plot_trajectory, plot_wheel_speeds
from harness.routes.model_exchange import EventLog

__all__ = ["EXAMPLES_PACKAGE", "is_platform_example_model", "platform_details", "platform_table", "run_platform"]

EXAMPLES_PACKAGE = "OmniWheels.Examples"


def is_platform_example_model(model: str) -> bool:
    """The examples of OmniWheels.Examples drive platforms (their partial bases are not simulatable)."""
    return model.startswith(EXAMPLES_PACKAGE + ".")


def run_platform(model: str, out_dir: Path, tolerance: float | None):
    """Build, simulate (the demo's FMU route), evaluate and plot one platform example; returns its ModelReport."""
    rep = ModelReport(model, kind="platform")
    spec = frontend.resolve(model)
    rep.model_time = spec.experiment.stop_time - spec.experiment.start_time
    info = build_into(rep, spec)
    if info is None:
        return rep
    events = EventLog()
    try:
        t = time.perf_counter()
        result = routes.simulate(info, FMU_ROUTE, routes.Options(tolerance=tolerance), events=events)
        rep.sim_seconds[FMU_ROUTE] = time.perf_counter() - t
    except HarnessError as exc:
        rep.failures.append(f"{FMU_ROUTE}: {exc}")
        return rep
    rep.results[FMU_ROUTE] = result
    integration = result.stats.get("integration_seconds")
    if integration:
        rep.integration_seconds = float(integration)
    rep.events = len(events.times)
    result.to_csv(out_dir / "results" / f"{model}.{FMU_ROUTE}.csv")
    rep.notes += [f"warning: {w}" for w in result.warnings]
    try:
        setup = setup_of(info.fmu)
        reference, rep.metrics = evaluate(result, setup)
    except (KeyError, ValueError) as exc:
        rep.failures.append(f"kinematic reference: {exc}")
        return rep
    rep.setup = setup
    description = library.get_class(model).description
    rep.figures = [
        plot_trajectory(result, setup, reference, out_dir / f"{model}.trajectory.png",
                        title=f"{model}\n{description}\n"
                              f"trajectory of the platform centre ({setup.wheel_model} wheels)"),
        plot_wheel_speeds(result, setup, out_dir / f"{model}.wheels.png",
                          title=f"{model}: wheel speed commands (Figure 13 style)"),
    ]
    animate_into(rep, info.fmu, result, out_dir)
    return rep


def _reference_name(setup: PlatformSetup) -> str:
    if setup.kind == "mecanum":
        return "eq. (8)" if setup.n_rollers is None else f"eq. (8) with k({setup.n_rollers})"
    return "eq. (9)" if setup.kind == "kiwi" else "the layout's wheel Jacobian"


def platform_table(reports: list, tolerance: float | None) -> list[str]:
    """The platform part of report.md: one row per example, errors against the kinematic reference."""
    lines = [
        "## Platforms",
        "",
        "Each example drives a platform (the demo's FMU route: the compiled FMU, CVODE inside; the "
        "tolerance of its experiment annotation unless set). The "
        "reference integrates the body velocity that the kinematic equations give for the commanded wheel "
        "speeds: eq. (8) or (9), and for individual-roller Mecanum wheels eq. (8) with k(n)*tan(delta) "
        "(DESIGN.md). Position error: largest distance of the platform centre from the reference, also as a "
        "share of the path length; heading error: largest difference of the yaw; slip: RMS of the wheel "
        "speeds against the kinematic equations of the motion the platform made. Wall: the whole simulate "
        "call (loading the FMU included); RTF: model time over the integration alone, as `harness simulate` "
        "prints it (`make bench` has medians of repeated runs). Targets (issue 7): "
        "single-roller wheels < 1% and < 1 deg, individual-roller wheels < 1.5% and < 1.5 deg.",
        "",
        "| example | platform | wheels | reference | states | events | build s | wall s | RTF "
        "| path m | position error | heading deg | slip rad/s | status |",
        "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in reports:
        m, s = r.metrics, r.setup
        sim = r.sim_seconds.get(FMU_ROUTE)
        spent = r.integration_seconds or sim
        rtf = f"{r.model_time / spent:.0f}" if spent and r.model_time else "-"
        if m is not None and s is not None:
            relative = f" ({100 * m.relative_position_error:.2f}%)" if m.path_length > 0.1 else " (spin)"
            cells = (f"{s.kind} | {s.wheel_model} | {_reference_name(s)}", f"{m.path_length:.2f}",
                     f"{1000 * m.max_position_error:.1f} mm{relative}", f"{m.max_heading_error_deg:.3f}",
                     f"{m.rms_wheel_speed_error:.3f}")
        else:
            cells = ("- | - | -", "-", "-", "-", "-")
        lines.append(f"| {r.model.rsplit('.', 1)[-1]} | {cells[0]} | {r.states if r.states is not None else '-'} "
                     f"| {r.events if r.events is not None else '-'} | {r.build_seconds or 0:.1f} | "
                     f"{sim if sim is None else f'{sim:.2f}'} | {rtf} | {cells[1]} | {cells[2]} | {cells[3]} "
                     f"| {cells[4]} | {'ok' if r.ok else 'FAILED'} |")
    return lines


def platform_details(r) -> list[str]:
    """The section of one platform example: diagram, the two figures, animation, result file, notes, failures."""
    lines = [f"### {r.model}", ""]
    if r.diagram is not None:
        lines += [f"![diagram of {r.model.rsplit('.', 1)[-1]}]({r.diagram.name})", ""]
    for figure in r.figures:
        lines += [f"![{figure.stem}]({figure.name})", ""]
    lines += animation_lines(r)
    if FMU_ROUTE in r.results:
        lines.append(f"- result: [`results/{r.model}.{FMU_ROUTE}.csv`](results/{r.model}.{FMU_ROUTE}.csv)")
    lines += [f"- {note}" for note in r.notes]
    if r.failures:
        lines += ["", "Failures:", "", "```", *r.failures, "```"]
    lines.append("")
    return lines
