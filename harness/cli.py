"""Command line: ``python -m harness list|build|export|simulate|check|lint|draw|animate|sweep|demo``.

Every harness error is printed as one message naming the model and the
problem (with the compiler's diagnostics where there are some) and gives exit
code 1; a usage error gives 2.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from harness import routes
from harness.checks import om_check, regress
from harness.compiler import build_compiled, file_stem, frontend
from harness.compiler.exported import describe, export_fmu
from harness.errors import HarnessError
from harness.modelica import library, lint, userlib
from harness.modelica.svg import write
from harness.outputs import sweep
from harness.outputs.animate import animate
from harness.outputs.plots import plot_outside_tube
from harness.outputs.report import run_demo
from harness.result import Result
from harness.routes import model_exchange
from harness.routes.co_simulation import simulate_cs

LIBRARY_HELP = ("a library of your own that the model is in or uses: a .mo file or a package folder (repeatable); "
                "OmniWheels stays loaded, and a top-level package named by the model is also looked for on the "
                "MODELICAPATH (folders holding Name/package.mo or Name.mo)")


class UsageError(Exception):
    """A command line that cannot be carried out as written: exit status 2, as argparse's own errors."""


def _number(option: str, name: str, value: str) -> float:
    try:
        return float(value)
    except ValueError:
        raise UsageError(f"{option} {name}: {value!r} is not a number") from None


def _params(pairs: list[str], start_values: list[list[str]] | None = None) -> dict[str, float]:
    """--param NAME=VALUE and --start-value NAME VALUE (fmpy's spelling), merged."""
    out: dict[str, float] = {}
    for pair in pairs:
        name, sep, value = pair.partition("=")
        if not sep or not name:
            raise UsageError(f"--param expects name=value, got {pair!r}")
        out[name.strip()] = _number("--param", name, value)
    for name, value in start_values or []:
        out[name] = _number("--start-value", name, value)
    return out


def _is_fmu_file(name: str) -> bool:
    return name.endswith(".fmu") and Path(name).is_file()


def cmd_list(args: argparse.Namespace) -> int:

    if args.library:
        libraries = [userlib.open_library(path) for path in args.library]
        found = [c for lib in libraries for c in userlib.classes(lib)]
        classes = found if args.all else library.simulatable(found)
    else:
        classes = library.simulatable_models() if not args.all else library.find_classes()
    for c in classes:
        exp = c.experiment
        extra = f"  StopTime={exp.stop_time:g}" if exp is not None else ""
        print(f"{c.name}  [{c.kind}]{extra}  {c.description}")
    return 0


def cmd_build(args: argparse.Namespace) -> int:

    compiled = build_compiled(args.model, force=args.force, library_file=args.library or None)
    state = "cached" if compiled.cached else f"built in {compiled.seconds:.2f} s"
    for version, fmu in compiled.fmus.items():
        model_exchange.check_valid(fmu)
        print(f"{args.model}: FMI {version} ME+CS {fmu} ({state})")
    return 0


def cmd_info(args: argparse.Namespace) -> int:
    """What a master sees of a model's FMU or of a given .fmu file: interfaces, inputs, outputs, parameters."""

    if _is_fmu_file(args.model):
        fmu = Path(args.model)
    else:
        fmu = build_compiled(args.model, library_file=args.library or None).fmu(args.fmi_version)
    print("\n".join(describe(fmu)))
    return 0


def cmd_export(args: argparse.Namespace) -> int:

    fmu = export_fmu(args.model, args.fmi_version, args.out, library_file=args.library or None)
    model_exchange.check_valid(fmu)
    print("\n".join(describe(fmu)))
    return 0


def _simulate_fmu_file(args: argparse.Namespace, params: dict[str, float],
                       events: model_exchange.EventLog | None) -> Result:
    """A given .fmu file on the cs route (its Co-Simulation interface) or the fmu route (Model Exchange)."""
    if args.route not in ("fmu", "cs"):
        raise UsageError(f"an FMU file is simulated on the fmu or the cs route, not {args.route!r}")
    fmu = Path(args.model)
    try:
        t0, t1, dt, rtol = model_exchange.experiment_of(fmu).resolve(args.start_time, args.stop_time,
                                                                     args.output_interval, args.tolerance)
    except ValueError as exc:
        raise UsageError(f"{fmu}: {exc}") from None
    run = simulate_cs if args.route == "cs" else model_exchange.simulate_fmu
    return run(fmu, model_exchange.SolverOptions(t0, t1, dt, rtol, args.max_step), start_values=params,
               outputs=args.output_variables, model=fmu.stem, events=events)


def _print_step_limits(events: model_exchange.EventLog, shown: int = 10) -> None:
    """The states that set the most steps, with their shares (``--step-limits``)."""
    total = sum(events.step_limits.values())
    ranked = sorted(events.step_limits.items(), key=lambda kv: -kv[1])
    print(f"  steps set by (the state with the largest weighted local error in each of the {total} steps):")
    for state, count in ranked[:shown]:
        print(f"  {state:48s} {count:8d} {100 * count / (total or 1):6.1f} %")
    if len(ranked) > shown:
        rest = sum(count for _, count in ranked[shown:])
        print(f"  {f'({len(ranked) - shown} more states)':48s} {rest:8d} {100 * rest / (total or 1):6.1f} %")


def cmd_simulate(args: argparse.Namespace) -> int:

    params = _params(args.param, args.start_value)
    if args.output_variables and args.route not in ("fmu", "cs"):
        raise UsageError(f"--output-variables needs the fmu or the cs route, not {args.route!r}")
    if args.step_limits and args.route != "cs":
        raise UsageError(f"--step-limits needs the cs route (the FMU's own CVODE counts them), not {args.route!r}")
    events = model_exchange.EventLog(count_step_limits=True) if args.step_limits else None
    if _is_fmu_file(args.model):
        if args.library:
            raise UsageError("--library names Modelica libraries; an FMU file needs none")
        t0 = time.perf_counter()
        result = _simulate_fmu_file(args, params, events)
        stem = Path(args.model).stem
    else:
        options = routes.Options(stop_time=args.stop_time, start_time=args.start_time,
                                 interval=args.output_interval, tolerance=args.tolerance, max_step=args.max_step,
                                 params=params, outputs=args.output_variables, fmi_version=args.fmi_version,
                                 library_file=args.library or None)
        build = routes.prepare(args.model, args.route, options)  # so that the time below is the simulation's
        t0 = time.perf_counter()
        result = routes.simulate(build, args.route, options, events=events)
        stem = file_stem(args.model)
    seconds = time.perf_counter() - t0
    if args.output_file is not None:
        path = Path(args.output_file)
        path.parent.mkdir(parents=True, exist_ok=True)
    else:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        path = out / f"{stem}.{args.route}.csv"
    result.to_csv(path)
    for warning in result.warnings:
        print(f"{args.model}: {warning}", file=sys.stderr)
    span = result.time[-1] - result.time[0]
    # The cs route times its integration itself (without unpacking the FMU and reading its description).
    integration = result.stats.get("integration_seconds", seconds)
    print(f"{args.model} ({args.route}): {len(result.time)} points, {span:g} s of model time in {integration:.3f} s "
          f"(real-time factor {span / integration:.1f}; {seconds:.3f} s with set-up) -> {path}")
    if args.stats:
        for key, value in result.stats.items():
            print(f"  {key:28s} {value:g}")
    if events is not None:
        _print_step_limits(events)
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    if args.route == "openmodelica":
        return om_check.main(args.models or None, args.time_limit)

    libraries = args.library or None
    if args.models:
        models = args.models
    elif libraries:
        models = [c.name for lib in map(userlib.open_library, libraries)
                  for c in library.simulatable(userlib.classes(lib))]
    else:
        models = [c.name for c in library.simulatable_models()]
    failures = 0
    for k, model in enumerate(models, 1):
        prefix = f"[{k}/{len(models)}] {model}"
        print(f"{prefix} ...", end=" ", flush=True)
        try:
            spec = frontend.resolve(model, libraries)
            build = routes.prepare(spec, "fmu", routes.Options(library_file=libraries))
            assert build.fmu is not None
            model_exchange.check_valid(build.fmu)
            if spec.annotated:  # a model without an experiment annotation has nothing to run
                routes.simulate(build, "fmu")
            print("ok" + (" (cached)" if build.cached else f" ({build.seconds:.1f} s)"))
        except HarnessError as error:
            failures += 1
            print("FAILED")
            print(f"  {error}".replace("\n", "\n  "), file=sys.stderr)
    print(f"{len(models) - failures} passed, {failures} failed")
    return 1 if failures else 0


def cmd_lint(args: argparse.Namespace) -> int:

    return lint.main(args.root, args.rule or None)


def cmd_draw(args: argparse.Namespace) -> int:

    layers = ("icon", "diagram") if args.layer == "both" else (args.layer,)
    for model in args.models:
        for path in write(model, Path(args.out), layers, root=args.root):
            print(path)
    return 0


def cmd_demo(args: argparse.Namespace) -> int:

    ok = run_demo(Path(args.out), args.models or None)
    return 0 if ok is not False else 1


def _frame_rate(text: str) -> float:
    """``--fps``: a positive number of frames per second of model time."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"{text} frames per second: it must be a positive number")
    return value


def cmd_animate(args: argparse.Namespace) -> int:

    animation = animate(args.model, Path(args.out), route=args.route, library_file=args.library or None,
                        stop_time=args.stop_time, fps=args.fps, params=_params(args.param))
    print(f"{args.model}: {animation.kind} animation, {animation.frames} frames, {animation.bytes / 1e6:.2f} MB "
          f"in {animation.seconds:.1f} s -> {animation.path}")
    return 0


def cmd_regress(args: argparse.Namespace) -> int:

    models = args.models or regress.default_models()
    if args.update:
        for model in models:
            csv, changes = regress.update(model, route=args.route)
            worst = max(changes, key=lambda c: c.relative, default=None)
            moved = (f"largest change {worst.relative:.3g} of its range in {worst.signal} at t = {worst.at_time:g} s"
                     if worst else "new reference")
            print(f"{model}: {csv} ({moved})")
        return 0
    failed = 0
    print(f"{'model':58s} {'signals':>7s} {'largest difference (of range)':>30s}  status")
    for model in models:
        try:
            result = routes.simulate(model, args.route)
            outcome = regress.check(model, result)
        except HarnessError as error:
            failed += 1
            print(f"{model:58s} {'-':>7s} {'-':>30s}  ERROR: {error}")
            continue
        worst = outcome.largest
        cell = f"{worst.relative:.2e} {worst.signal}" if worst else "-"
        print(f"{model:58s} {len(outcome.signals):7d} {cell:>30s}  {'ok' if outcome.ok else 'FAILED'}")
        for failure in outcome.failures:
            print(f"    {failure}")
        for plot in plot_outside_tube(result, outcome.reference, outcome.failing, regress.TUBE_TOL, Path(args.plots)):
            print(f"    plot: {plot}")
        failed += not outcome.ok
    print(f"{len(models) - failed} of {len(models)} models within their reference's tube (tol {regress.TUBE_TOL:g})")
    return 1 if failed else 0


def cmd_sweep(args: argparse.Namespace) -> int:

    params: dict[str, str] = {}
    for pair in args.param:
        name, sep, values = pair.partition("=")
        if not sep or not name.strip():
            print(f"harness: --param expects NAME=VALUES, got {pair!r}", file=sys.stderr)
            return 2
        params[name.strip()] = values
    try:
        for name, values in params.items():
            sweep.parse_values(name, values)
    except sweep.SweepError as error:
        print(f"harness: {error}", file=sys.stderr)
        return 2
    try:
        table = sweep.sweep(args.model, params, out=args.out, samples=args.samples, method=args.method,
                            seed=args.seed, outputs=args.output, scheduler=args.scheduler, workers=args.workers,
                            stop_time=args.stop_time, library_file=args.library or None, plots=not args.no_plots)
    except KeyboardInterrupt:
        print(f"\nharness: sweep stopped; the finished cases are in {args.out}: run the same command to resume",
              file=sys.stderr)
        return 130
    failed = int((table["status"] != "ok").sum())
    print(f"{args.model}: {len(table)} cases ({failed} failed) -> {Path(args.out) / 'results.csv'}"
          + ("" if args.no_plots else f", plots in {Path(args.out) / 'plots'}"))
    return 0


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m harness", description="Build, simulate and check OmniWheels models.")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("list", help="list the simulatable models (those with an experiment annotation)")
    s.add_argument("--all", action="store_true", help="list every class of the library")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER",
                   help="list the models of this library of your own instead (repeatable)")
    s.set_defaults(run=cmd_list)
    s = sub.add_parser("build", help="build the FMI 2.0 and 3.0 FMUs of a model (Model Exchange and Co-Simulation, "
                                     "CVODE inside), cached as build/fmu-cache/<MODEL>-<key>.fmi2.fmu and .fmi3.fmu "
                                     "under a key of the sources and tools; use 'export' for one FMU where you want it")
    s.add_argument("model")
    s.add_argument("--force", action="store_true", help="rebuild even if cached")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.set_defaults(run=cmd_build)
    s = sub.add_parser("export", help="write one compiled FMU (Model Exchange + Co-Simulation, CVODE inside) and "
                                      "print its interfaces, inputs, outputs and parameters")
    s.add_argument("model")
    s.add_argument("--fmi-version", choices=["2.0", "3.0"], default="2.0")
    s.add_argument("--out", type=Path, default=None,
                   help="the FMU's path, or a folder for <MODEL>.fmu (default: build/fmu/<MODEL>.fmu)")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.set_defaults(run=cmd_export)
    s = sub.add_parser("info", help="what a master sees of a model's FMU or of an .fmu file: interfaces, inputs, "
                                    "outputs, parameters")
    s.add_argument("model", metavar="MODEL|FILE.fmu")
    s.add_argument("--fmi-version", choices=["2.0", "3.0"], default="3.0")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.set_defaults(run=cmd_info)
    s = sub.add_parser("simulate", help="simulate a model (or an .fmu file) and write its result as CSV")
    s.add_argument("model", metavar="MODEL|FILE.fmu")
    s.add_argument("--route", choices=routes.ROUTES, default=routes.DEFAULT_ROUTE,
                   help="; ".join(f"{name}: {text}" for name, text in routes.DESCRIPTIONS.items())
                   + f" (default: {routes.DEFAULT_ROUTE})")
    s.add_argument("--fmi-version", choices=["2.0", "3.0"], default="3.0", help="cs route: which compiled FMU")
    s.add_argument("--stats", action="store_true", help="print the solver's counters (fmu and cs routes)")
    s.add_argument("--step-limits", action="store_true",
                   help="cs route: print which states set the solver's steps (in each step the one with the largest "
                        "weighted local error; the run takes the same steps)")
    s.add_argument("--start-time", type=float, default=None, help="default: the experiment annotation's")
    s.add_argument("--stop-time", type=float, default=None, help="default: the experiment annotation's")
    s.add_argument("--output-interval", type=float, default=None, help="default: the experiment's Interval")
    s.add_argument("--tolerance", type=float, default=None)
    s.add_argument("--max-step", type=float, default=None, help="fmu/cs routes: bound on the solver step")
    s.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--start-value", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="as --param, in fmpy's spelling (repeatable)")
    s.add_argument("--output-variables", nargs="+", default=None, metavar="NAME",
                   help="fmu/cs routes: record only these variables (default: all)")
    s.add_argument("--output-file", default=None, metavar="FILE.csv", help="the result's path (instead of --out)")
    s.add_argument("--out", default="build/results", help="folder of <MODEL>.<route>.csv")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.set_defaults(run=cmd_simulate)
    s = sub.add_parser("check", help="build, validate and simulate every model")
    s.add_argument("models", nargs="*", help="default: every example (with --library: every model of those libraries)")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.add_argument("--route", choices=["fmu", "openmodelica"], default="fmu",
                   help="openmodelica: simulate each model in omc (its default settings) and compare it with the fmu "
                        "route (2e-3 of range over +-2 output intervals, event rows as left/right limits), a table")
    s.add_argument("--time-limit", type=float, default=om_check.TIME_LIMIT,
                   help="openmodelica: seconds allowed for each model's omc process: translation, compilation "
                        f"and simulation (default {om_check.TIME_LIMIT:g})")
    s.set_defaults(run=cmd_check)
    s = sub.add_parser("lint", help="check the library's rules (documentation, units, diagrams, ...); "
                                    "prints path:line: rule: message")
    s.add_argument("--library", "--root", dest="root", type=Path, default=None, metavar="FOLDER",
                   help="library folder (default: the OmniWheels library)")
    s.add_argument("--rule", action="append", default=[], help="run only this rule (repeatable)")
    s.set_defaults(run=cmd_lint)
    s = sub.add_parser("draw", help="render a class's icon and diagram to SVG from its graphical annotations")
    s.add_argument("models", nargs="+", metavar="MODEL")
    s.add_argument("--layer", choices=["icon", "diagram", "both"], default="both")
    s.add_argument("--out", default="build/draw", help="folder for <MODEL>.<layer>.svg (default build/draw)")
    s.add_argument("--library", "--root", dest="root", type=Path, default=None, metavar="FOLDER",
                   help="library folder (default: the OmniWheels library)")
    s.set_defaults(run=cmd_draw)
    s = sub.add_parser("regress", help="compare the examples with their reference results (csv-compare tube)")
    s.add_argument("models", nargs="*", help="default: every example")
    s.add_argument("--update", action="store_true",
                   help="rewrite the reference(s), simulated 100x tighter than the experiment, and say what moved")
    s.add_argument("--route", choices=["fmu", "cs"], default="fmu")
    s.add_argument("--plots", default="build/regress", help="where the plots of failing signals go")
    s.set_defaults(run=cmd_regress)
    s = sub.add_parser("animate", help="write an HTML page that plays a platform run (top view) or a wheel rig "
                                       "(Figure 8a: side and top view of the wheel)")
    s.add_argument("model")
    s.add_argument("--route", choices=["cs", "fmu"], default="cs")
    s.add_argument("--out", default="build/animate", help="folder for <MODEL>.html (default build/animate)")
    s.add_argument("--fps", type=_frame_rate, default=100.0, help="frames per second of model time (default 100)")
    s.add_argument("--stop-time", type=float, default=None)
    s.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.set_defaults(run=cmd_animate)
    s = sub.add_parser("sweep", help="a parameter study on Dask (a local cluster by default): a table and plots",
                       description="Run MODEL's compiled Co-Simulation FMU for a grid or samples of parameters on "
                                   "Dask workers. VALUES: 1,2,3 (a list), lo:hi:n (n values, a grid), lo:hi (a range "
                                   "for --samples), x... (factors of the default). Resumes in the same --out.")
    s.add_argument("model")
    s.add_argument("--param", action="append", required=True, metavar="NAME=VALUES",
                   help="a parameter to sweep (repeatable); * in NAME matches a part of a name between dots")
    s.add_argument("--samples", type=int, default=None, metavar="N", help="N samples of the lo:hi ranges")
    s.add_argument("--method", choices=["lhs", "random"], default="lhs",
                   help="sampling: Latin hypercube (default) or uniform random")
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--output", action="append", default=[], metavar="NAME",
                   help="record NAME.final, NAME.min, NAME.max of this variable (repeatable)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a running Dask scheduler (tcp://host:port)")
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="worker processes of the local cluster (default: one per core)")
    s.add_argument("--stop-time", type=float, default=None, help="default: the experiment annotation's")
    s.add_argument("--library", type=Path, action="append", default=[], metavar="FILE|FOLDER", help=LIBRARY_HELP)
    s.add_argument("--no-plots", action="store_true")
    s.add_argument("--out", required=True, help="output folder (results.csv, plots/); a sweep resumes in it")
    s.set_defaults(run=cmd_sweep)
    s = sub.add_parser("demo", help="build the example FMUs, simulate, write plots and a report")
    s.add_argument("models", nargs="*")
    s.add_argument("--out", default="build/demo")
    s.set_defaults(run=cmd_demo)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return int(args.run(args))
    except UsageError as error:
        print(f"harness {args.command}: {error}", file=sys.stderr)
        return 2
    except HarnessError as error:
        print(f"harness: {error}", file=sys.stderr)
        return 1
