"""The defects of issue 11, each reproduced by a model of our own and checked against a closed form.

Wrong numbers (a matrix power), NaN and infinity reported as success, a
relation that alias elimination leaves constant, quoted identifiers, the
source scanner (quoted names, a byte-order mark), a compiler crash, on every
route where the model runs.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness.compiler import frontend
from harness.errors import CompileError, SimulationError
from harness.modelica import library, userlib
from harness.modelica.scan import scan_source
from harness.result import Result
from harness.routes import native

REPO = Path(__file__).resolve().parents[1]
PACKAGE = r"""package Defects "Models for the defects of issue 11, each with a closed form"
  model MatrixPower "A^0 is the identity, A^k the k-fold matrix product"
    parameter Real A[2, 2] = [1, 2; 3, 4];
    Real P0[2, 2] = A^0*time;
    Real P1[2, 2] = A^1*time;
    Real P2[2, 2] = A^2*time;
    Real P3[2, 2] = A^3*time;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end MatrixPower;
  model InvalidSqrt "sqrt of a negative argument from t = 0.5 on"
    Real r = sqrt(0.5 - time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InvalidSqrt;
  model InvalidLog "log of zero at t = 0.5, of a negative argument after"
    Real r = log(0.5 - time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InvalidLog;
  model InvalidLog10 "log10 of a negative argument after t = 0.5"
    Real r = log10(0.5 - time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InvalidLog10;
  model InvalidAsin "asin of an argument above 1 after t = 0.5"
    Real r = asin(0.5 + time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InvalidAsin;
  model InvalidAcos "acos of an argument above 1 after t = 0.5"
    Real r = acos(0.5 + time);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end InvalidAcos;
  model NotFiniteState "a derivative that is not finite from the start"
    Real x(start = 0, fixed = true);
  equation
    der(x) = sqrt(x - 1);
    annotation(experiment(StopTime = 1, Interval = 0.01));
  end NotFiniteState;
  model ConstantRelation "a relation that alias elimination leaves constant (a = 1): no zero crossing"
    Real a;
    Real b;
    Real y;
  equation
    a = 1;
    b = a;
    y = if b > 0.5 then 2*time else -time;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end ConstantRelation;
  model 'quoted model' "a class and variables with quoted names"
    Real 'x y'(start = 1, fixed = true);
    Real 'a\'b' = 2*'x y';
  equation
    der('x y') = -'x y';
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end 'quoted model';
  function checked "the square root of an argument that must be positive"
    input Real u;
    output Real y;
  algorithm
    assert(u > 0, "u must be positive, got " + String(u));
    y := sqrt(u);
  end checked;
  model FunctionAssert "checked(1 - time): its assert fails as time passes 1"
    Real y = checked(1.0 - time);
    annotation(experiment(StopTime = 2, Interval = 0.01));
  end FunctionAssert;
  model GuardedCall "a branch under a false constant condition is never evaluated: its assert never fails"
    parameter Boolean use = false;
    Real y = if use then checked(-1) else 2*time;
    annotation(experiment(StopTime = 1, Interval = 0.1));
  end GuardedCall;
end Defects;
"""


@pytest.fixture(scope="module")
def defects(write_shared_mo) -> Path:
    return write_shared_mo("Defects", PACKAGE)


def run(route: str, model: str, lib: Path) -> Result:
    name = f"Defects.{model}"
    if route == "native":
        return native.simulate(name, library_file=lib)
    if route == "cs":
        return simulations.simulate(name, "cs", library_file=lib)
    return simulations.simulate(name, library_file=lib)


@pytest.mark.parametrize("route", ["fmu", "cs"])  # Rumoca's simulator has no matrix power
def test_matrix_power_is_a_matrix_product(route: str, defects: Path) -> None:
    r = run(route, "MatrixPower", defects)
    a = np.array([[1.0, 2.0], [3.0, 4.0]])
    for k in range(4):
        expected = np.linalg.matrix_power(a, k)  # A^0 = identity, not a matrix of ones
        for i in range(2):
            for j in range(2):
                np.testing.assert_allclose(r[f"P{k}[{i + 1},{j + 1}]"], expected[i, j] * r.time, rtol=1e-12,
                                           err_msg=f"A^{k}[{i + 1},{j + 1}]")


@pytest.mark.parametrize("route", ["fmu", "cs", "native"])
@pytest.mark.parametrize("function", ["Sqrt", "Log", "Log10", "Asin", "Acos"])
def test_invalid_argument_fails_naming_the_variable_and_time(function: str, route: str, defects: Path) -> None:
    """The argument leaves the function's domain at t = 0.5 (log(0) = -inf there): the run must fail."""
    with pytest.raises(SimulationError) as caught:
        run(route, f"Invalid{function}", defects)
    text = str(caught.value)
    assert "Defects.Invalid" in text and "r" in text
    if route != "native":
        time = float(text.split("at t = ")[1].split(":")[0])
        assert 0.5 <= time <= 0.51 + 1e-9, text
        assert "not finite" in text and ("nan" in text or "inf" in text)


@pytest.mark.parametrize("route", ["fmu", "cs"])
def test_a_derivative_that_is_not_finite_is_named(route: str, defects: Path) -> None:
    with pytest.raises(SimulationError, match=r"NotFiniteState.*not finite at t = 0.*der\(x\) = -?nan"):
        run(route, "NotFiniteState", defects)


@pytest.mark.parametrize("route", ["fmu", "cs", "native"])
def test_a_relation_left_constant_needs_no_zero_crossing(route: str, defects: Path) -> None:
    r = run(route, "ConstantRelation", defects)
    np.testing.assert_allclose(r["y"], 2 * r.time, atol=1e-12)  # b = a = 1 > 0.5 throughout


@pytest.mark.parametrize("route", ["fmu", "cs", "native"])
def test_quoted_identifiers(route: str, defects: Path) -> None:
    r = run(route, "'quoted model'", defects)
    np.testing.assert_allclose(r["'x y'"], np.exp(-r.time), rtol=1e-5)
    np.testing.assert_allclose(r["'a\\'b'"], 2 * r["'x y'"], rtol=1e-12)


def test_fmu_identifier_of_a_quoted_name_is_a_c_name() -> None:
    from harness.compiler.cache import model_identifier

    ident = model_identifier(r"P.'a/b\\c \"x\"'")
    assert ident[0].isalpha() and "__" not in ident and all(c.isalnum() or c == "_" for c in ident)
    assert model_identifier("P.'a/b'") != model_identifier("P.'a_b'")  # no two names share one
    assert model_identifier("OmniWheels.Verification.BouncingBall") == "OmniWheels_Verification_BouncingBall"


# ------------------------------------------------------------------ the source scanner

def test_scanner_reads_quoted_class_names_and_keeps_the_experiments(tmp_path: Path) -> None:
    folder = tmp_path / "Q"
    folder.mkdir()
    (folder / "package.mo").write_text(
        "package Q\n"
        "  model 'odd \\' name' \"quoted, with an escaped quote\"\n    Real 'x y' = time;\n"
        "    annotation(experiment(StopTime = 3));\n  end 'odd \\' name';\n"
        "  model Plain\n    Real x = time;\n    annotation(experiment(StopTime = 2));\n  end Plain;\n"
        "end Q;\n", encoding="utf-8")
    classes = {c.name: c for c in library.find_classes(folder)}
    assert classes["Q.Plain"].experiment.stop_time == 2
    quoted = classes["Q.'odd \\' name'"]
    assert quoted.experiment.stop_time == 3 and quoted.description == "quoted, with an escaped quote"
    assert native.experiment_of("Q.Plain", library_file=folder / "package.mo").stop_time == 2


def test_scanner_reads_a_file_with_a_byte_order_mark(tmp_path: Path) -> None:
    folder = tmp_path / "B"
    folder.mkdir()
    (folder / "package.mo").write_text("package B\nend B;\n", encoding="utf-8")
    (folder / "M.mo").write_bytes("\ufeffwithin B;\nmodel M\n  Real x = time;\n"
                                  "  annotation(experiment(StopTime = 4));\nend M;\n".encode())
    assert native.experiment_of("B.M", library_file=folder / "package.mo").stop_time == 4
    # Rumoca 0.10.2 itself stops at the mark: the error says so and names the file
    with pytest.raises(CompileError, match=r"(?s)B\.M.*M\.mo.*byte-order mark"):
        native.load("B.M", library_file=folder / "package.mo")


def test_scanner_closes_a_replaceable_class_with_constraining_clause() -> None:
    text = ("model R\n  replaceable model A\n    Real x;\n  end A constrainedby Base;\n"
            "  annotation(experiment(StopTime = 5));\nend R;\n")
    classes = {c.name: c for c in scan_source(text)}
    assert set(classes) == {"R", "R.A"} and classes["R"].experiment.stop_time == 5


def test_one_unscannable_file_does_not_hide_the_other_experiments(tmp_path: Path) -> None:
    folder = tmp_path / "U"
    folder.mkdir()
    (folder / "package.mo").write_text("package U\nend U;\n", encoding="utf-8")
    (folder / "Good.mo").write_text("within U;\nmodel Good\n  Real x = time;\n  annotation(experiment(StopTime = 7));\n"
                                    "end Good;\n", encoding="utf-8")
    (folder / "Broken.mo").write_text("within U;\nmodel Broken\n  Real x;\n", encoding="utf-8")  # no end
    assert native.experiment_of("U.Good", library_file=folder / "package.mo").stop_time == 7


# ------------------------------------------------------------------ the front end

CLASS_EXTENDS = """package CE
  model Top
    model A
      replaceable model B
        Real x = 1.0;
      end B;
    end A;
    extends A;
    model extends B
      Real y = 2.0;
    end B;
    B b;
    annotation(experiment(StopTime = 0.1));
  end Top;
end CE;
"""


def test_a_compiler_crash_becomes_an_error_naming_the_model(tmp_path: Path) -> None:
    """Rumoca 0.10.2 dies with a segmentation fault on class-extends: the harness must report it."""
    folder = tmp_path / "CE"
    folder.mkdir()
    (folder / "package.mo").write_text(CLASS_EXTENDS, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "harness", "simulate", "CE.Top", "--route", "native",
                           "--library", str(folder / "package.mo"), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, cwd=REPO, timeout=300)
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "CE.Top" in proc.stderr and "compiler crashed" in proc.stderr and "class-extends" in proc.stderr
    assert "package.mo:9" in proc.stderr  # where the class-extends is


def test_the_crash_probe_runs_only_for_risky_sources() -> None:
    """The library has no class-extends: its loads pay nothing for the probe."""
    assert frontend.crash_risk(userlib.resolve("OmniWheels.Examples.MecanumStraight", None)) == ""


def test_a_front_end_error_without_position_gets_one(tmp_path: Path) -> None:
    """Rumoca names the offending variables but gives no line: the message adds where the model uses them."""
    folder = tmp_path / "V"
    folder.mkdir()
    (folder / "package.mo").write_text("package V\n  model M\n    Real x = time;\n    constant Real y = x;\n"
                                       "  end M;\nend V;\n", encoding="utf-8")
    with pytest.raises(CompileError) as caught:
        native.load("V.M", library_file=folder / "package.mo")
    text = str(caught.value)
    assert "V.M" in text and "'y'" in text
    assert f"y: {folder / 'package.mo'}:4" in text and f"x: {folder / 'package.mo'}:3" in text


@pytest.mark.parametrize("route", ["fmu", "cs", "native"])
def test_an_assert_in_a_function_is_checked_where_the_call_runs(route: str, defects: Path) -> None:
    with pytest.raises(SimulationError, match=r"u must be positive") as caught:
        run(route, "FunctionAssert", defects)
    if route != "native":
        time = float(str(caught.value).split("at t = ")[1].split(":")[0])
        assert 1.0 <= time <= 1.01 + 1e-9


@pytest.mark.parametrize("route", ["fmu", "cs", "native"])
def test_an_untaken_branch_is_not_evaluated(route: str, defects: Path) -> None:
    r = run(route, "GuardedCall", defects)
    np.testing.assert_allclose(r["y"], 2 * r.time, atol=1e-12)


def test_a_partial_model_is_not_simulated(tmp_path: Path) -> None:
    folder = tmp_path / "PM"
    folder.mkdir()
    (folder / "package.mo").write_text("package PM\n  partial model Base\n    Real x = time;\n  end Base;\nend PM;\n",
                                       encoding="utf-8")
    with pytest.raises(CompileError, match=r"PM\.Base is declared partial"):
        native.load("PM.Base", library_file=folder / "package.mo")


@pytest.mark.parametrize("source, pattern", [
    ("Real v(stateSelect = StateSelect.always) = if time < 0.5 then 1 else 2;", r"v is declared stateSelect"),
    ("Real x(stateSelect = StateSelect.never);\n  equation\n    der(x) = time;", r"x: declared stateSelect = "
     r"StateSelect\.never"),
])
def test_state_select_that_cannot_hold_is_an_error(source: str, pattern: str, tmp_path: Path) -> None:
    """Rumoca accepts these; the exporter does not (Modelica 3.4, 4.8.7.1)."""
    from harness.compiler import build_fmu

    folder = tmp_path / "S"
    folder.mkdir()
    (folder / "package.mo").write_text(f"package S\n  model M\n    {source}\n  end M;\nend S;\n", encoding="utf-8")
    with pytest.raises(CompileError, match=pattern):
        build_fmu("S.M", library_file=folder / "package.mo", cache_dir=tmp_path / "cache")
