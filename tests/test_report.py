"""The demo report: one verification model and one example through :func:`harness.outputs.report.run_demo`.

The example is a wheel rig whose DAE has index above one: Rumoca's own
simulator refuses it, which the report must show as a note, not a failure,
while a failure of the FMU route still fails the demo.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from harness.errors import SimulationError
from harness.modelica import examples
from harness.outputs import report
from harness.outputs.model_report import short_name

VERIFICATION = "OmniWheels.Verification.InertiaConstantTorque"
EXAMPLE = "OmniWheels.Wheels.Examples.SingleRollerWheelOnRig"


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The output directory of a demo run on VERIFICATION and EXAMPLE."""
    out = tmp_path_factory.mktemp("demo")
    report.run_demo(out, models=[VERIFICATION, EXAMPLE])
    return out


def _table_row(text: str, model: str) -> str:
    """The table row of *model* in report.md."""
    rows = [line for line in text.splitlines() if line.startswith(f"| {short_name(model)} |")]
    assert len(rows) == 1, f"expected one table row for {model}, found {rows}"
    return rows[0]


def test_demo_writes_plots_results_and_report(demo: Path) -> None:
    text = (demo / "report.md").read_text(encoding="utf-8")
    assert "## Verification models" in text and "## Examples" in text
    for model in (VERIFICATION, EXAMPLE):
        png = demo / f"{model}.png"
        assert png.stat().st_size > 10_000
        assert f"]({png.name})" in text
        diagram = demo / f"{model}.diagram.svg"
        assert ET.parse(diagram).getroot().get("data-model") == model
        assert f"]({diagram.name}) | ![" in text  # beside the plot
        assert (demo / "results" / f"{model}.cs.csv").exists()
        assert _table_row(text, model).endswith("| ok |")
    assert (demo / "results" / f"{VERIFICATION}.native.csv").exists()
    # The example row: states, event indicators, build, fmu time with its real-time factor.
    cells = [c.strip() for c in _table_row(text, EXAMPLE).strip("|").split("|")]
    assert len(cells) == 8
    assert int(cells[1]) > 0
    assert "real time" in cells[4]
    csv_header = (demo / "results" / f"{EXAMPLE}.cs.csv").read_text(encoding="utf-8").splitlines()[0]
    for signal in examples.signals_of(EXAMPLE, ()):
        assert f'"{signal}"' in csv_header


def test_rig_animation_beside_its_page(demo: Path) -> None:
    """The rig's section plays a GIF (a Markdown viewer shows it) and links the HTML page; the verification has none."""
    text = (demo / "report.md").read_text(encoding="utf-8")
    gif, page = (demo / "animations" / f"{EXAMPLE}.{ext}" for ext in ("gif", "html"))
    assert gif.read_bytes()[:6] == b"GIF89a" and '<script type="application/json" id="scene">' in page.read_text()
    assert f"](animations/{gif.name})" in text and f"](animations/{page.name})" in text
    assert not (demo / "animations" / f"{VERIFICATION}.gif").exists()


def test_native_refusal_is_a_note_not_a_failure(demo: Path) -> None:
    text = (demo / "report.md").read_text(encoding="utf-8")
    row = _table_row(text, EXAMPLE)
    assert "not run — " in row
    assert "- native: not run — " in text
    assert not (demo / "results" / f"{EXAMPLE}.native.csv").exists()
    assert "Failures:" not in text


def test_fmu_route_failure_fails_the_demo(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from harness import routes

    def refuse(model: str, route: str = "cs", *_: object, **__: object) -> None:
        raise SimulationError(model, route, "refused by the test")

    monkeypatch.setattr(routes, "simulate", refuse)  # the demo's FMU column runs routes.simulate(model, FMU_ROUTE)
    with pytest.raises(report.DemoFailed) as info:
        report.run_demo(tmp_path, models=[EXAMPLE])
    assert info.value.failed == [EXAMPLE]
    row = _table_row((tmp_path / "report.md").read_text(encoding="utf-8"), EXAMPLE)
    assert row.endswith("| **FAIL** |")
