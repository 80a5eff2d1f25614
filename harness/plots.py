"""Plots of simulation results against each other and against a reference, as PNG files.

:func:`plot_signals` draws one row per signal: on the left the routes'
curves over the reference, on the right the absolute error of each route
against the reference on a log scale (against the first result when there is
no reference). Matplotlib runs with the non-interactive Agg backend, so the
functions work on a machine without a display.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402 - the backend must be chosen first
import numpy as np  # noqa: E402

from harness.result import Result  # noqa: E402

__all__ = ["Reference", "plot_signals"]

Reference = Mapping[str, np.ndarray] | Callable[[np.ndarray], Mapping[str, np.ndarray]]
"""Either sampled values with a ``"time"`` entry (a Result qualifies), or a
function of the time points returning the signals there (an oracle)."""

# Errors are drawn on a log axis; an exact zero is drawn at this floor instead of vanishing.
_ERROR_FLOOR = 1e-17

_ROUTE_STYLES = {"native": ("tab:blue", "-"), "fmu": ("tab:orange", "--"), "openmodelica": ("tab:green", "-.")}


def _label(result: Result, index: int) -> str:
    """The legend label of a result: its route, else its position."""
    return result.route or f"result {index + 1}"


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
    its times. Signals missing in a result are left out of that result's
    curves and noted in the legend. Returns the path of the PNG.
    """
    if not results:
        raise ValueError("plot_signals: no results to plot")
    if not signals:
        raise ValueError("plot_signals: no signals to plot")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = len(signals)
    fig, axes = plt.subplots(rows, 2, figsize=(13, 2.6 * rows + 0.8), squeeze=False, sharex=True)
    base = results[0]
    for row, signal in enumerate(signals):
        ax_v, ax_e = axes[row]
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
        ax_v.set_ylabel(signal)
        ax_v.grid(True, alpha=0.3)
        ax_e.grid(True, which="both", alpha=0.3)
        ax_v.legend(loc="best", fontsize="small")
        if ax_e.lines:
            ax_e.legend(loc="best", fontsize="small")
        ax_e.set_ylabel(f"|error| of {signal}")
        worst = max((float(np.max(line.get_ydata())) for line in ax_e.lines), default=0.0)
        if worst > _ERROR_FLOOR:
            # Show twelve decades below the largest error, not down to the floor of exact zeros.
            ax_e.set_ylim(bottom=max(_ERROR_FLOOR, worst * 1e-12) / 2)
    axes[0][0].set_title("value")
    axes[0][1].set_title("absolute error (log scale)")
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or base.model or "results")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
