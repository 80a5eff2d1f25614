"""The bench's roller-count sweep asks only for valid wheel geometry, and MuJoCo's step is chosen by its rule
(no timing is asserted anywhere)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from harness import routes
from harness.checks import platforms
from harness.checks.kinematics import MecanumGeometry, turn_while_translate
from harness.outputs import bench, mujoco_models

R = 0.1
DEFAULTS = {"platform.R": R, "platform.wheel[1].R0": 0.75 * R, "platform.wheel[1].profileRadius": 0.95 * R}


@pytest.mark.parametrize("n", range(3, 17))
def test_sweep_geometry_leaves_every_roller_a_radius_at_its_ends(n: int) -> None:
    """The wheel's assert: R - R0 > profileRadius*(1 - cos(pi/n)); the default R0 = 0.75 R is kept where it holds."""
    mods = bench.sweep_modifiers(n, DEFAULTS)
    assert mods["nRollers"] == n
    r0 = [mods.get(f"platform.wheel[{i}].R0", 0.75 * R) for i in range(1, 5)]
    assert len(set(r0)) == 1
    end_radius = R - r0[0] - 0.95 * R * (1 - math.cos(math.pi / n))
    assert end_radius > 0
    assert 0 < r0[0] < R and 0.95 * R >= R - r0[0]  # the wheel's other asserts on R0 and profileRadius
    if n >= 5:
        assert set(mods) == {"nRollers"}
    else:
        assert end_radius == pytest.approx(bench.END_RADIUS_SHARE * (R - r0[0]))


@pytest.mark.parametrize("model", ["MecanumStraight", "KiwiZigzag"])
def test_a_bench_row_carries_the_tracking_error_of_the_kinematic_reference(model: str) -> None:
    """What make bench prints beside the time: the platform's error against eqs. (8)/(9), below the targets."""
    row = bench.measure(f"OmniWheels.Examples.{model}", "cs", 1, routes.Options(stop_time=2.0, interval=0.01), 2.0)
    assert row.error is None, row.error
    assert row.states and row.wall_s and row.wall_s > 0
    assert 0 < row.position_error < 0.01 and 0 <= row.heading_error_deg < 1.0
    # single-roller wheels: the reference is plain eqs. (8)/(9), so both errors are the same figure
    assert row.position_error_plain == pytest.approx(row.position_error)


# --- MuJoCo's step, chosen as its users would (harness.outputs.mujoco_models) -----------------------------------

def _euler_run(rate: float, step: float, stop: float = 4.0, interval: float = 0.01) -> mujoco_models.MujocoRun:
    """A point whose velocity relaxes at ``rate`` (1/s) onto a turning command, by explicit Euler with ``step``:
    stable exactly where |1 - rate*step| <= 1, i.e. step <= 2/rate, and first-order accurate."""
    n = int(round(stop / step))
    per_output = max(1, int(round(interval / step)))
    t = np.arange(n + 1) * step
    command = np.column_stack([np.cos(0.5 * t), np.sin(0.5 * t)])
    v = np.zeros((n + 1, 2))
    v[0] = [0.0, 1.0]
    with np.errstate(over="ignore", invalid="ignore"):
        for k in range(n):
            v[k + 1] = v[k] + step * rate * (command[k] - v[k])
    x = np.concatenate([[[0.0, 0.0]], np.cumsum(step * v[:-1], axis=0)])
    keep = slice(0, None, per_output)
    stable = bool(np.isfinite(v).all() and np.abs(v).max() < 10.0)
    zeros = np.zeros_like(t[keep])
    return mujoco_models.MujocoRun(t[keep], x[keep, 0], x[keep, 1], zeros, zeros[None], (zeros, zeros, zeros),
                                   0.0, n, step, stable)


def test_the_step_rule_passes_over_the_steps_beyond_the_stability_limit() -> None:
    rate = 700.0  # explicit Euler's limit 2/rate = 2.86 ms: 10, 5 and 4 ms diverge
    choice = mujoco_models.largest_accurate_step(lambda h: _euler_run(rate, h))
    assert choice.timestep < 2 / rate < 4e-3
    assert [h for h, d in choice.tried if d is None] == [10e-3, 5e-3, 4e-3]
    assert choice.tried[-1] == (choice.timestep, pytest.approx(mujoco_models.path_deviation(
        _euler_run(rate, choice.timestep), _euler_run(rate, choice.timestep / 4))))
    assert choice.tried[-1][1] <= mujoco_models.STEP_PATH_TOLERANCE and choice.run.stable


def test_the_step_rule_takes_the_largest_step_within_one_percent_of_its_quarter_step_run() -> None:
    rate = 2.0  # non-stiff: every step is stable, the error is Euler's, proportional to the step
    choice = mujoco_models.largest_accurate_step(lambda h: _euler_run(rate, h), candidates=(0.2, 0.1, 0.05, 0.02))
    deviations = dict(choice.tried)
    assert all(d is not None for d in deviations.values())
    assert deviations[choice.timestep] <= 0.01
    larger = [h for h in (0.2, 0.1, 0.05, 0.02) if h > choice.timestep]
    assert larger and all(deviations[h] > 0.01 for h in larger)
    # first order: the deviation from the quarter-step run is (3/4)*C*h, so it halves with the step
    assert deviations[0.1] / deviations[0.2] == pytest.approx(0.5, rel=0.15)
    assert not choice.below_floor


def test_the_step_rule_says_which_steps_failed_when_none_passes() -> None:
    with pytest.raises(ValueError, match=r"10 ms: unstable, 5 ms: unstable"):
        mujoco_models.largest_accurate_step(lambda h: _euler_run(1e4, h), candidates=(10e-3, 5e-3))


FORKLIFT = {"platform.R": 0.1, "platform.wheel[1].R0": 0.075, "platform.rollerAngle": math.pi / 4,
            **{f"platform.mirror[{i}]": (1.0, -1.0, 1.0, -1.0)[i - 1] for i in range(1, 5)},
            "platform.mBody": 270.0, "platform.mLoad": 10.0, "platform.mWheel": 5.0,
            **{f"platform.IBody[{i},{j}]": (20.0 if i == j else 0.0) for i in (1, 2, 3) for j in (1, 2, 3)}}


@pytest.fixture(scope="module")
def mujoco():
    """MuJoCo, the bench's extra: the tests that use it are marked ``mujoco`` and run by ``make bench``."""
    import mujoco

    return mujoco


def _forklift_setup() -> platforms.PlatformSetup:
    geometry = MecanumGeometry(0.5, 0.4, 0.1, math.pi / 4)
    positions = np.array([[-0.5, 0.4], [0.5, 0.4], [0.5, -0.4], [-0.5, -0.4]])
    return platforms.PlatformSetup("mecanum", geometry, geometry, 6, (0.0, 0.0, 0.0), positions)


@pytest.mark.mujoco
def test_mujoco_hubs_carry_the_drives_reflected_rotor_inertia(mujoco) -> None:
    model = mujoco.MjModel.from_xml_string(mujoco_models.mjcf(FORKLIFT, _forklift_setup(), 6, 2e-3))
    # 300 kg on 4 wheels of R = 0.1 m: 0.05*75 kg*0.01 m^2 (a 4e-5 kg.m^2 rotor behind 30:1 is 0.036)
    hubs = [model.joint(f"hub{i}").dofadr[0] for i in range(1, 5)]
    np.testing.assert_allclose(model.dof_armature[hubs], 0.0375, rtol=1e-5)
    assert model.opt.timestep == 2e-3
    others = np.setdiff1d(np.arange(model.nv), hubs)
    assert not model.dof_armature[others].any()


@pytest.mark.mujoco
def test_mujoco_rollout_run_is_mj_step_stepped_by_hand(mujoco) -> None:
    """The bench's rollout against MuJoCo's plain stepping loop with the same set-points (the same integration)."""
    setup = _forklift_setup()
    step, stop = 2e-3, 0.2
    run = mujoco_models.run(FORKLIFT, setup, 6, stop, 0.01, step)
    model = mujoco.MjModel.from_xml_string(mujoco_models.mjcf(FORKLIFT, setup, 6, step))
    data = mujoco.MjData(model)
    vx, vy, om = (float(v[0]) for v in turn_while_translate(np.zeros(1)))
    data.qvel[0:3], data.qvel[5] = [vx, vy, 0.0], om
    hub_v = [model.joint(f"hub{i}").dofadr[0] for i in range(1, 5)]
    data.qvel[hub_v] = setup.geometry.inverse(vx, vy, om)[:, 0]
    x0, y0, xs = data.qpos[0], data.qpos[1], []
    for k in range(int(round(stop / step))):
        data.ctrl[:] = setup.geometry.inverse(*turn_while_translate(np.array([k * step])))[:, 0]
        mujoco.mj_step(model, data)
        if (k + 1) % 5 == 0:
            xs.append((data.qpos[0] - x0, data.qpos[1] - y0))
    np.testing.assert_allclose(np.column_stack([run.x[1:], run.y[1:]]), np.array(xs), rtol=0, atol=1e-12)
    assert run.stable and run.steps == 100 and run.x[-1] > 0.05  # it drove off at about 0.5 m/s


# --- the bench's table and profile --------------------------------------------------------------------

def test_the_table_puts_mujoco_beside_our_cs_run_as_a_ratio() -> None:
    model = "OmniWheels.Examples.MecanumZigzagRollers"
    row = bench.Row(model, "cs", 10.0, wall_s=0.25, states=16, position_error=0.0071, heading_error_deg=0.75,
                    stats={"steps": 25300, "rhsEvaluations": 40000, "jacobianEvaluations": 900, "events": 197})
    other = bench.Row("OmniWheels.Examples.MecanumStraight", "fmu", 5.0, wall_s=1.0)
    lines = bench.summary_table({(model, "cs"): row, (other.model, "fmu"): other},
                                [{"model": model, "mujoco_rtf": 20.0, "timestep": 2e-3, "ours_rtf": 42.0,
                                  "rtf_ratio_ours_over_mujoco": 42.0 / 20.0}])
    assert len(lines) == 3  # header, rule, the one cs row
    cells = [c.strip() for c in lines[2].strip("|").split("|")]
    assert cells == ["MecanumZigzagRollers", "16", "25300", "40000", "900", "197", "0.2500", "40.0",
                     "0.710 % / 0.750 deg", "42.0 / 20.0 (2 ms)", "2.10"]


def test_the_ratio_takes_both_sides_in_turn_so_that_a_drifting_load_falls_on_both() -> None:
    """A machine that slows by 10 % with every run (a load that builds up during the bench): ours costs 1, theirs 4.
    Taken in turn, the medians keep the ratio within 10 % of 4; five of ours and then five of theirs would be 42 %
    off (the medians of 1.0-1.4 and 1.5-1.9)."""
    calls: list[str] = []

    def timed(side: str, cost: float):
        def run() -> float:
            calls.append(side)
            return cost * (1 + 0.1 * (len(calls) - 1))
        return run

    ours, theirs = bench.interleaved(timed("ours", 1.0), timed("theirs", 4.0), 5)
    assert calls == ["ours", "theirs"] * 5
    assert (ours, theirs) == (pytest.approx(1.4), pytest.approx(4 * 1.5))
    assert theirs / ours == pytest.approx(4.0, rel=0.1)


def test_step_density_finds_the_bounces_and_counts_every_step_once() -> None:
    """The bouncing ball's events from its closed form: touch-down after a fall of sqrt(2*h0/g), lift-off half a
    period pi*sqrt(m/c) later, and (elastic) a flight of 2*sqrt(2*h0/g) to the next touch-down."""
    entry = bench.step_density("OmniWheels.Verification.BouncingBall", None)
    fall, contact = math.sqrt(2 * 1.0 / 9.81), math.pi * math.sqrt(1.0 / 1e5)
    touch_downs = [fall + k * (2 * fall + contact) for k in range(5)]
    expected = sum(1 for t in touch_downs for e in (t, t + contact) if e < 2.5)
    assert expected == 6 and entry["events"] == expected
    between = entry["steps_per_second_between"] * entry["seconds_between"]
    assert entry["steps_after_events"] + between == pytest.approx(entry["steps"], rel=1e-12)
    assert entry["steps_after_events"] > 0 and between > 0
    assert entry["seconds"] == pytest.approx(2.5)
    assert 0 < entry["seconds_between"] < 2.5 - 3 * bench.AFTER_EVENT  # three windows of 50 ms at least


def test_the_profile_splits_one_run_into_parts_that_add_up() -> None:
    entry = bench.profile("OmniWheels.Examples.MecanumStraight", 1, 1.0)
    parts = entry["parts"]
    assert all(v >= 0 for v in parts.values())
    assert sum(parts.values()) == pytest.approx(entry["total_seconds"], rel=1e-9)
    for clock, label in bench.PROFILE_CLOCKS.items():  # every clock of the runtime has its part
        if clock != "rootSeconds":  # (the straight run has no event indicators)
            assert parts[label] > 0, label
    assert entry["stats"]["steps"] > 0 and entry["stats"]["rhsEvaluations"] >= entry["stats"]["steps"]
