"""One small model per Modelica construct the FMU exporter claims to handle.

Each model has a closed-form solution written out here; the FMU route must
reproduce it, and where the construct implies events the event times too.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from harness.compiler import build_fmu
from harness.routes.model_exchange import EventLog, SolverOptions, simulate_fmu

PACKAGE = """
package Constructs
  record Gains
    parameter Real a = 1;
    parameter Real b = 2;
  end Gains;
  function saturatedAffine "y = a*x + b, saturated at 10 + b"
    input Real x;
    input Gains g;
    output Real y;
  protected
    Real ax;
  algorithm
    ax := g.a*x;
    if ax > 10 then
      y := 10 + g.b;
    elseif ax < -10 then
      y := -10;
    else
      y := ax + g.b;
    end if;
  end saturatedAffine;
  model MatrixVector
    parameter Real A[2,2] = {{-1.0, 0.0}, {0.0, -2.0}};
    parameter Real R[2,2] = {{0.6, -0.8}, {0.8, 0.6}};
    Real x[2](start={1.0, 2.0}, each fixed=true);
    Real y[2];
    Real c[3];
    Real s;
  equation
    der(x) = transpose(R)*(R*(A*x));
    y = R*x;
    c = cross({x[1], x[2], 0.0}, {0.0, 0.0, 1.0});
    s = sum(x) + y*y;
  end MatrixVector;
  model FunctionWithRecord
    parameter Gains g(a=2);
    Real x(start=0, fixed=true);
  equation
    der(x) = saturatedAffine(time, g);
  end FunctionWithRecord;
  connector Flange
    Real phi;
    flow Real tau;
  end Flange;
  model Inertia
    parameter Real J = 1;
    Flange flange;
    Real w(start=0, fixed=true);
    Real phi(start=0, fixed=true);
  equation
    phi = flange.phi;
    der(phi) = w;
    J*der(w) = flange.tau;
  end Inertia;
  model Torque
    parameter Real tau = 1;
    Flange flange;
  equation
    flange.tau = -tau;
  end Torque;
  model ComponentArrays
    parameter Integer n = 3;
    Inertia inertia[n](J={1.0, 2.0, 4.0});
    Torque torque[n](tau={1.0, 1.0, 2.0});
  equation
    for i in 1:n loop
      connect(torque[i].flange, inertia[i].flange);
    end for;
  end ComponentArrays;
  model Restitution
    parameter Real e = 0.8;
    parameter Real g = 9.81;
    Real h(start=1, fixed=true);
    Real v(start=0, fixed=true);
  equation
    der(h) = v;
    der(v) = -g;
    when h < 0 then
      reinit(v, -e*v);
    end when;
  end Restitution;
  model DependentParameter
    parameter Real k = 1;
    parameter Real k2 = 2*k;
    Real x(start=1, fixed=true);
  equation
    der(x) = -k2*x;
  end DependentParameter;
  model MaxOfTime
    Real x(start=0, fixed=true);
  equation
    der(x) = max(1 - time, 0);
  end MaxOfTime;
  model ElseIf
    Real x(start=0, fixed=true);
  equation
    der(x) = if time < 1 then 1 elseif time < 2 then 2 else 3;
  end ElseIf;
  connector Frame
    Real x; Real y; Real phi;
    flow Real fx; flow Real fy; flow Real t;
  end Frame;
  model Body
    parameter Real m = 2;
    parameter Real I = 0.5;
    Frame frame;
    Real x(start=0, fixed=true); Real y(start=0, fixed=true); Real phi(start=0, fixed=true);
    Real vx(start=1, fixed=true); Real vy(start=0, fixed=true); Real w(start=2, fixed=true);
  equation
    frame.x = x; frame.y = y; frame.phi = phi;
    der(x) = vx; der(y) = vy; der(phi) = w;
    m*der(vx) = frame.fx; m*der(vy) = frame.fy; I*der(w) = frame.t;
  end Body;
  model PointDamper "damps the velocity of a point fixed to the frame: der() of a rotated position"
    parameter Real rx = 0.5;
    parameter Real ry = 0.2;
    parameter Real d = 3;
    Frame frame;
    Real px; Real py;
  equation
    px = frame.x + cos(frame.phi)*rx - sin(frame.phi)*ry;
    py = frame.y + sin(frame.phi)*rx + cos(frame.phi)*ry;
    frame.fx = d*der(px);
    frame.fy = d*der(py);
    frame.t = (px - frame.x)*frame.fy - (py - frame.y)*frame.fx;
  end PointDamper;
  model IndexReduction
    Body body;
    PointDamper damper;
  equation
    connect(body.frame, damper.frame);
  end IndexReduction;
  model PrescribedMotion
    Real carrier;
    Real v;
  equation
    carrier = sin(2*time);
    v = der(carrier);
  end PrescribedMotion;
  model SpeedDrivenInertia "an ideal speed source on an inertia: a DAE of index 2"
    parameter Real J = 2;
    Real phiDrive(start=0, fixed=true);
    Real phi;
    Real omega;
    Real tau;
  equation
    der(phiDrive) = 3*time;
    phi = phiDrive;
    omega = der(phi);
    J*der(omega) = tau;
  end SpeedDrivenInertia;
  model ForLoopEvents "relations and row equations inside a for-loop"
    parameter Integer n = 3;
    Real x[n](start={1.0, 2.0, 3.0}, each fixed=true);
    Real u[n, 2];
  equation
    for i in 1:n loop
      u[i, :] = {x[i], 2*x[i]};
      der(x[i]) = if x[i] > 0.5 then -1.0 else 0.0;
    end for;
  end ForLoopEvents;
  model NoEventSwitch
    Real x(start=1, fixed=true);
  equation
    der(x) = noEvent(if x > 0.5 then -1 else -2);
  end NoEventSwitch;
end Constructs;
"""


@dataclass
class Case:
    model: str
    stop: float
    check: Callable[[object, list[float], object], None]
    params: dict[str, float] | None = None


def _matrix_vector(r, events, info) -> None:
    t = r.time
    x1, x2 = np.exp(-t), 2 * np.exp(-2 * t)
    np.testing.assert_allclose(r["x[1]"], x1, rtol=1e-7)
    np.testing.assert_allclose(r["x[2]"], x2, rtol=1e-7)
    np.testing.assert_allclose(r["y[1]"], 0.6 * x1 - 0.8 * x2, atol=1e-8)
    np.testing.assert_allclose(r["c[1]"], x2, rtol=1e-7)
    np.testing.assert_allclose(r["c[2]"], -x1, rtol=1e-7)
    np.testing.assert_allclose(r["s"], x1 + x2 + x1**2 + x2**2, rtol=1e-7)  # R is a rotation


def _function_with_record(r, events, info) -> None:
    t = r.time
    expected = np.where(t < 5, t**2 + 2 * t, 35 + 12 * (t - 5))  # 2t+2 saturates at 12 from t = 5
    np.testing.assert_allclose(r["x"], expected, atol=1e-7)


def _component_arrays(r, events, info) -> None:
    for i, (J, tau) in enumerate([(1, 1), (2, 1), (4, 2)], start=1):
        np.testing.assert_allclose(r[f"inertia[{i}].w"], tau / J * r.time, atol=1e-9)


def _restitution(r, events, info) -> None:
    g, e = 9.81, 0.8
    t1 = math.sqrt(2 / g)
    v1 = g * t1
    bounces = [t1, t1 + 2 * e * v1 / g, t1 + 2 * e * v1 / g + 2 * e * e * v1 / g]
    # after each reinit h is a hair below 0 and crosses back up at once: a second, empty event
    distinct = [t for k, t in enumerate(events) if k == 0 or t - events[k - 1] > 1e-6]
    np.testing.assert_allclose(distinct[:3], bounces, atol=1e-6)
    assert info.event_indicators >= 1


def _dependent_parameter(r, events, info) -> None:
    np.testing.assert_allclose(r["x"], np.exp(-2 * 1.5 * r.time), rtol=1e-7)


def _max_of_time(r, events, info) -> None:
    t = r.time
    np.testing.assert_allclose(r["x"], np.where(t < 1, t - t**2 / 2, 0.5), atol=1e-8)
    assert events and events[0] == pytest.approx(1.0, abs=1e-9)


def _else_if(r, events, info) -> None:
    t = r.time
    np.testing.assert_allclose(r["x"], np.where(t < 1, t, np.where(t < 2, 1 + 2 * (t - 1), 3 + 3 * (t - 2))),
                               atol=1e-8)
    np.testing.assert_allclose(events[:2], [1.0, 2.0], atol=1e-9)


def _index_reduction(r, events, info) -> None:
    """A body dragged by a damper at an off-centre point, integrated independently by SciPy."""
    from scipy.integrate import solve_ivp

    m, inertia, rx, ry, d = 2.0, 0.5, 0.5, 0.2, 3.0

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        _, _, phi, vx, vy, w = y
        ox, oy = math.cos(phi) * rx - math.sin(phi) * ry, math.sin(phi) * rx + math.cos(phi) * ry
        fx, fy = -d * (vx - w * oy), -d * (vy + w * ox)  # the damper's force on the body
        return [vx, vy, w, fx / m, fy / m, (ox * fy - oy * fx) / inertia]

    ref = solve_ivp(rhs, (0, r.time[-1]), [0, 0, 0, 1, 0, 2], t_eval=r.time, rtol=1e-12, atol=1e-13)
    for k, name in enumerate(["x", "y", "phi", "vx", "vy", "w"]):
        np.testing.assert_allclose(r[f"body.{name}"], ref.y[k], atol=1e-7, err_msg=name)
    assert info.states == 6  # the damper's point positions are no states of their own


def _prescribed_motion(r, events, info) -> None:
    np.testing.assert_allclose(r["v"], 2 * np.cos(2 * r.time), atol=1e-12)
    assert info.states == 0


def _speed_driven(r, events, info) -> None:
    np.testing.assert_allclose(r["omega"], 3 * r.time, atol=1e-12)
    np.testing.assert_allclose(r["phi"], 1.5 * r.time**2, atol=1e-9)
    np.testing.assert_allclose(r["tau"], 2 * 3, rtol=1e-12)  # J*d(omega)/dt
    assert info.states == 1  # omega is no state of its own: it follows the drive


def _for_loop_events(r, events, info) -> None:
    for i, x0 in enumerate([1.0, 2.0, 3.0], start=1):
        np.testing.assert_allclose(r[f"x[{i}]"], np.maximum(x0 - r.time, 0.5), atol=1e-8)
        np.testing.assert_allclose(r[f"u[{i},2]"], 2 * r[f"x[{i}]"], rtol=1e-12)
    np.testing.assert_allclose(events[:3], [0.5, 1.5, 2.5], atol=1e-8)


def _no_event(r, events, info) -> None:
    t = r.time
    np.testing.assert_allclose(r["x"], np.where(t < 0.5, 1 - t, 0.5 - 2 * (t - 0.5)), atol=1e-6)
    assert events == [] and info.event_indicators == 0


CASES = [
    Case("MatrixVector", 2.0, _matrix_vector),
    Case("FunctionWithRecord", 8.0, _function_with_record),
    Case("ComponentArrays", 1.0, _component_arrays),
    Case("Restitution", 2.0, _restitution),
    Case("DependentParameter", 1.0, _dependent_parameter, {"k": 1.5}),
    Case("MaxOfTime", 2.0, _max_of_time),
    Case("ElseIf", 3.0, _else_if),
    Case("NoEventSwitch", 1.0, _no_event),
    Case("IndexReduction", 2.0, _index_reduction),
    Case("PrescribedMotion", 1.0, _prescribed_motion),
    Case("SpeedDrivenInertia", 1.0, _speed_driven),
    Case("ForLoopEvents", 4.0, _for_loop_events),
]


@pytest.fixture(scope="module")
def constructs_file(write_shared_mo) -> Path:
    return write_shared_mo("Constructs", PACKAGE)


@pytest.mark.parametrize("case", CASES, ids=[c.model for c in CASES])
def test_construct_matches_closed_form(case: Case, constructs_file: Path) -> None:
    info = build_fmu(f"Constructs.{case.model}", library_file=constructs_file,
                     cache_dir=constructs_file.parent / "cache")
    events = EventLog()
    r = simulate_fmu(info.fmu, SolverOptions(0.0, case.stop, case.stop / 200, 1e-10), start_values=case.params,
                     events=events)
    case.check(r, events.times, info)
