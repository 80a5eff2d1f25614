"""The individual-roller wheel (issue 4, paper section 2.3.1) against geometry and closed forms.

Oracles (:mod:`roller_oracle`, written from the documented equations, and :mod:`harness.checks.tmeasy`):
the closed-form load ripple and its Fourier coefficient, the closed-form hand-over times, an
independent NumPy/SciPy integration of the wheel on the rig, and the SingleRollerWheel on the
same rig for the revolution-averaged force.

The rigs differentiate the prescribed carrier position, which Rumoca's own simulator does not
reduce; they run on the FMU route.  The native route runs the wheel on a free carried mass
(``CoastingOmniWheel`` with the wheel redeclared, written into a copy of the library).
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
import simulations
from roller_oracle import (
    CX,
    CY,
    CZ,
    DZ,
    HEIGHT,
    IRW_RIG,
    J_ROLLER,
    MECANUM,
    RAMP,
    SRW_RIG,
    Case,
    R,
    Reference,
    fundamental_of_closed_form,
    handover_times,
    load_at,
    resample,
    revolution_mean,
    ripple_height,
)

from harness.checks.tmeasy import FZ_NOM, X_2NOM, X_NOM, Y_2NOM, Y_NOM, Table, line_through, quadratic_through
from harness.errors import SimulationError
from harness.routes import native
from harness.routes.model_exchange import EventLog

INTERVAL = 5e-4  # output interval and maximum step of the rig runs
VARIANT_N = (6, 12)  # rigs with other roller counts, written into a copy of the library
_library: dict[str, object] = {}
_cache: dict[tuple, tuple] = {}


@pytest.fixture(scope="session", autouse=True)
def _variants_in_tmp(tmp_path_factory):
    """Write the library copy of :func:`variants_library` under pytest's temporary directory."""
    variants_library(tmp_path_factory.mktemp("irw_variants"))


def variants_library(folder=None):
    """A copy of the library with rig variants: nRollers is structural, so each n is its own model.

    Also a coasting wheel on a free mass (``CoastingIRW``: CoastingOmniWheel with the wheel
    redeclared) that Rumoca's own simulator runs, and invalid-parameter variants in source.
    """
    if "file" not in _library:
        import tempfile
        from pathlib import Path

        from harness.modelica import library

        folder = Path(folder) if folder is not None else Path(tempfile.mkdtemp(prefix="irw-variants-"))
        root = folder / "OmniWheels"
        shutil.copytree(library.LIBRARY_ROOT, root)
        examples = root / "Wheels" / "Examples"
        names = []
        for n in VARIANT_N:
            names.append(f"IrwRig{n}")
            (examples / f"IrwRig{n}.mo").write_text(
                "within OmniWheels.Wheels.Examples;\n"
                f'model IrwRig{n} "The individual-roller rig with {n} rollers"\n'
                f"  extends OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig(nRollers={n});\n"
                f"end IrwRig{n};\n", encoding="utf-8")
        names.append("CoastingIRW")
        (examples / "CoastingIRW.mo").write_text(
            "within OmniWheels.Wheels.Examples;\n"
            'model CoastingIRW "The coasting omni-wheel with the individual-roller wheel"\n'
            "  OmniWheels.Wheels.Examples.CoastingOmniWheel rig(\n"
            "    redeclare OmniWheels.Wheels.IndividualRollerWheel wheel(nRollers=8));\n"
            "end CoastingIRW;\n", encoding="utf-8")
        # The roller tables changed in Modelica source (a modifier, as a user writes it), on the
        # rig (FMU route) and on the coasting mass (native route): see TABLE_CHANGES.
        names.append("IrwTables")
        (examples / "IrwTables.mo").write_text(
            "within OmniWheels.Wheels.Examples;\n"
            'model IrwTables "The individual-roller rig with changed roller tables"\n'
            f"  extends OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig(wheel({TABLE_MODIFIER}));\n"
            "end IrwTables;\n", encoding="utf-8")
        names.append("CoastingIRWTables")
        (examples / "CoastingIRWTables.mo").write_text(
            "within OmniWheels.Wheels.Examples;\n"
            'model CoastingIRWTables "The coasting individual-roller wheel with changed roller tables"\n'
            "  OmniWheels.Wheels.Examples.CoastingOmniWheel rig(\n"
            f"    redeclare OmniWheels.Wheels.IndividualRollerWheel wheel(nRollers=8, {TABLE_MODIFIER}));\n"
            "end CoastingIRWTables;\n", encoding="utf-8")
        for case, modifier in SOURCE_BAD.items():
            names.append(f"IrwBad_{case}")
            (examples / f"IrwBad_{case}.mo").write_text(
                "within OmniWheels.Wheels.Examples;\n"
                f'model IrwBad_{case} "Coasting individual-roller wheel with an invalid parameter"\n'
                "  OmniWheels.Wheels.Examples.CoastingOmniWheel rig(\n"
                f"    redeclare OmniWheels.Wheels.IndividualRollerWheel wheel({modifier}));\n"
                f"end IrwBad_{case};\n", encoding="utf-8")
        with (examples / "package.order").open("a", encoding="utf-8") as order:
            order.writelines(f"{name}\n" for name in names)
        _library["file"] = root / "package.mo"
    return _library["file"]


def rig_model(n: int) -> str:
    return IRW_RIG if n == 8 else f"OmniWheels.Wheels.Examples.IrwRig{n}"


def rig(case: Case, stop_time: float = 2.0, events: EventLog | None = None):
    """The rig result on the cs route (CVODE inside the FMU, tolerance 1e-8), cached per case.

    The compiled FMU is about ten times faster on the rollers than the ME route's Python loop; the two
    routes are compared on this rig in tests/test_cs_route.py."""
    key = (case, stop_time)
    if key not in _cache:
        log = EventLog()
        lib = None if case.n == 8 else variants_library()
        r = simulations.simulate(rig_model(case.n), "cs", params=case.params(), stop_time=stop_time, interval=INTERVAL,
                              tolerance=1e-8, events=log, library_file=lib)
        _cache[key] = (r, log)
    r, log = _cache[key]
    if events is not None:
        events.times.extend(log.times)
    return r


SOURCE_BAD = {
    "nRollers_2": "nRollers=2",
    "rollers_without_ends": "nRollers=3",
    "R0_zero": "R0=0",
    "rollerInertia_zero": "rollerInertia=0",
    "roller_table": "rollerData(yNom(sS=0.1))",
}
SOURCE_BAD_KEYS = {"nRollers_2": "nRollers_2", "rollers_without_ends": "rollers_without_ends",
                   "R0_zero": "roller_radius_equals_wheel_radius",
                   "rollerInertia_zero": "rollerInertia_zero", "roller_table": "roller_table_invalid"}

# Changed roller tables (each field of each table moved, within the valid ranges) for the tests
# that the x tables reach the axial force and the y tables the rolling force (issue 10).
TABLE_CHANGES = {
    "xNom": Table(47000.0, 0.16, 2900.0, 0.42, 2650.0),
    "x2Nom": Table(79000.0, 0.15, 5500.0, 0.63, 4800.0),
    "yNom": Table(42000.0, 0.2, 2650.0, 0.58, 2400.0),
    "y2Nom": Table(55000.0, 0.24, 4700.0, 0.78, 4300.0),
}
TABLE_MODIFIER = "rollerData(" + ", ".join(
    f"{name}(" + ", ".join(f"{k}={v!r}" for k, v in vars(table).items()) + ")"
    for name, table in TABLE_CHANGES.items()) + ")"

# --- ripple ----------------------------------------------------------------------------------

RIPPLE_CASES = {
    "n6_mecanum": Case(n=6),
    "n8_mecanum": Case(n=8),
    "n12_mecanum": Case(n=12),
    "n8_omni": Case(n=8, delta=0.0),
    "n8_flat_profile": Case(n=8, rho=0.08, spin=9.0),
}


SAMPLES_PER_PERIOD = 64


def spectrum_grid(case: Case, periods: int) -> np.ndarray:
    """A uniform grid over ``periods`` roller periods in steady state (the spin is constant from RAMP on)."""
    t_roller = 2 * math.pi / (case.n * case.spin)
    # Offset by a fraction of a sample so that no sample falls on a hand-over.
    return 1.0 + t_roller * (np.arange(SAMPLES_PER_PERIOD * periods) + 0.37) / SAMPLES_PER_PERIOD


def amplitude_spectrum(y: np.ndarray, case: Case):
    m = y.size
    t_roller = 2 * math.pi / (case.n * case.spin)
    amp = 2 * np.abs(np.fft.rfft(y)) / m
    freq = np.fft.rfftfreq(m, d=t_roller / SAMPLES_PER_PERIOD)
    return freq, amp


def fourier_amplitude(result, name: str, case: Case, periods: int, t_start: float = 1.0) -> float:
    """|2/T * integral of y*exp(-i*2*pi*f*t)| at the roller frequency f, over whole periods."""
    t_roller = 2 * math.pi / (case.n * case.spin)
    t = np.asarray(result.time)
    y = np.asarray(result[name])
    t_end = t_start + periods * t_roller
    sel = (t > t_start) & (t < t_end)
    ts = np.concatenate([[t_start], t[sel], [t_end]])
    ys = np.concatenate([[np.interp(t_start, t, y)], y[sel], [np.interp(t_end, t, y)]])
    ys = ys - np.trapezoid(ys, ts) / (t_end - t_start)  # the mean would leak through the quadrature error
    kernel = np.exp(-2j * math.pi * ts / t_roller)
    return float(2 * abs(np.trapezoid(ys * kernel, ts)) / (t_end - t_start))


def spectrum(result, name: str, case: Case, periods: int):
    """One-sided amplitude spectrum of a signal over ``periods`` roller periods in steady state."""
    return amplitude_spectrum(resample(result, name, spectrum_grid(case, periods)), case)


@pytest.mark.parametrize("case", list(RIPPLE_CASES.values()), ids=list(RIPPLE_CASES))
def test_load_ripple_peak_at_roller_frequency_with_profile_amplitude(case: Case) -> None:
    """The load ripples at n*omega/(2*pi) with the amplitude the profile predicts:
    cz*(R_eff(beta) - h) - dz*(R - rho)*omega*sin(beta), peak to peak at least cz*DeltaR."""
    r = rig(case)
    periods = int(0.9 / (2 * math.pi / (case.n * case.spin)))
    freq, amp = spectrum(r, "wheel.fGround[3]", case, periods)
    f_roller = case.n * case.spin / (2 * math.pi)
    peak = 1 + int(np.argmax(amp[1:]))
    assert freq[peak] == pytest.approx(f_roller, rel=1e-9)
    # Amplitude: the load is the closed form of the profile at every sample (events excepted,
    # where the closed form's branch is ambiguous), so its spectrum is that of the profile; the
    # resampled FFT smears the damper's jump at each hand-over by a few percent.
    t = np.asarray(r.time)
    steady = (t > 1.0) & (np.abs(t[:, None] - handover_times(case.n, case.spin, 2.0)[None, :]).min(axis=1) > 1e-6)
    load = np.asarray(r["wheel.fGround[3]"])[steady]
    np.testing.assert_allclose(load, load_at(t[steady], case), rtol=1e-6)
    assert amp[peak] == pytest.approx(fundamental_of_closed_form(case), rel=0.05)
    assert fourier_amplitude(r, "wheel.fGround[3]", case, periods) == pytest.approx(
        fundamental_of_closed_form(case), rel=0.01)
    # Peak to peak of the spring part is cz*DeltaR: the load swings between these bounds.
    fz = resample(r, "wheel.fGround[3]", 1.0 + np.linspace(0, 0.9, 4000))
    spring_max = CZ * (R - HEIGHT)
    assert fz.max() <= spring_max + DZ * (R - case.rho) * case.spin * math.sin(math.pi / case.n) + 1e-6
    assert fz.min() >= spring_max - CZ * ripple_height(case) - DZ * (R - case.rho) * case.spin - 1e-6
    assert fz.max() - fz.min() >= CZ * ripple_height(case)


@pytest.mark.parametrize("case", [RIPPLE_CASES["n8_mecanum"], RIPPLE_CASES["n8_omni"]], ids=["mecanum", "omni"])
def test_force_ripple_peak_at_roller_frequency(case: Case) -> None:
    """The force along We_fw ripples at the roller-passing frequency too (load and slip ripple)."""
    r = rig(case)
    periods = int(0.9 / (2 * math.pi / (case.n * case.spin)))
    freq, amp = spectrum(r, "wheel.fFw", case, periods)
    peak = 1 + int(np.argmax(amp[1:]))
    assert freq[peak] == pytest.approx(case.n * case.spin / (2 * math.pi), rel=1e-9)
    assert amp[peak] > 0.02 * abs(revolution_mean(r, "wheel.fFw", case))


def test_round_profile_has_no_load_ripple() -> None:
    """profileRadius = R: a round rim, the load is cz*(R - h) throughout, hand-overs included."""
    case = Case(n=8, rho=R, delta=0.0)
    r = rig(case)
    fz = resample(r, "wheel.fGround[3]", 1.0 + np.linspace(0, 0.9, 2000))
    assert np.max(np.abs(fz - CZ * (R - HEIGHT))) < 1e-6 * CZ * (R - HEIGHT)


# --- against the SingleRollerWheel on the same rig ----------------------------------------------

_srw: dict[Case, object] = {}


def srw(case: Case):
    if case not in _srw:
        _srw[case] = simulations.simulate(SRW_RIG, "cs", params=case.srw_params(), stop_time=2.0, interval=INTERVAL,
                                       tolerance=1e-8)
    return _srw[case]


AGREEMENT_CASES = {
    "n6_mecanum": Case(n=6, rho=R),
    "n8_mecanum": Case(n=8, rho=R),
    "n12_mecanum": Case(n=12, rho=R),
    "n8_omni": Case(n=8, delta=0.0, rho=R),
    "n8_mecanum_braking": Case(n=8, rho=R, spin=9.2),
    "n8_mecanum_profile": Case(n=8, rho=0.095),
    "n8_mirrored_sideways": Case(n=8, delta=-MECANUM, rho=R, travel=0.2),
}


@pytest.mark.parametrize("case", list(AGREEMENT_CASES.values()), ids=list(AGREEMENT_CASES))
def test_revolution_average_matches_single_roller_wheel(case: Case) -> None:
    """Moderate slip (3-8% along the roller axis): mean force along We_fw within 10% of the SRW's,
    mean force along We_r below 5% of it."""
    irw, single = rig(case), srw(case)
    f_fw = revolution_mean(irw, "wheel.fFw", case)
    f_r = revolution_mean(irw, "wheel.fR", case)
    f_srw = float(single["wheel.fFw"][-1])
    assert abs(f_srw) > 100.0  # a moderate, not a vanishing, slip
    print(f"{case}: IRW fFw {f_fw:.2f} N, fR {f_r:.2f} N; SRW fFw {f_srw:.2f} N; "
          f"ratio {f_fw / f_srw:.4f}, |fR/fFw| {abs(f_r / f_srw):.4f}")
    assert f_fw == pytest.approx(f_srw, rel=0.10)
    assert abs(f_r) < 0.05 * abs(f_srw)


# --- hand-overs are state events ------------------------------------------------------------------


@pytest.mark.parametrize("n", [6, 8, 12], ids=["n6", "n8", "n12"])
def test_handovers_are_state_events_one_per_roller_pitch(n: int) -> None:
    """The FMU route locates one event per roller pitch, at the instants |beta| = pi/n.

    The hub angle is an integrated state (rtol 1e-8), so the instants agree with the closed form
    to about 1e-8 s; a smoothed hand-over would give no events at all.
    """
    case = Case(n=n)
    log = EventLog()
    rig(case, events=log)
    events = np.asarray(log.times)
    events = events[np.abs(events - RAMP) > 1e-9]  # the time event at the end of the ramp
    expected = handover_times(n, case.spin, 2.0)
    assert events.size == expected.size
    np.testing.assert_allclose(events, expected, rtol=0, atol=1e-6)
    # One per pitch: in steady state they are a roller period apart.
    gaps = np.diff(events[events > RAMP])
    np.testing.assert_allclose(gaps, 2 * math.pi / (n * case.spin), rtol=1e-6)


# --- against an independent integration (SciPy, bounded step) -----------------------------------

REFERENCE_CASES = {
    "omni_straight": Case(n=8, delta=0.0),
    "mecanum": Case(n=6, delta=MECANUM),
    "mecanum_sideways": Case(n=8, delta=MECANUM, travel=0.3, spin=10.0),
}


@pytest.mark.parametrize("case", list(REFERENCE_CASES.values()), ids=list(REFERENCE_CASES))
def test_rig_matches_independent_scipy_integration(case: Case) -> None:
    """From rest through the 0.5 s ramp and 0.4 s of hand-overs at full spin (about 30 of them): forces
    on the cs route against the NumPy/SciPy integration of the same equations (Radau, rtol 1e-9,
    max_step 2e-4 s)."""
    stop = 0.9
    r = rig(case, stop_time=stop)
    t = np.asarray(r.time)
    # Compare away from the events, where the two solutions' switching instants differ by ~1e-8 s.
    far = np.abs(t[:, None] - handover_times(case.n, case.spin, stop)[None, :]).min(axis=1) > 1e-5
    samples = t[far][::4]
    ref = Reference(case).run(stop, samples)
    fx = np.interp(samples, t[far], np.asarray(r["wheel.fGround[1]"])[far])
    fy = np.interp(samples, t[far], np.asarray(r["wheel.fGround[2]"])[far])
    fz = np.interp(samples, t[far], np.asarray(r["wheel.fGround[3]"])[far])
    scale = np.max(np.abs(ref["fx"])) + np.max(np.abs(ref["fy"]))
    assert scale > 100.0
    np.testing.assert_allclose(fz, ref["fz"], rtol=0, atol=1e-6 * CZ * (R - HEIGHT))
    np.testing.assert_allclose(fx, ref["fx"], rtol=0, atol=2e-3 * scale)
    np.testing.assert_allclose(fy, ref["fy"], rtol=0, atol=2e-3 * scale)


# --- bad input: each assert stops the simulation with the parameter's name and range -------------

COASTING_IRW = "OmniWheels.Wheels.Examples.CoastingIRW"
BAD = {
    "nRollers_2": ("nRollers", 2, "nRollers = 2 is invalid: an individual-roller wheel needs nRollers >= 3"),
    "roller_radius_equals_wheel_radius": (
        "R0", 0.0, "R0 = 0 m is invalid: the roller radius R - R0 = 0.1 m must be < the wheel radius R = 0.1 m"),
    "roller_radius_above_wheel_radius": (
        "R0", -0.01, "R0 = -0.01 m is invalid: the roller radius R - R0 = 0.11 m must be < the wheel radius"),
    "roller_radius_zero": ("R0", 0.1, "R0 = 0.1 m is invalid: the roller radius R - R0 must be > 0"),
    "profile_below_roller_radius": (
        "profileRadius", 0.02, "profileRadius = 0.02 m is invalid: it must lie in [R - R0, R] = [0.025, 0.1] m"),
    "profile_above_wheel_radius": (
        "profileRadius", 0.11, "profileRadius = 0.11 m is invalid: it must lie in [R - R0, R] = [0.025, 0.1] m"),
    "rollers_without_ends": (
        "nRollers", 3, "R0 = 0.075 m is invalid with nRollers = 3 and profileRadius = 0.095 m: the rollers would "
                       "have no radius left at their ends"),
    "rollerInertia_zero": ("rollerInertia", 0.0, "rollerInertia = 0 kg.m2 is invalid: the roller inertia must be > 0"),
    "rollerInertia_negative": (
        "rollerInertia", -1e-5, "rollerInertia = -1e-5 kg.m2 is invalid: the roller inertia must be > 0"),
    "rollerFriction_negative": (
        "rollerFriction", -1e-6,
        "rollerFriction = -1e-6 N.m.s/rad is invalid: the roller bearing friction must be >= 0"),
    "rollingResistance_negative": (
        "rollingResistance", -0.01,
        "rollingResistance = -0.01 is invalid: the rolling resistance coefficient must be >= 0"),
    "contact_stiffness_negative": ("cz", -1.0, "cz = -1 N/m is invalid: the vertical contact stiffness must be >= 0"),
    "contact_damping_negative": ("dz", -1.0, "dz = -1 N.s/m is invalid: the vertical contact damping must be >= 0"),
    "roller_stiffness_negative": (
        "rollerData.cx", -1.0, "rollerData.cx = -1 N/m is invalid: the tire stiffness must be >= 0"),
    "roller_table_invalid": (
        "rollerData.yNom.sS", 0.1, "rollerData.yNom.sS = 0.1 is invalid: the sliding slip sS must be > sM (0.21)"),
    "rollerAngle_90deg": ("rollerAngle", 1.6, "rollerAngle = 1.6 rad is invalid: it must lie in (-90 deg, 90 deg)"),
}
BAD_IDS = list(BAD)
# On the FMU route: the rig's own parameters where the rig binds the wheel's (a bound parameter of
# the FMU is an expression of others), the wheel's free ones directly; nRollers and R0 (bound to R)
# are checked through the source variants of SOURCE_BAD.
BAD_FMU = {"profile_above_wheel_radius": "profileRadius", "rollerAngle_90deg": "rollerAngle",
           "rollerInertia_zero": "wheel.rollerInertia", "rollingResistance_negative": "wheel.rollingResistance",
           "contact_stiffness_negative": "wheel.cz", "roller_table_invalid": "wheel.rollerData.yNom.sS"}


@pytest.mark.parametrize("case", BAD_IDS, ids=BAD_IDS)
def test_bad_input_stops_native_route(case: str) -> None:
    name, value, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        native.simulate(COASTING_IRW, stop_time=0.01, library_file=variants_library(),
                        params={f"rig.wheel.{name}": value})
    assert "assert failed at t=0" in str(info.value)
    assert message in str(info.value)


@pytest.mark.parametrize("case", list(BAD_FMU), ids=list(BAD_FMU))
def test_bad_input_stops_fmu_route(case: str) -> None:
    _, value, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        simulations.simulate(IRW_RIG, stop_time=0.01, params={BAD_FMU[case]: value})
    assert "assertion failed at t = 0" in str(info.value)
    assert message in str(info.value)


@pytest.mark.parametrize("case", list(SOURCE_BAD), ids=list(SOURCE_BAD))
@pytest.mark.parametrize("route", ["native", "fmu"])
def test_bad_input_in_source_stops(case: str, route: str) -> None:
    """The same checks with the value modified in Modelica source (nRollers is structural)."""
    model = f"OmniWheels.Wheels.Examples.IrwBad_{case}"
    with pytest.raises(SimulationError) as info:
        if route == "native":
            native.simulate(model, stop_time=0.01, library_file=variants_library())
        else:
            simulations.simulate(model, stop_time=0.01, library_file=variants_library())
    assert BAD[SOURCE_BAD_KEYS[case]][2] in str(info.value)


# --- parameters reach the rollers -----------------------------------------------------------------


def test_coasting_native_route_never_gains_energy() -> None:
    """Rumoca's own simulator runs the wheel on a free mass; it coasts down and its stored energy
    (motion, contact springs of the rollers in contact, roller tire deflections, roller spins)
    never increases: the forces are power-consistent with the slips they come from."""
    r = native.simulate(COASTING_IRW, stop_time=1.0, interval=1e-3, tolerance=1e-8, library_file=variants_library())
    energy = np.asarray(r["rig.kineticEnergy"]).copy()
    for i in range(1, 9):
        in_contact = np.asarray(r[f"rig.wheel.fz[{i}]"]) > 0
        energy += np.where(in_contact, 0.5 * CZ * np.asarray(r[f"rig.wheel.p[{i}]"]) ** 2, 0.0)
        energy += 0.5 * CX * np.asarray(r[f"rig.wheel.axial[{i}].deflection.e"]) ** 2
        energy += 0.5 * CY * np.asarray(r[f"rig.wheel.rolling[{i}].deflection.e"]) ** 2
        energy += 0.5 * J_ROLLER * np.asarray(r[f"rig.wheel.w[{i}]"]) ** 2
    assert energy[-1] < 0.9 * energy[0]
    assert np.max(np.diff(energy)) <= 1e-9 * energy[0]


# --- the rollers' tables: x tables along the roller axis, y tables along the rolling direction ----
#
# Issue 10: OpenModelica kept a record-constructor binding of DirectionalTireForce.atTwiceNom (the
# longitudinal 2*FzNom table) and dropped the wheel's field modifiers, so every roller's rolling
# direction used x2Nom there. The curve parameters each roller computes at its load are compared
# with the closed forms of eq. (3) (quadratic for dF0, FM, FS; linear for sM, sS) at that load.

CURVE_FIELDS = ("dF0", "sM", "FM", "sS", "FS")


def curve_at(load: np.ndarray, nom: Table, twice: Table) -> dict[str, np.ndarray]:
    """The five curve parameters at the loads (negative load counts as zero), after eq. (3)."""
    fz = np.maximum(load, 0.0)
    quad = {"dF0", "FM", "FS"}
    return {k: (quadratic_through if k in quad else line_through)(fz, FZ_NOM, getattr(nom, k), getattr(twice, k))
            for k in CURVE_FIELDS}


TABLE_ROUTES = {
    # id: (route, model, library variant?, prefix of the wheel, runtime parameters, tables)
    "fmu_defaults": ("fmu", IRW_RIG, False, "wheel.", {}, (X_NOM, X_2NOM, Y_NOM, Y_2NOM)),
    "fmu_changed_at_runtime": ("fmu", IRW_RIG, False, "wheel.",
                               {f"wheel.rollerData.{n}.{k}": v for n, tb in TABLE_CHANGES.items()
                                for k, v in vars(tb).items()},
                               tuple(TABLE_CHANGES.values())),
    "fmu_changed_in_source": ("fmu", "OmniWheels.Wheels.Examples.IrwTables", True, "wheel.", {},
                              tuple(TABLE_CHANGES.values())),
    "native_defaults": ("native", COASTING_IRW, True, "rig.wheel.", {}, (X_NOM, X_2NOM, Y_NOM, Y_2NOM)),
    "native_changed_in_source": ("native", "OmniWheels.Wheels.Examples.CoastingIRWTables", True, "rig.wheel.", {},
                                 tuple(TABLE_CHANGES.values())),
}


@pytest.mark.parametrize("case", list(TABLE_ROUTES), ids=list(TABLE_ROUTES))
def test_roller_curves_use_x_tables_axially_and_y_tables_rolling(case: str) -> None:
    route, model, variant, prefix, params, (x_nom, x_2nom, y_nom, y_2nom) = TABLE_ROUTES[case]
    lib = variants_library() if variant else None
    if route == "fmu":
        r = simulations.simulate(model, stop_time=0.6, interval=INTERVAL, tolerance=1e-8, params=params,
                                 library_file=lib)
    else:
        r = native.simulate(model, stop_time=0.3, interval=1e-3, tolerance=1e-8, params=params, library_file=lib)
    loads_seen = []
    for i in range(1, 9):
        load = np.asarray(r[f"{prefix}fz[{i}]"])
        loads_seen.append(load.max())
        for direction, (nom, twice) in (("axial", (x_nom, x_2nom)), ("rolling", (y_nom, y_2nom))):
            expected = curve_at(load, nom, twice)
            for k in CURVE_FIELDS:
                got = np.asarray(r[f"{prefix}{direction}[{i}].curve.{k}"])
                np.testing.assert_allclose(got, expected[k], rtol=1e-9, atol=1e-9 * abs(getattr(twice, k)),
                                           err_msg=f"{direction}[{i}].curve.{k}")
    # The test tells the tables apart: what OpenModelica read before the fix (the rolling
    # direction with x2Nom as its 2*FzNom table) differs from the y tables at the loads seen by
    # far more than the tolerance.
    peak = np.array([max(loads_seen)])
    assert peak[0] > 100.0
    right, misread = curve_at(peak, y_nom, y_2nom), curve_at(peak, y_nom, x_2nom)
    assert max(abs(misread[k][0] - right[k][0]) / abs(right[k][0]) for k in CURVE_FIELDS) > 1e-2
