"""A user's own models outside the library, run through the command line (issue 15).

The user's package ``MyBots`` lives in a temporary folder, not in the
repository: a shuttle of its own (the OmniWheels Mecanum platform driven by the
user's own wheel command block) and a first-order decay in OmniWheels units; a
single file beside it extends the decay.  Each is simulated through every
route by ``--library FOLDER``, ``--library FILE`` and the MODELICAPATH and
checked against a closed form: the decay against exp(-t/tau), the shuttle
against eq. (8) (equal wheel speeds drive the platform straight ahead at
R*w).  Errors in the user's sources name the user's file and line; bad paths
and unknown names are clear errors with exit code 1.
"""

from __future__ import annotations

import filecmp
import math
import os
import uuid
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from harness import cli
from harness.checks.kinematics import LayoutGeometry, integrate_pose, tracking_metrics
from harness.modelica.library import REPO_ROOT
from harness.result import Result

ROUTES = ("native", "fmu", "cs")

PACKAGE = {
    "package.mo": '''package MyBots "A user's own robots, outside the OmniWheels library"
  annotation (Documentation(info="<html><p>Robots of a user's own.</p></html>"));
end MyBots;
''',
    "package.order": "WheelRamp\nShuttle\nDecay\n",
    "WheelRamp.mo": '''within MyBots;
block WheelRamp "The same wheel speed on every wheel, ramped up from rest"
  parameter Integer n = 4 "Number of wheels";
  parameter OmniWheels.Units.AngularVelocity w0 = 5 "Final wheel speed";
  parameter OmniWheels.Units.Time rampTime = 0.5 "Duration of the ramp (> 0)";
  OmniWheels.Interfaces.RealOutput w[n] "Wheel speed commands";
protected
  Real share(unit="1") "Share of w0 reached";
equation
  share = if time < rampTime then time/rampTime else 1;
  for i in 1:n loop
    w[i] = w0*share;
  end for;
end WheelRamp;
''',
    "Shuttle.mo": '''within MyBots;
model Shuttle "A Mecanum shuttle of my own: the OmniWheels platform, my own wheel commands"
  OmniWheels.Platforms.MecanumPlatform platform(mLoad=20, rLoad={0, 0, 0.2}) "The platform";
  WheelRamp command(w0=4, rampTime=0.4) "Every wheel at the same speed: straight ahead (eq. 8)";
equation
  connect(command.w, platform.wRef);
  annotation (experiment(StopTime=1.5, Interval=0.01, Tolerance=1e-7));
end Shuttle;
''',
    "Decay.mo": '''within MyBots;
model Decay "First-order decay x' = -x/tau, in OmniWheels units"
  parameter OmniWheels.Units.Time tau = 0.5 "Time constant";
  Real x(start=1, fixed=true) "Decaying quantity";
equation
  der(x) = -x/tau;
  annotation (experiment(StopTime=1, Interval=0.01, Tolerance=1e-8));
end Decay;
''',
}

# A single file that uses the package above; it lies beside a broken file, which must not matter.
USER_FILE = '''model FastDecay "MyBots.Decay, faster"
  extends MyBots.Decay(tau=0.25);
  annotation (experiment(StopTime=1, Interval=0.01, Tolerance=1e-8));
end FastDecay;
'''

R, W0, RAMP, STOP = 0.1, 4.0, 0.4, 1.5  # the platform's wheel radius and the shuttle's command


def write_package(home: Path, package: str, files: dict[str, str]) -> Path:
    """The package folder ``home/package`` of ``files`` (name -> text), outside the repository; returns ``home``."""
    assert REPO_ROOT not in home.parents
    (home / package).mkdir()
    for name, text in files.items():
        (home / package / name).write_text(text, encoding="utf-8")
    return home


@pytest.fixture(scope="module")
def user(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The user's folder (outside the repository): ``MyBots/`` and ``fast.mo`` beside a broken ``junk.mo``."""
    home = write_package(tmp_path_factory.mktemp("user"), "MyBots", PACKAGE)
    (home / "fast.mo").write_text(USER_FILE, encoding="utf-8")
    (home / "junk.mo").write_text("model FastDecay\n  Real x\nequation\nend FastDecay;\n", encoding="utf-8")
    return home


Run = Callable[..., Result]


@pytest.fixture
def run(tmp_path: Path, capsys: pytest.CaptureFixture) -> Run:
    """``python -m harness simulate MODEL --route ROUTE ARGS...`` through ``cli.main``; its result read back."""

    def simulate(model: str, route: str, *args: str) -> Result:
        code = cli.main(["simulate", model, "--route", route, "--out", str(tmp_path), *args])
        assert code == 0, capsys.readouterr().err
        return Result.from_csv(tmp_path / f"{model}.{route}.csv")

    return simulate


def _assert_decay(result: Result, tau: float) -> None:
    np.testing.assert_allclose(result["x"], np.exp(-result.time / tau), rtol=1e-5, atol=1e-7)
    assert result.time[-1] == pytest.approx(1.0)


@pytest.mark.parametrize("route", ROUTES)
def test_decay_by_folder_and_by_modelicapath(route: str, user: Path, run: Run,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    _assert_decay(run("MyBots.Decay", route, "--library", str(user / "MyBots")), 0.5)
    monkeypatch.setenv("MODELICAPATH", f"/nonexistent:{user}")
    _assert_decay(run("MyBots.Decay", route), 0.5)


@pytest.mark.parametrize("route", ROUTES)
def test_a_single_file_that_uses_the_folder(route: str, user: Path, run: Run,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    _assert_decay(run("FastDecay", route, "--library", str(user / "fast.mo"), "--library", str(user / "MyBots")), 0.25)
    monkeypatch.setenv("MODELICAPATH", str(user))  # the package it extends found there
    _assert_decay(run("FastDecay", route, "--library", str(user / "fast.mo")), 0.25)


def test_a_file_named_by_its_class_on_the_modelicapath(tmp_path: Path, run: Run,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "Solo.mo").write_text(USER_FILE.replace("FastDecay", "Solo"), encoding="utf-8")
    monkeypatch.setenv("MODELICAPATH", str(tmp_path))
    with pytest.raises(AssertionError, match="`MyBots.Decay` does not exist"):
        run("Solo", "native")  # Solo extends MyBots.Decay, which is not on this path
    monkeypatch.setenv("MODELICAPATH", os.pathsep.join([str(tmp_path), str(tmp_path.parent / "nowhere")]))
    (tmp_path / "MyBots").mkdir()
    for name, text in PACKAGE.items():
        (tmp_path / "MyBots" / name).write_text(text, encoding="utf-8")
    _assert_decay(run("Solo", "native"), 0.25)


def _straight_ahead(t: np.ndarray) -> np.ndarray:
    """Eq. (8) with equal wheel speeds w(t): vx = R*w, vy = Omega = 0; x is the integral of the ramp."""
    return R * W0 * np.where(t < RAMP, t**2 / (2 * RAMP), t - RAMP / 2)


@pytest.mark.parametrize("route", ROUTES)
def test_the_users_shuttle_follows_eq_8(route: str, user: Path, run: Run) -> None:
    result = run("MyBots.Shuttle", route, "--library", str(user / "MyBots"))
    assert result.time[-1] == pytest.approx(STOP)
    # Slip of the traction the ramp needs is the only difference from the kinematics: a fraction of a percent.
    assert result.final("platform.vx") == pytest.approx(R * W0, rel=0.01)
    np.testing.assert_allclose(result["platform.x"], _straight_ahead(result.time), rtol=0.02, atol=2e-3)
    assert np.max(np.abs(result["platform.y"])) < 1e-3 * result.final("platform.x")
    assert np.max(np.abs(result["platform.psi"])) < 1e-3


def test_the_shuttle_by_modelicapath(user: Path, run: Run, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MODELICAPATH", str(user))
    result = run("MyBots.Shuttle", "cs")
    np.testing.assert_allclose(result["platform.x"], _straight_ahead(result.time), rtol=0.02, atol=2e-3)


def test_list_and_check_take_the_library(user: Path, capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["list", "--library", str(user / "MyBots"), "--library", str(user / "fast.mo")]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert listed == ["MyBots.Decay", "MyBots.Shuttle", "FastDecay"]
    assert cli.main(["check", "FastDecay", "--library", str(user / "fast.mo"), "--library", str(user / "MyBots")]) == 0
    assert "1 passed, 0 failed" in capsys.readouterr().out


def test_build_takes_the_library_and_caches_on_its_sources(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    library = tmp_path / "MyBots"
    library.mkdir()
    for name, text in PACKAGE.items():
        (library / name).write_text(text, encoding="utf-8")

    def build() -> tuple[list[str], str]:
        assert cli.main(["build", "MyBots.Decay", "--library", str(library)]) == 0
        out = capsys.readouterr().out  # a line per FMI version: MODEL: FMI v ME+CS FMU (cached | built in ... s)
        fmus = [word for word in out.split() if word.endswith(".fmu")]
        assert len(fmus) == 2 and all(Path(f).is_file() for f in fmus)
        return fmus, out

    first, _ = build()
    (library / "Decay.mo").write_text(PACKAGE["Decay.mo"].replace("tau = 0.5", "tau = 0.4"), encoding="utf-8")
    changed, _ = build()
    assert not set(changed) & set(first)  # new FMUs for the changed source
    (library / "Decay.mo").write_text(PACKAGE["Decay.mo"], encoding="utf-8")
    again, out = build()
    assert again == first and out.count("(cached)") == 2


def test_an_edit_elsewhere_in_the_library_finds_the_built_fmus(tmp_path: Path,
                                                               capsys: pytest.CaptureFixture) -> None:
    """Decay uses nothing of WheelRamp: an edit there changes the library's sources, not Decay's flattened
    model, so Decay's FMUs are found again (the same files under the new sources' key, no build); an edit of
    Decay itself, or one that moves the lines its messages cite, builds anew."""
    library = tmp_path / "MyBots"
    library.mkdir()
    # a time constant of this run's own, so that no earlier run's FMUs are in the cache
    source = PACKAGE["Decay.mo"].replace("tau = 0.5", f"tau = 0.5{uuid.uuid4().int % 10**9:09d}")
    for name, text in (PACKAGE | {"Decay.mo": source}).items():
        (library / name).write_text(text, encoding="utf-8")

    def build() -> tuple[list[str], str]:
        assert cli.main(["build", "MyBots.Decay", "--library", str(library)]) == 0
        out = capsys.readouterr().out
        return [word for word in out.split() if word.endswith(".fmu")], out

    first, out = build()
    assert "(cached)" not in out
    ramp = library / "WheelRamp.mo"
    ramp.write_text(ramp.read_text(encoding="utf-8").replace("w0 = 5", "w0 = 6"), encoding="utf-8")
    found, out = build()
    assert not set(found) & set(first) and out.count("(cached)") == 2
    assert all(filecmp.cmp(a, b, shallow=False) for a, b in zip(first, found, strict=True))
    decay = library / "Decay.mo"
    decay.write_text(source.replace("within MyBots;\n", "within MyBots;\n\n"), encoding="utf-8")
    moved, out = build()
    assert "(cached)" not in out  # the model's lines moved: its messages would cite the old ones
    decay.write_text(source.replace("tau = 0.5", "tau = 0.4"), encoding="utf-8")
    changed, out = build()
    assert "(cached)" not in out and not set(changed) & set(first)


# --------------------------------------------------- a robot of the user's own, on the new parts

SIX_MECANUM = {
    "package.mo": '''package SixBots "A user's six-wheel Mecanum carrier, outside the OmniWheels library"
  annotation (Documentation(info="<html><p>A carrier of a user's own.</p></html>"));
end SixBots;
''',
    "package.order": "Carrier\n",
    "Carrier.mo": '''within SixBots;
model Carrier "Six Mecanum wheels on a LayoutPlatform, driven by its own Jacobian, a payload body on the port"
  parameter OmniWheels.Units.Length L = 0.6 "Distance of the outer wheel pairs from the centre along x";
  parameter OmniWheels.Units.Length W = 0.35 "Half track";
  parameter OmniWheels.Units.Angle delta = 0.78539816339744830962 "Roller angle";
  OmniWheels.Platforms.Sources.TurnWhileTranslate command "The paper's manoeuvre";
  OmniWheels.Platforms.Kinematics.LayoutInverse inverse(geometry=platform.geometry) "The layout's own Jacobian";
  OmniWheels.Platforms.LayoutPlatform platform(nWheels=6,
    wheelPositions={{-L, W}, {0, W}, {L, W}, {L, -W}, {0, -W}, {-L, -W}}, wheelYaws=zeros(6),
    rollerAngles={delta, delta, -delta, delta, -delta, -delta},
    R=0.1, J=0.026, mWheel=5, mBody=240, rBody={0, 0, 0.1}, IBody={{16, 0, 0}, {0, 36, 0}, {0, 0, 50}},
    rPort={0.2, -0.1, 0.3}, velocity0={command.velocity, 0}, Omega0=command.yawRate,
    zStart=platform.R - (platform.mBody + 6*platform.mWheel + payload.m)*9.81/(6*platform.contactStiffness))
    "My carrier";
  OmniWheels.Platforms.Kinematics.LayoutForward odometry(geometry=platform.geometry) "Odometry";
  OmniWheels.Platforms.Components.Payload payload(m=80,
    r0={platform.rPort[1], platform.rPort[2], platform.zStart + platform.rPort[3]},
    v0={platform.velocity0[1] - platform.Omega0*platform.rPort[2], platform.Omega0*platform.rPort[1], 0})
    "A crate on the port";
  Real vxRef = inverse.vx;
  Real vyRef = inverse.vy;
  Real OmegaRef = inverse.Omega;
equation
  connect(command.vx, inverse.vx);
  connect(command.vy, inverse.vy);
  connect(command.Omega, inverse.Omega);
  connect(inverse.w, platform.wRef);
  connect(platform.omega, odometry.w);
  connect(payload.frame, platform.port);
  annotation (experiment(StopTime=10, Interval=0.01, Tolerance=1e-8));
end Carrier;
''',
}
SIX_L, SIX_W, SIX_R, SIX_DELTA = 0.6, 0.35, 0.1, math.pi / 4
SIX_MASS = 240 + 6 * 5 + 80  # chassis, wheels, payload


@pytest.fixture(scope="module")
def six_carrier(tmp_path_factory: pytest.TempPathFactory) -> Result:
    """The user's carrier simulated from its own folder (cs route): six Mecanum wheels and a payload body."""
    home = write_package(tmp_path_factory.mktemp("six"), "SixBots", SIX_MECANUM)
    out = home / "out"
    assert cli.main(["simulate", "SixBots.Carrier", "--route", "cs", "--library", str(home / "SixBots"),
                     "--out", str(out)]) == 0
    return Result.from_csv(out / "SixBots.Carrier.cs.csv")


def _six_geometry() -> LayoutGeometry:
    L, W, d = SIX_L, SIX_W, SIX_DELTA
    positions = np.array([[-L, W], [0, W], [L, W], [L, -W], [0, -W], [-L, -W]])
    return LayoutGeometry(positions, np.zeros(6), np.array([d, d, -d, d, -d, -d]), SIX_R)


def _wheels(result: Result, name: str) -> np.ndarray:
    return np.vstack([result[f"platform.{name}[{i}]"] for i in range(1, 7)])


def test_the_users_six_wheel_carrier_is_commanded_by_its_own_jacobian(six_carrier: Result) -> None:
    """The one geometry record reached the inverse: its commands are numpy's Jacobian of the user's layout."""
    r = six_carrier
    np.testing.assert_allclose(_wheels(r, "wRef"), _six_geometry().inverse(r["vxRef"], r["vyRef"], r["OmegaRef"]),
                               rtol=1e-9, atol=1e-9)


def test_the_users_six_wheel_carrier_tracks_its_own_kinematics(six_carrier: Result) -> None:
    """Its pose against the integral of its own kinematics (least squares of the commanded wheel speeds)."""
    r, geometry = six_carrier, _six_geometry()
    reference = integrate_pose(r.time, *geometry.forward(_wheels(r, "wRef")))
    metrics = tracking_metrics(reference, r.time, r["platform.x"], r["platform.y"], r["platform.psi"],
                               _wheels(r, "omega"), (r["platform.vx"], r["platform.vy"], r["platform.Omega"]),
                               geometry)
    assert metrics.path_length > 4.5
    assert metrics.relative_position_error < 0.01, metrics
    # odometry given the same record explains the six wheel speeds (a geometry of its own would leave a residual)
    assert np.max(r["odometry.residual"][r.time > 0.5]) < 1e-3


def test_the_payload_on_the_users_port_weighs_on_the_wheels(six_carrier: Result) -> None:
    """The ground carries chassis, wheels and the payload body hung on the port: sum(Fz) = m*g on average."""
    loads = _wheels(six_carrier, "Fz")
    settled = six_carrier.time > 0.5
    assert np.mean(loads.sum(axis=0)[settled]) == pytest.approx(SIX_MASS * 9.81, rel=2e-3)
    assert np.all(loads[:, settled] > 0)  # no wheel lifts

# ------------------------------------------------------------------------ errors

BROKEN = {
    # file name -> (source, the line the message must point at)
    "Typo.mo": ("within BadBots;\nmodel Typo \"A misspelt parameter\"\n  parameter OmniWheels.Units.Time tau = 1;\n"
                "  Real x(start=1, fixed=true);\nequation\n  der(x) = -x/taw;\nend Typo;\n", 6),
    "Syntax.mo": ("within BadBots;\nmodel Syntax \"A missing semicolon\"\n  Real x(start=1, fixed=true)\n"
                  "equation\n  der(x) = -x;\nend Syntax;\n", 4),
}


@pytest.mark.parametrize("name", sorted(BROKEN))
def test_an_error_names_the_users_file_and_line(name: str, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    folder = tmp_path / "BadBots"
    folder.mkdir()
    (folder / "package.mo").write_text("package BadBots\nend BadBots;\n", encoding="utf-8")
    source, line = BROKEN[name]
    (folder / name).write_text(source, encoding="utf-8")
    model = "BadBots." + name.removesuffix(".mo")
    assert cli.main(["simulate", model, "--route", "native", "--library", str(folder), "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert model in err and f"{folder / name}:{line}" in err, err


def test_an_error_in_a_single_file_names_it_not_its_copy(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = tmp_path / "robot.mo"
    path.write_text("model Robot\n  Real x(start=1, fixed=true);\nequation\n  der(x) = -x +;\nend Robot;\n",
                    encoding="utf-8")
    assert cli.main(["simulate", "Robot", "--route", "fmu", "--library", str(path), "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert f"{path}:4" in err and "omniwheels-user-sources" not in err, err


@pytest.mark.parametrize("case", ["missing", "missing-beside-a-library-model", "not-modelica", "prose",
                                  "binary", "folder-without-package", "unknown-model", "unknown-package"])
def test_bad_input_is_a_clear_error(case: str, user: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    notes = tmp_path / "notes.txt"
    notes.write_text("model M end M;\n", encoding="utf-8")
    (tmp_path / "Empty").mkdir()
    (tmp_path / "prose.mo").write_text("These are my notes, not Modelica.\n", encoding="utf-8")
    (tmp_path / "image.mo").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe")
    library, model, named = {
        "missing": (tmp_path / "nowhere.mo", "X", "nowhere.mo: no such file or folder"),
        "missing-beside-a-library-model": (tmp_path / "Nowhere", "OmniWheels.Verification.InertiaConstantTorque",
                                           "Nowhere: no such file or folder"),
        "not-modelica": (notes, "M", "notes.txt: not a Modelica file"),
        "prose": (tmp_path / "prose.mo", "M", "prose.mo: not a Modelica file (it defines no class)"),
        "binary": (tmp_path / "image.mo", "M", "image.mo: not a Modelica file (not UTF-8 text)"),
        "folder-without-package": (tmp_path / "Empty", "Empty.M", "Empty: not a Modelica package folder"),
        "unknown-model": (user / "MyBots", "MyBots.Shutle", "did you mean 'MyBots.Shuttle'"),
        "unknown-package": (user / "MyBots", "YourBots.Shuttle", "no library defines 'YourBots'"),
    }[case]
    for command in (["simulate", model, "--route", "native", "--out", str(tmp_path)], ["build", model]):
        assert cli.main([*command, "--library", str(library)]) == 1
        err = capsys.readouterr().err
        assert named in err and "Traceback" not in err, err


def test_a_library_option_without_a_path_is_a_usage_error(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as info:
        cli.main(["simulate", "MyBots.Decay", "--library"])
    assert info.value.code == 2

