"""The TMeasy tire in NumPy: an oracle for the tests of the Tires and Wheels packages.

The steady-state characteristic (Hirschberg, Rill, Weinfurter 2007, "Tire
model TMeasy", Vehicle System Dynamics 45(S)), the quadratic load
interpolation of the paper's eq. (3) (linear for the slips, as TMeasy does),
and the combined-slip blend are written here from the formulas, independently
of the Modelica code, together with the defaults of
``OmniWheels.Tires.Records.TireData``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Table:
    """One TMeasy load table: initial slope, maximum, sliding (Figure 4)."""

    dF0: float
    sM: float
    FM: float
    sS: float
    FS: float

    def params(self, prefix: str) -> dict[str, float]:
        return {f"{prefix}.{k}": getattr(self, k) for k in ("dF0", "sM", "FM", "sS", "FS")}


def tmeasy_force(s, t: Table):
    """TMeasy steady-state force F(s) (Hirschberg/Rill/Weinfurter 2007), vectorised."""
    s = np.asarray(s, dtype=float)
    a = np.abs(s)
    out = np.empty_like(a)
    rise = a <= t.sM
    fall = (a > t.sM) & (a < t.sS)
    slide = a >= t.sS
    sig = a[rise] / t.sM
    out[rise] = t.dF0 * a[rise] / (1.0 + sig * (sig + t.dF0 * t.sM / t.FM - 2.0))
    sig = (a[fall] - t.sM) / (t.sS - t.sM)
    out[fall] = t.FM - (t.FM - t.FS) * sig**2 * (3.0 - 2.0 * sig)
    out[slide] = t.FS
    return np.sign(s) * out


def quadratic_through(Fz, Fz_nom, y1, y2):
    """The Lagrange quadratic through (0, 0), (Fz_nom, y1), (2*Fz_nom, y2)."""
    Fz = np.asarray(Fz, dtype=float)
    F1, F2 = Fz_nom, 2.0 * Fz_nom
    return y1 * Fz * (Fz - F2) / (F1 * (F1 - F2)) + y2 * Fz * (Fz - F1) / (F2 * (F2 - F1))


def line_through(Fz, Fz_nom, y1, y2):
    return y1 + (y2 - y1) * (np.asarray(Fz, dtype=float) - Fz_nom) / Fz_nom


# TireData defaults: Table 1 of the paper for the nominal tables, the library's 2*FzNom tables.
FZ_NOM = 3000.0
X_NOM = Table(50000.0, 0.15, 3000.0, 0.4, 2800.0)
X_2NOM = Table(83000.0, 0.14, 5800.0, 0.6, 5000.0)
Y_NOM = Table(40000.0, 0.21, 2750.0, 0.6, 2500.0)
Y_2NOM = Table(58000.0, 0.23, 4900.0, 0.75, 4500.0)
CX = CY = 1e5
DX = DY = 1500.0
CZ, DZ, R0, V_NUM = 2e5, 500.0, 0.3, 0.01
V_ROLL = 5.0  # the rig's default rolling speed


def table_at(Fz: float, nom: Table, twice: Table) -> Table:
    """Curve parameters at load Fz: eq. (3) for forces and slopes, linear for slips."""
    return Table(
        dF0=float(quadratic_through(Fz, FZ_NOM, nom.dF0, twice.dF0)),
        sM=float(line_through(Fz, FZ_NOM, nom.sM, twice.sM)),
        FM=float(quadratic_through(Fz, FZ_NOM, nom.FM, twice.FM)),
        sS=float(line_through(Fz, FZ_NOM, nom.sS, twice.sS)),
        FS=float(quadratic_through(Fz, FZ_NOM, nom.FS, twice.FS)),
    )


def combined_force(sx: float, sy: float, Fz: float, x_nom: Table = X_NOM,
                   y_nom: Table = Y_NOM) -> tuple[float, float]:
    """TMeasy generalised slip; FM and FS as the friction-ellipse radius in the slip direction."""
    X, Y = table_at(Fz, x_nom, X_2NOM), table_at(Fz, y_nom, Y_2NOM)
    rx, ry = X.FM / X.dF0, Y.FM / Y.dF0
    hx = X.sM / (X.sM + Y.sM) + rx / (rx + ry)
    hy = Y.sM / (X.sM + Y.sM) + ry / (rx + ry)
    nx, ny = sx / hx, sy / hy
    s = math.hypot(nx, ny)
    if s == 0.0:
        return 0.0, 0.0
    c, n = nx / s, ny / s
    t = Table(
        dF0=math.hypot(X.dF0 * hx * c, Y.dF0 * hy * n),
        sM=math.hypot(X.sM / hx * c, Y.sM / hy * n),
        FM=1.0 / math.hypot(c / X.FM, n / Y.FM),
        sS=math.hypot(X.sS / hx * c, Y.sS / hy * n),
        FS=1.0 / math.hypot(c / X.FS, n / Y.FS),
    )
    F = float(tmeasy_force(s, t))
    return F * c, F * n
