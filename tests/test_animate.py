"""The animated pages (harness.outputs.animate) in a real browser, and the kinematics they draw the reference with.

The browser tests drive Debian's headless Chromium through Selenium and
chromedriver (``make test`` installs both where it can, tools/system-packages);
where they are missing, those tests fail saying so.  The oracles: the result of the run itself for
what is drawn (pose, heading, the roller a model reports in contact), the
wheel's geometry for the drawn spokes (the roller in contact points down), and
eqs. (8)/(9) and a hand-derived closed form for the layout kinematics.
"""

from __future__ import annotations

import base64
import io
import json
import math
import re
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
import simulations
from conftest import write_package

from harness import cli, routes
from harness.checks.kinematics import KiwiGeometry, MecanumGeometry, finite_roller_factor
from harness.outputs import animate
from harness.result import Result

PLATFORM_MODEL = "OmniWheels.Examples.MecanumZigzagRollers"
RIG_MODEL = "OmniWheels.Wheels.Examples.MasslessRollerWheelOnRig"
NOT_ANIMATABLE = "OmniWheels.Tires.Examples.CharacteristicCurve"
CHROMIUM, CHROMEDRIVER = shutil.which("chromium"), shutil.which("chromedriver")


def _run(model: str) -> tuple[Path, Result]:
    """The model's FMU (for its geometry) and the session's result of it."""
    fmu = routes.prepare(model, simulations.ROUTE).fmu
    assert fmu is not None
    return fmu, simulations.run(model)


def _page(run: tuple[Path, Result], model: str, factory: pytest.TempPathFactory) -> Path:
    """The page of a run at 100 frames per second of model time."""
    scene = animate.scene_of(*run, model=model, fps=100)
    return animate.write_page(scene, factory.mktemp("animate") / f"{model}.html")


@pytest.fixture(scope="module")
def platform_run() -> tuple[Path, Result]:
    return _run(PLATFORM_MODEL)


@pytest.fixture(scope="module")
def platform_page(platform_run, tmp_path_factory) -> Path:
    return _page(platform_run, PLATFORM_MODEL, tmp_path_factory)


@pytest.fixture(scope="module")
def rig_run() -> tuple[Path, Result]:
    return _run(RIG_MODEL)


@pytest.fixture(scope="module")
def rig_page(rig_run, tmp_path_factory) -> Path:
    return _page(rig_run, RIG_MODEL, tmp_path_factory)


@pytest.fixture(scope="module")
def browser():
    """Headless Chromium through chromedriver, one for the module; a clear failure where either is missing."""
    missing = [name for name, path in (("chromium", CHROMIUM), ("chromedriver (Debian's chromium-driver)",
                                                                  CHROMEDRIVER)) if path is None]
    from selenium import webdriver

    if missing:
        pytest.fail(f"the browser tests need {' and '.join(missing)} on PATH (make test installs them where it runs "
                    "as root with apt: tools/system-packages; else apt-get install chromium chromium-driver)",
                    pytrace=False)
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1200,900", "--force-device-scale-factor=1"):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    yield driver
    driver.quit()


def _open(driver, page: Path) -> list[dict]:
    """Load a page; the browser's console messages of the load."""
    driver.get(page.resolve().as_uri())
    return driver.get_log("browser")


def _seek(driver, t: float) -> dict:
    return json.loads(driver.execute_script(
        "var a = window.omniAnimation; a.seek(arguments[0]); return JSON.stringify({t: a.t, frame: a.frame, "
        "frames: a.frames, scale: a.scale, origin: a.origin, chassis: a.chassis, contacts: a.contacts, "
        "wheel: a.wheel, playing: a.playing});", t))


def _state(driver) -> dict:
    return json.loads(driver.execute_script(
        "var a = window.omniAnimation; return JSON.stringify({t: a.t, frame: a.frame, frames: a.frames, "
        "playing: a.playing, chassis: a.chassis});"))


def _canvas(driver, element_id: str) -> np.ndarray:
    from PIL import Image

    png = driver.find_element("id", element_id).screenshot_as_png
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def _expected_pixels(state: dict, result: Result, t: float) -> tuple[float, float, float]:
    """Where the page must draw the centre (px) and which way the heading (screen angle, y down)."""
    x, y, psi = (float(result.at(f"platform.{name}", t)) for name in ("x", "y", "psi"))
    scale, origin = state["scale"], state["origin"]
    return origin["x"] + scale * x, origin["y"] - scale * y, -psi


def _share_in_contact(result: Result, wheel: str, n: int, t: float) -> int:
    """The roller the model reports in contact at the output point t (0: none)."""
    k = int(np.searchsorted(result.time, t + 1e-9, side="right")) - 1
    shares = [result[f"{wheel}.contact[{j}].share"][k] for j in range(1, n + 1)]
    return shares.index(1.0) + 1 if 1.0 in shares else 0


def _steady_times(result: Result, wheels: list[str], n: int, times: np.ndarray) -> list[float]:
    """Sample times at which no wheel hands its contact over within one output interval either side."""
    dt = float(np.median(np.diff(result.time)))
    return [float(t) for t in times
            if all(len({_share_in_contact(result, w, n, t + s) for s in (-dt, 0.0, dt)}) == 1 for w in wheels)]


# --- without a browser ----------------------------------------------------------------------------------


def test_layout_kinematics_are_eqs_8_and_9() -> None:
    """The layout matrix the reference path uses is eq. (8) (with k(n)) and eq. (9) on the paper's layouts."""
    L, W, R, delta, k = 0.5, 0.4, 0.1, math.pi / 4, finite_roller_factor(6)
    mecanum = animate.layout_matrix(np.array([[-L, W], [L, W], [L, -W], [-L, -W]]), np.zeros(4),
                                    np.array([delta, -delta, delta, -delta]), R, k)
    np.testing.assert_allclose(mecanum, MecanumGeometry(L, W, R, delta, k).matrix(), atol=1e-12)
    angles = np.radians([30.0, 150.0, 270.0])
    kiwi = animate.layout_matrix(0.3 * np.column_stack([np.cos(angles), np.sin(angles)]), angles - math.pi / 2,
                                 np.zeros(3), 0.05)
    np.testing.assert_allclose(kiwi, KiwiGeometry(0.3, 0.05).matrix(), atol=1e-12)


def test_page_is_self_contained_and_small(platform_page: Path, platform_run) -> None:
    """10 s at 100 frames per second: one file under 5 MB that names no other file or host."""
    html = platform_page.read_text(encoding="utf-8")
    assert platform_page.stat().st_size < 5e6
    assert re.search(r"""(src|href)\s*=\s*["'](?!data:)""", html) is None
    assert "http://" not in html and "https://" not in html
    scene = json.loads(re.search(r'<script type="application/json" id="scene">(.*?)</script>', html, re.S).group(1))
    assert scene["frames"] == 1001 and scene["dt"] == pytest.approx(0.01)
    assert scene["geometry"]["positions"] == [[-0.5, 0.4], [0.5, 0.4], [0.5, -0.4], [-0.5, -0.4]]
    assert scene["geometry"]["nRollers"] == 6


def test_not_a_platform_or_rig_says_what_can_be_animated(tmp_path: Path, capsys) -> None:
    simulations.run(NOT_ANIMATABLE)  # the session's build of it
    assert cli.main(["animate", NOT_ANIMATABLE, "--out", str(tmp_path)]) == 1
    message = capsys.readouterr().err
    assert "cannot be animated" in message and "platform" in message and "OnRig" in message
    assert not list(tmp_path.iterdir())


def test_usage_errors_exit_2_and_an_unknown_model_1(tmp_path: Path, capsys) -> None:
    with pytest.raises(SystemExit) as usage:
        cli.main(["animate", PLATFORM_MODEL, "--fps", "0"])
    assert usage.value.code == 2 and "must be a positive number" in capsys.readouterr().err
    assert cli.main(["animate", "OmniWheels.Examples.MecanumZigzg", "--out", str(tmp_path)]) == 1
    assert "OmniWheels.Examples.MecanumZigzag" in capsys.readouterr().err  # the suggestion


@pytest.mark.parametrize("signal", ["platform.psi", "platform.Fz[3]", "platform.wRef[2]"])
def test_result_without_a_needed_signal_names_it(platform_run, signal: str) -> None:
    fmu, result = platform_run
    with pytest.raises(animate.NotAnimatableError, match=re.escape(repr(signal))):
        animate.scene_of(fmu, result.select([n for n in result.names if n != signal]), model=PLATFORM_MODEL)


def test_rig_without_contact_points_names_them(rig_run) -> None:
    fmu, result = rig_run
    with pytest.raises(animate.NotAnimatableError, match=re.escape("'wheel.q[1,1]'")):
        animate.scene_of(fmu, result.select([n for n in result.names if not n.startswith("wheel.q[")]))


# --- in the browser: the platform -----------------------------------------------------------------------


def test_platform_page_loads_without_console_error_and_plays(browser, platform_page: Path) -> None:
    log = _open(browser, platform_page)
    assert [entry for entry in log if entry["level"] in ("SEVERE", "WARNING")] == []
    first = _state(browser)
    assert first["playing"]
    deadline = time.monotonic() + 5
    while _state(browser)["frame"] == first["frame"] and time.monotonic() < deadline:
        time.sleep(0.05)
    assert _state(browser)["frame"] != first["frame"], "the page does not play by itself"
    assert browser.get_log("browser") == []


@pytest.mark.parametrize("t", [0.0, 5.0], ids=["t0", "t5"])
def test_chassis_is_drawn_at_the_simulated_pose(browser, platform_page: Path, platform_run, t: float) -> None:
    """Centre within one pixel, heading within one pixel at the tip of the heading arrow, the centre dot there."""
    _open(browser, platform_page)
    state = _seek(browser, t)
    assert state["t"] == pytest.approx(t) and not state["playing"]
    cx, cy, heading = _expected_pixels(state, platform_run[1], t)
    chassis = state["chassis"]
    assert math.hypot(chassis["cx"] - cx, chassis["cy"] - cy) <= 1.0
    nose = 0.5 + 0.1  # m: the hull's front edge, wheel centre L plus the wheel radius
    tolerance = 1.0 / (nose * state["scale"])
    assert abs(math.remainder(chassis["heading"] - heading, 2 * math.pi)) <= tolerance
    # What the page says it drew is on the canvas: the red centre dot (canvas pixel + its 1 px border).
    image = _canvas(browser, "top")
    patch = image[round(cy) : round(cy) + 3, round(cx) : round(cx) + 3]
    assert np.any((patch[..., 0] > 200) & (patch[..., 1] < 40) & (patch[..., 2] < 40))


def test_slider_moves_the_picture(browser, platform_page: Path, platform_run) -> None:
    from selenium.webdriver.common.keys import Keys

    _open(browser, platform_page)
    start = _seek(browser, 0.0)
    before = _canvas(browser, "top")
    browser.find_element("id", "slider").send_keys(Keys.END)
    end = _state(browser)
    assert end["frame"] == start["frames"] - 1 and not end["playing"]
    cx, cy, _ = _expected_pixels(start, platform_run[1], end["t"])
    assert math.hypot(end["chassis"]["cx"] - cx, end["chassis"]["cy"] - cy) <= 1.0
    moved = math.hypot(end["chassis"]["cx"] - start["chassis"]["cx"], end["chassis"]["cy"] - start["chassis"]["cy"])
    assert moved > 100
    after = _canvas(browser, "top")
    assert np.mean(np.any(before != after, axis=2)) > 0.005


def test_follow_zooms_onto_the_platform(browser, platform_page: Path, platform_run) -> None:
    """The follow box: the platform stays in the middle of the plot, drawn at the simulated pose, larger."""
    _open(browser, platform_page)
    fitted = _seek(browser, 5.0)
    browser.find_element("id", "follow").click()
    for t in (5.0, 7.5):
        state = _seek(browser, t)
        assert state["scale"] > 2 * fitted["scale"]
        cx, cy, _ = _expected_pixels(state, platform_run[1], t)
        assert math.hypot(state["chassis"]["cx"] - cx, state["chassis"]["cy"] - cy) <= 1.0
        assert state["chassis"]["cx"] == pytest.approx((58 + 760 - 14) / 2) and state["chassis"]["cy"] == \
            pytest.approx((14 + 540 - 42) / 2)
    browser.find_element("id", "follow").click()
    assert _seek(browser, 5.0)["chassis"] == fitted["chassis"]


def test_screenshots_differ_between_two_times(browser, platform_page: Path) -> None:
    _open(browser, platform_page)
    _seek(browser, 0.0)
    early = _canvas(browser, "top")
    _seek(browser, 5.0)
    late = _canvas(browser, "top")
    _seek(browser, 0.0)
    assert np.array_equal(early, _canvas(browser, "top")), "the same time draws the same picture"
    assert np.mean(np.any(early != late, axis=2)) > 0.005


def test_platform_rollers_in_contact_are_the_models(browser, platform_page: Path, platform_run) -> None:
    result = platform_run[1]
    wheels = [f"platform.wheel[{i}]" for i in range(1, 5)]
    times = _steady_times(result, wheels, 6, np.linspace(0.5, 9.5, 12).round(2))
    assert len(times) >= 6
    _open(browser, platform_page)
    for t in times:
        assert _seek(browser, t)["contacts"] == [_share_in_contact(result, w, 6, t) for w in wheels], t


# --- in the browser: the wheel rig (Figure 8a) ----------------------------------------------------------


def test_wheel_view_marks_the_roller_the_model_reports(browser, rig_page: Path, rig_run) -> None:
    """The drawn roller in contact is the model's (share = 1), and its drawn spoke points down (within pi/n)."""
    result, n = rig_run[1], 8
    times = _steady_times(result, ["wheel"], n, np.linspace(0.6, 1.9, 14).round(2))
    assert len(times) >= 8
    log = _open(browser, rig_page)
    assert [entry for entry in log if entry["level"] in ("SEVERE", "WARNING")] == []
    seen = set()
    for t in times:
        wheel = _seek(browser, t)["wheel"]
        expected = _share_in_contact(result, "wheel", n, t)
        assert expected and wheel["contact"] == expected, t
        seen.add(expected)
        down = math.remainder(wheel["spokeAngles"][expected - 1] - math.pi / 2, 2 * math.pi)
        assert abs(down) <= math.pi / n + 1e-6, (t, down)
    assert len(seen) >= 4, "the samples should see the contact handed on"
    first = _seek(browser, times[0])
    image_a = _canvas(browser, "side")
    _seek(browser, times[-1])
    assert np.mean(np.any(image_a != _canvas(browser, "side"), axis=2)) > 0.005
    assert first["wheel"]["contactPoint"][1] > first["origin"]["y"], "the contact point is below the hub"


# --- a user's own platform, outside the repository ------------------------------------------------------

USER_PACKAGE = """package UserRobots "A user's own platform (written by the test)"
  model TriOmni "Three omni-wheels at 0, 120 and 240 deg, 0.25 m from the centre, each rolling about the centre"
    extends OmniWheels.Platforms.Interfaces.PartialPlatform(
      final nWheels=3,
      wheelPositions={{0.25*cos(2*pi*(i - 1)/3), 0.25*sin(2*pi*(i - 1)/3)} for i in 1:3},
      wheelYaws={2*pi*(i - 1)/3 + pi/2 for i in 1:3},
      rollerAngles=zeros(3),
      R=0.04, J=5e-4, mWheel=0.4,
      mBody=8, rBody={0, 0, 0.04}, IBody={{0.2, 0, 0}, {0, 0.2, 0}, {0, 0, 0.35}});
  protected
    constant Real pi = 3.14159265358979323846;
  end TriOmni;

  model Drive "TriOmni with constant wheel speed commands"
    TriOmni platform annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
    OmniWheels.Blocks.Sources.Constant speeds[3](k={4, -2, -2}) "Wheel speed commands"
      annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  equation
    connect(speeds.y, platform.wRef) annotation (Line(points={{-39,0},{-12,0}}, color={0,0,127}));
    annotation (experiment(StartTime=0, StopTime=2, Interval=0.01, Tolerance=1e-6));
  end Drive;
end UserRobots;
"""


@pytest.mark.slow
def test_a_users_own_platform_animates(browser, tmp_path: Path) -> None:
    """A three-wheel layout of the user's: drawn from its own tables, its reference the closed form.

    With wheel 1 at (0.25, 0) rolling along +y and wheels 2, 3 at 120 and 240 deg,
    the layout's kinematics give for w = (4, -2, -2) rad/s: Omega = R*(w1+w2+w3)/0.75 = 0,
    vx = R*(w3 - w2)/sqrt(3) = 0, vy = R*w1 = 0.16 m/s: a straight line along y.
    """
    library = write_package(tmp_path, "UserRobots", USER_PACKAGE).parent  # a package folder outside the library
    model = "UserRobots.Drive"
    made = animate.animate(model, tmp_path / "out", library_file=library, fps=50)
    assert made.kind == "platform" and made.path.exists()
    html = made.path.read_text(encoding="utf-8")
    scene = json.loads(re.search(r'id="scene">(.*?)</script>', html, re.S).group(1))
    angles = 2 * np.pi * np.arange(3) / 3
    np.testing.assert_allclose(scene["geometry"]["positions"], 0.25 * np.column_stack([np.cos(angles),
                                                                                      np.sin(angles)]), atol=1e-12)
    np.testing.assert_allclose(scene["geometry"]["yaws"], angles + np.pi / 2, atol=1e-12)
    result = routes.simulate(model, "cs", routes.Options(library_file=library))
    log = _open(browser, made.path)
    assert [entry for entry in log if entry["level"] == "SEVERE"] == []
    state = _seek(browser, 2.0)
    cx, cy, heading = _expected_pixels(state, result, 2.0)
    assert math.hypot(state["chassis"]["cx"] - cx, state["chassis"]["cy"] - cy) <= 1.0
    assert abs(math.remainder(state["chassis"]["heading"] - heading, 2 * math.pi)) <= 0.02
    # The reference the page draws is the closed form; the platform follows it after its start from rest.
    reference = {key: np.frombuffer(base64.b64decode(scene["series"][key]), dtype="<f4") for key in ("refx", "refy")}
    np.testing.assert_allclose(reference["refy"], 0.16 * (np.arange(len(reference["refy"])) / 50), atol=1e-5)
    np.testing.assert_allclose(reference["refx"], 0.0, atol=1e-5)
    assert float(result.at("platform.y", 2.0)) == pytest.approx(0.32, abs=0.01)


# --- the demo report's animated image ---------------------------------------------------------------------


@pytest.mark.parametrize("which", ["platform", "rig"])
def test_gif_plays_the_run(which: str, platform_run, rig_run, tmp_path: Path) -> None:
    """An animated GIF of a few frames, each a different picture, and the report's lines that show it."""
    from PIL import Image

    from harness.outputs.animation_gif import write_gif
    from harness.outputs.report import ModelReport, animation_lines

    model, run = (PLATFORM_MODEL, platform_run) if which == "platform" else (RIG_MODEL, rig_run)
    scene = animate.scene_of(*run, model=model, fps=20)
    gif = write_gif(scene, tmp_path / "animations" / f"{model}.gif", frames=4)
    with Image.open(gif) as image:
        assert image.n_frames == 4 and image.info.get("loop") == 0
        frames = []
        for k in range(4):
            image.seek(k)
            frames.append(np.asarray(image.convert("RGB")))
    assert all(not np.array_equal(a, b) for a, b in zip(frames, frames[1:], strict=False))
    rep = ModelReport(model, animation=(tmp_path / "animations" / f"{model}.html", gif))
    lines = animation_lines(rep)
    assert f"(animations/{model}.gif)" in lines[0] and f"(animations/{model}.html)" in lines[-1]
