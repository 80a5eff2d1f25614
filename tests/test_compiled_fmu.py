"""The compiled FMUs (FMI 2.0 and 3.0, Model Exchange and Co-Simulation, CVODE inside) against closed forms.

Three importers run them: fmpy's own master (``fmpy.simulate_fmu``, CS and ME),
and the harness's cs route (:mod:`harness.routes.co_simulation`).  Every expected value comes
from :mod:`harness.checks.oracles` or a closed form written here, never from a run of
the model.
"""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path
from types import SimpleNamespace

import fmpy
import numpy as np
import pytest
import simulations
from test_exporter_constructs import CASES, PACKAGE  # the construct models and their closed forms

from harness.checks import oracles
from harness.compiler import build_compiled, sundials
from harness.compiler.compiled import RUNTIME_SOURCES, VERSIONS, runtime_objects
from harness.errors import SimulationError
from harness.modelica import library
from harness.routes.co_simulation import simulate_cs
from harness.routes.model_exchange import EventLog, SolverOptions, simulate_fmu, validate

VERIFICATION = [c.name for c in library.simulatable_models() if c.name.startswith("OmniWheels.Verification.")]
TIGHT = 1e-10
RELATIVE = 1e-6
EVENT_GUARD = 1e-6
SHORT = {m: m.rsplit(".", 1)[-1] for m in VERIFICATION}


@pytest.fixture(scope="session")
def compiled() -> dict[str, dict[str, Path]]:
    """Each verification model's compiled FMUs by FMI version, built once (and cached across sessions)."""
    return {m: build_compiled(m).fmus for m in VERIFICATION}


def _check_closed_form(model: str, time: np.ndarray, values: dict[str, np.ndarray]) -> None:
    expected = oracles.ORACLES[model](time)
    keep = np.ones_like(time, dtype=bool)
    if model in oracles.CONTACTS:
        for start, end in oracles.CONTACTS[model](float(time[-1])):
            keep &= (np.abs(time - start) > EVENT_GUARD) & (np.abs(time - end) > EVENT_GUARD)
    for name in oracles.SIGNALS_TO_COMPARE[model]:
        exact = expected[name][keep]
        scale = max(float(np.max(np.abs(exact))), 1e-12)
        error = float(np.max(np.abs(values[name][keep] - exact))) / scale
        assert error < RELATIVE, f"{model}: {name} is {error:.2e} of its peak away from the closed form"


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("model", VERIFICATION, ids=SHORT.get)
def test_compiled_fmu_passes_fmpy_validation(model: str, version: str, compiled) -> None:
    assert validate(compiled[model][version]) == []


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("model", VERIFICATION, ids=SHORT.get)
def test_fmpy_master_runs_the_cs_fmu_to_the_closed_form(model: str, version: str, compiled) -> None:
    """fmpy's own Co-Simulation master, the tolerance set through the FMU's parameter."""
    exp = library.get_class(model).experiment
    signals = list(oracles.SIGNALS_TO_COMPARE[model])
    tight = 1e-12 if model.endswith("BouncingBall") else TIGHT
    r = fmpy.simulate_fmu(str(compiled[model][version]), fmi_type="CoSimulation", output=signals,
                          start_values={"solver.tolerance": tight}, output_interval=exp.interval)
    _check_closed_form(model, r["time"], {n: r[n] for n in signals})


@pytest.mark.parametrize("model", VERIFICATION, ids=SHORT.get)
def test_fmpy_master_runs_the_fmi2_me_fmu_to_the_closed_form(model: str, compiled) -> None:
    """fmpy's CVode on the FMI 2.0 Model Exchange interface (its step cap of T/50: the event indicators
    must catch every contact)."""
    exp = library.get_class(model).experiment
    signals = list(oracles.SIGNALS_TO_COMPARE[model])
    tight = 1e-12 if model.endswith("BouncingBall") else TIGHT
    r = fmpy.simulate_fmu(str(compiled[model]["2.0"]), fmi_type="ModelExchange", output=signals,
                          relative_tolerance=tight, output_interval=exp.interval)
    _check_closed_form(model, r["time"], {n: r[n] for n in signals})


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("params", [{}, {"h0": 0.5, "c": 2e5}], ids=["defaults", "h0.5_c2e5"])
def test_cs_route_locates_bouncing_ball_contacts(params: dict[str, float], version: str, compiled) -> None:
    model = "OmniWheels.Verification.BouncingBall"
    events = EventLog()
    r = simulate_cs(compiled[model][version], SolverOptions(0.0, 2.5, 0.001, 1e-9), start_values=params,
                    model=model, events=events)
    touch, lift = oracles.bouncing_ball_contacts(1.0, **params)[0]
    assert events.times[0] == pytest.approx(touch, abs=1e-6)
    assert events.times[1] == pytest.approx(lift, abs=1e-6)
    flight = (r.time > lift + 1e-6) & (r.time < lift + 0.5)
    h0 = params.get("h0", 1.0)
    np.testing.assert_allclose(r["v"][flight] ** 2 / 2 + 9.81 * r["h"][flight], 9.81 * h0, rtol=1e-6)
    assert r.stats["events"] == len(events.times) and r.stats["steps"] > 0 and r.stats["jacobianEvaluations"] > 0


@pytest.mark.parametrize("max_step", [None, 0.2, 2.0], ids=["interval", "fmpy_cap", "huge"])
def test_cs_route_does_not_skip_the_short_contact(max_step: float | None, compiled) -> None:
    model = "OmniWheels.Verification.ShortContact"
    events = EventLog()
    r = simulate_cs(compiled[model]["3.0"], SolverOptions(0.0, 10.0, 0.01, 1e-9, max_step), model=model,
                    events=events)
    start, end = oracles.short_contact_interval()
    assert events.times[0] == pytest.approx(start, abs=1e-6)
    assert events.times[1] == pytest.approx(end, abs=1e-6)
    exact = oracles.short_contact(np.array([10.0]))
    assert r["x"][-1] == pytest.approx(exact["x"][0], abs=1e-5)
    assert r["v"][-1] == pytest.approx(exact["v"][0], rel=1e-6)


def test_parameter_dependent_start_values_follow_the_parameters(compiled) -> None:
    """h(start=h0): the runtime computes the start from the parameter, in fmpy's master too."""
    r = fmpy.simulate_fmu(str(compiled["OmniWheels.Verification.BouncingBall"]["2.0"]), fmi_type="CoSimulation",
                          start_values={"h0": 0.5}, output=["h"], stop_time=0.1)
    np.testing.assert_allclose(r["h"], 0.5 - 9.81 / 2 * r["time"] ** 2, atol=1e-7)


# --------------------------------------------------------------------- binaries

def _needed(binary: bytes, tmp_path: Path) -> list[str]:
    path = tmp_path / "fmu.so"
    path.write_bytes(binary)
    out = subprocess.run(["readelf", "-d", str(path)], capture_output=True, text=True, check=True).stdout
    return [line.split("[", 1)[1].rstrip("]") for line in out.splitlines() if "(NEEDED)" in line]


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("model", VERIFICATION, ids=SHORT.get)
def test_binary_needs_only_libc_and_libm(model: str, version: str, compiled, tmp_path: Path) -> None:
    with zipfile.ZipFile(compiled[model][version]) as z:
        binaries = [n for n in z.namelist() if n.startswith("binaries/") and n.endswith(".so")]
        assert binaries
        for name in binaries:
            needed = _needed(z.read(name), tmp_path)
            assert set(needed) <= {"libc.so.6", "libm.so.6", "ld-linux-x86-64.so.2"}, (name, needed)
            (tmp_path / "fmu.so").unlink()


# ------------------------------------------------------------------ bad input

@pytest.mark.parametrize("setting, value, message", [
    ("solver.tolerance", -1e-6, r"solver\.tolerance = -1e-06 is invalid: the relative tolerance must be > 0"),
    ("solver.tolerance", 0.0, r"solver\.tolerance = 0 is invalid"),
    ("solver.maxStep", 0.0, r"solver\.maxStep = 0 is invalid: the maximum step must be > 0"),
    ("solver.maxStep", -0.1, r"solver\.maxStep = -0\.1 is invalid"),
])
@pytest.mark.parametrize("version", VERSIONS)
def test_invalid_solver_setting_is_an_error_naming_the_model(setting, value, message, version, compiled) -> None:
    model = "OmniWheels.Verification.InertiaConstantTorque"
    with pytest.raises(SimulationError, match=rf"InertiaConstantTorque.*{message}"):
        simulate_cs(compiled[model][version], SolverOptions(0.0, 1.0, 0.01, 1e-6), start_values={setting: value},
                    model=model)


@pytest.mark.parametrize("version", VERSIONS)
def test_stop_time_before_start_is_an_error(version: str, compiled) -> None:
    model = "OmniWheels.Verification.InertiaConstantTorque"
    with pytest.raises(SimulationError, match=r"InertiaConstantTorque: the stop time 1 is before the start time 2"):
        simulate_cs(compiled[model][version], SolverOptions(2.0, 1.0, 0.01, 1e-6), model=model)


def test_fmpy_master_gets_an_error_not_a_crash(compiled) -> None:
    """An importer other than the harness sees an FMI error status (and the FMU's log), not a crash."""
    with pytest.raises(Exception, match="(?i)fmi2ExitInitializationMode|status 3|error"):
        fmpy.simulate_fmu(str(compiled["OmniWheels.Verification.InertiaConstantTorque"]["2.0"]),
                          fmi_type="CoSimulation", start_values={"solver.maxStep": -1.0})


BLOW_UP = """package BlowUp
  model Finite "x = 1/(1 - t): infinite at t = 1"
    Real x(start=1, fixed=true);
  equation
    der(x) = x*x;
    annotation(experiment(StopTime=2, Interval=0.01, Tolerance=1e-6));
  end Finite;
end BlowUp;
"""


@pytest.mark.parametrize("version", VERSIONS)
def test_solver_failure_names_model_time_and_cvode_message(version: str, write_mo) -> None:
    path = write_mo("BlowUp", BLOW_UP)
    info = build_compiled("BlowUp.Finite", library_file=path, cache_dir=path.parent / "cache")
    with pytest.raises(SimulationError) as caught:
        simulate_cs(info.fmu(version), SolverOptions(0.0, 2.0, 0.01, 1e-6), model="BlowUp.Finite")
    text = str(caught.value)
    assert "BlowUp.Finite" in text and "CVODE failed" in text
    t = float(text.split(" at t = ")[1].split(":")[0])
    assert 0.99 < t <= 1.0, text  # the solution leaves every bound just before t = 1


def test_assertion_stops_the_cs_fmu_with_its_message(compiled) -> None:
    model = "OmniWheels.Verification.ShortContact"
    with pytest.raises(SimulationError, match=r"assertion failed at t = 0: ShortContact: needs v0 > 0.*v0 = -1"):
        simulate_cs(compiled[model]["3.0"], SolverOptions(0.0, 1.0, 0.01, 1e-6), start_values={"v0": -1.0},
                    model=model)


def test_a_computed_parameter_cannot_be_set_on_the_cs_route() -> None:
    with pytest.raises(SimulationError, match=r"\['inertia.J'\] cannot be set: computed from other parameters"):
        simulations.simulate("OmniWheels.Verification.InertiaConstantTorque", "cs", params={"inertia.J": 5.0})


BOUND = """package Bound
  model Ramp "x = b*t with b bound to 3*a"
    parameter Real a = 2;
    parameter Real b = 3*a;
    Real x(start=0, fixed=true);
  equation
    der(x) = b;
    annotation(experiment(StopTime=1, Interval=0.01, Tolerance=1e-8));
  end Ramp;
end Bound;
"""


@pytest.mark.parametrize("modifiers, slope", [({"b": 1.5}, 1.5), ({"a": 1.0}, 3.0), ({"a": 1.0, "b": 0.5}, 0.5)])
def test_a_modifier_replaces_a_parameter_binding(modifiers: dict, slope: float, write_mo) -> None:
    """A build modifier of a bound parameter replaces its binding (as a Modelica modifier does), one of an
    independent parameter propagates to the parameters bound to it: x(1) = b."""
    path = write_mo("Bound", BOUND)
    info = build_compiled("Bound.Ramp", library_file=path, cache_dir=path.parent / "cache", modifiers=modifiers)
    r = simulate_cs(info.fmu("3.0"), SolverOptions(0.0, 1.0, 0.01, 1e-8), model="Bound.Ramp")
    assert float(np.asarray(r["x"])[-1]) == pytest.approx(slope, rel=1e-9)


# ------------------------------------------------------------- the constructs

@pytest.fixture(scope="module")
def constructs_file(write_shared_mo) -> Path:
    return write_shared_mo("Constructs", PACKAGE)


@pytest.mark.parametrize("case", CASES, ids=[c.model for c in CASES])
def test_construct_matches_its_closed_form_on_the_cs_route(case, constructs_file: Path) -> None:
    """The exporter's construct models (reinit, dependent parameters, time events, ...) through the compiled FMU."""
    info = build_compiled(f"Constructs.{case.model}", library_file=constructs_file,
                          cache_dir=constructs_file.parent / "cache")
    events = EventLog()
    r = simulate_cs(info.fmu("3.0"), SolverOptions(0.0, case.stop, case.stop / 200, 1e-10),
                    start_values=case.params, events=events, model=case.model)
    counts = SimpleNamespace(states=int(info.counts["states"]), event_indicators=int(info.counts["event_indicators"]))
    case.check(r, events.times, counts)


# --- the nominal attribute scales the absolute tolerance ------------------------------------------

SMALL = """
package Small
  model Decay "x(t) = 1e-6*exp(-t), its nominal saying how small it is"
    Real x(start=1e-6, fixed=true, nominal=1e-6);
  equation
    der(x) = -x;
    annotation(experiment(StopTime=3, Interval=0.01, Tolerance=1e-4));
  end Decay;
  model DecayWithoutNominal "the same without a nominal (1)"
    Real x(start=1e-6, fixed=true);
  equation
    der(x) = -x;
    annotation(experiment(StopTime=3, Interval=0.01, Tolerance=1e-4));
  end DecayWithoutNominal;
end Small;
"""


@pytest.mark.parametrize("route", ["fmu", "cs"])
def test_the_nominal_attribute_scales_the_absolute_tolerance(route: str, write_mo) -> None:
    """With an absolute tolerance of rtol x 1 a state of 1e-6 is hardly controlled; with its nominal
    1e-6 it follows exp(-t) to about the relative tolerance. Both FMU routes honour it, and the
    compiled FMUs declare it in their model description."""
    path = write_mo("Small", SMALL)
    errors = {}
    for model in ("Small.Decay", "Small.DecayWithoutNominal"):
        r = simulations.simulate(model, route, library_file=path)
        errors[model] = np.max(np.abs(r["x"] - 1e-6 * np.exp(-r.time))) / 1e-6
    assert errors["Small.Decay"] < 1e-3
    assert errors["Small.DecayWithoutNominal"] > 10 * errors["Small.Decay"]
    md = fmpy.read_model_description(str(build_compiled("Small.Decay", library_file=path).fmu("3.0")))
    assert float({v.name: v.nominal for v in md.modelVariables}["x"]) == 1e-6


def test_the_runtime_is_compiled_once_for_every_model(tmp_path: Path) -> None:
    """The C runtime holds nothing of a model: its objects are compiled at the first build and shared."""
    sun = sundials.ensure()
    first = runtime_objects(sun, tmp_path)
    stamps = {name: path.stat().st_mtime_ns for name, path in first.items()}
    again = runtime_objects(sun, tmp_path)
    assert again == first and {name: path.stat().st_mtime_ns for name, path in again.items()} == stamps
    assert set(first) == set(RUNTIME_SOURCES) and all(path.stat().st_size > 0 for path in first.values())
    first["ow_core"].unlink()  # a missing object is compiled anew, not taken for built
    assert runtime_objects(sun, tmp_path)["ow_core"].is_file()


SCALES = """
package Scales
  model SlowAndFast "A decay of rate 1 beside an uncoupled oscillator of 5 Hz"
    parameter Real omega(unit="rad/s") = 2*3.141592653589793*5 "Angular frequency of the oscillator";
    Real slow(start=1, fixed=true) "Decays at rate 1";
    Real x(start=1, fixed=true) "The oscillator's position";
    Real v(start=0, fixed=true) "The oscillator's speed";
  equation
    der(slow) = -slow;
    der(x) = v;
    der(v) = -omega^2*x;
    annotation (experiment(StopTime=2, Tolerance=1e-8));
  end SlowAndFast;

  model Chords "Three uncoupled oscillators of 1, 4 and 16 Hz, in arrays"
    parameter Real omega[3](each unit="rad/s") = 2*3.141592653589793*{1, 4, 16} "Angular frequencies";
    Real x[3](each start=1, each fixed=true) "Positions";
    Real v[3](each start=0, each fixed=true) "Speeds";
    Real slow(start=1, fixed=true) "Decays at rate 1";
  equation
    der(x) = v;
    for i in 1:3 loop
      der(v[i]) = -omega[i]^2*x[i];
    end for;
    der(slow) = -slow;
    annotation (experiment(StopTime=1, Tolerance=1e-8));
  end Chords;
end Scales;
"""


@pytest.mark.parametrize("version", VERSIONS)
def test_step_limits_name_the_fast_state_and_leave_the_run_as_it_is(version: str, write_mo) -> None:
    """The local error of a step of order q grows with the (q+1)-th derivative of the solution, omega^(q+1)
    times larger for the oscillator than for the decay: the oscillator sets the steps.  Counting them takes the
    same steps (the solution and the counters of a run without counting, bit for bit), each step counted once."""
    path = write_mo("Scales", SCALES)
    fmu = build_compiled("Scales.SlowAndFast", library_file=path, cache_dir=path.parent / "cache").fmu(version)
    options = SolverOptions(0.0, 2.0, 0.01, 1e-8)
    counted = EventLog(count_step_limits=True)
    result = simulate_cs(fmu, options, model="Scales.SlowAndFast", events=counted)
    plain = simulate_cs(fmu, options, model="Scales.SlowAndFast")
    steps = result.stats["steps"]
    assert sum(counted.step_limits.values()) == steps > 100
    assert set(counted.step_limits) <= {"slow", "x", "v"}
    assert counted.step_limits.get("slow", 0) <= 0.01 * steps, counted.step_limits
    assert plain.stats["steps"] == steps and plain.stats["rhsEvaluations"] == result.stats["rhsEvaluations"]
    for name in ("slow", "x", "v"):
        np.testing.assert_array_equal(result[name], plain[name])
    omega = 2 * np.pi * 5
    np.testing.assert_allclose(result["x"], np.cos(omega * result.time), atol=1e-5)
    np.testing.assert_allclose(result["slow"], np.exp(-result.time), atol=1e-7)


def test_the_bench_gathers_the_step_limits_of_an_array_and_puts_the_fastest_first(write_mo) -> None:
    """Of three oscillators the 16 Hz one, whose derivatives are the largest, sets the steps: its two states
    x[3] and v[3] gathered over the index with the others as x[*] and v[*], the decay far behind."""
    from harness.outputs import bench

    entry = bench.step_limits("Scales.Chords", None, library_file=write_mo("Scales", SCALES))
    assert entry["counted"] == entry["steps"] == sum(entry["states"].values()) == sum(entry["each"].values())
    assert set(entry["states"]) <= {"x[*]", "v[*]", "slow"} and list(entry["states"])[0] != "slow"
    fastest = entry["each"].get("x[3]", 0) + entry["each"].get("v[3]", 0)
    assert fastest >= 0.9 * entry["counted"], entry["each"]
    assert entry["states"].get("slow", 0) <= 0.01 * entry["counted"]


@pytest.mark.parametrize("version", VERSIONS)
def test_counting_the_step_limits_leaves_a_run_with_events_as_it_is(version: str, compiled) -> None:
    """The bouncing ball's six contacts: every restart after an event counts the step before it, and the run takes
    the steps, the events and the values of a run without counting, bit for bit."""
    model = "OmniWheels.Verification.BouncingBall"
    options = SolverOptions(0.0, 2.5, 0.01, 1e-8)
    counted, plain_events = EventLog(count_step_limits=True), EventLog()
    result = simulate_cs(compiled[model][version], options, model=model, events=counted)
    plain = simulate_cs(compiled[model][version], options, model=model, events=plain_events)
    assert counted.times == plain_events.times and len(counted.times) == 6
    for key in ("steps", "rhsEvaluations", "rootEvaluations", "jacobianEvaluations", "events"):
        assert result.stats[key] == plain.stats[key], key
    for name in plain.names:
        np.testing.assert_array_equal(result[name], plain[name], err_msg=name)
    assert sum(counted.step_limits.values()) == result.stats["steps"]
    assert set(counted.step_limits) <= {"h", "v"}


def test_step_limits_are_counted_on_the_cs_route_only(compiled) -> None:
    """The fmu route's CVODE is fmpy's, which does not count them: asking there is an error, not an empty count."""
    model = "OmniWheels.Verification.BouncingBall"
    with pytest.raises(SimulationError, match="cs route"):
        simulate_fmu(compiled[model]["3.0"], SolverOptions(0.0, 1.0, 0.01, 1e-6), model=model,
                     events=EventLog(count_step_limits=True))
