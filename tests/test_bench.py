"""The bench's roller-count sweep asks only for valid wheel geometry (no timing is asserted anywhere)."""

from __future__ import annotations

import math

import pytest

from harness import bench, routes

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
