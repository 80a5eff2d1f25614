"""One source for what each example plots and compares: its comparisonSignals.txt (harness.modelica.examples).

The demo's plots (harness.outputs.report), the regression run (harness.checks.regress) and the
lint rule ``example-signals`` all read the one listing; these tests check that
they agree on every example, that no listing is left of an example that is
gone, and that the lint rule catches an example without one.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from harness.checks import regress
from harness.modelica import examples, library, lint

EXAMPLES = regress.default_models()


def _short(model: str) -> str:
    return model.rsplit(".", 1)[-1]


@pytest.mark.parametrize("model", EXAMPLES, ids=_short)
def test_the_demo_plots_what_regress_compares(model: str) -> None:
    reference, compared = regress.load_reference(model)
    plotted = examples.signals_of(model, states=("a state the listing overrides",))
    assert plotted == tuple(compared)
    assert all(signal in reference for signal in plotted)  # columns of the reference the model made


def test_every_listing_is_that_of_an_example() -> None:
    listed = {path.parent.relative_to(examples.REFERENCE_ROOT).as_posix().replace("/", ".")
              for path in examples.REFERENCE_ROOT.rglob(examples.LISTING)}
    assert listed == set(EXAMPLES)


def test_an_example_without_a_listing_shows_its_first_states() -> None:
    states = [f"x{i}" for i in range(9)]
    assert examples.signals_of("Lib.Examples.Unlisted", states) == tuple(states[:examples.DEFAULT_SIGNALS])


LIBRARY = '''package Lib "A library with reference results"
  package Examples "Examples"
    model Run "An example"
      Real x(start=1, fixed=true) "State";
    equation
      der(x) = -x;
      annotation (experiment(StartTime=0, StopTime=1, Interval=0.01, Tolerance=1e-6));
    end Run;
  end Examples;
end Lib;
'''


@pytest.mark.parametrize("listing", [None, "x\n", "time\n", "time\nx\n"], ids=["missing", "no-time", "no-signal",
                                                                             "good"])
def test_lint_wants_a_listing_for_every_example(listing: str | None, tmp_path: Path) -> None:
    root = tmp_path / "Lib"
    root.mkdir()
    (root / "package.mo").write_text(LIBRARY, encoding="utf-8")
    folder = examples.reference_dir("Lib.Examples.Run", tmp_path / "ReferenceResults")
    folder.mkdir(parents=True)
    if listing is not None:
        (folder / examples.LISTING).write_text(listing, encoding="utf-8")
    found = lint.lint(root, ["example-signals"])
    if listing == "time\nx\n":
        assert found == []
        return
    assert len(found) == 1 and found[0].path == root / "package.mo" and found[0].line == 3
    expected = "regress --update Lib.Examples.Run" if listing is None else "malformed comparisonSignals.txt"
    assert expected in found[0].message


def test_lint_asks_nothing_of_a_library_without_reference_results(tmp_path: Path) -> None:
    root = tmp_path / "Lib"
    root.mkdir()
    (root / "package.mo").write_text(LIBRARY, encoding="utf-8")
    assert lint.lint(root, ["example-signals"]) == []
    assert lint.lint(library.LIBRARY_ROOT, ["example-signals"]) == []
