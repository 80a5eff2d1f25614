"""Plots of simulation results against each other and against a reference, as PNG files.

:func:`plot_signals` draws one row per signal: on the left the routes'
curves over the reference, on the right the absolute error of each route
against the reference on a log scale (against the first result when there is
no reference; left out when there is neither a reference nor a second
result). Labels carry the signals' units where the caller knows them.
Matplotlib runs with the non-interactive Agg backend, so the functions work
on a machine without a display.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first
import numpy as np  # noqa: E402

from harness.result import Result  # noqa: E402

__all__ = ["Reference", "plot_outside_tube", "plot_signals", "save_figure"]

Reference = Mapping[str, np.ndarray] | Callable[[np.ndarray], Mapping[str, np.ndarray]]
"""Either sampled values with a ``"time"`` entry (a Result qualifies), or a
function of the time points returning the signals there (an oracle)."""

# Errors are drawn on a log axis; an exact zero is drawn at this floor instead of vanishing.
_ERROR_FLOOR = 1e-17
# A signal whose values all stay below this is zero up to round-off: drawn on a fixed axis, not as noise.
_ROUND_OFF = 1e-10

_ROUTE_STYLES = {"native": ("tab:blue", "-"), "cs": ("tab:orange", "--"), "fmu": ("tab:purple", ":"),
                 "openmodelica": ("tab:green", "-.")}


def save_figure(fig, path: Path, dpi: int = 100) -> Path:
    """Lay out, write (creating the folder) and close a figure; returns its path."""
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def _label(result: Result, index: int) -> str:
    """The legend label of a result: its route, else its position."""
    return result.route or f"result {index + 1}"


def _axis_label(signal: str, units: Mapping[str, str] | None) -> str:
    """``signal [unit]``, or the bare signal name when its unit is unknown or empty."""
    unit = (units or {}).get(signal)
    return f"{signal} [{unit}]" if unit else signal


def _mark_round_off(ax) -> None:
    """Draw a signal that is zero up to round-off on a fixed axis (-1, 1) and say so."""
    values = [np.asarray(line.get_ydata(), dtype=float) for line in ax.lines if len(line.get_ydata())]
    if not values:
        return
    peak = max(float(np.max(np.abs(v))) for v in values)
    if peak <= _ROUND_OFF:
        ax.set_ylim(-1.0, 1.0)
        ax.text(0.5, 0.8, f"zero up to round-off (max |value| {peak:.1e})", transform=ax.transAxes,
                ha="center", fontsize="small")


def _reference_at(reference: Reference, signal: str, time: np.ndarray) -> np.ndarray:
    """The reference values of *signal* at *time* (exact for a function, interpolated otherwise)."""
    if callable(reference):
        return np.asarray(reference(time)[signal], dtype=float)
    if "time" not in reference:
        raise ValueError("a sampled reference needs a 'time' entry")
    return np.interp(time, np.asarray(reference["time"], dtype=float), np.asarray(reference[signal], dtype=float))


def _reference_curve(reference: Reference, signal: str, results: Sequence[Result],
                     dense: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Time points and values to draw the reference curve with."""
    if not callable(reference):
        return np.asarray(reference["time"], dtype=float), np.asarray(reference[signal], dtype=float)
    times = [r.time for r in results] + ([np.asarray(dense, dtype=float)] if dense is not None else [])
    t = np.unique(np.concatenate(times))
    return t, _reference_at(reference, signal, t)


def plot_signals(
    results: Sequence[Result],
    signals: Sequence[str],
    reference: Reference | None,
    path: Path | str,
    *,
    title: str | None = None,
    reference_label: str = "reference",
    dense_time: np.ndarray | None = None,
    units: Mapping[str, str] | None = None,
) -> Path:
    """Overlay *signals* of *results* (one per route) and their errors; save a PNG at *path*.

    Each signal gets a row: values of every result with the reference drawn
    beneath in black, and ``|result - reference|`` per result on a log axis.
    A callable *reference* (an oracle ``f(time) -> {signal: values}``) is
    evaluated exactly at each result's own time points, so the error panel
    contains no interpolation error; a sampled one is interpolated linearly.
    *dense_time* adds time points to the drawn reference curve (e.g. inside a
    contact shorter than the output interval). Without a reference, the error
    panel shows each further result against the first one, interpolated onto
    its times; with a single result and no reference there is no error
    column. *units* maps signal names to units for the axis labels. Signals
    missing in a result are left out of that result's curves and noted in
    the legend. Returns the path of the PNG.
    """
    if not results:
        raise ValueError("plot_signals: no results to plot")
    if not signals:
        raise ValueError("plot_signals: no signals to plot")
    path = Path(path)
    rows = len(signals)
    with_errors = reference is not None or len(results) > 1
    cols = 2 if with_errors else 1
    fig, axes = plt.subplots(rows, cols, figsize=(13 if with_errors else 9, 2.6 * rows + 0.9), squeeze=False,
                             sharex=True)
    base = results[0]
    for row, signal in enumerate(signals):
        ax_v = axes[row][0]
        label_of = _axis_label(signal, units)
        if reference is not None:
            t_ref, y_ref = _reference_curve(reference, signal, results, dense_time)
            ax_v.plot(t_ref, y_ref, color="black", lw=2.8, alpha=0.35, label=reference_label)
        for i, result in enumerate(results):
            color, style = _ROUTE_STYLES.get(result.route, (f"C{(i + 3) % 10}", ":"))
            label = _label(result, i)
            if signal not in result:
                ax_v.plot([], [], color=color, ls=style, label=f"{label} (missing)")
                continue
            ax_v.plot(result.time, result[signal], color=color, ls=style, lw=1.2, label=label)
            if not with_errors:
                continue
            ax_e = axes[row][1]
            if reference is not None:
                err = np.abs(result[signal] - _reference_at(reference, signal, result.time))
                against = reference_label
            elif i > 0 and signal in base:
                err = np.abs(result[signal] - np.interp(result.time, base.time, base[signal]))
                against = _label(base, 0)
            else:
                continue
            ax_e.semilogy(result.time, np.maximum(err, _ERROR_FLOOR), color=color, ls=style, lw=1.0,
                          label=f"{label} vs {against} (max {np.max(err):.2e})")
        _mark_round_off(ax_v)
        ax_v.set_ylabel(label_of)
        ax_v.grid(True, alpha=0.3)
        ax_v.legend(loc="best", fontsize="small")
        if not with_errors:
            continue
        ax_e = axes[row][1]
        ax_e.grid(True, which="both", alpha=0.3)
        if ax_e.lines:
            ax_e.legend(loc="best", fontsize="small")
        ax_e.set_ylabel(f"|error| of {label_of}")
        worst = max((float(np.max(line.get_ydata())) for line in ax_e.lines), default=0.0)
        if worst > _ERROR_FLOOR:
            # Show twelve decades below the largest error, not down to the floor of exact zeros.
            ax_e.set_ylim(bottom=max(_ERROR_FLOOR, worst * 1e-12) / 2)
    if with_errors:
        axes[0][0].set_title("value")
        axes[0][1].set_title("absolute error (log scale)")
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or base.model or "results")
    return save_figure(fig, path)


def plot_outside_tube(result: Result, reference: Result, names: Sequence[str], tube: float,
                      out_dir: Path) -> list[Path]:
    """One picture per signal that left its tube: the reference, its value tube (``tube`` of its range), the result."""
    paths = []
    for name in names:
        y_ref = reference[name]
        dv = tube * max(float(np.ptp(y_ref)), 0.001)
        fig, ax = plt.subplots(figsize=(8, 3.5))
        ax.fill_between(reference.time, y_ref - dv, y_ref + dv, color="0.85", label=f"tube (tol {tube:g})")
        ax.plot(reference.time, y_ref, "k-", lw=1, label="reference")
        ax.plot(result.time, result[name], "tab:red", lw=1, label="this run")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(name)
        ax.legend(fontsize=8)
        ax.set_title(f"{result.model}: {name} outside its tube", fontsize=9)
        paths.append(save_figure(fig, out_dir / f"{result.model}.{name}.regress.png"))
    return paths
