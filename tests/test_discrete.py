"""The discrete half of Modelica on every route: one small model per construct, each with a closed form.

The models are written here (not taken from any test suite); each is run on
the ME route (``fmu``: the compiled FMU's Model Exchange interface in the
harness's CVode loop), the compiled Co-Simulation route (``cs``) and, where
Rumoca's simulator takes it, the native route.  Values are compared with
closed forms away from the event instants (at an instant itself either limit
is right); event times are checked on the ME route, which records them.
"""

from __future__ import annotations

import math
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import simulations

from harness.compiler import build_compiled
from harness.errors import SimulationError, UnsupportedConstructError
from harness.result import Result
from harness.routes import native
from harness.routes.model_exchange import EventLog

PACKAGE = """package Discrete "Discrete-time constructs, each with a closed-form solution (tests/test_discrete.py)"
  type Mode = enumeration(idle "waiting", run "running", stop "stopped");
  model Counter "n counts the upward crossings of sin(2*pi*time) through 0.5, at time = 1/12 + k"
    Real s = sin(2*3.141592653589793*time);
    Integer n(start = 0, fixed = true);
  equation
    when s > 0.5 then
      n = pre(n) + 1;
    end when;
    annotation(experiment(StopTime = 2.5, Interval = 0.01, Tolerance = 1e-8));
  end Counter;
  model BooleanRelation "late = time > 0.3, and y follows it"
    Boolean late = time > 0.3;
    Real y = if late then 2 else 1;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end BooleanRelation;
  model EnumerationMode "an enumeration variable stepping through its literals"
    Mode m;
    Real y = if m == Mode.run then 10 elseif m > Mode.run then 20 else 0;
  equation
    m = if time < 0.4 then Mode.idle elseif time < 0.7 then Mode.run else Mode.stop;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end EnumerationMode;
  model DoublingSample "y doubles at every sample instant 0.05 + 0.1*k: y = 2^(number of instants so far)"
    discrete Real y(start = 1, fixed = true);
  equation
    when sample(0.05, 0.1) then
      y = 2*pre(y);
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end DoublingSample;
  model Priority "when/elsewhen: both conditions rise at 0.5, the first branch wins; the second alone at 0.8"
    Integer k(start = 0, fixed = true);
  equation
    when time > 0.5 then
      k = 1;
    elsewhen {2*time > 1, time > 0.8} then
      k = 2;
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end Priority;
  model EventIteration "b is set at 0.5 and its when-clause fires in the next pass of the same event"
    Boolean a = time > 0.5;
    Boolean b(start = false, fixed = true);
    Integer k(start = 0, fixed = true);
  equation
    when a then
      b = true;
    end when;
    when b then
      k = pre(k) + 1;
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end EventIteration;
  model EdgeAndChange "rises counts edge(a) with a = time > 0.25; changes counts change(q), q = integer(4*time)"
    Boolean a = time > 0.25;
    Integer q = integer(4*time);
    Integer rises(start = 0, fixed = true);
    Integer changes(start = 0, fixed = true);
  equation
    when edge(a) then
      rises = pre(rises) + 1;
    end when;
    when change(q) then
      changes = pre(changes) + 1;
    end when;
    annotation(experiment(StopTime = 1.1, Interval = 0.01, Tolerance = 1e-8));
  end EdgeAndChange;
  model Initial "when initial(): k0 is set once, at the start; i is initial() itself"
    Integer k0(start = 0, fixed = true);
    Boolean i = initial();
  equation
    when initial() then
      k0 = 7;
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end Initial;
  model NoEventSwitch "noEvent: the switch at 0.5 needs no event"
    Real y = noEvent(if time > 0.5 then 1 else 0);
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end NoEventSwitch;
  model Concatenation "cat, [a, b; c, d] and {a, b} of arrays"
    Real v[5] = cat(1, {1.0, 2.0}, {3.0, 4.0, 5.0})*time;
    Real M[2, 3] = [1, 2, 3; 4, 5, 6]*time;
    Real N[2, 2] = [[1; 2], [3; 4]]*time;
    Real A[2, 3] = {{1, 2, 3}, {4, 5, 6}}*time;
    Real B[2, 2] = {v[1:2], v[3:4]};
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end Concatenation;
  model Terminate "terminate() ends the simulation, successfully, when x reaches 0.55"
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    when x > 0.55 then
      terminate("x reached 0.55");
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end Terminate;
  model BounceCounter "a ball dropped from 1 m (e = 0.5): reinit and an Integer in one when-clause"
    parameter Real e = 0.5;
    parameter Real g = 9.81;
    Real h(start = 1, fixed = true);
    Real v(start = 0, fixed = true);
    Integer n(start = 0, fixed = true);
  equation
    der(h) = v;
    der(v) = -g;
    when h < 0 then
      reinit(v, -e*pre(v));
      n = pre(n) + 1;
    end when;
    annotation(experiment(StopTime = 1.2, Interval = 0.01, Tolerance = 1e-10));
  end BounceCounter;
  model InitialEquation "an initial equation of a state: refused, naming the line"
    Real x;
  initial equation
    x = 2;
  equation
    der(x) = -x;
    annotation(experiment(StopTime = 1));
  end InitialEquation;
  model TerminalAssert "an assert of when terminal() is checked at the end, and fails there"
    Real x(start = 0, fixed = true);
  equation
    der(x) = 1;
    when terminal() then
      assert(x < 0.5, "x ended above 0.5");
    end when;
    annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-8));
  end TerminalAssert;
end Discrete;
"""

ROUTES = ("fmu", "cs", "native")


def _away(t: np.ndarray, instants: list[float], margin: float = 1e-6) -> np.ndarray:
    """The samples not at an event instant."""
    keep = np.ones_like(t, dtype=bool)
    for s in instants:
        keep &= np.abs(t - s) > margin
    return keep


def _counter(r: Result) -> list[float]:
    t = r.time
    up = [1 / 12 + k for k in range(3)]
    keep = _away(t, up)
    expected = np.floor(t - 1 / 12) + 1
    np.testing.assert_array_equal(r["n"][keep], expected[keep])
    return sorted(up + [5 / 12 + k for k in range(3)])  # the relation switches back at 5/12 + k: events too


def _boolean_relation(r: Result) -> list[float]:
    keep = _away(r.time, [0.3])
    np.testing.assert_array_equal(r["late"][keep], (r.time > 0.3)[keep])
    np.testing.assert_array_equal(r["y"][keep], np.where(r.time > 0.3, 2.0, 1.0)[keep])
    return [0.3]


def _enumeration_mode(r: Result) -> list[float]:
    t = r.time
    keep = _away(t, [0.4, 0.7])
    code = np.where(t < 0.4, 1, np.where(t < 0.7, 2, 3))  # an enumeration's values are its ordinals
    np.testing.assert_array_equal(r["m"][keep], code[keep])
    np.testing.assert_array_equal(r["y"][keep], np.choose(code - 1, [0.0, 10.0, 20.0])[keep])
    return [0.4, 0.7]


def _doubling_sample(r: Result) -> list[float]:
    t = r.time
    instants = [0.05 + 0.1 * k for k in range(10)]
    keep = _away(t, instants)
    ticks = np.where(t >= 0.05 - 1e-12, np.floor((t - 0.05) / 0.1 + 1e-9) + 1, 0)
    np.testing.assert_allclose(r["y"][keep], 2.0 ** ticks[keep], rtol=0, atol=0)
    return instants


def _priority(r: Result) -> list[float]:
    keep = _away(r.time, [0.5, 0.8])
    t = r.time
    np.testing.assert_array_equal(r["k"][keep], np.where(t < 0.5, 0, np.where(t < 0.8, 1, 2))[keep])
    return [0.5, 0.8]


def _event_iteration(r: Result) -> list[float]:
    keep = _away(r.time, [0.5])
    after = (r.time > 0.5)[keep]
    np.testing.assert_array_equal(r["b"][keep], after)
    np.testing.assert_array_equal(r["k"][keep], after.astype(float))
    return [0.5]


def _edge_and_change(r: Result) -> list[float]:
    t = r.time
    steps = [0.25 * k for k in range(1, 5)]
    keep = _away(t, steps)
    np.testing.assert_array_equal(r["rises"][keep], (t > 0.25)[keep].astype(float))
    np.testing.assert_array_equal(r["q"][keep], np.floor(4 * t)[keep])
    np.testing.assert_array_equal(r["changes"][keep], np.floor(4 * t)[keep])  # q changes at every step
    return steps


def _initial(r: Result) -> list[float]:
    np.testing.assert_array_equal(r["k0"], 7.0)
    if r.route != "native":  # Rumoca 0.10.2's simulator reports initial() true throughout (its defect)
        np.testing.assert_array_equal(r["i"][1:], 0.0)  # initial() is false after the start
    return []


def _no_event(r: Result) -> list[float]:
    keep = _away(r.time, [0.5])
    np.testing.assert_array_equal(r["y"][keep], (r.time > 0.5)[keep].astype(float))
    return []  # noEvent: no event at 0.5


def _concatenation(r: Result) -> list[float]:
    t = r.time
    for k, c in enumerate([1, 2, 3, 4, 5], start=1):
        np.testing.assert_allclose(r[f"v[{k}]"], c * t, rtol=1e-12)
    rows = {"M": [[1, 2, 3], [4, 5, 6]], "N": [[1, 3], [2, 4]], "A": [[1, 2, 3], [4, 5, 6]], "B": [[1, 2], [3, 4]]}
    for name, matrix in rows.items():
        for i, row in enumerate(matrix, start=1):
            for j, c in enumerate(row, start=1):
                np.testing.assert_allclose(r[f"{name}[{i},{j}]"], c * t, rtol=1e-12, err_msg=f"{name}[{i},{j}]")
    return []


def _bounce_counter(r: Result) -> list[float]:
    g, e = 9.81, 0.5
    t1 = math.sqrt(2 / g)
    impacts, speeds = [t1], [e * g * t1]  # the speed right after each impact
    while impacts[-1] + 2 * speeds[-1] / g < 1.2:
        impacts.append(impacts[-1] + 2 * speeds[-1] / g)
        speeds.append(e * speeds[-1])
    t = r.time
    keep = _away(t, impacts, 1e-4)
    k = np.searchsorted(impacts, t)  # impacts before t
    np.testing.assert_array_equal(r["n"][keep], k[keep].astype(float))
    since = t - np.where(k > 0, np.asarray([0.0] + impacts)[k], 0.0)
    v0 = np.where(k > 0, np.asarray([0.0] + speeds)[k], 0.0)
    h = np.where(k > 0, v0 * since - g / 2 * since**2, 1 - g / 2 * t**2)
    np.testing.assert_allclose(r["h"][keep], h[keep], atol=1e-6)
    return impacts


@dataclass(frozen=True)
class Case:
    model: str
    check: Callable[[Result], list[float]]  # asserts the values, returns the event instants


CASES = [
    Case("Counter", _counter),
    Case("BooleanRelation", _boolean_relation),
    Case("EnumerationMode", _enumeration_mode),
    Case("DoublingSample", _doubling_sample),
    Case("Priority", _priority),
    Case("EventIteration", _event_iteration),
    Case("EdgeAndChange", _edge_and_change),
    Case("Initial", _initial),
    Case("NoEventSwitch", _no_event),
    Case("Concatenation", _concatenation),
    Case("BounceCounter", _bounce_counter),
]


@pytest.fixture(scope="module")
def library(write_shared_mo) -> Path:
    return write_shared_mo("Discrete", PACKAGE)


def run(route: str, model: str, library: Path, events: EventLog | None = None) -> Result:
    name = f"Discrete.{model}"
    if route == "native":
        return native.simulate(name, library_file=library)
    if route == "cs":
        return simulations.simulate(name, "cs", library_file=library, events=events)
    return simulations.simulate(name, library_file=library, events=events)


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("case", CASES, ids=[c.model for c in CASES])
def test_construct_matches_closed_form(case: Case, route: str, library: Path) -> None:
    events = EventLog()
    r = run(route, case.model, library, events)
    instants = case.check(r)
    if route == "fmu":
        distinct = [t for k, t in enumerate(events.times) if k == 0 or t - events.times[k - 1] > 1e-9]
        np.testing.assert_allclose(distinct, [s for s in instants if s <= r.time[-1]], atol=1e-7)


@pytest.mark.parametrize("route", ROUTES)
def test_terminate_ends_the_run_successfully(route: str, library: Path) -> None:
    r = run(route, "Terminate", library)
    assert r.time[-1] == pytest.approx(0.55, abs=1e-6)
    np.testing.assert_allclose(r["x"], r.time, atol=1e-9)
    assert any("terminate()" in w and "x reached 0.55" in w for w in r.warnings), r.warnings


@pytest.mark.parametrize("route", ROUTES)
def test_terminal_assertion_is_checked_at_the_end(route: str, library: Path) -> None:
    """x = time ends at 1 > 0.5: the assert of 'when terminal()' fails then, and only then."""
    with pytest.raises(SimulationError, match=r"x ended above 0\.5") as caught:
        run(route, "TerminalAssert", library)
    assert "t = 1" in str(caught.value) or "t=1.0" in str(caught.value)


@pytest.mark.parametrize("version, types", [("3.0", {"n": "Int32"}), ("2.0", {"n": "Integer"})])
def test_discrete_variables_are_typed_fmi_variables(version: str, types: dict[str, str], library: Path) -> None:
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    fmu = build_compiled("Discrete.Counter", library_file=library).fmu(version)
    md = read_model_description(str(fmu))
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["n"].type == types["n"] and by_name["n"].variability == "discrete"
    assert by_name["s"].type in ("Real", "Float64")
    assert validate_fmu(str(fmu)) == []
    fmu_b = build_compiled("Discrete.BooleanRelation", library_file=library).fmu(version)
    assert {v.name: v for v in read_model_description(str(fmu_b)).modelVariables}["late"].type == "Boolean"
    with zipfile.ZipFile(fmu) as z:
        assert "modelDescription.xml" in z.namelist()


@pytest.mark.parametrize("route", ["fmu", "cs"])
def test_what_is_refused_is_named_with_its_line(route: str, library: Path) -> None:
    with pytest.raises(UnsupportedConstructError, match=r"InitialEquation.*initial equations \(.*package\.mo:\d+\)"):
        run(route, "InitialEquation", library)
