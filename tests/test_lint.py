"""The library check (``python -m harness lint``): each rule on a small bad class, and the library itself.

A small library that passes every rule is written to a temporary folder; each case changes one
file so that exactly one rule fails once, and the test checks the rule, the file and the line
(the line that carries a marker comment in the bad text).
"""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

from harness.modelica import library, lint

DOC = 'annotation (Documentation(info="<html><p>Doc.</p></html>"))'

GOOD: dict[str, str] = {
    "package.mo": f'''within;
package L "A small library"
  type Length = Real (final unit="m") "Length";
  type Force = Real (final unit="N") "Force";
  {DOC};
end L;
''',
    "package.order": "Length\nForce\nPin\nData\nPart\nUseData\nExamples\n",
    "Pin.mo": f'''within L;
connector Pin "A mechanical pin"
  L.Length x "Position";
  flow L.Force f "Force into the component";
  {DOC};
end Pin;
''',
    "Data.mo": f'''within L;
record Data "Two lengths"
  parameter L.Length a = 1 "First";
  parameter L.Length b = 2 "Second";
  {DOC};
end Data;
''',
    "Part.mo": f'''within L;
model Part "A part with a pin"
  parameter L.Length x0 = 0 "Position of the pin";
  parameter Real k(unit="1") = 2 "A gain";
  L.Force f "Force";
  Pin p "Pin" annotation (Placement(transformation(extent={{{{-10,-10}},{{10,10}}}})));
equation
  p.x = x0;
  f = k*p.f;
  {DOC};
end Part;
''',
    "UseData.mo": f'''within L;
model UseData "Uses a record"
  parameter L.Data d(a=3) "Data";
  L.Length y "Sum";
equation
  y = d.a + d.b;
  {DOC};
end UseData;
''',
    "Examples/package.mo": f'''within L;
package Examples "Examples"
  {DOC};
end Examples;
''',
    "Examples/package.order": "Run\n",
    "Examples/Run.mo": '''within L.Examples;
model Run "Two parts connected"
  L.Part a annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));
  L.Part b(x0=0) annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  L.UseData u(d(b=4)) annotation (Placement(transformation(extent={{-10,30},{10,50}})));
  L.Length s "Signal";
equation
  connect(a.p, b.p) annotation (Line(points={{-30,0},{30,0}}));
  s = if time > 0.5 then (if time < 0.7 then 1 else 0) else 0;
  annotation (experiment(StartTime=0, StopTime=1, Interval=0.01, Tolerance=1e-6),
    Documentation(info="<html><p>Run it.</p></html>"), Diagram(coordinateSystem(extent={{-100,-100},{100,100}})));
end Run;
''',
}


@pytest.fixture
def make_library(tmp_path: Path) -> Callable[[dict[str, str | None]], Path]:
    """Write GOOD, changed by *changes* (a path mapped to its new text, or None to delete it)."""

    def _make(changes: dict[str, str | None]) -> Path:
        root = tmp_path / "L"
        files = {**GOOD, **changes}
        for rel, text in files.items():
            if text is None:
                continue
            path = root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
        return root

    return _make


def test_good_library_passes(make_library) -> None:
    assert lint.lint(make_library({})) == []


def _replace(rel: str, old: str, new: str) -> dict[str, str]:
    assert old in GOOD[rel], old
    return {rel: GOOD[rel].replace(old, new)}


MARK = "// <-"


def _mass_matrix(binding: str, equation: str) -> dict[str, str]:
    """Part.mo with a 2x2 mass matrix parameter bound to *binding* and *equation* for its velocity."""
    text = GOOD["Part.mo"].replace(
        'L.Force f "Force";',
        f'L.Force f "Force";\n  parameter Real M[2, 2](each unit="kg") = {binding} "Mass matrix";\n'
        '  parameter Real MInv[2, 2](each unit="kg-1") = {{0.5, 0}, {0, 0.5}} "Its inverse";\n'
        '  Real v[2](each unit="m/s") "Velocity";')
    return {"Part.mo": text.replace("f = k*p.f;", f"f = k*p.f;\n  {equation}")}


ROTATED = "{{cos(0.5)^2 + 2*sin(0.5)^2, -sin(0.5)*cos(0.5)}, {-sin(0.5)*cos(0.5), sin(0.5)^2 + 2*cos(0.5)^2}}"
CASES: dict[str, tuple[dict[str, str | None], str, str]] = {
    # case: (changes, rule, file whose marked line (or line 1) is reported)
    "missing_unit": (_replace("Part.mo", 'parameter Real k(unit="1") = 2 "A gain";',
                              f'parameter Real k = 2 "A gain"; {MARK}'), "unit", "Part.mo"),
    "missing_unit_of_variable": (_replace("Part.mo", 'L.Force f "Force";', f'Real f "Force"; {MARK}'),
                                 "unit", "Part.mo"),
    "missing_line": (_replace("Examples/Run.mo", "connect(a.p, b.p) annotation (Line(points={{-30,0},{30,0}}));",
                              f"connect(a.p, b.p); {MARK}"), "placement", "Examples/Run.mo"),
    "missing_placement": (_replace("Examples/Run.mo",
                                   "L.Part a annotation (Placement(transformation(extent={{-40,-10},{-20,10}})));",
                                   f"L.Part a; {MARK}"), "placement", "Examples/Run.mo"),
    "missing_diagram": (_replace("Examples/Run.mo", ", Diagram(coordinateSystem(extent={{-100,-100},{100,100}}))", ""),
                        "placement", "Examples/Run.mo:2"),
    "stale_package_order": ({"package.order": GOOD["package.order"] + "Gone\n"}, "package-order", "package.order:8"),
    "class_missing_from_package_order": ({"package.order": GOOD["package.order"].replace("UseData\n", "")},
                                         "package-order", "UseData.mo:1"),
    "class_listed_twice": ({"package.order": GOOD["package.order"] + "Pin\n"}, "package-order", "package.order:8"),
    "missing_constrainedby": (_replace("Examples/Run.mo", "L.Part a annotation",
                                       f"replaceable L.Part a annotation {MARK}\n   "),
                              "constrainedby", "Examples/Run.mo"),
    "record_binding_and_field_modifiers": (
        _replace("UseData.mo", 'parameter L.Data d(a=3) "Data";',
                 f'parameter L.Data d = L.Data(a=3, b=2) "Data"; {MARK}'),
        "record-binding", "UseData.mo"),
    "record_field_modifiers_and_whole_binding": (
        _replace("Examples/Run.mo", "L.UseData u(d(b=4))", "L.UseData u(d=L.Data(a=1, b=4))"),
        "record-binding", "UseData.mo:3"),
    "event_condition_with_and": (
        _replace("Examples/Run.mo", "s = if time > 0.5 then (if time < 0.7 then 1 else 0) else 0;",
                 f"s = if time > 0.5 and time < 0.7 then 1 else 0; {MARK}"), "event-condition", "Examples/Run.mo"),
    "event_condition_with_or_in_binding": (
        _replace("Part.mo", 'L.Force f "Force";',
                 f'L.Force f; L.Length z = if p.x < 0 or p.x > 1 then 1 else 0; {MARK}'),
        "event-condition", "Part.mo"),
    "missing_description": (_replace("Pin.mo", 'connector Pin "A mechanical pin"', f"connector Pin {MARK}"),
                            "documentation", "Pin.mo"),
    "missing_documentation": (_replace("Data.mo", f"  {DOC};\n", ""), "documentation", "Data.mo:2"),
    "documentation_paragraph_around_a_list": (
        _replace("Data.mo", DOC, DOC.replace("<p>Doc.</p>", "<p>Doc.<ul><li>a</li></ul></p>")), "documentation",
        "Data.mo:2"),
    "documentation_paragraph_not_closed": (
        _replace("Data.mo", DOC, DOC.replace("<p>Doc.</p>", "<p>Doc.")), "documentation", "Data.mo:2"),
    "incomplete_experiment": (_replace("Examples/Run.mo", "Interval=0.01, Tolerance=1e-6", "Interval=0.01"),
                              "experiment", "Examples/Run.mo:10"),
    "example_without_experiment": (
        _replace("Examples/Run.mo", "annotation (experiment(StartTime=0, StopTime=1, Interval=0.01, Tolerance=1e-6),\n"
                                    "    Documentation", "annotation (Documentation"),
        "experiment", "Examples/Run.mo:2"),
    "matrix_times_derivative": (_mass_matrix("{{2, 0}, {0, 2}}", f"M*der(v) = {{p.f, 0}}; {MARK}"),
                                "matrix-derivative", "Part.mo"),
    "matrix_from_a_layout_times_derivative": (
        _mass_matrix(ROTATED, f"M*der(v) + {{0, 1}} = {{p.f, 1}}; {MARK}"), "matrix-derivative", "Part.mo"),
    "outer_reference_in_an_array_constructor": (
        {"Part.mo": GOOD["Part.mo"].replace(
            'L.Force f "Force";', 'L.Force f "Force";\n  outer Pin q "A pin found outside" '
            'annotation (Placement(transformation(extent={{-10,20},{10,40}})));').replace(
            "p.x = x0;", f"p.x = {{q.x, x0}}*{{1, 0}}; {MARK}")}, "outer-in-array", "Part.mo"),
    "outer_in_for_after_a_comprehension": ({  # a comprehension's 'for' opens no for-equation
        "Part.mo": GOOD["Part.mo"].replace(
            'L.Force f "Force";', 'L.Force f "Force";\n  outer Pin q "A pin found outside" '
            'annotation (Placement(transformation(extent={{-10,20},{10,40}})));').replace(
            "p.x = x0;", f"p.x = x0 + 0*sum({{i for i in 1:2}});\n  for i in 1:1 loop\n"
            f"    f = k*p.f + 0*q.x; {MARK}\n  end for;").replace("  f = k*p.f;\n", "", 1)},
        "outer-in-array", "Part.mo"),
    "outer_in_for": ({
        "Part.mo": GOOD["Part.mo"].replace(
            'L.Force f "Force";', 'L.Force f "Force";\n  outer Pin q "A pin found outside" '
            'annotation (Placement(transformation(extent={{-10,20},{10,40}})));').replace(
            "p.x = x0;", f"for i in 1:1 loop\n    p.x = x0 + 0*q.x; {MARK}\n  end for;")}, "outer-in-array", "Part.mo"),
    "diagram_text_over_a_label": (_replace(  # told once, not again in the class that extends Run
        "Examples/Run.mo", "Diagram(coordinateSystem(extent={{-100,-100},{100,100}}))",
        'Diagram(coordinateSystem(extent={{-100,-100},{100,100}}), graphics={Text(extent={{-44,-3},{-16,3}}, '
        'textString="the first part")})') | {
        "Examples/package.order": "Run\nRunLonger\n",
        "Examples/RunLonger.mo": f'''within L.Examples;
model RunLonger "Run, for longer"
  extends L.Examples.Run;
  annotation (experiment(StartTime=0, StopTime=2, Interval=0.01, Tolerance=1e-6), {DOC[len("annotation ("):-1]});
end RunLonger;
'''}, "diagram-text", "Examples/Run.mo:2"),
    "unbalanced_connector": (_replace("Pin.mo", 'flow L.Force f "Force into the component";',
                                      'L.Force f "Force, no longer a flow";'), "connector-balance", "Pin.mo:2"),
}


def _expected_place(root: Path, spec: str) -> tuple[Path, int]:
    rel, _, line = spec.partition(":")
    path = root / rel
    if line:
        return path, int(line)
    lines = path.read_text(encoding="utf-8").splitlines()
    return path, next(i for i, text in enumerate(lines, 1) if MARK in text)


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_bad_class_gives_one_message_with_file_and_line(make_library, case: str) -> None:
    changes, rule, where = CASES[case]
    root = make_library(changes)
    found = lint.lint(root)
    assert len(found) == 1, "\n".join(map(str, found))
    f = found[0]
    path, line = _expected_place(root, where)
    assert (f.rule, f.path.resolve(), f.line) == (rule, path.resolve(), line), str(f)
    text = str(f)
    assert text.startswith(f"{f.path}:{line}: {rule}: ") or f":{line}: {rule}: " in text


ALLOWED = {
    "nested_ifs": _replace("Examples/Run.mo", "s = if time > 0.5", "s = if time > 0.5"),
    "parameters_only": _replace("Part.mo", "f = k*p.f;", "f = if k > 0 and x0 < 1 then k*p.f else p.f;"),
    "inside_noEvent": _replace("Examples/Run.mo", "s = if time > 0.5 then (if time < 0.7 then 1 else 0) else 0;",
                               "s = if noEvent(time > 0.5 and time < 0.7) then 1 else 0;"),
    "assert_on_parameters": _replace("Part.mo", "f = k*p.f;", 'f = k*p.f;\n  assert(k > 0 and x0 >= 0, "bad");'),
    "record_fields_modified_only": _replace("Examples/Run.mo", "L.UseData u(d(b=4))", "L.UseData u(d(a=1, b=4))"),
    "derivative_solved_with_the_inverse": _mass_matrix(ROTATED, "der(v) = MInv*{p.f, 0};"),
    "diagonal_matrix_times_derivative": _mass_matrix("diagonal({2, 3})", "M*der(v) = {p.f, 0};"),
    "scalar_times_derivative": _replace("Part.mo", "f = k*p.f;", "f = k*p.f;\n  k*der(p.x) = 0;"),
}


@pytest.mark.parametrize("case", list(ALLOWED), ids=list(ALLOWED))
def test_allowed_constructs_pass(make_library, case: str) -> None:
    assert lint.lint(make_library(ALLOWED[case])) == []


def test_unreadable_class_is_a_finding_not_a_traceback(make_library) -> None:
    root = make_library(_replace(
        "Part.mo", 'Pin p "Pin" annotation (Placement(transformation(extent={{-10,-10},{10,10}})));',
        'Pin p "Pin" annotation (Placement(transformation(extent={{-10,-10},{10,10}}));'))
    found = lint.lint(root)
    assert found and all(f.path.name == "Part.mo" for f in found)


def test_cli_exit_codes_and_format(make_library) -> None:
    good = make_library({})
    ok = subprocess.run([sys.executable, "-m", "harness", "lint", "--root", str(good)], capture_output=True, text=True,
                        cwd=library.REPO_ROOT)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    (good / "Part.mo").write_text(GOOD["Part.mo"].replace('(unit="1")', ""), encoding="utf-8")
    bad = subprocess.run([sys.executable, "-m", "harness", "lint", "--root", str(good)], capture_output=True, text=True,
                         cwd=library.REPO_ROOT)
    assert bad.returncode == 1
    first = bad.stdout.splitlines()[0]
    assert first.endswith("Part.mo:4: unit: Real parameter Part.k has no unit: use a type from OmniWheels.Units "
                          'or give unit=... (unit="1" if dimensionless)'), first
    unknown = subprocess.run([sys.executable, "-m", "harness", "lint", "--rule", "nonsense"], capture_output=True,
                             text=True, cwd=library.REPO_ROOT)
    assert unknown.returncode == 1 and "unknown lint rule" in unknown.stderr and "Traceback" not in unknown.stderr


def test_library_passes_lint() -> None:
    """The OmniWheels library keeps every rule (make test runs the same check first)."""
    found = lint.lint()
    assert found == [], "\n".join(map(str, found))
