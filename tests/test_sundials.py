"""The CVODE inside the compiled FMUs: built from Debian's sources at -O2, the results of Debian's -O0 archive.

Optimisation may change the speed, not the numbers: every verification model,
built once against each library and run through the cs route at a tight
tolerance, gives the same signals within 1e-10 of their ranges and the same
solver path (steps, right-hand sides, Jacobians, events).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from harness.compiler import build_compiled, frontend, sundials
from harness.modelica import library
from harness.result import Result, compare
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import SolverOptions

VERIFICATION = [c.name for c in library.simulatable_models() if c.name.startswith("OmniWheels.Verification.")]
TIGHT = 1e-10
SAME = 1e-10  # of each signal's range
PATH_COUNTERS = ("steps", "rhsEvaluations", "jacobianEvaluations", "events")


def _text_bytes(archive: Path) -> int:
    """Machine code in a static archive (``size``'s text column summed over its members)."""
    lines = subprocess.run(["size", str(archive)], capture_output=True, text=True, check=True).stdout.splitlines()
    return sum(int(line.split()[0]) for line in lines[1:])


def _run(fmus: dict[str, Path], model: str) -> Result:
    t0, t1, dt, rtol = frontend.experiment_of(model).resolve(None, None, None, TIGHT)
    return simulate_cs(fmus["3.0"], SolverOptions(t0, t1, dt, rtol), model=model)


@pytest.fixture(scope="session")
def optimised() -> sundials.Sundials:
    return sundials.ensure()


@pytest.fixture(scope="session")
def unoptimised_fmus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, dict[str, Path]]:
    """Each verification model's compiled FMUs linked against Debian's -O0 archive (a cache of their own)."""
    debian = sundials.debian_archive()
    cache = tmp_path_factory.mktemp("fmus-cvode-O0")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(sundials, "ensure", lambda directory=None: debian)
        return {m: build_compiled(m, cache_dir=cache).fmus for m in VERIFICATION}


def test_the_fmus_link_an_optimised_cvode(optimised: sundials.Sundials) -> None:
    assert optimised.optimised, "the -O2 build fell back to Debian's -O0 archive (see the warning for why)"
    assert optimised.version == sundials.VERSION
    assert "-O2" in sundials.build_record()["c_flags"]
    assert optimised.license is not None and "BSD 3-Clause" in optimised.license.read_text()
    # -O0 code keeps every variable on the stack: the optimised archive is markedly smaller.
    assert _text_bytes(optimised.cvode_library) < 0.8 * _text_bytes(sundials.debian_archive().cvode_library)


@pytest.mark.parametrize("model", VERIFICATION, ids=lambda m: m.rsplit(".", 1)[-1])
def test_optimised_cvode_gives_the_results_of_the_unoptimised(
        model: str, optimised: sundials.Sundials, unoptimised_fmus: dict[str, dict[str, Path]]) -> None:
    assert optimised.optimised
    fast = _run(build_compiled(model).fmus, model)
    slow = _run(unoptimised_fmus[model], model)
    failures = compare(fast, slow, tol=SAME)
    assert not failures, f"{model}: -O2 and -O0 CVODE differ:\n" + "\n".join(failures[:10])
    assert {k: fast.stats[k] for k in PATH_COUNTERS} == {k: slow.stats[k] for k in PATH_COUNTERS}


def test_without_cmake_the_fmus_fall_back_to_debians_archive_saying_why(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    sundials.debian_archive()  # unpacked once, as a fresh machine would on the fallback
    which = shutil.which
    monkeypatch.setattr(shutil, "which", lambda name: None if name == "cmake" else which(name))
    with pytest.warns(sundials.SundialsFallbackWarning, match=r"apt-get install cmake"):
        found = sundials.ensure(tmp_path / "sundials-O2")
    assert not found.optimised and found.cvode_library == sundials.debian_archive().cvode_library
    assert not (tmp_path / "sundials-O2").exists()


def test_the_fmus_carry_the_licences_and_name_their_cvode(unoptimised_fmus: dict[str, dict[str, Path]]) -> None:
    """CVODE's BSD licence asks for its text beside a binary that holds its code; the cache key says which
    CVODE an FMU links, so an FMU built on Debian's -O0 archive is never taken for an -O2 one."""
    import zipfile

    for model in VERIFICATION:
        optimised = build_compiled(model).fmus
        for version in ("2.0", "3.0"):
            with zipfile.ZipFile(optimised[version]) as z:
                names = set(z.namelist())
                assert {"documentation/licenses/SUNDIALS.txt", "documentation/licenses/OmniWheels.txt"} <= names
                text = z.read("documentation/licenses/SUNDIALS.txt").decode()
                assert "BSD 3-Clause" in text and "Lawrence Livermore" in text
            assert optimised[version].name != unoptimised_fmus[model][version].name
