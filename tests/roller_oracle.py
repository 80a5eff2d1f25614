"""Oracles of the individual-roller wheels on the level test rig, written from their documentation.

Independent of the Modelica code (shared by tests/test_individual_roller_wheel.py and
tests/test_massless_roller_wheel.py):

- the roller profile: rolling radius ``R_eff(beta) = (R - rho)*cos(beta) + rho`` on the sector
  ``|beta| < pi/n``, so on the rig (wheel centre at a fixed height) the load of the roller in
  contact is ``cz*(R_eff(beta) - h) - dz*(R - rho)*omega*sin(beta)``, periodic at
  ``n*omega/(2*pi)``;
- the hand-over times: the hub angle is prescribed, so the instants at which a spoke is at
  ``|beta| = pi/n`` follow from the rig's speed ramp in closed form;
- the wheels' equations (geometry, contact, TMeasy with the first-order dynamics of eq. 2, roller
  spin or rolling without slip) written out in NumPy for the level rig and integrated with SciPy's
  Radau, piecewise between the hand-overs with a bounded step: :class:`Reference` (rollers with
  inertia, IndividualRollerWheel) and :class:`MasslessReference` (MasslessRollerWheel).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from harness.checks.tmeasy import FZ_NOM, X_2NOM, X_NOM, Y_2NOM, Y_NOM, line_through, quadratic_through

IRW_RIG = "OmniWheels.Wheels.Examples.IndividualRollerWheelOnRig"
SRW_RIG = "OmniWheels.Wheels.Examples.SingleRollerWheelOnRig"
R, HEIGHT, RAMP = 0.1, 0.095, 0.5  # PartialWheelRig defaults
MECANUM = math.pi / 4

# IndividualRollerWheel defaults (the oracle restates them; a changed default must change here too).
R0 = 0.75 * R
J_ROLLER, D_ROLLER, F_RR = 1.5e-5, 1e-5, 0.005
CX = CY = 1e7
DX = DY = 1500.0
CZ, DZ, V_NUM = 2e5, 500.0, 0.01
D_MIN = 1.0  # FirstOrderDeflection's lower bound of k + d


@dataclass(frozen=True)
class Case:
    n: int = 8
    delta: float = MECANUM
    rho: float = 0.09  # profileRadius
    speed: float = 1.0
    spin: float = 11.0
    travel: float = 0.0

    def params(self) -> dict[str, float]:
        """Rig parameters; nRollers is structural and chosen by the model (see :func:`rig_model`)."""
        return {"rollerAngle": self.delta, "profileRadius": self.rho,
                "speed": self.speed, "spin": self.spin, "travelAngle": self.travel}

    def srw_params(self) -> dict[str, float]:
        return {"rollerAngle": self.delta, "speed": self.speed, "spin": self.spin, "travelAngle": self.travel}


# --- closed forms ----------------------------------------------------------------------------


def hub_angle(t, spin: float):
    """phi(t) of the rig: the spin ramps linearly from 0 to ``spin`` in RAMP seconds."""
    t = np.asarray(t, dtype=float)
    return spin * np.where(t < RAMP, t * t / (2 * RAMP), t - RAMP / 2)


def time_of_hub_angle(phi: float, spin: float) -> float:
    """Inverse of :func:`hub_angle`."""
    if phi < spin * RAMP / 2:
        return math.sqrt(2 * RAMP * phi / spin)
    return phi / spin + RAMP / 2


def handover_times(n: int, spin: float, t_end: float) -> np.ndarray:
    """Instants at which some spoke is at beta = +-pi/n: alpha_i = phi + 2*pi*i/n = pi +- pi/n."""
    # Spoke i is at alpha = pi + pi/n (leaving) when phi = pi + pi/n - 2*pi*i/n (mod 2*pi); all such
    # phi form the lattice pi + pi/n + 2*pi*k/n, k integer.
    pitch = 2 * math.pi / n
    first = (math.pi + math.pi / n) % pitch
    out = []
    phi = first if first > 0 else pitch
    while True:
        t = time_of_hub_angle(phi, spin)
        if t > t_end:
            return np.asarray(out)
        out.append(t)
        phi += pitch


def load_closed_form(beta, case: Case):
    """Normal load of the roller in contact at spoke angle beta, wheel centre at HEIGHT, hub at full spin."""
    e = R - case.rho
    return CZ * (e * np.cos(beta) + case.rho - HEIGHT) - DZ * e * case.spin * np.sin(beta)


def ripple_height(case: Case) -> float:
    return (R - case.rho) * (1 - math.cos(math.pi / case.n))


def beta_in_contact(t, case: Case):
    """Spoke angle from the downward direction of the roller in contact, in [-pi/n, pi/n)."""
    pitch = 2 * math.pi / case.n
    # alpha_i - pi = phi + 2*pi*i/n - pi; the roller in contact is the one with it nearest 0.
    x = hub_angle(t, case.spin) - math.pi + pitch / 2
    return np.mod(x, pitch) - pitch / 2


def load_at(t, case: Case):
    """Closed-form load of the rig at times t (full spin)."""
    return load_closed_form(beta_in_contact(t, case), case)


def fundamental_of_closed_form(case: Case) -> float:
    """Amplitude of the roller-passing harmonic of the closed-form load (continuous Fourier coefficient)."""
    m = 20000
    beta = -math.pi / case.n + 2 * math.pi / case.n * (np.arange(m) + 0.5) / m
    f = load_closed_form(beta, case)
    return 2 * abs(np.mean(f * np.exp(-1j * 2 * math.pi * (np.arange(m) + 0.5) / m)))


# --- the wheel's equations in NumPy (level rig, yaw 0) -----------------------------------------


def _secant(s, dF0, sM, FM, sS, FS):
    """F(s)/s of the TMeasy curve, vectorised; 0 without load."""
    a = np.abs(s)
    safe_sM = np.where(sM > 0, sM, 1.0)
    safe_FM = np.where(FM > 0, FM, 1.0)
    sigma = a / safe_sM
    rise = dF0 / (1 + sigma * (sigma + dF0 * safe_sM / safe_FM - 2))
    sig2 = (a - sM) / (sS - sM)
    fall = (FM - (FM - FS) * sig2 * sig2 * (3 - 2 * sig2)) / np.where(a > 0, a, 1.0)
    slide = FS / np.where(a > 0, a, 1.0)
    g = np.where(a <= sM, rise, np.where(a < sS, fall, slide))
    return np.where((FM <= 0) | (dF0 <= 0), 0.0, g)


def _curve(Fz, nom, twice):
    Fz = np.maximum(Fz, 0.0)
    return (quadratic_through(Fz, FZ_NOM, nom.dF0, twice.dF0), line_through(Fz, FZ_NOM, nom.sM, twice.sM),
            quadratic_through(Fz, FZ_NOM, nom.FM, twice.FM), line_through(Fz, FZ_NOM, nom.sS, twice.sS),
            quadratic_through(Fz, FZ_NOM, nom.FS, twice.FS))


def _deflection(e, vslip, vroll, Fz, nom, twice, c, d):
    g = _secant(-vslip / (vroll + V_NUM), *_curve(Fz, nom, twice))
    k = g / (vroll + V_NUM)
    de = -(k * vslip + c * e) / np.maximum(k + d, D_MIN)
    return de, c * e + d * de


class Reference:
    """IndividualRollerWheel on the level rig, written out from the documented equations."""

    def __init__(self, case: Case):
        self.c = case
        self.i = np.arange(1, case.n + 1)

    def initial_state(self) -> np.ndarray:
        return np.zeros(3 * self.c.n)  # roller spins, axial and rolling deflections

    def motion(self, t: float):
        ramp = min(t / RAMP, 1.0)
        v = self.c.speed * ramp * np.array([math.cos(self.c.travel), math.sin(self.c.travel)])
        return v, self.c.spin * ramp, float(hub_angle(t, self.c.spin))

    def geometry(self, t: float) -> dict[str, np.ndarray]:
        """Per roller: load, contact flag, ground directions, levers and the hub's slip velocity."""
        c, n = self.c, self.c.n
        v, omega, phi = self.motion(t)
        alpha = phi + 2 * math.pi * self.i / n
        ecc = R - c.rho
        cos_beta = -np.cos(alpha)
        p = c.rho - (HEIGHT + ecc * np.cos(alpha))
        p_dot = ecc * omega * np.sin(alpha)
        touching = np.minimum(cos_beta - math.cos(math.pi / n), p / R) > 0
        fz = np.where(touching, np.maximum(CZ * p + DZ * p_dot, 0.0), 0.0)
        lever = c.rho - np.maximum(p, 0.0) / 3
        q3 = ecc * np.cos(alpha) - lever  # contact point below the centre (q1 = ecc*sin(alpha) has no effect)
        a1, a2 = -math.cos(c.delta) * np.cos(alpha), math.sin(c.delta) * np.ones(n)
        norm = np.sqrt(a1 ** 2 + a2 ** 2 + 1e-18)
        yr1, yr2 = a1 / norm, a2 / norm
        xr1, xr2 = yr2, -yr1
        r_roll = (R - R0) - c.rho * (1 - np.maximum(cos_beta, math.cos(math.pi / n))) - np.maximum(p, 0.0) / 3
        vs1, vs2 = v[0] + omega * q3, np.full(n, v[1])  # horizontal part of v + omega*Ce_y x q
        return dict(omega=omega, touching=touching, fz=fz, yr1=yr1, yr2=yr2, xr1=xr1, xr2=xr2, r_hub=-q3,
                    r_roll=r_roll, v_sy=vs1 * yr1 + vs2 * yr2, v_rolling=vs1 * xr1 + vs2 * xr2)

    def contact(self, t: float, x: np.ndarray):
        n, g = self.c.n, self.geometry(t)
        w, e_ax, e_rl = x[:n], x[n:2 * n], x[2 * n:]
        fz, r_roll = g["fz"], g["r_roll"]
        v_sx = g["v_rolling"] - r_roll * w
        v_roll = np.maximum(g["r_hub"] * abs(g["omega"]), r_roll * np.abs(w))
        de_ax, f_ax = _deflection(e_ax, g["v_sy"], v_roll, fz, X_NOM, X_2NOM, CX, DX)
        de_rl, f_rl = _deflection(e_rl, v_sx, v_roll, fz, Y_NOM, Y_2NOM, CY, DY)
        dw = (-r_roll * f_rl - D_ROLLER * w
              - F_RR * fz * r_roll * (r_roll * w) / (np.abs(r_roll * w) + V_NUM)) / J_ROLLER
        return self._forces(g, f_ax, f_rl, np.concatenate([dw, de_ax, de_rl]), w=w)

    @staticmethod
    def _forces(g, f_ax, f_rl, dx, **extra) -> dict:
        fx = f_ax * g["yr1"] + f_rl * g["xr1"]
        fy = f_ax * g["yr2"] + f_rl * g["xr2"]
        return dict(dx=dx, fx=fx.sum(), fy=fy.sum(), fz=g["fz"].sum(), f_ax=f_ax, f_rl=f_rl, **extra)

    def run(self, t_end: float, samples: np.ndarray,
            keys: tuple[str, ...] = ("fx", "fy", "fz")) -> dict[str, np.ndarray]:
        """Integrate piecewise between hand-overs (RHS discontinuities) and the ramp end."""
        breaks = np.unique(np.concatenate([[0.0, RAMP, t_end], handover_times(self.c.n, self.c.spin, t_end)]))
        x = self.initial_state()
        out: dict[str, list] = {k: [None] * samples.size for k in keys}
        for t0, t1 in zip(breaks[:-1], breaks[1:], strict=False):
            if t1 - t0 < 1e-12:
                continue
            # The right-hand side is evaluated strictly inside the piece, where it is smooth.
            sol = solve_ivp(lambda t, y, t0=t0, t1=t1: self.contact(min(max(t, t0 + 1e-13), t1 - 1e-13), y)["dx"],
                            (t0, t1), x, method="Radau", rtol=1e-7, atol=1e-9, max_step=1e-3,
                            dense_output=True)
            assert sol.success, sol.message
            here = (samples >= t0) & ((samples < t1) | (t1 == breaks[-1]))
            for j in np.where(here)[0]:
                tj = min(max(samples[j], t0 + 1e-13), t1 - 1e-13)
                res = self.contact(tj, sol.sol(samples[j]))
                for k in keys:
                    out[k][j] = res[k]
            x = sol.y[:, -1]
        return {k: np.asarray(v, dtype=float) for k, v in out.items()}


class MasslessReference(Reference):
    """MasslessRollerWheel on the level rig: rollers roll without slip, their rolling-direction
    force balances bearing friction and rolling resistance, and the axial tire of the roller in
    contact has one deflection state, carried over at the hand-overs."""

    def initial_state(self) -> np.ndarray:
        return np.zeros(1)

    def contact(self, t: float, x: np.ndarray):
        g = self.geometry(t)
        share = g["touching"].astype(float)
        fz, r_roll, v_rolling = g["fz"], g["r_roll"], g["v_rolling"]
        w = v_rolling / r_roll
        v_roll = np.maximum(g["r_hub"] * abs(g["omega"]), np.abs(v_rolling))
        de, f = _deflection(x[0], np.sum(share * g["v_sy"]), np.sum(share * v_roll), fz.sum(), X_NOM, X_2NOM, CX, DX)
        f_rl = -share * (D_ROLLER * w / r_roll + F_RR * fz * v_rolling / (np.abs(v_rolling) + V_NUM))
        return self._forces(g, share * f, f_rl, np.array([de]), w=w)


# --- helpers ----------------------------------------------------------------------------------


def resample(result, name: str, grid: np.ndarray) -> np.ndarray:
    """A signal on a uniform grid; of the two samples at an event the later one is kept."""
    t = np.asarray(result.time)
    y = np.asarray(result[name])
    keep = np.append(np.diff(t) > 1e-9, True)
    return np.interp(grid, t[keep], y[keep])


def revolution_mean(result, name: str, case: Case, t_start: float = 1.0, revolutions: int = 2) -> float:
    """Time average over whole revolutions (trapezoid on the raw samples; events have two)."""
    t = np.asarray(result.time)
    y = np.asarray(result[name])
    t_end = t_start + revolutions * 2 * math.pi / case.spin
    sel = (t >= t_start) & (t <= t_end)
    return float(np.trapezoid(y[sel], t[sel]) / (t[sel][-1] - t[sel][0]))


def energy_account(time, stored, loss, event_times) -> tuple[np.ndarray, np.ndarray]:
    """What a coasting wheel's stored energy lost since the start, and what its losses dissipated.

    ``loss`` is the dissipated power at the output points; an interval that ends at an event is
    integrated with its left (pre-event) value, the others by the trapezoid rule.
    """
    t = np.asarray(time)
    ends_at_event = np.isin(np.round(t[1:], 12), np.round(np.asarray(event_times), 12))
    steps = np.where(ends_at_event, loss[:-1], 0.5 * (loss[1:] + loss[:-1])) * np.diff(t)
    return stored[0] - stored, np.concatenate([[0.0], np.cumsum(steps)])
