"""Tests of the library scanner: class discovery, annotations, structure, connectors."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from harness.errors import HarnessError, UnknownModelError
from harness.modelica import library
from harness.modelica.scan import Experiment, parse_experiment, scan_source

KNOWN = {
    "OmniWheels": "package",
    "OmniWheels.Interfaces": "package",
    "OmniWheels.Verification": "package",
    "OmniWheels.Units": "package",
    "OmniWheels.Interfaces.Frame": "connector",
    "OmniWheels.Interfaces.Flange_a": "connector",
    "OmniWheels.Verification.InertiaConstantTorque": "model",
    "OmniWheels.Verification.PlanarSpringDamper": "model",
    "OmniWheels.Verification.NonlinearAlgebraicLoop": "model",
    "OmniWheels.Verification.BouncingBall": "model",
    "OmniWheels.Verification.ShortContact": "model",
}
VERIFICATION_MODELS = [n for n, k in KNOWN.items() if k == "model"]

BALANCE = library.connector_balance()


# --- discovery -------------------------------------------------------------------


@pytest.mark.parametrize("name", list(KNOWN), ids=list(KNOWN))
def test_known_class_found(name: str) -> None:
    cls = library.get_class(name)
    assert cls.name == name
    assert cls.kind == KNOWN[name]
    assert cls.path.is_file()


@pytest.mark.parametrize("name", VERIFICATION_MODELS, ids=VERIFICATION_MODELS)
def test_verification_model_is_simulatable(name: str) -> None:
    assert name in [c.name for c in library.simulatable_models()]
    exp = library.get_class(name).experiment
    assert exp is not None and exp.stop_time > exp.start_time


def test_simulatable_models_are_non_partial_models_with_experiment() -> None:
    models = library.simulatable_models()
    assert models, "no simulatable model found"
    for cls in models:
        assert cls.kind in ("model", "block") and not cls.partial and cls.experiment is not None


def test_unknown_model_suggests_close_match() -> None:
    with pytest.raises(UnknownModelError) as info:
        library.get_class("OmniWheels.Verification.InertiaConstantTorqe")
    message = str(info.value)
    assert "OmniWheels.Verification.InertiaConstantTorqe" in message
    assert "OmniWheels.Verification.InertiaConstantTorque" in info.value.suggestions
    assert "did you mean" in message
    assert isinstance(info.value, HarnessError)


def test_unknown_bare_name_suggests_qualified_name() -> None:
    with pytest.raises(UnknownModelError) as info:
        library.get_class("BouncingBall")
    assert "OmniWheels.Verification.BouncingBall" in info.value.suggestions


# --- the scanner on inline text -------------------------------------------------

SCAN_SOURCE = '''within A.B;
package P "outer \\"package\\""
  // model InComment end InComment;
  /* block InBlockComment
     end InBlockComment; */
  encapsulated partial model Base "a base"
    annotation(Documentation(info="<html>model InString end InString;</html>"));
  end Base;
  connector RealIn = input Real "causal";
  type Len = Real(final unit="m") "length";
  model M
    Real x(start=1, fixed=true);
    replaceable model Sub = Base;
  protected
    record R
      Real a;
    end R;
  equation
    if x > 0 then der(x) = -x; else der(x) = 0; end if;
    annotation(experiment(StopTime=3));
  end M;
end P;
'''


def test_scan_source_finds_classes_and_prefixes() -> None:
    classes = {c.name: c for c in scan_source(SCAN_SOURCE, "P.mo")}
    assert set(classes) == {
        "A.B.P",
        "A.B.P.Base",
        "A.B.P.RealIn",
        "A.B.P.Len",
        "A.B.P.M",
        "A.B.P.M.Sub",
        "A.B.P.M.R",
    }
    assert classes["A.B.P"].description == 'outer "package"'
    base = classes["A.B.P.Base"]
    assert base.partial and base.kind == "model" and "encapsulated" in base.prefixes
    assert classes["A.B.P.RealIn"].short and classes["A.B.P.RealIn"].kind == "connector"
    assert classes["A.B.P.RealIn"].description == "causal"
    assert classes["A.B.P.Len"].description == "length"
    assert classes["A.B.P.M.R"].protected and not classes["A.B.P.M"].protected
    assert classes["A.B.P.M"].experiment == Experiment(stop_time=3.0)
    assert classes["A.B.P"].experiment is None  # the nested class's annotation is not the package's


EXPERIMENTS = [
    ("annotation(experiment(StopTime=10))", Experiment(0.0, 10.0, None, None)),
    (
        "annotation(experiment(StartTime=1, StopTime=2.5, Interval=1e-3, Tolerance=1e-08))",
        Experiment(1.0, 2.5, 1e-3, 1e-8),
    ),
    ("annotation(Icon(), experiment(Tolerance = 1e-6, StopTime = 5))", Experiment(0.0, 5.0, None, 1e-6)),
    ('annotation(experiment(StopTime=4, __Dymola_Algorithm="Dassl"))', Experiment(0.0, 4.0, None, None)),
    ("annotation(experiment())", Experiment()),
    ("annotation(Documentation(info=\"<html>experiment(StopTime=9)</html>\"))", None),
    ("// annotation(experiment(StopTime=9))", None),
]


@pytest.mark.parametrize("text,expected", EXPERIMENTS, ids=[f"case{i}" for i in range(len(EXPERIMENTS))])
def test_parse_experiment(text: str, expected: Experiment | None) -> None:
    assert parse_experiment(text) == expected


def test_experiment_defaults() -> None:
    exp = Experiment(start_time=0.0, stop_time=2.0)
    assert exp.output_interval == pytest.approx(2.0 / 500)
    assert exp.rtol == 1e-6
    assert Experiment(interval=0.1, tolerance=1e-9).output_interval == 0.1
    assert Experiment(interval=0.1, tolerance=1e-9).rtol == 1e-9


# --- connectors -------------------------------------------------------------------


def test_library_has_connectors() -> None:
    assert "OmniWheels.Interfaces.Frame" in BALANCE
    assert "OmniWheels.Interfaces.Flange_a" in BALANCE


def test_balance_counter_detects_unbalance(write_mo) -> None:
    path = write_mo(
        "C",
        '''package C
  type Force = Real(unit="N");
  type Pos3 = Real[3](each unit="m");
  connector Good
    Pos3 r;
    flow Force f[n];
    parameter Integer n = 3;
  end Good;
  connector Derived extends Good; end Derived;
  connector Bad
    Good g;
    Real extra;
    flow Real t[2, 1];
  end Bad;
  connector Alias = Good;
  connector Out = output Real;
end C;
''',
    )
    balance = library.connector_balance(path.parent)
    assert balance["C.Good"] == (3, 3)
    assert balance["C.Derived"] == (3, 3)
    assert balance["C.Alias"] == (3, 3)
    assert balance["C.Bad"] == (5, 4) and not balance["C.Bad"].balanced
    assert balance["C.Out"].causal


# --- documentation and structure -----------------------------------------------------


# Documentation of every public class, package.order, complete experiment annotations and balanced
# connectors are lint rules (documentation, package-order, experiment, connector-balance), run on the
# library by tests/test_lint.py::test_library_passes_lint and by make test itself; tests/test_lint.py
# shows that each rule catches its defect. Here: the layout the lint does not check.


def test_every_library_folder_is_a_package() -> None:
    for folder in [library.LIBRARY_ROOT, *library.LIBRARY_ROOT.rglob("*")]:
        if folder.is_dir() and folder.name != "Resources" and "Resources" not in folder.parts:
            assert (folder / "package.mo").is_file(), f"{folder} has no package.mo"


@pytest.mark.parametrize(
    "path",
    sorted(library.LIBRARY_ROOT.rglob("*.mo")),
    ids=[p.relative_to(library.LIBRARY_ROOT).as_posix() for p in sorted(library.LIBRARY_ROOT.rglob("*.mo"))],
)
def test_file_defines_the_class_it_is_named_after(path: Path) -> None:
    rel = path.relative_to(library.LIBRARY_ROOT.parent).with_suffix("")
    expected = ".".join(rel.parts[:-1]) if path.name == "package.mo" else ".".join(rel.parts)
    names = [c.name for c in scan_source(path.read_text(encoding="utf-8"), path)]
    assert names and names[0] == expected, \
        f"{path} should define {expected} (with the matching 'within'), found {names[:1]}"


# --- source hash ------------------------------------------------------------------------


def test_source_hash_tracks_changes(tmp_path: Path) -> None:
    copy = tmp_path / "OmniWheels"
    shutil.copytree(library.LIBRARY_ROOT, copy)
    assert library.source_hash(copy) == library.source_hash()
    (copy / "package.order").write_text((copy / "package.order").read_text() + "\n", encoding="utf-8")
    assert library.source_hash(copy) != library.source_hash()


# Units on every Real parameter and variable: the 'unit' rule of harness.modelica.lint (tests/test_lint.py).


def test_the_readmes_pictures_are_in_the_repository() -> None:
    """A new user on the repository page sees every picture: none points into the git-ignored build/."""

    root = library.REPO_ROOT
    text = (root / "README.md").read_text(encoding="utf-8")
    pictures = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert pictures
    missing = [p for p in pictures if p.startswith("build/") or not (root / p).is_file()]
    assert not missing, f"README pictures not in the repository: {missing}"
