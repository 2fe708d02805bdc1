"""Plots of a motion record and its wear: turning points, sliding-distance fit, amplitudes, depth.

Built on ``matplotlib.figure.Figure`` (no pyplot, so no global back-end is touched). Each
function returns a Figure for :mod:`wearlife.results`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wearlife.plots import single_axes

if TYPE_CHECKING:  # pragma: no cover
    from wearlife.wear.motion import SlidingFit


def position_with_turning_points(ds: xr.Dataset) -> Figure:
    """Ring position vs time with the turning points marked (Yang, Hals & Moan Fig. 8)."""
    fig, ax = single_axes()
    t = ds["time"].values
    x = ds["position"].values
    marks = ds["turning_point"].values.astype(bool)
    ax.plot(t, x, lw=0.8, label="position")
    ax.plot(t[marks], x[marks], "o", ms=2.5, color="tab:red", label="turning points")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position X [m]")
    ax.set_title(f"Ring motion: {int(marks.sum())} turning points")
    ax.legend(loc="upper right")
    ax.grid(alpha=0.3)
    return fig


def sliding_distance_fit(fit: SlidingFit) -> Figure:
    """Sliding distance at fixed intervals with its linear fit (Yang, Hals & Moan Fig. 10)."""
    fig, ax = single_axes()
    ax.plot(fit.times, fit.distances, "o", label="sliding distance")
    line = fit.intercept + fit.slope * fit.times
    lo, hi = fit.slope_ci
    ax.plot(
        fit.times,
        line,
        "-",
        label=f"fit: {fit.slope:.4f} m/s ({fit.confidence:.0%} CI {lo:.4f}-{hi:.4f})",
    )
    ax.set_xlabel("time [s]")
    ax.set_ylabel("sliding distance x [m]")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def amplitude_histogram(amplitudes: np.ndarray) -> Figure:
    """Histogram (density) of the motion amplitudes s, with E[s] marked."""
    fig, ax = single_axes(6.0, 4.0)
    ax.hist(amplitudes, bins="auto", density=True, alpha=0.8)
    mean = float(np.mean(amplitudes))
    ax.axvline(mean, color="tab:red", label=f"E[s] = {mean:.3f} m")
    ax.set_xlabel("motion amplitude s [m]")
    ax.set_ylabel("probability density f_s(s) [1/m]")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def wear_depth(ds: xr.Dataset) -> Figure:
    """Archard wear depth accumulated over the record."""
    fig, ax = single_axes()
    ax.plot(ds["time"].values, ds["wear_depth"].values * 1e9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("wear depth h [nm]")
    ax.grid(alpha=0.3)
    return fig
