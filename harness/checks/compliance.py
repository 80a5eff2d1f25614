"""Run the Modelica Association's compliance suite through the harness's command line.

The suite (github.com/modelica/Modelica-Compliance) is another project's code
and is not part of this repository: point this runner at a checkout of it.
Each test is a class carrying ``__ModelicaAssociation(TestCase(shouldPass =
...))``; most valid ones check their own values with ``assert``.  Every test is
copied into a minimal library of its own (the suite's top package, ``Icons``,
``Util``, the enclosing packages and the test's file) and simulated as a new
user would, ``python -m harness simulate <test> --route <route> --library
<its package.mo>``, in a subprocess with a time limit, so that a crash or a
hang of one test is recorded and does not stop the run.

A valid test passes when the simulation exits 0; an invalid one
(``shouldPass = false``) when it is rejected with a harness error (exit 1).
A signal, a Python traceback or the time limit is a *crash* either way.

    python -m harness.checks.compliance PATH/ModelicaCompliance --route fmu --out build/compliance/fmu.jsonl
    python -m harness.checks.compliance --report build/compliance/fmu.jsonl build/compliance/native.jsonl

Results are appended to a JSON-lines file, one test a line; a rerun skips the
tests already in it (``--redo`` runs them again).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path

from harness.modelica.scan import LibraryScanError, annotations, read_source, scan_source

_TESTCASE = re.compile(r"__ModelicaAssociation\s*\(\s*TestCase\s*\(\s*shouldPass\s*=\s*(true|false)")
TIMEOUT_SECONDS = 300.0


@dataclass(frozen=True)
class Case:
    """One test of the suite: its class, its file and whether a tool must accept it."""

    name: str
    file: str  # relative to the suite's top package folder
    should_pass: bool

    @property
    def chapter(self) -> str:
        parts = self.name.split(".")
        return parts[1] if len(parts) > 2 else "(top)"


@dataclass
class Outcome:
    case: Case
    route: str
    status: str  # "ok", "rejected", "crash", "timeout"
    passed: bool
    seconds: float
    message: str


def discover(root: Path) -> list[Case]:
    """Every test class below ``root`` (the suite's ``ModelicaCompliance`` folder), sorted by name."""
    root = Path(root)
    cases = []
    for path in sorted(root.rglob("*.mo")):
        text = read_source(path)
        if "__ModelicaAssociation" not in text:
            continue
        try:
            classes = scan_source(text, path)
        except LibraryScanError as error:
            print(f"skipped: {error}", file=sys.stderr)
            continue
        for cls in classes:
            m = _TESTCASE.search(" ".join(annotations(_annotation_text(text, cls.offset, cls.body))))
            if m and cls.short_name != "Template":
                cases.append(Case(cls.name, path.relative_to(root).as_posix(), m.group(1) == "true"))
    return sorted(cases, key=lambda c: c.name)


def _annotation_text(text: str, offset: int, body: str) -> str:
    """The class's own text with the string contents restored (the masked body blanks them)."""
    own = text[offset:offset + len(body)]
    return "".join(o if b != " " or o == "\n" else " " for o, b in zip(own, body, strict=False)) if own else body


def prepare(root: Path, case: Case, workdir: Path) -> Path:
    """A library of the suite's top package, its helpers and the one test; returns its package.mo."""
    top = workdir / root.name
    top.mkdir(parents=True, exist_ok=True)
    for helper in ("package.mo", "Icons.mo", "Util.mo"):
        if (root / helper).exists():
            shutil.copy2(root / helper, top / helper)
    rel = Path(case.file)
    folder = root
    for part in rel.parts[:-1]:
        folder = folder / part
        (top / folder.relative_to(root)).mkdir(parents=True, exist_ok=True)
        if (folder / "package.mo").exists():
            shutil.copy2(folder / "package.mo", top / folder.relative_to(root) / "package.mo")
    shutil.copy2(root / rel, top / rel)
    if (root / "Resources").is_dir() and not (top / "Resources").exists():
        os.symlink(root / "Resources", top / "Resources")
    return top / "package.mo"


def _first_lines(text: str, n: int = 6) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    return "\n".join(lines[:n])[:1500]


def run_case(root: Path, case: Case, route: str, *, harness_root: Path, timeout: float = TIMEOUT_SECONDS) -> Outcome:
    """Simulate one test on ``route`` with the harness found in ``harness_root``."""
    with tempfile.TemporaryDirectory(prefix="omniwheels-compliance-") as tmp:
        package = prepare(root, case, Path(tmp))
        cmd = [sys.executable, "-m", "harness", "simulate", case.name, "--route", route,
               "--library", str(package), "--out", str(Path(tmp) / "out")]
        env = dict(os.environ, PYTHONPATH=str(harness_root))
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(cmd, cwd=harness_root, env=env, capture_output=True, text=True,
                                  timeout=timeout)
        except subprocess.TimeoutExpired:
            return Outcome(case, route, "timeout", False, time.perf_counter() - t0, f"no result after {timeout:g} s")
        seconds = time.perf_counter() - t0
    output = proc.stderr + proc.stdout
    if proc.returncode < 0 or proc.returncode > 2 or "Traceback (most recent call last)" in output:
        how = f"signal {-proc.returncode}" if proc.returncode < 0 else f"exit {proc.returncode}"
        tail = "\n".join(output.strip().splitlines()[-8:])
        return Outcome(case, route, "crash", False, seconds, f"{how}: {tail}"[:2000])
    if proc.returncode == 0:
        return Outcome(case, route, "ok", case.should_pass, seconds, "")
    return Outcome(case, route, "rejected", not case.should_pass, seconds, _first_lines(proc.stderr or proc.stdout))


def _load(path: Path) -> list[dict]:
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


def report(rows: list[dict], title: str = "") -> str:
    """Pass counts per chapter: valid tests passed, invalid tests rejected, crashes (the last run of each test)."""
    latest = {(r["case"]["name"], r["route"]): r for r in rows}
    by: dict[str, Counter] = defaultdict(Counter)
    for r in latest.values():
        chapter = r["case"]["name"].split(".")[1]
        c = by[chapter]
        kind = "valid" if r["case"]["should_pass"] else "invalid"
        c[kind] += 1
        c[f"{kind}_passed"] += int(r["passed"])
        c["crash"] += int(r["status"] in ("crash", "timeout"))
    lines = [title] if title else []
    lines.append(f"{'chapter':16s} {'valid passed':>14s} {'invalid rejected':>17s} {'crashes':>8s}")
    total: Counter = Counter()
    for chapter in sorted(by):
        c = by[chapter]
        total.update(c)
        lines.append(f"{chapter:16s} {c['valid_passed']:>6d} of {c['valid']:<5d} {c['invalid_passed']:>8d} of "
                     f"{c['invalid']:<5d} {c['crash']:>8d}")
    lines.append(f"{'total':16s} {total['valid_passed']:>6d} of {total['valid']:<5d} {total['invalid_passed']:>8d} of "
                 f"{total['invalid']:<5d} {total['crash']:>8d}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m harness.checks.compliance", description=__doc__.split("\n\n")[0])
    p.add_argument("suite", nargs="?", type=Path, help="the suite's ModelicaCompliance folder")
    p.add_argument("--route", choices=["fmu", "cs", "native"], default="fmu")
    p.add_argument("--out", type=Path, help="JSON-lines file of outcomes (appended; done tests are skipped)")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--only", action="append", default=[], help="run tests whose name contains this (repeatable)")
    p.add_argument("--valid-only", action="store_true", help="only the tests with shouldPass = true")
    p.add_argument("--names", type=Path, help="only the tests named in this file (one a line)")
    p.add_argument("--redo", action="store_true", help="run tests again that the output file already has")
    p.add_argument("--timeout", type=float, default=TIMEOUT_SECONDS)
    p.add_argument("--harness-root", type=Path, default=Path(__file__).resolve().parents[2],
                   help="the checkout whose harness runs the tests (default: this one)")
    p.add_argument("--report", nargs="+", type=Path, help="print the per-chapter table of these outcome files")
    args = p.parse_args(argv)
    if args.report:
        for path in args.report:
            print(report(_load(path), str(path)))
            print()
        return 0
    if args.suite is None:
        p.error("the suite's folder is needed")
    root = args.suite.resolve()
    cases = discover(root)
    if args.only:
        cases = [c for c in cases if any(o in c.name for o in args.only)]
    if args.valid_only:
        cases = [c for c in cases if c.should_pass]
    if args.names:
        wanted = set(args.names.read_text(encoding="utf-8").split())
        cases = [c for c in cases if c.name in wanted]
    done: set[str] = set()
    if args.out and not args.redo:
        done = {r["case"]["name"] for r in _load(args.out) if r["route"] == args.route}
    todo = [c for c in cases if c.name not in done]
    print(f"{len(cases)} tests, {len(todo)} to run on route {args.route}", file=sys.stderr)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
    results: list[Outcome] = []

    def one(case: Case) -> Outcome:
        return run_case(root, case, args.route, harness_root=args.harness_root.resolve(), timeout=args.timeout)

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for k, outcome in enumerate(pool.map(one, todo), 1):
            results.append(outcome)
            mark = "pass" if outcome.passed else "FAIL"
            print(f"[{k}/{len(todo)}] {mark} {outcome.status:8s} {outcome.seconds:6.1f} s {outcome.case.name}",
                  file=sys.stderr, flush=True)
            if args.out:
                with args.out.open("a", encoding="utf-8") as f:
                    row = asdict(outcome)
                    f.write(json.dumps(row) + "\n")
    rows = _load(args.out) if args.out else [asdict(o) for o in results]
    print(report([r for r in rows if r["route"] == args.route], f"route {args.route}"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
