"""Benchmark: real-time factors of the simulation routes (``make bench``).

Prints, per model, the best of ``--repeat`` wall-clock times of Rumoca's
native simulation, of the FMU route (the FMU built beforehand, so that
only integration is timed) and of the cs route (the compiled Co-Simulation
FMU's own CVODE; the integration as the route times it), the real-time factor
of each (model time / wall time; above 1 is faster than real time) and the
ratio fmu/native.  Speed is measured
here, never asserted in the tests: a busy machine would make such tests flaky.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass

from harness import library, native
from harness.errors import HarnessError
from harness.cosim import simulate_cs
from harness.fmu import build_compiled, build_fmu
from harness.simulate import SolverOptions, simulate_fmu


@dataclass
class Timing:
    model: str
    model_time: float
    build_s: float
    native_s: float | None
    fmu_s: float
    cs_s: float
    cs_build_s: float

    @property
    def native_rtf(self) -> float | None:
        return None if self.native_s is None else self.model_time / self.native_s

    @property
    def fmu_rtf(self) -> float:
        return self.model_time / self.fmu_s

    @property
    def cs_rtf(self) -> float:
        return self.model_time / self.cs_s


def _best(run, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - t0)
    return best


def measure(model: str, repeat: int = 3) -> Timing:
    exp = native.experiment_of(model)
    t0 = time.perf_counter()
    info = build_fmu(model)
    build_s = time.perf_counter() - t0 if not info.cached else info.seconds
    options = SolverOptions(exp.start_time, exp.stop_time, exp.interval, exp.rtol)
    fmu_s = _best(lambda: simulate_fmu(info.fmu, options, model=model), repeat)
    compiled = build_compiled(model)
    cs_s = min(simulate_cs(compiled.fmu("3.0"), options, model=model).stats["integration_seconds"]
               for _ in range(repeat))
    try:
        native.load(model)  # compile once, time the simulation only
        native_s: float | None = _best(lambda: native.simulate(model), repeat)
    except HarnessError:
        native_s = None  # e.g. a DAE of index above one, which Rumoca's simulator does not reduce
    return Timing(model, exp.stop_time - exp.start_time, build_s, native_s, fmu_s, cs_s, compiled.seconds)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.bench", description=__doc__.splitlines()[0])
    p.add_argument("models", nargs="*", help="default: every simulatable model")
    p.add_argument("--repeat", type=int, default=3)
    args = p.parse_args(argv)
    models = args.models or [c.name for c in library.simulatable_models()]
    print(f"{'model':58s} {'T/s':>6s} {'native s':>9s} {'RTF':>8s} {'fmu s':>8s} {'RTF':>8s} {'fmu/native':>10s}"
          f" {'cs s':>8s} {'RTF':>8s}")
    failures = 0
    for model in models:
        try:
            t = measure(model, args.repeat)
        except HarnessError as error:
            failures += 1
            print(f"{model:58s} failed: {error}")
            continue
        if t.native_s is None:
            native_cells = f"{'-':>9s} {'-':>8s}"
            ratio = f"{'-':>10s}"
        else:
            native_cells = f"{t.native_s:9.3f} {t.native_rtf:8.1f}"
            ratio = f"{t.fmu_s / t.native_s:10.2f}"
        print(f"{model:58s} {t.model_time:6.2f} {native_cells} {t.fmu_s:8.3f} {t.fmu_rtf:8.1f} {ratio}"
              f" {t.cs_s:8.4f} {t.cs_rtf:8.1f}  (build {t.build_s:.2f} s, compiled {t.cs_build_s:.2f} s)")
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
