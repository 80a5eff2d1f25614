"""Shared pytest fixtures for the OmniWheels tests.

Fixtures are grouped in blocks by author; keep each block self-contained.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

# --- library / native fixtures -------------------------------------------------


def write_package(root: Path, package: str, source: str) -> Path:
    """Write a one-package Modelica file ``<root>/<Pkg>/package.mo`` and return its path.

    Each package gets its own directory because a Rumoca Session scans the
    directory of the file it loads.
    """
    folder = root / package
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "package.mo"
    path.write_text(source, encoding="utf-8")
    return path


@pytest.fixture
def write_mo(tmp_path: Path) -> Callable[[str, str], Path]:
    """``write_package`` into this test's temporary directory."""
    return lambda package, source: write_package(tmp_path, package, source)


@pytest.fixture(scope="session")
def write_shared_mo(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str, str], Path]:
    """``write_package`` into a directory of its own that lives for the session (for module-scoped libraries)."""
    return lambda package, source: write_package(tmp_path_factory.mktemp(package.lower()), package, source)


# --- end library / native fixtures ---------------------------------------------


# --- tiers: what needs a tool that make test does not install ----------------------

def pytest_runtest_setup(item: pytest.Item) -> None:
    """A test of a tier whose tool is missing fails saying so (it is never skipped).

    ``make test`` deselects both tiers (``-m "not openmodelica and not mujoco"``);
    ``make test-openmodelica`` and ``make bench`` run them where the tool is.
    """
    if item.get_closest_marker("openmodelica"):
        from harness.routes import openmodelica

        if not openmodelica.available():
            pytest.fail(f"this test needs OpenModelica: {openmodelica.unavailable_reason()}", pytrace=False)
    if item.get_closest_marker("mujoco"):
        try:
            import mujoco  # noqa: F401
        except ImportError:
            pytest.fail("this test needs MuJoCo, the bench's extra (make bench installs requirements-bench.txt)",
                        pytrace=False)



# --- the fast tier: make test-fast ---------------------------------------------------------------

# One case of each part of the physics and of each tool, against its oracle (node ids, or their
# prefix before a parameter): what make test-fast runs in a few minutes; make test runs everything.
FAST = (
    "test_tires.py::test_rig_longitudinal_steady_state[sx+0.02_Fz3000]",  # TMeasy curve, load tables
    "test_tires.py::test_bad_input_stops_with_message[sM_zero]",
    "test_verification.py::test_route_matches_closed_form[BouncingBall-defaults-fmu]",  # events, closed form
    "test_verification.py::test_fmu_and_native_routes_agree[ShortContact]",
    "test_event_rows.py::test_bouncing_ball_touchdown_and_lift_off_rows",  # left/right limits
    "test_event_rows.py::test_a_relation_holds_its_branch_between_events[fmu]",
    "test_wheels.py::test_drive_torque_balances_the_tire_force_in_steady_state",  # single-roller wheel
    "test_wheels.py::test_srw_follows_the_tire_curve_with_the_slip_of_eq6",
    "test_massless_roller_wheel.py::test_handovers_are_state_events_one_per_roller_pitch",  # rollers
    "test_platforms.py::test_single_roller_platform_follows_its_kinematic_reference[OmniWheels.Examples.MecanumZigzag]",
    "test_platforms.py::test_wheel_loads_at_rest",  # eqs. 8/9, statics
    "test_kinematics.py",
    "test_world.py::test_a_bad_ground_stops_the_simulation_with_its_name[negative-length]",  # grounds
    "test_applications.py::test_assistant_does_not_disturb_a_straight_stop",  # brake assistant
    "test_cs_route.py::test_cs_route_reports_the_solver_counters",  # compiled Co-Simulation
    "test_compiled_fmu.py::test_fmpy_master_runs_the_fmi2_me_fmu_to_the_closed_form",  # FMI 2.0 via fmpy
    "test_user_library.py::test_the_users_shuttle_follows_eq_8[cs]",  # a user's model
    "test_lint.py",
    "test_library.py",
    "test_result.py",
    "test_oracles.py",
)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark the fast tier's tests ``fast`` (see FAST)."""
    for item in items:
        nodeid = item.nodeid.removeprefix("tests/")
        if any(nodeid == f or nodeid.startswith(f + "[") or nodeid.startswith(f + "::") for f in FAST):
            item.add_marker(pytest.mark.fast)


# --- workers: which tests share a process under pytest -n ------------------------------

# The test files that read the examples' results through tests/simulations.py (one simulation per
# model and settings for the session, in the process's memory): one worker runs them all, so that
# each platform example is simulated once; every other file goes to one worker as a whole (its
# fixtures and caches built once), as with --dist loadfile.
SHARED_SIMULATIONS = {"test_animate", "test_applications", "test_platforms", "test_regress", "test_world"}


def pytest_xdist_make_scheduler(config: pytest.Config, log):  # noqa: ANN201 - xdist's scheduler type
    """xdist's scope scheduling with the scopes above: a file, or the files that share the simulations."""
    from xdist.scheduler import LoadScopeScheduling

    class ByFile(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            path = nodeid.split("::", 1)[0]
            return "simulations" if Path(path).stem in SHARED_SIMULATIONS else path

    return ByFile(config, log)
