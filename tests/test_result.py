"""Tests of the Result type, its CSV layout and the tube comparison."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from harness.result import Result, compare


def _sine(n: int = 201, amplitude: float = 1.0, shift: float = 0.0) -> Result:
    t = np.linspace(0.0, 2.0, n)
    return Result(
        t,
        {"body.x": amplitude * np.sin(np.pi * t) + shift, "body.v": np.pi * np.cos(np.pi * t), "w[1]": 3.0 * t},
        model="Test",
        route="test",
    )


def test_csv_round_trip(tmp_path: Path) -> None:
    r = _sine()
    r.signals["tiny"] = np.full_like(r.time, 1.2345678901234567e-300)
    path = r.to_csv(tmp_path / "sub" / "r.csv")
    lines = path.read_text(encoding="utf-8").splitlines()
    assert lines[0] == '"time","body.x","body.v","w[1]","tiny"'
    assert len(lines) == 1 + len(r.time)
    back = Result.from_csv(path)
    assert back.names == r.names
    # %.16g keeps 16 significant digits: exact to one unit in the last place.
    np.testing.assert_allclose(back.time, r.time, rtol=1e-15, atol=0)
    for name in r.names:
        np.testing.assert_allclose(back[name], r[name], rtol=1e-15, atol=0)


def test_from_csv_accepts_openmodelica_trailing_commas(tmp_path: Path) -> None:
    path = tmp_path / "om.csv"
    path.write_text('"time","x","der(x)",\n0,1,2,\n0.5,1.5,2,\n', encoding="utf-8")
    r = Result.from_csv(path)
    assert r.names == ["x", "der(x)"]
    assert r.at("x", 0.25) == pytest.approx(1.25)


def test_from_csv_rejects_missing_time(tmp_path: Path) -> None:
    path = tmp_path / "bad.csv"
    path.write_text('"x","y"\n1,2\n', encoding="utf-8")
    with pytest.raises(ValueError, match="time"):
        Result.from_csv(path)


def test_access_and_interpolation() -> None:
    r = _sine()
    assert "body.x" in r and "time" in r and "nope" not in r
    assert r.at("w[1]", 0.123) == pytest.approx(0.369)
    np.testing.assert_allclose(r.at("w[1]", np.array([0.5, 1.5])), [1.5, 4.5])
    assert r.final("w[1]") == pytest.approx(6.0)
    assert r["time"] is r.time
    sub = r.select(["body.v"])
    assert sub.names == ["body.v"] and sub.model == "Test"


def test_missing_signal_names_close_matches() -> None:
    with pytest.raises(KeyError, match="body.x"):
        _sine()["body.xx"]


def test_shape_mismatch_rejected() -> None:
    with pytest.raises(ValueError, match="shape"):
        Result(np.arange(3.0), {"x": np.arange(4.0)})


def test_compare_identical_and_resampled_pass() -> None:
    ref = _sine()
    assert compare(_sine(), ref, ["body.x", "body.v"]) == []
    assert compare(_sine(n=2001), ref) == []  # a finer grid, interpolated onto the reference


def test_compare_detects_missing_signal() -> None:
    ref = _sine()
    res = _sine().select(["body.v"])
    failures = compare(res, ref, ["body.x", "body.v"])
    assert len(failures) == 1 and "body.x" in failures[0] and "missing" in failures[0]
    assert any("missing in the reference" in f for f in compare(ref, ref, ["nope"]))


def test_compare_detects_signal_outside_tube() -> None:
    ref = _sine()
    inside = _sine(shift=0.5 * 2e-3 * 2.0)  # half the value tolerance (range is 2)
    outside = _sine(shift=2.0 * 2e-3 * 2.0)
    assert compare(inside, ref, ["body.x"]) == []
    failures = compare(outside, ref, ["body.x"])
    assert len(failures) == 1 and "outside the tube" in failures[0]


def test_compare_time_tube_allows_small_time_shift() -> None:
    t = np.linspace(0.0, 1.0, 1001)
    ref = Result(t, {"s": np.where(t < 0.5, 0.0, 1.0)})
    early = Result(t, {"s": np.where(t < 0.5 - 1e-3, 0.0, 1.0)})  # within tol*(t1-t0) = 2e-3
    late = Result(t, {"s": np.where(t < 0.5 + 1e-2, 0.0, 1.0)})
    assert compare(early, ref) == []
    assert compare(late, ref) != []


def test_compare_flat_signal_uses_minimum_range() -> None:
    t = np.linspace(0.0, 1.0, 11)
    ref = Result(t, {"c": np.full_like(t, 5.0)})
    assert compare(Result(t, {"c": np.full_like(t, 5.0 + 1e-6)}), ref) == []
    assert compare(Result(t, {"c": np.full_like(t, 5.0 + 1e-5)}), ref) != []


def test_compare_detects_short_result() -> None:
    ref = _sine()
    short = Result(ref.time[:50], {n: v[:50] for n, v in ref.signals.items()})
    assert compare(short, ref) != []
