"""Tests of OmniWheels.Tires (issue 3) against closed forms written here.

The TMeasy characteristic (Hirschberg, Rill, Weinfurter 2007, "Tire model
TMeasy", Vehicle System Dynamics 45(S)), the quadratic load interpolation of
the paper's eq. (3), the combined-slip blend and the first-order dynamics of
eq. (2) are implemented below in numpy from the formulas, independently of the
Modelica code; the expected values are never taken from a simulation.

Functions are evaluated through the example models
``Tires.Examples.CharacteristicCurve`` and ``Tires.Examples.LoadInterpolation``
(slip resp. load swept over time); the tire through the rig
``Tires.Examples.TireOnRig`` and its variants, with parameters overridden.
Most checks use Rumoca's native simulator; a few repeat on the FMU route.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
import simulations

from harness.checks.tmeasy import (
    CX,
    DX,
    FZ_NOM,
    R0,
    V_NUM,
    V_ROLL,
    X_2NOM,
    X_NOM,
    Y_2NOM,
    Y_NOM,
    Table,
    combined_force,
    line_through,
    quadratic_through,
    table_at,
    tmeasy_force,
)
from harness.errors import SimulationError
from harness.routes import native

PKG = "OmniWheels.Tires.Examples"
CURVE = f"{PKG}.CharacteristicCurve"
LOAD = f"{PKG}.LoadInterpolation"
RIG = f"{PKG}.TireOnRig"
STEP = f"{PKG}.TireSlipStep"
LIFT = f"{PKG}.TireLiftOff"




# --- simulation helpers -------------------------------------------------------------------


def final(result, name: str) -> float:
    return float(np.asarray(result[name])[-1])


def rig(params: dict[str, float], stop_time: float = 1.5, tolerance: float = 1e-8):
    """The tire rig held at constant slips (no sweep) until the deflections have settled."""
    base = {"sxRate": 0.0, "syRate": 0.0}
    base.update(params)
    return native.simulate(RIG, stop_time=stop_time, interval=0.01, tolerance=tolerance, params=base)


# --- characteristic curve ----------------------------------------------------------------

CURVE_SETS = {
    "table1_longitudinal": X_NOM,
    "table1_lateral": Y_NOM,
    "stiff_roller": Table(120000.0, 0.05, 1500.0, 0.3, 1000.0),
    "flat_sliding": Table(30000.0, 0.25, 2000.0, 0.9, 2000.0),
}
CURVE_IDS = list(CURVE_SETS)


@pytest.fixture(scope="session", params=CURVE_IDS)
def curve_sweep(request):
    """The curve swept over s in [-1, 1] (step 1e-3) for one parameter set."""
    table = CURVE_SETS[request.param]
    r = native.simulate(CURVE, stop_time=2.0, interval=1e-3, tolerance=1e-8,
                        params={**table.params("curve"), "sStart": -1.0, "sRate": 1.0})
    return table, np.asarray(r["s"]), np.asarray(r["F"]), np.asarray(r["slope"])


def curve_point(table: Table, s: float) -> tuple[float, float]:
    """F and the central-difference slope (ds = 1e-6) of the Modelica function at one slip."""
    r = native.simulate(CURVE, stop_time=1e-3, interval=1e-3, tolerance=1e-8,
                        params={**table.params("curve"), "sStart": s, "sRate": 0.0})
    return final(r, "F"), final(r, "slope")


def test_curve_matches_closed_form(curve_sweep) -> None:
    table, s, F, _ = curve_sweep
    err = np.max(np.abs(F - tmeasy_force(s, table))) / table.FM
    assert err < 1e-12, f"curve deviates from the TMeasy closed form by {err:.2e} of FM"


@pytest.mark.parametrize("name", CURVE_IDS, ids=CURVE_IDS)
def test_curve_maximum_at_sM(name: str) -> None:
    table = CURVE_SETS[name]
    F, slope = curve_point(table, table.sM)
    assert F == pytest.approx(table.FM, rel=1e-12)
    assert abs(slope) < 1e-5 * table.dF0, f"slope at sM is {slope:.3g} N"


@pytest.mark.parametrize("name", CURVE_IDS, ids=CURVE_IDS)
def test_curve_initial_slope(name: str) -> None:
    table = CURVE_SETS[name]
    F, slope = curve_point(table, 0.0)
    assert F == 0.0
    # The curve is odd with a one-sided curvature at 0, so the central difference
    # quotient F(ds)/ds is first-order: dF0*(1 - (a - 2)*ds/sM + ...), a = dF0*sM/FM.
    ds, a = 1e-6, table.dF0 * table.sM / table.FM
    assert abs(slope / table.dF0 - 1.0) <= 1.01 * abs(a - 2.0) * ds / table.sM + 1e-9
    assert slope == pytest.approx(float(tmeasy_force(ds, table)) / ds, rel=1e-9)


@pytest.mark.parametrize("name", CURVE_IDS, ids=CURVE_IDS)
def test_curve_zero_slope_at_sS(name: str) -> None:
    table = CURVE_SETS[name]
    F, slope = curve_point(table, table.sS)
    assert F == pytest.approx(table.FS, rel=1e-12)
    assert abs(slope) < 1e-5 * table.dF0, f"slope at sS is {slope:.3g} N"


def test_curve_sliding_beyond_sS(curve_sweep) -> None:
    table, s, F, slope = curve_sweep
    beyond = np.abs(s) >= table.sS + 1e-5
    assert beyond.sum() > 100
    assert np.all(np.abs(F[beyond] - np.sign(s[beyond]) * table.FS) <= 1e-12 * table.FS)
    assert np.all(np.abs(slope[beyond]) < 1e-3)


def test_curve_is_odd(curve_sweep) -> None:
    table, s, F, _ = curve_sweep
    assert np.max(np.abs(s + s[::-1])) < 1e-12  # the sweep grid is symmetric about 0
    assert np.max(np.abs(F + F[::-1])) < 1e-9 * table.FM


def test_curve_monotone_up_to_sM(curve_sweep) -> None:
    table, s, F, slope = curve_sweep
    rising = (s >= 0) & (s <= table.sM)
    assert np.all(np.diff(F[rising]) > 0)
    assert np.all(slope[rising][:-1] > 0)


# --- load dependency, eq. (3) ----------------------------------------------------------------

LOAD_SETS = {
    "dF0x_table": (3000.0, 50000.0, 83000.0),
    "FMy_table": (3000.0, 2750.0, 4900.0),
    "progressive_small": (150.0, 40.0, 100.0),
}
LOAD_IDS = list(LOAD_SETS)


@pytest.fixture(scope="session", params=LOAD_IDS)
def load_sweep(request):
    Fz_nom, y1, y2 = LOAD_SETS[request.param]
    r = native.simulate(LOAD, stop_time=3.0, interval=0.01, tolerance=1e-8,
                        params={"FzNom": Fz_nom, "atNom": y1, "atTwiceNom": y2, "FzRate": Fz_nom})
    return (Fz_nom, y1, y2), np.asarray(r["Fz"]), np.asarray(r["value"]), np.asarray(r["valueLinear"])


def test_load_dependency_exact_at_table_loads(load_sweep) -> None:
    (Fz_nom, y1, y2), Fz, value, linear = load_sweep
    for load, expected in ((0.0, 0.0), (Fz_nom, y1), (2 * Fz_nom, y2)):
        i = int(np.argmin(np.abs(Fz - load)))
        assert Fz[i] == pytest.approx(load, abs=1e-9 * Fz_nom)
        assert value[i] == pytest.approx(expected, rel=1e-12, abs=1e-12 * abs(y1))
    i1 = int(np.argmin(np.abs(Fz - Fz_nom)))
    i2 = int(np.argmin(np.abs(Fz - 2 * Fz_nom)))
    assert linear[i1] == pytest.approx(y1, rel=1e-12) and linear[i2] == pytest.approx(y2, rel=1e-12)


def test_load_dependency_is_the_quadratic(load_sweep) -> None:
    (Fz_nom, y1, y2), Fz, value, linear = load_sweep
    picks = [int(np.argmin(np.abs(Fz - f * Fz_nom))) for f in np.linspace(0.15, 2.85, 10)]
    expected = quadratic_through(Fz[picks], Fz_nom, y1, y2)
    np.testing.assert_allclose(value[picks], expected, rtol=1e-12, atol=1e-12 * abs(y1))
    np.testing.assert_allclose(linear[picks], line_through(Fz[picks], Fz_nom, y1, y2), rtol=1e-12)


# --- the tire on the rig: steady state -----------------------------------------------------

LONGITUDINAL = [(-0.3, 3000.0), (-0.05, 3000.0), (0.02, 3000.0), (0.1, 3000.0), (0.15, 3000.0),
                (0.25, 3000.0), (0.7, 3000.0), (0.08, 1500.0), (0.3, 1500.0), (0.05, 4500.0),
                (0.2, 6000.0), (-0.12, 5000.0)]


@pytest.mark.parametrize("sx,Fz", LONGITUDINAL, ids=[f"sx{sx:+g}_Fz{Fz:g}" for sx, Fz in LONGITUDINAL])
def test_rig_longitudinal_steady_state(sx: float, Fz: float) -> None:
    r = rig({"sx0": sx, "sy0": 0.0, "Fz0": Fz})
    expected = float(tmeasy_force(sx, table_at(Fz, X_NOM, X_2NOM)))
    assert final(r, "tire.fz") == pytest.approx(Fz, rel=1e-9)
    assert final(r, "tire.fx") == pytest.approx(expected, rel=5e-3)
    assert abs(final(r, "tire.fy")) < 1e-6
    # the 1-D force of DirectionalTireForce (for the single-roller wheel) is the same curve
    assert final(r, "roller.F") == pytest.approx(expected, rel=5e-3)


LATERAL = [(-0.4, 3000.0), (0.03, 3000.0), (0.21, 3000.0), (0.35, 3000.0), (0.9, 3000.0),
           (0.1, 2000.0), (0.15, 5500.0)]


@pytest.mark.parametrize("sy,Fz", LATERAL, ids=[f"sy{sy:+g}_Fz{Fz:g}" for sy, Fz in LATERAL])
def test_rig_lateral_steady_state(sy: float, Fz: float) -> None:
    r = rig({"sx0": 0.0, "sy0": sy, "Fz0": Fz})
    expected = float(tmeasy_force(sy, table_at(Fz, Y_NOM, Y_2NOM)))
    assert final(r, "tire.fy") == pytest.approx(expected, rel=5e-3)
    assert abs(final(r, "tire.fx")) < 1e-6


def test_rig_slip_is_eq5() -> None:
    """The tire's slip from the rig kinematics: eq. (5) with the rolling radius R0 - p/3."""
    r = native.simulate(RIG, stop_time=2.0, interval=0.01, tolerance=1e-8, params={"sy0": 0.1, "syRate": -0.05})
    vx, vy, omega, h = (np.asarray(r[f"tire.{n}"]) for n in ("vx", "vy", "omega", "h"))
    rD = R0 - (R0 - h) / 3.0
    vref = rD * np.abs(omega) + V_NUM
    np.testing.assert_allclose(r["tire.sx"], (rD * omega - vx) / vref, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(r["tire.sy"], -vy / vref, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(r["tire.sx"], r["sxSet"], rtol=1e-12, atol=1e-14)


COMBINED = [(0.05, 0.05), (0.1, -0.2), (-0.15, 0.1), (0.3, 0.3), (-0.6, -0.4), (1.0, 0.5), (0.02, 0.4)]


@pytest.mark.parametrize("sx,sy", COMBINED, ids=[f"sx{sx:+g}_sy{sy:+g}" for sx, sy in COMBINED])
def test_rig_combined_slip_inside_ellipse(sx: float, sy: float) -> None:
    Fz = 3000.0
    r = rig({"sx0": sx, "sy0": sy, "Fz0": Fz})
    fx, fy = final(r, "tire.fx"), final(r, "tire.fy")
    X, Y = table_at(Fz, X_NOM, X_2NOM), table_at(Fz, Y_NOM, Y_2NOM)
    assert (fx / X.FM) ** 2 + (fy / Y.FM) ** 2 <= 1.0 + 1e-9
    ex, ey = combined_force(sx, sy, Fz)
    assert math.hypot(fx - ex, fy - ey) <= 5e-3 * math.hypot(ex, ey)
    # the force opposes the slip velocity: same signs as the slips
    assert fx * sx > 0 and fy * sy > 0


def test_rig_combined_sweep_stays_inside_ellipse() -> None:
    """A slow combined sweep through all quadrants, dynamics included, never leaves the ellipse."""
    r = native.simulate(RIG, stop_time=10.0, interval=0.005, tolerance=1e-8,
                        params={"sx0": -1.0, "sxRate": 0.2, "sy0": 0.8, "syRate": -0.16})
    X, Y = table_at(3000.0, X_NOM, X_2NOM), table_at(3000.0, Y_NOM, Y_2NOM)
    ratio = (np.asarray(r["tire.fx"]) / X.FM) ** 2 + (np.asarray(r["tire.fy"]) / Y.FM) ** 2
    assert np.max(ratio) <= 1.0 + 1e-9, f"max (Fx/FMx)^2 + (Fy/FMy)^2 = {np.max(ratio):.6f}"


# --- step in slip: first-order rise of eq. (2) ------------------------------------------------

STEP_SX, STEP_T = 0.02, 0.1


def step_expectation() -> tuple[float, float, float]:
    """Final force, secant stiffness k and time constant (k + dx)/cx after the step."""
    F_end = float(tmeasy_force(STEP_SX, X_NOM))
    k = F_end / STEP_SX / (V_ROLL + V_NUM)
    return F_end, k, (k + DX) / CX


def fitted_time_constant(t, e, e_end) -> float:
    """Least-squares slope of log(1 - e/e_end) over 0.05 .. 3 time constants after the step."""
    _, _, tau = step_expectation()
    window = (t > STEP_T + 0.05 * tau) & (t < STEP_T + 3 * tau)
    slope = np.polyfit(t[window] - STEP_T, np.log(1.0 - e[window] / e_end), 1)[0]
    return -1.0 / slope


@pytest.fixture(scope="session")
def step_native():
    return native.simulate(STEP, tolerance=1e-9)


@pytest.fixture(scope="session")
def step_fmu():
    return simulations.simulate(STEP, tolerance=1e-9, max_step=1e-3)


@pytest.mark.parametrize("route", ["native", "fmu"], ids=["native", "fmu"])
def test_step_first_order_rise(route: str, request) -> None:
    r = request.getfixturevalue(f"step_{route}")
    F_end, k, tau = step_expectation()
    t = np.asarray(r.time)
    e, F = np.asarray(r["tire.deflectionX.e"]), np.asarray(r["tire.fx"])
    tau_fit = fitted_time_constant(t, e, F_end / CX)
    assert tau_fit == pytest.approx(tau, rel=0.05), f"tau {tau_fit:.5f} s vs closed form {tau:.5f} s"
    assert tau_fit == pytest.approx(tau, rel=1e-3)  # measured: far inside the 5% of the issue
    # the whole force response: F_end*(1 - k/(k + d)*exp(-(t - tStep)/tau)) after the step
    after = t > STEP_T + 1e-3
    expected = F_end * (1.0 - k / (k + DX) * np.exp(-(t[after] - STEP_T) / tau))
    assert np.max(np.abs(F[after] - expected)) < 5e-3 * F_end
    assert np.all(np.abs(F[t < STEP_T - 1e-3]) < 1e-9)


# --- standstill, lift-off, full sliding ---------------------------------------------------------


def test_standstill_gives_finite_zero_forces() -> None:
    r = rig({"vRoll": 0.0, "sx0": 0.0, "sy0": 0.0})
    for name in ("tire.fx", "tire.fy", "roller.F", "tire.sx", "tire.sy"):
        v = np.asarray(r[name])
        assert np.all(np.isfinite(v)), name
        assert np.max(np.abs(v)) < 1e-6, name
    assert final(r, "tire.fz") == pytest.approx(3000.0, rel=1e-9)


def test_standstill_creep_is_regularised() -> None:
    """A creeping locked wheel (vx = 1 mm/s): slip -vx/vNum of eq. (5), the force builds up by eq. (2).

    At standstill the secant stiffness k = (F/s)/vNum is large, so the time constant
    (k + d)/c is long (about 45 s here): the tire holds like a spring, c*e with
    e growing with the creep, until it reaches the curve's force.
    """
    s, t_end = -0.1, 3.0
    r = rig({"vRoll": 0.0, "sx0": s, "sy0": 0.0}, stop_time=t_end)
    assert final(r, "tire.vx") == pytest.approx(-s * V_NUM, rel=1e-12)
    assert final(r, "tire.sx") == pytest.approx(s, rel=1e-12)
    F_end = float(tmeasy_force(s, X_NOM))
    k = F_end / s / V_NUM
    tau = (k + DX) / CX
    expected = F_end * (1.0 - k / (k + DX) * math.exp(-t_end / tau))
    assert final(r, "tire.fx") == pytest.approx(expected, rel=5e-3)
    assert np.all(np.isfinite(r["tire.fx"]))


@pytest.fixture(scope="session")
def liftoff_native():
    return native.simulate(LIFT, tolerance=1e-8)


@pytest.fixture(scope="session")
def liftoff_fmu():
    return simulations.simulate(LIFT, tolerance=1e-8, max_step=1e-3)


@pytest.mark.parametrize("route", ["native", "fmu"], ids=["native", "fmu"])
def test_liftoff_zero_forces(route: str, request) -> None:
    r = request.getfixturevalue(f"liftoff_{route}")
    t = np.asarray(r.time)
    fz, fx, fy = (np.asarray(r[n]) for n in ("tire.fz", "tire.fx", "tire.fy"))
    assert np.all(fz >= 0.0), "the normal force pulled"
    loaded = t < 0.5
    assert np.allclose(fz[loaded], 3000.0, rtol=1e-9)
    assert fx[loaded][-1] > 100 and fy[loaded][-1] > 100  # driving and cornering before lift-off
    off = np.nonzero(fz == 0.0)[0]
    assert off.size and t[off[0]] < 0.8  # the damper unloads the tire before the spring is free
    assert np.all(fz[off[0]:] == 0.0)
    assert np.max(np.abs(fx[off[0]:])) < 1e-6 and np.max(np.abs(fy[off[0]:])) < 1e-6


SLIDING = {
    "locked_wheel": ({"vRoll": 0.0, "sx0": -500.0, "sy0": 0.0}, "x"),
    "spinning_wheel": ({"sx0": 2.0, "sy0": 0.0}, "x"),
    "lateral": ({"sx0": 0.0, "sy0": -1.5}, "y"),
    "combined": ({"sx0": 1.2, "sy0": 1.5}, "xy"),
}


@pytest.mark.parametrize("case", list(SLIDING), ids=list(SLIDING))
def test_full_sliding_force_magnitude(case: str) -> None:
    params, kind = SLIDING[case]
    Fz = 3000.0
    r = rig({**params, "Fz0": Fz})
    fx, fy = final(r, "tire.fx"), final(r, "tire.fy")
    X, Y = table_at(Fz, X_NOM, X_2NOM), table_at(Fz, Y_NOM, Y_2NOM)
    if kind == "x":
        assert abs(fx) == pytest.approx(X.FS, rel=1e-6) and abs(fy) < 1e-6
        assert math.copysign(1.0, fx) == math.copysign(1.0, params["sx0"])
    elif kind == "y":
        assert abs(fy) == pytest.approx(Y.FS, rel=1e-6) and abs(fx) < 1e-6
        assert math.copysign(1.0, fy) == math.copysign(1.0, params["sy0"])
    else:
        ex, ey = combined_force(params["sx0"], params["sy0"], Fz)
        phi = math.atan2(ey, ex)
        FS = 1.0 / math.hypot(math.cos(phi) / X.FS, math.sin(phi) / Y.FS)
        assert math.hypot(fx, fy) == pytest.approx(FS, rel=1e-6)
        assert math.hypot(fx - ex, fy - ey) < 1e-6 * FS


# --- FMU route: a steady state -------------------------------------------------------------------


def test_fmu_route_steady_state() -> None:
    Fz, sx, sy = 4000.0, 0.08, -0.1
    r = simulations.simulate(RIG, stop_time=1.5, tolerance=1e-8, max_step=1e-2,
                       params={"sx0": sx, "sxRate": 0.0, "sy0": sy, "syRate": 0.0, "Fz0": Fz})
    ex, ey = combined_force(sx, sy, Fz)
    assert final(r, "tire.fx") == pytest.approx(ex, rel=5e-3)
    assert final(r, "tire.fy") == pytest.approx(ey, rel=5e-3)
    assert final(r, "tire.fz") == pytest.approx(Fz, rel=1e-9)


# --- bad input: each assert stops the simulation with the parameter and its range -------------

BAD = {
    "dF0_zero": ("xNom.dF0", 0.0, "data.xNom.dF0 = 0 N is invalid: the initial slope dF0 must be > 0"),
    "dF0_negative_y2": ("y2Nom.dF0", -1.0, "data.y2Nom.dF0 = -1 N is invalid: the initial slope dF0 must be > 0"),
    "FM_zero": ("xNom.FM", 0.0, "data.xNom.FM = 0 N is invalid: the maximum force FM must be > 0"),
    "FM_negative_y": ("yNom.FM", -5.0, "data.yNom.FM = -5 N is invalid: the maximum force FM must be > 0"),
    "FS_negative": ("x2Nom.FS", -1.0, "data.x2Nom.FS = -1 N is invalid: the sliding force FS must be >= 0"),
    "FS_above_FM": ("yNom.FS", 3000.0, "data.yNom.FS = 3000 N is invalid: the sliding force FS must be <= FM (2750 N)"),
    "sM_zero": ("xNom.sM", 0.0, "data.xNom.sM = 0 is invalid: the slip at maximum force sM must be > 0"),
    "sM_negative_y": ("yNom.sM", -0.1, "data.yNom.sM = -0.1 is invalid: the slip at maximum force sM must be > 0"),
    "sS_equal_sM": ("xNom.sS", 0.15, "data.xNom.sS = 0.15 is invalid: the sliding slip sS must be > sM (0.15)"),
    "sS_below_sM": ("y2Nom.sS", 0.1, "data.y2Nom.sS = 0.1 is invalid: the sliding slip sS must be > sM (0.23)"),
    "cx_negative": ("cx", -1.0, "data.cx = -1 N/m is invalid: the tire stiffness must be >= 0"),
    "dx_negative": ("dx", -1.0, "data.dx = -1 N.s/m is invalid: the tire damping must be >= 0"),
    "cy_negative": ("cy", -1.0, "data.cy = -1 N/m is invalid: the tire stiffness must be >= 0"),
    "dy_negative": ("dy", -1.0, "data.dy = -1 N.s/m is invalid: the tire damping must be >= 0"),
    "cz_negative": ("cz", -1.0, "data.cz = -1 N/m is invalid: the vertical contact stiffness must be >= 0"),
    "dz_negative": ("dz", -1.0, "data.dz = -1 N.s/m is invalid: the vertical contact damping must be >= 0"),
    "FzNom_zero": ("FzNom", 0.0, "FzNom = 0 N is invalid: the nominal load FzNom must be > 0"),
    "FzNom_negative": ("FzNom", -3000.0, "FzNom = -3000 N is invalid: the nominal load FzNom must be > 0"),
    "R0_zero": ("R0", 0.0, "data.R0 = 0 m is invalid: the unloaded radius R0 must be > 0"),
    "vNum_zero": ("vNum", 0.0, "data.vNum = 0 m/s is invalid: the slip regularisation v_num must be > 0"),
    "sM_zero_load": ("x2Nom.sM", 0.3, "data.x2Nom.sM = 0.3 is invalid: it must be < 2*data.xNom.sM (0.3) "
                     "so that sM stays > 0 at zero load"),
    "sS_zero_load": ("y2Nom.sS", 1.1, "data.y2Nom.sS = 1.1 is invalid: sS must stay > sM at zero load"),
}
BAD_IDS = list(BAD)
BAD_FMU = ["dF0_zero", "FS_above_FM", "sS_below_sM", "dy_negative", "cz_negative", "FzNom_zero"]


@pytest.mark.parametrize("case", BAD_IDS, ids=BAD_IDS)
def test_bad_input_stops_with_message(case: str) -> None:
    name, value, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        native.simulate(RIG, stop_time=0.1, params={f"tire.data.{name}": value})
    assert "assert failed at t=0" in str(info.value)
    assert message in str(info.value)


@pytest.mark.parametrize("case", BAD_FMU, ids=BAD_FMU)
def test_bad_input_stops_fmu_route(case: str) -> None:
    name, value, message = BAD[case]
    with pytest.raises(SimulationError) as info:
        simulations.simulate(RIG, stop_time=0.1, params={f"tire.data.{name}": value})
    assert "assertion failed at t = 0" in str(info.value)
    assert message in str(info.value)


SOURCE_MODIFIED = {"FS_above_FM": "yNom(FS=3000)", "FzNom_negative": "FzNom=-3000", "dx_negative": "dx=-1"}


@pytest.fixture(scope="session")
def modified_library(tmp_path_factory):
    """A copy of the library with rig variants whose tire data is modified in Modelica source."""
    from harness.modelica import library

    root = tmp_path_factory.mktemp("bad_input") / "OmniWheels"
    shutil.copytree(library.LIBRARY_ROOT, root)
    examples = root / "Tires" / "Examples"
    for case, modifier in SOURCE_MODIFIED.items():
        (examples / f"Bad_{case}.mo").write_text(
            "within OmniWheels.Tires.Examples;\n"
            f'model Bad_{case} "Rig with invalid tire data"\n'
            f"  extends OmniWheels.Tires.Examples.TireOnRig(tire(data({modifier})));\n"
            f"end Bad_{case};\n",
            encoding="utf-8",
        )
    (examples / "ModifiedData.mo").write_text(
        "within OmniWheels.Tires.Examples;\n"
        'model ModifiedData "Rig with other, valid tire data"\n'
        "  extends OmniWheels.Tires.Examples.TireOnRig(sx0=0.12, sxRate=0, sy0=0.1,\n"
        "    tire(data(xNom(dF0=45000, FM=2500, FS=2400), yNom(sM=0.25), cx=8e4)));\n"
        "end ModifiedData;\n",
        encoding="utf-8",
    )
    (examples / "LinearTire.mo").write_text(
        "within OmniWheels.Tires.Examples;\n"
        'model LinearTire "Another tire behind PartialTire: force linear in slip and load"\n'
        "  extends OmniWheels.Tires.BaseClasses.PartialContactTire;\n"
        "equation\n"
        "  fx = -data.xNom.dF0*fz/data.FzNom*vSx/vRef;\n"
        "  fy = -data.yNom.dF0*fz/data.FzNom*vSy/vRef;\n"
        "end LinearTire;\n",
        encoding="utf-8",
    )
    (examples / "RigWithLinearTire.mo").write_text(
        "within OmniWheels.Tires.Examples;\n"
        'model RigWithLinearTire "The rig with its tire replaced"\n'
        "  OmniWheels.Tires.Examples.TireOnRig rig(sx0=0.04, sxRate=0, sy0=-0.03, Fz0=2000,\n"
        "    redeclare OmniWheels.Tires.Examples.LinearTire tire);\n"
        "end RigWithLinearTire;\n",
        encoding="utf-8",
    )
    with (examples / "package.order").open("a", encoding="utf-8") as order:
        order.writelines(f"Bad_{case}\n" for case in SOURCE_MODIFIED)
        order.write("ModifiedData\nLinearTire\nRigWithLinearTire\n")
    return root / "package.mo"


@pytest.mark.parametrize("case", list(SOURCE_MODIFIED), ids=list(SOURCE_MODIFIED))
def test_bad_input_in_source_stops_with_message(case: str, modified_library) -> None:
    with pytest.raises(SimulationError) as info:
        native.simulate(f"{PKG}.Bad_{case}", stop_time=0.1, library_file=modified_library)
    assert BAD[case][2] in str(info.value)


def test_data_modified_in_source_reaches_the_tire(modified_library) -> None:
    """tire(data(xNom(...), yNom(...))) changes the curves as the closed form predicts."""
    r = native.simulate(f"{PKG}.ModifiedData", stop_time=1.5, interval=0.01, tolerance=1e-8,
                        library_file=modified_library)
    x_nom = Table(45000.0, 0.15, 2500.0, 0.4, 2400.0)
    y_nom = Table(40000.0, 0.25, 2750.0, 0.6, 2500.0)
    ex, ey = combined_force(0.12, 0.1, 3000.0, x_nom, y_nom)
    assert abs(ex - combined_force(0.12, 0.1, 3000.0)[0]) > 0.02 * abs(ex)  # the change matters
    assert final(r, "tire.fx") == pytest.approx(ex, rel=5e-3)
    assert final(r, "tire.fy") == pytest.approx(ey, rel=5e-3)
    assert final(r, "tire.deflectionX.e") == pytest.approx(ex / 8e4, rel=5e-3)


def test_tire_is_replaceable(modified_library) -> None:
    """Another PartialTire redeclared into the rig is used (linear law: dF0*s*Fz/FzNom)."""
    r = native.simulate(f"{PKG}.RigWithLinearTire", stop_time=0.5, interval=0.01, tolerance=1e-8,
                        library_file=modified_library)
    assert final(r, "rig.tire.fx") == pytest.approx(X_NOM.dF0 * 0.04 * 2000.0 / FZ_NOM, rel=1e-9)
    assert final(r, "rig.tire.fy") == pytest.approx(Y_NOM.dF0 * -0.03 * 2000.0 / FZ_NOM, rel=1e-9)
    assert final(r, "rig.tire.fz") == pytest.approx(2000.0, rel=1e-9)
