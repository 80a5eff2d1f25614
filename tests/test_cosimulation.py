"""FMUs a co-simulation master drives: top-level inputs and outputs, input events, bad input from a master.

The user's model lives in a temporary folder, not in the library: the forklift
behind its inverse kinematics, ``input Real vx, vy, Omega`` and ``output Real
x, y, psi``.  Its oracles: the integral of the commanded body velocity
(:func:`harness.checks.kinematics.integrate_pose`, as the platform tests judge eq. (8)),
and the same command computed inside the model (parameter ``inside = 1``), which
an input step set by the master must reproduce.
"""

from __future__ import annotations

import ctypes
import re
from pathlib import Path

import fmpy
import numpy as np
import pytest
from conftest import write_package
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu
from scipy.integrate import BDF

from harness import cli
from harness.checks import oracles
from harness.checks.kinematics import integrate_pose
from harness.compiler import build_compiled
from harness.compiler.compiled import VERSIONS
from harness.modelica import library

FORKLIFT = """package UserCosim "A user's FMU around the forklift: body velocity commands in, pose out"
  model Forklift "The forklift behind its inverse kinematics"
    input Real vx(unit="m/s") "Command along the platform x axis";
    input Real vy(unit="m/s") "Command along the platform y axis";
    input Real Omega(unit="rad/s") "Yaw rate command";
    output Real x(unit="m") = platform.x "Platform centre along world x";
    output Real y(unit="m") = platform.y "Platform centre along world y";
    output Real psi(unit="rad") = platform.psi "Platform heading";
    parameter Real inside(unit="1") = 0 "1: the command below, 0: the inputs";
    parameter Real vxInside(unit="m/s") = 0.3 "The command inside: vx";
    parameter Real vyStep(unit="m/s") = 0.4 "The command inside: vy steps to this at t = 1 s";
    parameter Real OmegaInside(unit="rad/s") = 0.2 "The command inside: Omega";
    OmniWheels.Platforms.Kinematics.MecanumInverse inverse(L=platform.L, W=platform.W, R=platform.R,
      rollerAngle=platform.rollerAngle);
    OmniWheels.Platforms.MecanumPlatform platform;
  equation
    inverse.vx = inside*vxInside + (1 - inside)*vx;
    inverse.vy = inside*(if time >= 1 then vyStep else 0) + (1 - inside)*vy;
    inverse.Omega = inside*OmegaInside + (1 - inside)*Omega;
    connect(inverse.w, platform.wRef);
    annotation(experiment(StopTime=3, Interval=0.01, Tolerance=1e-8));
  end Forklift;
end UserCosim;
"""

SMALL = """package Small "inputs of every type, a relation on an input, an output fed through"
  model InOut
    input Real u(unit="m/s") "Speed command";
    input Integer gear(start=1) "Gear: multiplies the speed";
    input Boolean reverse(start=false) "Drive backwards";
    output Real y(unit="m") "Position, doubled";
    output Real v(unit="m/s") = u "The command, fed through";
    Real x(start=0, fixed=true, unit="m") "Position";
    Integer shifts(start=0, fixed=true) "Shifts up from first gear";
  equation
    der(x) = (if reverse then -1 else 1)*gear*u;
    y = 2*x;
    when gear > 1 then
      shifts = pre(shifts) + 1;
    end when;
    annotation(experiment(StopTime=2, Interval=0.01, Tolerance=1e-8));
  end InOut;
end Small;
"""

COMMAND = (0.3, 0.4, 0.2)  # vx, vy after the step at t = 1 s, Omega
START = {"platform.velocity0[1]": COMMAND[0], "platform.Omega0": COMMAND[2]}  # in motion: no step at t = 0
STOP, INTERVAL = 3.0, 0.01
STEP_AGREEMENT = 1e-6  # of each signal's range: an input step against the same command inside the model
PATH_ERROR = 0.02  # of the path: the forklift lags a step of vy by its tire slip (the platform tests' 1% is for ramps)


@pytest.fixture(scope="module")
def forklift(tmp_path_factory) -> dict[str, Path]:
    """The user's FMUs, FMI 2.0 and 3.0, from a package folder outside the library (OmniWheels stays loaded)."""
    root = tmp_path_factory.mktemp("user-cosim")
    path = write_package(root, "UserCosim", FORKLIFT)
    return build_compiled("UserCosim.Forklift", library_file=path, cache_dir=root / "cache").fmus


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> dict[str, Path]:
    path = write_package(tmp_path_factory.mktemp("small-inout"), "Small", SMALL)
    return build_compiled("Small.InOut", library_file=path, cache_dir=path.parent / "cache").fmus


def _signals() -> np.ndarray:
    vx, vy, omega = COMMAND
    rows = [(0.0, vx, 0.0, omega), (1.0, vx, 0.0, omega), (1.0, vx, vy, omega), (STOP, vx, vy, omega)]
    return np.array(rows, dtype=[("time", float), ("vx", float), ("vy", float), ("Omega", float)])


def _run(fmu: Path, fmi_type: str, **kw) -> np.ndarray:
    return fmpy.simulate_fmu(str(fmu), fmi_type=fmi_type, output=["x", "y", "psi"], output_interval=INTERVAL,
                             relative_tolerance=1e-8, stop_time=STOP, **kw)


@pytest.fixture(scope="module")
def inside(forklift) -> np.ndarray:
    """The command computed inside the model: the reference of the input runs."""
    return _run(forklift["2.0"], "CoSimulation", start_values={**START, "inside": 1.0})


def _model_variables(fmu: Path) -> dict[str, fmpy.model_description.ModelVariable]:
    return {v.name: v for v in fmpy.read_model_description(str(fmu)).modelVariables}


@pytest.mark.parametrize("version", VERSIONS)
def test_user_model_exports_its_inputs_and_outputs(version: str, forklift) -> None:
    fmu = forklift[version]
    assert validate_fmu(str(fmu)) == []
    variables = _model_variables(fmu)
    units = {"vx": "m/s", "vy": "m/s", "Omega": "rad/s", "x": "m", "y": "m", "psi": "rad"}
    for name, unit in units.items():
        v = variables[name]
        assert v.causality == ("input" if name in ("vx", "vy", "Omega") else "output"), name
        assert v.unit == unit and v.description, name
    assert {n for n, v in variables.items() if v.causality == "input"} == {"vx", "vy", "Omega"}
    assert {n for n, v in variables.items() if v.causality == "output"} == {"x", "y", "psi"}
    md = fmpy.read_model_description(str(fmu))
    outputs = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    # the pose is a state of the chassis: no direct feedthrough of the commands
    assert outputs.keys() == {"x", "y", "psi"} and all(not d & {"vx", "vy", "Omega"} for d in outputs.values())
    derivative_deps = set().union(*({d.name for d in u.dependencies} for u in md.derivatives))
    assert {"vx", "vy", "Omega"} <= derivative_deps  # the commands drive the wheels, and so the chassis


def test_master_with_an_input_table_follows_the_integral_of_the_commands(forklift, inside) -> None:
    """fmpy's simulate_fmu feeds a step of vy at t = 1 s: the forklift follows the integral of the commands
    as closely as it does with the same command inside the model (its slip after the step)."""
    r = _run(forklift["2.0"], "CoSimulation", input=_signals(), start_values=START)
    t = np.linspace(0.0, STOP, 30001)
    vx, vy, omega = COMMAND
    pose = integrate_pose(t, np.full_like(t, vx), np.where(t >= 1.0, vy, 0.0), np.full_like(t, omega))

    def error(run: np.ndarray) -> float:
        return float(np.max(np.hypot(run["x"] - np.interp(run["time"], pose.t, pose.x),
                                     run["y"] - np.interp(run["time"], pose.t, pose.y))))

    assert error(r) < PATH_ERROR * pose.path_length, f"{error(r):.4f} m on a path of {pose.path_length:.3f} m"
    assert error(r) <= error(inside) + STEP_AGREEMENT * pose.path_length
    assert np.max(np.abs(r["psi"] - np.interp(r["time"], pose.t, pose.psi))) < np.radians(1.0)


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("version", VERSIONS)
def test_an_input_step_gives_the_trajectory_of_the_same_command_inside(version: str, fmi_type: str, forklift,
                                                                         inside) -> None:
    r = _run(forklift[version], fmi_type, input=_signals(), start_values=START)
    for name in ("x", "y", "psi"):
        scale = float(np.ptp(inside[name]))
        deviation = float(np.max(np.abs(r[name] - np.interp(r["time"], inside["time"], inside[name]))))
        assert deviation < STEP_AGREEMENT * scale, f"{name}: {deviation / scale:.2e} of its range"


# ------------------------------------------------------- every input type, feedthrough


@pytest.mark.parametrize("version", VERSIONS)
def test_inputs_of_every_type_are_exported_with_their_dependencies(version: str, small) -> None:
    fmu = small[version]
    assert validate_fmu(str(fmu)) == []
    variables = _model_variables(fmu)
    assert {n: (v.causality, v.variability, v.type) for n, v in variables.items() if v.causality == "input"} == {
        "u": ("input", "continuous", "Real" if version == "2.0" else "Float64"),
        "gear": ("input", "discrete", "Integer" if version == "2.0" else "Int32"),
        "reverse": ("input", "discrete", "Boolean")}
    md = fmpy.read_model_description(str(fmu))
    outputs = {u.variable.name: sorted(d.name for d in u.dependencies) for u in md.outputs}
    assert outputs == {"y": ["x"], "v": ["u"]}
    assert sorted(d.name for d in md.derivatives[0].dependencies) == ["gear", "reverse", "u"]  # not on x itself
    assert variables["der(x)"].unit == "m/s"


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("version", VERSIONS)
def test_discrete_inputs_are_events(version: str, fmi_type: str, small) -> None:
    """x = integral of (reverse ? -1 : 1)*gear*u; a gear change is an event the when-clause sees."""
    rows = [(0.0, 1.0, 1, False), (0.5, 1.0, 1, False), (0.5, 1.0, 2, False), (1.5, 1.0, 2, False),
            (1.5, 1.0, 2, True), (2.0, 1.0, 2, True)]
    signals = np.array(rows, dtype=[("time", float), ("u", float), ("gear", np.int32), ("reverse", np.bool_)])
    r = fmpy.simulate_fmu(str(small[version]), fmi_type=fmi_type, input=signals, output=["y", "shifts"],
                          output_interval=0.01, stop_time=2.0)
    t = r["time"]
    x = np.where(t < 0.5, t, np.where(t < 1.5, 0.5 + 2 * (t - 0.5), 2.5 - 2 * (t - 1.5)))
    keep = (np.abs(t - 0.5) > 0.011) & (np.abs(t - 1.5) > 0.011)  # CS: the input changes at a communication point
    np.testing.assert_allclose(r["y"][keep], 2 * x[keep], atol=1e-6)
    assert r["shifts"][-1] == 1


# ------------------------------------------------------- bad input from a master


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("case, message", [
    ("nan", r"the input u = nan at t = 0\.5 is not finite"),
    ("inf", r"the input u = inf at t = 0\.5 is not finite"),
    ("output", r"y cannot be set: it is computed"),
    ("parameter", r"the parameter solver\.maxStep is fixed after initialisation"),
    ("negative", r"the communication step -0\.1 is negative"),
    ("huge", r"past the stop time"),
    ("order", r"doStep from t = 0\.25, but the FMU is at t = 0\.5"),
    ("terminated", r"doStep called after terminate"),
])
def test_bad_input_from_a_master_is_an_error_naming_the_variable(version: str, case: str, message: str,
                                                                   small, capfd) -> None:
    fmu = small[version]
    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = _slave(fmu, version)
    try:
        if version == "2.0":
            slave.setupExperiment(startTime=0.0, stopTime=2.0)
            slave.enterInitializationMode()
        else:
            slave.enterInitializationMode(startTime=0.0, stopTime=2.0)
        slave.exitInitializationMode()
        _do_step(slave, version, 0.0, 0.5)
        with pytest.raises(FMICallException):
            if case in ("nan", "inf"):
                _set_real(slave, version, [vr["u"]], [float(case)])
            elif case == "output":
                _set_real(slave, version, [vr["y"]], [1.0])
            elif case == "parameter":
                _set_real(slave, version, [vr["solver.maxStep"]], [1.0])
            elif case == "negative":
                _do_step(slave, version, 0.5, -0.1)
            elif case == "huge":
                _do_step(slave, version, 0.5, 1e9)
            elif case == "terminated":
                slave.terminate()
                _do_step(slave, version, 0.5, 0.1)
            else:
                _do_step(slave, version, 0.25, 0.1)
    finally:
        slave.freeInstance()
    assert re.search(message, capfd.readouterr().out), message


def _slave(fmu: Path, version: str):
    md = fmpy.read_model_description(str(fmu))
    unzipped = fmpy.extract(str(fmu))
    if version == "2.0":
        slave = fmpy.fmi2.FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
        slave.instantiate(loggingOn=True)
    else:
        slave = fmpy.fmi3.FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
        slave.instantiate(loggingOn=True)
    return slave


def _set_real(slave, version: str, vrs: list[int], values: list[float]) -> None:
    (slave.setReal if version == "2.0" else slave.setFloat64)(vrs, values)


def _do_step(slave, version: str, t: float, h: float) -> None:
    slave.doStep(t, h)


# ------------------------------------------------------- FMU state


class _Api:
    """The few calls of a CS or ME instance that the state tests make, for FMI 2.0 and 3.0 alike."""

    def __init__(self, fmu: Path, version: str, interface: str = "CoSimulation") -> None:
        self.md = fmpy.read_model_description(str(fmu))
        self.version = version
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        unzipped = fmpy.extract(str(fmu))
        kinds = {("2.0", "CoSimulation"): fmpy.fmi2.FMU2Slave, ("3.0", "CoSimulation"): fmpy.fmi3.FMU3Slave,
                 ("2.0", "ModelExchange"): fmpy.fmi2.FMU2Model, ("3.0", "ModelExchange"): fmpy.fmi3.FMU3Model}
        ident = (self.md.coSimulation if interface == "CoSimulation" else self.md.modelExchange).modelIdentifier
        self.fmu = kinds[(version, interface)](guid=self.md.guid, unzipDirectory=unzipped, modelIdentifier=ident,
                                               instanceName="state")
        self.fmu.instantiate()

    def initialize(self, stop: float, inputs: dict[str, float]) -> None:
        if self.version == "2.0":
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
        self.set(inputs)
        self.fmu.exitInitializationMode()

    def set(self, values: dict[str, float]) -> None:
        setter = self.fmu.setReal if self.version == "2.0" else self.fmu.setFloat64
        setter([self.vr[n] for n in values], list(values.values()))

    def get(self, names: list[str]) -> list[float]:
        getter = self.fmu.getReal if self.version == "2.0" else self.fmu.getFloat64
        return list(getter([self.vr[n] for n in names]))

    def save(self):
        return self.fmu.getFMUstate() if self.version == "2.0" else self.fmu.getFMUState()

    def restore(self, state) -> None:
        (self.fmu.setFMUstate if self.version == "2.0" else self.fmu.setFMUState)(state)

    def serialize(self, state) -> bytes:
        return bytes(self.fmu.serializeFMUstate(state) if self.version == "2.0" else self.fmu.serializeFMUState(state))

    def deserialize(self, data: bytes):
        return (self.fmu.deSerializeFMUstate if self.version == "2.0" else self.fmu.deserializeFMUState)(data)

    def steps(self, t0: float, t1: float, h: float, names: list[str]) -> list[list[float]]:
        out = []
        for k in range(int(round((t1 - t0) / h))):
            self.fmu.doStep(t0 + k * h, h)
            out.append(self.get(names))
        return out


POSE = ["x", "y", "psi"]


@pytest.mark.parametrize("version", VERSIONS)
def test_a_restored_cs_state_repeats_the_run_bit_for_bit(version: str, forklift) -> None:
    """To 2 s, save, on to 4 s; restore, on to 4 s again; and the serialized state in a fresh instance:
    the same values, bit for bit (CVODE's step history included)."""
    command = dict(zip(("vx", "vy", "Omega"), COMMAND, strict=False))
    a = _Api(forklift[version], version)
    a.initialize(4.0, command)
    a.steps(0.0, 2.0, 0.05, POSE)
    saved = a.save()
    first = a.steps(2.0, 4.0, 0.05, [*POSE, "platform.Fz[1]"])
    a.restore(saved)
    again = a.steps(2.0, 4.0, 0.05, [*POSE, "platform.Fz[1]"])
    data = a.serialize(saved)
    b = _Api(forklift[version], version)
    b.restore(b.deserialize(data))
    fresh = b.steps(2.0, 4.0, 0.05, [*POSE, "platform.Fz[1]"])
    assert first == again == fresh
    assert first[-1][1] > 0.5  # it moved: vy = 0.4 m/s for 2 s


@pytest.mark.parametrize("version", VERSIONS)
def test_a_restored_me_state_gives_the_same_values(version: str, small) -> None:
    """Model Exchange: the state holds time, states, inputs and discrete memory; an explicit Euler loop
    from a restored state repeats its values exactly."""
    a = _Api(small[version], version, "ModelExchange")
    a.initialize(2.0, {"u": 1.5})
    if version == "2.0":
        a.fmu.newDiscreteStates()
    else:
        a.fmu.updateDiscreteStates()
    a.fmu.enterContinuousTimeMode()

    x, dx = np.zeros(1), np.zeros(1)
    px, pdx = (v.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for v in (x, dx))
    derivatives = a.fmu.getDerivatives if version == "2.0" else a.fmu.getContinuousStateDerivatives

    def euler(t0: float, n: int, h: float) -> list[float]:
        a.fmu.getContinuousStates(px, 1)
        for k in range(n):
            a.fmu.setTime(t0 + k * h)
            derivatives(pdx, 1)
            x[:] = x + h * dx
            a.fmu.setTime(t0 + (k + 1) * h)
            a.fmu.setContinuousStates(px, 1)
        return a.get(["x", "y", "v"])

    euler(0.0, 100, 0.005)
    saved = a.save()
    first = euler(0.5, 100, 0.005)
    a.restore(saved)
    assert a.get(["x"])[0] == pytest.approx(0.75, rel=1e-12)  # x = u*t at t = 0.5
    again = euler(0.5, 100, 0.005)
    assert first == again and first[0] == pytest.approx(1.5, rel=1e-12)


def test_a_state_of_another_model_is_refused(forklift, small, capfd) -> None:
    a = _Api(small["2.0"], "2.0")
    a.initialize(2.0, {"u": 1.0})
    data = a.serialize(a.save())
    b = _Api(forklift["2.0"], "2.0")
    with pytest.raises(FMICallException):
        b.deserialize(data)
    assert "a serialized FMU state of" in capfd.readouterr().out


# ------------------------------------------------------- Model Exchange events


def _restart_only_on_flag(fmu: Path, version: str, stop: float, max_step: float, names: list[str]):
    """A minimal ME importer: scipy's BDF, event indicators checked after each step and the event located
    by bisection on the step's dense output; the integrator restarts at an event only when the FMU
    reports valuesOfContinuousStatesChanged (as fmusim 0.0.39 does), else it goes on with its history."""
    api = _Api(fmu, version, "ModelExchange")
    api.initialize(stop, {})
    nx, nz = api.md.numberOfContinuousStates, api.md.numberOfEventIndicators
    x, dx, z = np.zeros(nx), np.zeros(nx), np.zeros(nz)
    px, pdx, pz = (a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in (x, dx, z))
    fmu_ = api.fmu
    derivatives = fmu_.getDerivatives if version == "2.0" else fmu_.getContinuousStateDerivatives

    def event_update() -> bool:  # fmpy gives the event info as a tuple, valuesOfContinuousStatesChanged 4th
        return bool((fmu_.newDiscreteStates() if version == "2.0" else fmu_.updateDiscreteStates())[3])

    def at(t: float, y: np.ndarray) -> None:
        fmu_.setTime(t)
        x[:] = y
        fmu_.setContinuousStates(px, nx)

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        at(t, y)
        derivatives(pdx, nx)
        return dx.copy()

    def indicators(t: float, y: np.ndarray) -> np.ndarray:
        at(t, y)
        fmu_.getEventIndicators(pz, nz)
        return np.sign(z)

    def start(t: float) -> BDF:
        fmu_.getContinuousStates(px, nx)
        return BDF(rhs, t, x.copy(), stop, max_step=max_step, rtol=1e-9, atol=1e-12)

    event_update()
    fmu_.enterContinuousTimeMode()
    solver, times, rows, restarts = start(0.0), [0.0], [api.get(names)], 0
    side = indicators(0.0, solver.y)
    while solver.status == "running":
        t_before = solver.t
        solver.step()
        now = indicators(solver.t, solver.y)
        if np.array_equal(now, side):
            times.append(solver.t)
            rows.append(api.get(names))
            continue
        dense, lo, hi = solver.dense_output(), t_before, solver.t
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if not np.array_equal(indicators(mid, dense(mid)), side) else (mid, hi)
        at(hi, dense(hi))
        fmu_.enterEventMode()
        changed = event_update()
        fmu_.enterContinuousTimeMode()
        times.append(hi)
        rows.append(api.get(names))
        side = indicators(hi, dense(hi))
        if changed:
            solver, restarts = start(hi), restarts + 1
        else:
            at(solver.t, solver.y)
    fmu_.terminate()
    return np.array(times), {n: np.array([r[k] for r in rows]) for k, n in enumerate(names)}, restarts


ME_IMPORTER_CASES = [pytest.param("OmniWheels.Verification.ShortContact", 0.01, id="ShortContact"),
                     pytest.param("OmniWheels.Verification.BouncingBall", 0.001, id="BouncingBall")]


@pytest.fixture(scope="module")
def verification_fmus() -> dict[str, dict[str, Path]]:
    return {case.values[0]: build_compiled(case.values[0]).fmus for case in ME_IMPORTER_CASES}


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("model, max_step", ME_IMPORTER_CASES)
def test_an_importer_that_restarts_only_on_the_flag_gets_the_contacts_right(model: str, max_step: float,
                                                                            version: str, verification_fmus) -> None:
    fmu = verification_fmus[model][version]
    stop = float(fmpy.read_model_description(str(fmu)).defaultExperiment.stopTime)
    names = list(oracles.SIGNALS_TO_COMPARE[model])
    t, values, restarts = _restart_only_on_flag(fmu, version, stop, max_step, names)
    contacts = oracles.CONTACTS[model](stop)
    assert restarts >= 2 * len(contacts)  # at least each touch-down and each lift-off switches the force
    assert t[-1] == pytest.approx(stop)
    keep = np.ones_like(t, dtype=bool)
    for begin, end in contacts:
        keep &= (np.abs(t - begin) > 1e-6) & (np.abs(t - end) > 1e-6)
    expected = oracles.ORACLES[model](t)
    for name in names:
        scale = float(np.max(np.abs(expected[name])))
        error = float(np.max(np.abs(values[name][keep] - expected[name][keep])))
        assert error < 1e-4 * scale, f"{name}: {error / scale:.2e} of its peak off the closed form"


# ------------------------------------------------------- what a master shows and logs


@pytest.mark.parametrize("version", VERSIONS)
@pytest.mark.parametrize("model", [case.values[0] for case in ME_IMPORTER_CASES], ids=lambda m: m.rsplit(".", 1)[-1])
def test_the_model_description_a_master_shows(model: str, version: str, verification_fmus) -> None:
    """fmpy's validation is clean; no runtime helper (__...) is listed but the event indicators that FMI 3.0's
    ModelStructure requires; every Real has a unit (derivatives included); the metadata are there."""
    fmu = verification_fmus[model][version]
    assert validate_fmu(str(fmu)) == []
    md = fmpy.read_model_description(str(fmu))
    helpers = [v.name for v in md.modelVariables if v.name.startswith("__")]
    assert all(n.startswith("__event_indicator_") for n in helpers) and (version == "3.0" or not helpers), helpers
    assert len(md.eventIndicators if version == "3.0" else []) == (len(helpers) if version == "3.0" else 0)
    reals = [v for v in md.modelVariables if v.type in ("Real", "Float64") and not v.name.startswith("__")]
    assert [v.name for v in reals if not v.unit] == []
    assert any(v.name.startswith("der(") for v in reals)
    assert md.description == library.get_class(model).description
    assert md.version and md.author and md.license and md.generationDateAndTime


def _events_logged(fmu: Path, version: str, logging_on: bool) -> list[str]:
    messages: list[str] = []
    md = fmpy.read_model_description(str(fmu))
    unzipped = fmpy.extract(str(fmu))
    if version == "2.0":
        slave = fmpy.fmi2.FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                                    modelIdentifier=md.coSimulation.modelIdentifier)
        callbacks = fmpy.fmi2.fmi2CallbackFunctions()
        callbacks.logger = fmpy.fmi2.fmi2CallbackLoggerTYPE(lambda env, name, status, cat, msg: messages.append(
            cat.decode()))
        callbacks.allocateMemory = fmpy.fmi2.fmi2CallbackAllocateMemoryTYPE(fmpy.fmi2.calloc)
        callbacks.freeMemory = fmpy.fmi2.fmi2CallbackFreeMemoryTYPE(fmpy.fmi2.free)
        slave.instantiate(callbacks=callbacks, loggingOn=logging_on)
        slave.setupExperiment(startTime=0.0, stopTime=6.0)
        slave.enterInitializationMode()
    else:
        slave = fmpy.fmi3.FMU3Slave(guid=md.guid, unzipDirectory=unzipped,
                                    modelIdentifier=md.coSimulation.modelIdentifier)
        slave.instantiate(loggingOn=logging_on, logMessage=lambda env, status, cat, msg: messages.append(
            cat.decode()))
        slave.enterInitializationMode(startTime=0.0, stopTime=6.0)
    slave.exitInitializationMode()
    slave.doStep(0.0, 6.0)
    slave.terminate()
    slave.freeInstance()
    return messages


@pytest.mark.parametrize("version", VERSIONS)
def test_logging_on_at_instantiation_logs_the_events(version: str, verification_fmus) -> None:
    fmu = verification_fmus["OmniWheels.Verification.ShortContact"][version]
    assert _events_logged(fmu, version, True).count("logEvents") >= 2  # into the fence and out of it
    assert _events_logged(fmu, version, False) == []


# ------------------------------------------------------- python -m harness export


@pytest.mark.parametrize("version", VERSIONS)
def test_export_writes_one_fmu_where_the_user_says_and_lists_it(version: str, small, tmp_path, capsys) -> None:
    library_file = next(iter(small.values())).parent.parent / "package.mo"
    out = tmp_path / "mine" / "InOut.fmu"
    assert cli.main(["export", "Small.InOut", "--fmi-version", version, "--out", str(out),
                     "--library", str(library_file)]) == 0
    md = fmpy.read_model_description(str(out))
    assert md.fmiVersion == version and md.modelExchange and md.coSimulation
    text = capsys.readouterr().out
    assert "interfaces: Model Exchange" in text and "Co-Simulation" in text
    inputs = text.split("inputs (3):")[1].split("outputs")[0]
    assert all(name in inputs for name in ("u = 0.0 [m/s] \"Speed command\"", "gear", "reverse"))
    assert "outputs (2):" in text and "    y [m]" in text


def test_export_of_an_unknown_model_is_a_harness_error(capsys) -> None:
    assert cli.main(["export", "OmniWheels.Verification.NoSuchModel"]) == 1
    assert "NoSuchModel" in capsys.readouterr().err


# ------------------------------------------------------- the README's master


README_MASTER = "### A co-simulation master in Python"


@pytest.fixture(scope="module")
def readme_master() -> dict:
    """The README's master, run as the README prints it (the first Python block after its heading)."""
    text = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
    code = text.split(README_MASTER, 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102 - our own README's example
    return namespace


def test_the_readme_master_tracks_the_circle_and_its_rollback_leaves_no_trace(readme_master) -> None:
    fmu = str(build_compiled("OmniWheels.Examples.Cosimulation.MecanumPlatformFMU").fmu("2.0"))
    run = np.array(readme_master["track"](fmu))
    t, x, y, psi = run.T
    angle = 0.25 * t  # the circle of the README: radius 1 m at 0.25 m/s
    error = np.hypot(x - np.sin(angle), y - (1 - np.cos(angle)))
    assert t[-1] == pytest.approx(8.0) and np.hypot(x[-1], y[-1]) > 1.5  # it went more than half way round
    assert np.max(error) < 0.02 and np.max(error[t > 2.0]) < 0.005 and np.max(np.abs(psi)) < np.radians(0.1)
    # the look-ahead after the saved state changed nothing: the same run with the state only saved and restored
    assert np.array_equal(run, np.array(readme_master["track"](fmu, look_ahead=False)))


@pytest.mark.parametrize("model, wheels", [("MecanumPlatformFMU", 4), ("KiwiPlatformFMU", 3)])
def test_the_library_platform_fmus_show_commands_in_and_motion_out(model: str, wheels: int) -> None:
    fmu = build_compiled(f"OmniWheels.Examples.Cosimulation.{model}").fmu("2.0")
    assert validate_fmu(str(fmu)) == []
    variables = _model_variables(fmu)
    inputs = {n: v.unit for n, v in variables.items() if v.causality == "input"}
    outputs = {n: v.unit for n, v in variables.items() if v.causality == "output"}
    assert inputs == {"vxRef": "m/s", "vyRef": "m/s", "OmegaRef": "rad/s"}
    assert outputs == {"x": "m", "y": "m", "psi": "rad", "vx": "m/s", "vy": "m/s", "Omega": "rad/s",
                       **{f"omega[{i}]": "rad/s" for i in range(1, wheels + 1)},
                       **{f"Fz[{i}]": "N" for i in range(1, wheels + 1)}}
