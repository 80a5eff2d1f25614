"""The demo: build, simulate both routes, compare with the oracles and each other, report.

:func:`run_demo` takes each simulatable model through the whole tool chain:
it builds the FMU, simulates the model with Rumoca's own simulator (route
``native``) and with the compiled FMU (route ``cs``) and compares the two routes.
Part one, the models of ``OmniWheels.Verification``: each route is also
compared with the model's closed-form solution from :mod:`harness.checks.oracles`.
Part two, the examples (every other simulatable model): the signals of
:mod:`harness.modelica.examples` are plotted and the routes compared on them; a
native route that cannot run the model (a DAE of index above one) is a note,
not a failure. Part three, the platform examples of ``OmniWheels.Examples``
(:mod:`harness.outputs.platform_report`): each against its kinematic reference, with
the trajectory (Figure 12 style) and the wheel speed commands (Figure 13
style). Written into the output directory:

- ``report.md``: a table per part, one row per model, then the details per signal;
- ``<model>.png``: values and errors of the compared signals (:mod:`harness.outputs.plots`);
- ``<model>.diagram.svg``: the model's diagram (:mod:`harness.modelica.draw`), shown beside the plot;
- ``results/<model>.<route>.csv``: every route's result (MSL CSV layout).

A :class:`~harness.errors.HarnessError` on one model (or one route) is written
into the report and the run goes on; at the end :class:`DemoFailed` is raised
if any model failed, so that the command line exits non-zero.

Error measures. For each signal the *absolute* error is the largest
``|result - oracle|`` over the result's own time points (the oracle is
evaluated exactly there, so no interpolation enters); the *relative* error
divides it by the signal's peak ``max|oracle|``, taken over the result's
time points and a dense sampling of every contact (a 3 ms contact falls
between the output points). The table shows the largest relative error over
a model's signals. Routes are compared with each other on the output time
points both have (event points excluded), relative to the larger peak of the
two. Pass or fail is decided by :func:`harness.result.compare`, the
csv-compare tube (tol 2e-3), against the oracle sampled on the same points.
"""

from __future__ import annotations

import math
import time
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from harness import routes
from harness.checks import oracles
from harness.compiler import frontend
from harness.compiler.cache import read_resource
from harness.compiler.frontend import ModelSpec
from harness.errors import HarnessError
from harness.modelica import examples, library
from harness.modelica.svg import write
from harness.outputs.model_report import (
    FMU_ROUTE,
    VERIFICATION_PACKAGE,
    ModelReport,
    SignalError,
    animate_into,
    animation_lines,
    build_into,
    short_name,
)
from harness.outputs.platform_report import is_platform_example_model, platform_details, platform_table, run_platform
from harness.outputs.plots import plot_signals
from harness.result import Result, compare
from harness.routes.model_exchange import EventLog

__all__ = ["DemoFailed", "ModelReport", "SignalError", "compare_to_oracle", "compare_routes", "run_demo"]

ROUTES = ("native", FMU_ROUTE)
# csv-compare tolerance of the pass/fail tube (the Modelica Association default).
TUBE_TOL = 2e-3
# Points of the reference drawn inside each contact, which is shorter than an output interval.
CONTACT_SAMPLES = 201
# Two time points closer than this fraction of the time span are the two sides of one event.
EVENT_PAIR_GAP = 1e-9


class DemoFailed(HarnessError):
    """At least one model failed in the demo; ``report`` is the report written anyway."""

    def __init__(self, report: Path, failed: Sequence[str]) -> None:
        self.report = Path(report)
        self.failed = list(failed)
        super().__init__(f"{len(self.failed)} model(s) failed the demo: "
                         f"{', '.join(self.failed)}; see {self.report}")


# --- comparisons --------------------------------------------------------------


def _peak(values: np.ndarray) -> float:
    """``max|values|``, or 0 for an empty array."""
    return float(np.max(np.abs(values))) if values.size else 0.0


def _signal_error(signal: str, time: np.ndarray, diff: np.ndarray, peak: float) -> SignalError:
    """SignalError of a difference sampled at *time*, relative to *peak* (absolute when 0)."""
    err = np.abs(diff)
    i = int(np.argmax(err))
    return SignalError(signal, float(err[i]), float(err[i]) / peak if peak > 0 else float(err[i]), float(time[i]))


def compare_to_oracle(result: Result, oracle: Callable[[np.ndarray], dict[str, np.ndarray]],
                      dense_time: np.ndarray | None = None) -> list[SignalError]:
    """Errors of every oracle signal in *result*, the oracle evaluated at the result's times.

    Raises KeyError when the result lacks a signal the oracle has.
    """
    ref = oracle(result.time)
    dense = oracle(dense_time) if dense_time is not None and dense_time.size else {}
    errors = []
    for signal, values in ref.items():
        peak = max(_peak(values), _peak(dense.get(signal, np.empty(0))))
        errors.append(_signal_error(signal, result.time, result[signal] - values, peak))
    return errors


def _plain_points(t: np.ndarray) -> np.ndarray:
    """Indices of time points that are not one side of an event (no neighbour at ~the same time)."""
    gap = EVENT_PAIR_GAP * max(float(t[-1] - t[0]), 1.0) if t.size else 0.0
    close = np.diff(t) <= gap
    paired = np.zeros(t.size, dtype=bool)
    paired[:-1] |= close
    paired[1:] |= close
    return np.flatnonzero(~paired)


def event_times(result: Result) -> np.ndarray:
    """Times at which the result holds two points (left and right limit of an event)."""
    t = result.time
    if t.size < 2:
        return np.empty(0)
    gap = EVENT_PAIR_GAP * max(float(t[-1] - t[0]), 1.0)
    return t[:-1][np.diff(t) <= gap]


def compare_routes(a: Result, b: Result, signals: Sequence[str]) -> list[SignalError]:
    """Errors of *b* against *a* on the output time points both have (event points excluded)."""
    ia, ib = _plain_points(a.time), _plain_points(b.time)
    ta, tb = a.time[ia], b.time[ib]
    span = max(float(a.time[-1] - a.time[0]), 1.0)
    j = np.clip(np.searchsorted(tb, ta), 1, max(tb.size - 1, 1))
    nearest = np.where(np.abs(tb[j - 1] - ta) <= np.abs(tb[np.minimum(j, tb.size - 1)] - ta), j - 1, j)
    nearest = np.minimum(nearest, tb.size - 1)
    match = np.abs(tb[nearest] - ta) <= 1e-9 * span
    sa, sb = ia[match], ib[nearest[match]]
    if not sa.size:
        raise ValueError(f"the {a.route} and {b.route} results have no time point in common")
    errors = []
    for signal in signals:
        if signal not in a or signal not in b:
            continue
        ya, yb = a[signal][sa], b[signal][sb]
        errors.append(_signal_error(signal, a.time[sa], yb - ya, max(_peak(ya), _peak(yb))))
    return errors


def _event_check(model: str, route: str, found: np.ndarray, contacts: list[tuple[float, float]],
                 t_end: float) -> tuple[str, str | None]:
    """Summary of the events a route located against the oracle's, and a failure message or None."""
    expected = np.array(sorted(t for pair in contacts for t in pair if t <= t_end))
    found = np.sort(np.asarray(found, dtype=float))
    if found.size != expected.size:
        return (f"{found.size} events, expected {expected.size}",
                f"{route}: located {found.size} events, the oracle has {expected.size} "
                f"(at {', '.join(f'{t:.6g}' for t in expected)} s)")
    err = float(np.max(np.abs(found - expected))) if found.size else 0.0
    return f"{found.size} events, max time error {err:.2e} s", None


# --- one model ----------------------------------------------------------------


def _dense_contact_times(contacts: list[tuple[float, float]], t0: float, t1: float) -> np.ndarray:
    """CONTACT_SAMPLES points inside every contact, clipped to [t0, t1]."""
    pieces = [np.linspace(a, b, CONTACT_SAMPLES) for a, b in contacts]
    t = np.concatenate(pieces) if pieces else np.empty(0)
    return t[(t >= t0) & (t <= t1)]


def _simulate_routes(rep: ModelReport, spec: ModelSpec, info: routes.Build | None, out_dir: Path,
                     tolerance: float | None, fmu_events: EventLog | None = None, *,
                     native_refusal_is_note: bool = False) -> None:
    """Run both routes into the report and write their CSVs.

    The FMU route runs only when the build succeeded (its failure is already
    reported). With *native_refusal_is_note*, a native-route error becomes a
    note ("native: not run — ...") instead of a failure.
    """
    model = rep.model
    options = routes.Options(tolerance=tolerance)
    runs: dict[str, Callable[[], Result]] = {
        "native": lambda: routes.simulate(spec, "native", options),
        FMU_ROUTE: lambda: routes.simulate(info, FMU_ROUTE, options, events=fmu_events),
    }
    for route in ROUTES:
        if route == FMU_ROUTE and info is None:
            continue
        try:
            t = time.perf_counter()
            result = runs[route]()
            rep.sim_seconds[route] = time.perf_counter() - t
        except HarnessError as exc:
            if route == "native" and native_refusal_is_note:
                detail = getattr(exc, "detail", None) or str(exc)
                rep.notes.append(f"native: not run — {detail.strip().splitlines()[0]}")
            else:
                rep.failures.append(f"{route}: {exc}")
            continue
        rep.results[route] = result
        result.to_csv(out_dir / "results" / f"{model}.{route}.csv")


def _compare_both_routes(rep: ModelReport, names: Sequence[str] | None) -> None:
    """The cs route against native on *names* (None: every signal both have) into ``rep.vs_routes``, if both ran."""
    if not set(ROUTES) <= set(rep.results):
        return
    a, b = rep.results["native"], rep.results[FMU_ROUTE]
    try:
        rep.vs_routes = compare_routes(a, b, names if names is not None else [n for n in a.names if n in b])
    except ValueError as exc:
        rep.failures.append(f"native vs cs: {exc}")


def _units(info: routes.Build | None, signals: Sequence[str]) -> dict[str, str]:
    """Units of *signals* from the FMU's model description (empty when there is no FMU)."""
    if info is None:
        return {}
    wanted = set(signals)
    return {v.name: v.unit for v in read_model_description(str(info.fmu)).modelVariables
            if v.name in wanted and getattr(v, "unit", None)}


def _plot(rep: ModelReport, out_dir: Path, signals: Sequence[str], info: routes.Build | None, title: str,
          reference=None, **options) -> None:
    """Plot *signals* of every route's result into ``<out_dir>/<model>.png``; failures go into the report.

    *reference* and *options* (``reference_label``, ``dense_time``) are passed on to
    :func:`harness.outputs.plots.plot_signals`; without a reference the routes are drawn against each other.
    """
    if not rep.results or not signals:
        return
    try:
        rep.plot = plot_signals(list(rep.results.values()), list(signals), reference,
                                out_dir / f"{rep.model}.png", title=title, units=_units(info, signals),
                                **options)
    except (KeyError, ValueError) as exc:
        rep.failures.append(f"plot: {exc}")


def _draw(rep: ModelReport, out_dir: Path) -> None:
    """Write the model's diagram to ``<out_dir>/<model>.diagram.svg``; a drawing error goes into the report."""
    try:
        rep.diagram = write(rep.model, out_dir, ("diagram",))[0]
    except HarnessError as exc:
        rep.failures.append(f"diagram: {exc}")


def _run_verification(model: str, out_dir: Path, tolerance: float | None) -> ModelReport:
    """Verification model: build, simulate, compare with the oracle, write CSV and PNG."""
    rep = ModelReport(model)
    spec = frontend.resolve(model)
    info = build_into(rep, spec)
    fmu_events = EventLog()
    _simulate_routes(rep, spec, info, out_dir, tolerance, fmu_events)

    oracle_fn = oracles.ORACLES.get(model)
    if oracle_fn is None:
        rep.failures.append(f"no oracle for {model} in harness.checks.oracles.ORACLES")
        oracle = None
        signals: tuple[str, ...] = tuple(next(iter(rep.results.values())).names[:6]) if rep.results else ()
        dense = None
    else:
        exp = spec.experiment
        oracle = oracle_fn
        contacts = oracles.CONTACTS[model](exp.stop_time) if model in oracles.CONTACTS else []
        dense = _dense_contact_times(contacts, exp.start_time, exp.stop_time)
        signals = oracles.SIGNALS_TO_COMPARE.get(model, tuple(oracle_fn(np.zeros(1))))
        for route, result in rep.results.items():
            try:
                rep.vs_oracle[route] = compare_to_oracle(result, oracle, dense)
            except KeyError as exc:
                rep.failures.append(f"{route}: {exc.args[0]}")
                continue
            grid = np.unique(np.concatenate([result.time, dense]))
            reference = oracles.evaluate(model, grid)
            for message in compare(result, reference, tol=TUBE_TOL):
                rep.failures.append(f"{route} vs oracle (tube tol {TUBE_TOL:g}): {message}")
            if model in oracles.CONTACTS:
                found = fmu_events.times if route == FMU_ROUTE else event_times(result)
                summary, failure = _event_check(model, route, np.asarray(found), contacts, exp.stop_time)
                rep.event_errors[route] = summary
                if failure:
                    rep.failures.append(failure)
    _compare_both_routes(rep, list(oracle(np.zeros(1))) if oracle is not None else None)
    _plot(rep, out_dir, signals, info, model, reference=oracle, reference_label="oracle", dense_time=dense)
    _draw(rep, out_dir)
    return rep


def _run_example(model: str, out_dir: Path, tolerance: float | None) -> ModelReport:
    """Example model: build, simulate both routes, compare them on the plotted signals, write CSV and PNG.

    A native-route error is a note (the native simulator reduces no DAE index,
    so rigs with a prescribed carrier cannot run there); an FMU-route error,
    or a signal of its listing (:mod:`harness.modelica.examples`) missing in the FMU
    result, is a failure.
    """
    rep = ModelReport(model, kind="example")
    spec = frontend.resolve(model)
    rep.model_time = spec.experiment.stop_time - spec.experiment.start_time
    info = build_into(rep, spec)
    _simulate_routes(rep, spec, info, out_dir, tolerance, native_refusal_is_note=True)
    states = (read_resource(info.fmu) or {}).get("states", []) if info is not None else []
    signals = examples.signals_of(model, states)
    fmu_result = rep.results.get(FMU_ROUTE)
    if fmu_result is not None:
        missing = [s for s in signals if s not in fmu_result]
        if missing:
            rep.failures.append(f"plot: no signal(s) {', '.join(missing)} in the cs result "
                                f"(see {examples.listing_path(model)})")
            signals = tuple(s for s in signals if s in fmu_result)
    _compare_both_routes(rep, signals)
    description = library.get_class(model).description
    title = f"{model}\n{description}" if description else model
    if "native" not in rep.results and rep.notes:
        title += "\n(cs route only; native route not run)"
    _plot(rep, out_dir, signals, info, title)
    _draw(rep, out_dir)
    if fmu_result is not None and info is not None:
        animate_into(rep, info.fmu, fmu_result, out_dir)
    return rep


# --- the report ---------------------------------------------------------------


def _num(value: float | int | None, fmt: str) -> str:
    """A table cell: formatted number, or a dash for a missing value."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    return format(value, fmt)


def _worst(errors: list[SignalError] | None) -> float | None:
    """Largest relative error of a list, None for no list."""
    if not errors:
        return None
    return max(e.max_rel for e in errors)


def _status(r: ModelReport) -> str:
    """The status cell of a model."""
    return "ok" if r.ok else "**FAIL**"


def _build_cell(r: ModelReport) -> str:
    """Build time, marked when the FMU came from the cache."""
    return _num(r.build_seconds, ".2f") + (" (cached)" if r.cached else "")


def _fmu_cell(r: ModelReport) -> str:
    """FMU simulation time with its real-time factor (model time / wall time)."""
    wall = r.sim_seconds.get(FMU_ROUTE)
    cell = _num(wall, ".3f")
    if wall and r.model_time:
        cell += f" ({r.model_time / wall:.3g}× real time)"
    return cell


def _native_cell(r: ModelReport) -> str:
    """Native simulation time, else the note why it did not run."""
    if "native" in r.sim_seconds:
        return _num(r.sim_seconds["native"], ".3f")
    notes = [n for n in r.notes if n.startswith("native:")]
    return notes[0].removeprefix("native: ") if notes else "–"


def _tolerance_text(tolerance: float | None) -> str:
    """How the report names the tolerance the models ran at."""
    return "the experiment annotation's" if tolerance is None else f"{tolerance:g}"


def _verification_table(reports: list[ModelReport], tolerance: float | None) -> list[str]:
    """Part 1 of report.md: the verification models against their oracles."""
    tol = _tolerance_text(tolerance)
    lines = [
        "## Verification models",
        "",
        f"Tolerance: {tol}. Errors are the largest `|result - oracle|` over a model's signals, "
        "relative to each signal's peak `max|oracle|` (details per signal below). "
        f"Pass/fail: csv-compare tube with tol {TUBE_TOL:g} against the oracle, and the number of "
        "located contact events. Build time marked *(cached)* when the FMU came from the cache.",
        "",
        "| model | states | event indicators | nonlinear blocks | build s | native s | cs s "
        "| native vs oracle | cs vs oracle | native vs cs | status |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in reports:
        lines.append(
            f"| {short_name(r.model)} | {_num(r.states, 'd')} | {_num(r.event_indicators, 'd')} "
            f"| {_num(r.nonlinear_blocks, 'd')} | {_build_cell(r)} | {_num(r.sim_seconds.get('native'), '.3f')} "
            f"| {_num(r.sim_seconds.get(FMU_ROUTE), '.3f')} | {_num(_worst(r.vs_oracle.get('native')), '.2e')} "
            f"| {_num(_worst(r.vs_oracle.get(FMU_ROUTE)), '.2e')} | {_num(_worst(r.vs_routes), '.2e')} "
            f"| {_status(r)} |"
        )
    return lines


def _example_table(reports: list[ModelReport], tolerance: float | None) -> list[str]:
    """Part 2 of report.md: the library's examples, FMU route against the native route."""
    tol = _tolerance_text(tolerance)
    lines = [
        "## Examples",
        "",
        f"Tolerance: {tol}. The examples have no closed form: each is simulated on the FMU route and, "
        "where Rumoca's own simulator can run it, on the native route (it reduces no DAE index, so a "
        "wheel on a prescribed carrier does not run there: a note, not a failure). *native vs cs* is "
        "the largest difference of the plotted signals at the output points both routes have (event "
        "instants excluded), relative to each signal's peak. Real-time factor = model time / wall time.",
        "",
        "| model | states | event indicators | build s | cs s | native s | native vs cs | status |",
        "|---|---:|---:|---:|---:|---|---:|---|",
    ]
    for r in reports:
        lines.append(
            f"| {short_name(r.model)} | {_num(r.states, 'd')} | {_num(r.event_indicators, 'd')} "
            f"| {_build_cell(r)} | {_fmu_cell(r)} | {_native_cell(r)} "
            f"| {_num(_worst(r.vs_routes), '.2e')} | {_status(r)} |"
        )
    return lines


def _details(r: ModelReport) -> list[str]:
    """The section of one model: plot, errors per signal, events, result files, notes, failures."""
    lines = [f"### {r.model}", ""]
    if r.diagram is not None and r.plot is not None:
        lines += ["| diagram | signals |", "|:---:|:---:|",
                  f"| ![diagram of {short_name(r.model)}]({r.diagram.name}) "
                  f"| ![{short_name(r.model)}]({r.plot.name}) |", ""]
    elif r.plot is not None or r.diagram is not None:
        shown = r.plot if r.plot is not None else r.diagram
        lines += [f"![{short_name(r.model)}]({shown.name})", ""]  # type: ignore[union-attr]
    if r.vs_oracle or r.vs_routes:
        lines += ["| signal | comparison | max abs error | max rel error | at t [s] |",
                  "|---|---|---:|---:|---:|"]
        rows = [(f"{route} vs oracle", e) for route, errs in r.vs_oracle.items() for e in errs]
        rows += [("cs vs native", e) for e in r.vs_routes]
        for what, e in sorted(rows, key=lambda row: row[1].signal):
            lines.append(f"| `{e.signal}` | {what} | {e.max_abs:.3e} | {e.max_rel:.3e} | {e.t_worst:.6g} |")
        lines.append("")
    for route, summary in r.event_errors.items():
        lines.append(f"- events, {route}: {summary}")
    lines += animation_lines(r)
    for route in ROUTES:
        if route in r.results:
            lines.append(f"- result: [`results/{r.model}.{route}.csv`](results/{r.model}.{route}.csv)")
    for note in r.notes:
        lines.append(f"- {note}")
    if r.failures:
        lines += ["", "Failures:", ""]
        lines += ["```", *r.failures, "```"]
    lines.append("")
    return lines


def _markdown(reports: list[ModelReport], tolerance: float | None, seconds: float) -> str:
    """The text of report.md: a table per part (verification, examples), then each model's details."""
    lines = ["# OmniWheels demo", ""]
    parts = [("verification", _verification_table), ("example", _example_table), ("platform", platform_table)]
    for kind, table in parts:
        part = [r for r in reports if r.kind == kind]
        if part:
            lines += table(part, tolerance)
            lines.append("")
    lines += [f"{sum(r.ok for r in reports)} of {len(reports)} models ok; total {seconds:.1f} s.", ""]
    for kind, _ in parts:
        for r in reports:
            if r.kind == kind:
                lines += platform_details(r) if kind == "platform" else _details(r)
    return "\n".join(lines)


def _is_verification(model: str) -> bool:
    """True for a model of the Verification package (checked against an oracle)."""
    return model.startswith(VERIFICATION_PACKAGE + ".")


def _default_models() -> list[str]:
    """The simulatable models: Verification first, then every other (the examples), in library order."""
    names = [c.name for c in library.simulatable_models()]
    return [n for n in names if _is_verification(n)] + [n for n in names if not _is_verification(n)]


def _kind_of(model: str) -> tuple[str, Callable[[str, Path, float | None], ModelReport]]:
    """Which part of the demo a model belongs to, and the function that runs it."""
    if _is_verification(model):
        return "verification", _run_verification
    if is_platform_example_model(model):
        return "platform", _run_platform
    return "example", _run_example


def _run_platform(model: str, out_dir: Path, tolerance: float | None) -> ModelReport:
    rep = run_platform(model, out_dir, tolerance)
    _draw(rep, out_dir)
    return rep


def run_demo(out_dir: Path, models: list[str] | None = None, *, tolerance: float | None = None) -> Path:
    """Run the demo into *out_dir* and return the path of ``report.md``.

    *models* defaults to every simulatable model: those of
    ``OmniWheels.Verification`` are checked against their oracles, every
    other one is run as an example (both routes, compared with each other).
    *tolerance* defaults to each model's experiment annotation. Prints one
    progress line per model. Raises :class:`DemoFailed` (a HarnessError)
    after writing the report when any model failed; an unexpected exception
    in one model is recorded as that model's failure too, so the others
    still run.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(models) if models else _default_models()
    reports: list[ModelReport] = []
    start = time.perf_counter()
    for i, model in enumerate(names, start=1):
        print(f"[{i}/{len(names)}] {model} ...", end=" ", flush=True)
        kind, run = _kind_of(model)
        try:
            rep = run(model, out_dir, tolerance)
        except Exception as exc:  # noqa: BLE001 - one broken model must not hide the others
            rep = ModelReport(model, kind=kind)
            rep.failures.append(f"unexpected {type(exc).__name__}: {exc}\n{traceback.format_exc()}")
        reports.append(rep)
        if not rep.ok:
            print(f"FAILED ({rep.failures[0].splitlines()[0]})", flush=True)
        else:
            print("ok" + ("".join(f" ({n.split(' — ')[0]})" for n in rep.notes)), flush=True)
    path = out_dir / "report.md"
    path.write_text(_markdown(reports, tolerance, time.perf_counter() - start), encoding="utf-8")
    failed = [r.model for r in reports if not r.ok]
    if failed:
        raise DemoFailed(path, failed)
    return path
