"""Figures of the running-in wear of the fire ring (MSU thesis, figs. 5.2-5.7 and Table 4).

Each function takes a Diesel wear dataset (``wear.fire_ring.DieselWear.cycle_dataset`` or
``hours_dataset``) or the coefficient table and returns a ``matplotlib.figure.Figure``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.plots import single_axes

if TYPE_CHECKING:
    from wearlife.wear.fire_ring import DieselWear


def wear_rate_over_cycle(ds: xr.Dataset) -> Figure:
    """Worn-width rate over one cycle per speed, new and run-in ring (thesis Figs. 5.2-5.5)."""
    speeds = ds["speed"].values
    cols = 2 if speeds.size > 1 else 1
    rows = int(np.ceil(speeds.size / cols))
    fig = Figure(figsize=(9.0, 3.0 * rows), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False, sharex=True, sharey=True).ravel()
    deg = np.degrees(ds["crank_angle"].values)
    for ax, i in zip(axes, range(speeds.size), strict=False):
        new = ds["worn_width_rate_new"].values[i] * SECONDS_PER_HOUR
        steady = ds["worn_width_rate_steady"].values[i] * SECONDS_PER_HOUR
        ax.plot(deg, new, lw=0.9, label="new ring (0 h)")
        ax.plot(deg, steady, lw=0.9, label="after running-in")
        ax.set_title(f"{speeds[i]:g} rpm")
        ax.grid(alpha=0.3)
    for ax in axes[speeds.size :]:
        ax.set_visible(False)
    for ax in axes[-cols:]:
        ax.set_xlabel("crank angle [deg]")
    for ax in axes[::cols]:
        ax.set_ylabel("worn-width rate [m/h]")
    axes[0].legend(loc="upper right", fontsize="small")
    axes[0].set_xlim(0.0, 720.0)
    return fig


def worn_width_vs_hours(ds: xr.Dataset, limit: float) -> Figure:
    """Accumulated worn width vs engine hours per speed, with the limit (the thesis fig. 5.6)."""
    fig, ax = single_axes(8.0, 4.0)
    h = ds["engine_hours"].values
    for i, n in enumerate(ds["speed"].values):
        ax.plot(h, ds["worn_width"].values[i] * 1e6, label=f"{n:g} rpm")
    top = float(ds["worn_width"].max()) * 1e6
    if limit * 1e6 <= 1.5 * top:
        ax.axhline(limit * 1e6, color="k", ls="--", lw=0.8, label="limit")
    ax.set_xlabel("engine operating time [h]")
    ax.set_ylabel("worn width W_w [µm]")
    ax.set_title("Accumulated fire-ring wear")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def mean_wear_rate_vs_hours(ds: xr.Dataset) -> Figure:
    """Cycle-mean worn-width rate vs engine hours per speed (the thesis fig. 5.7)."""
    fig, ax = single_axes(8.0, 4.0)
    h = ds["engine_hours"].values
    for i, n in enumerate(ds["speed"].values):
        ax.plot(h, ds["mean_worn_width_rate"].values[i] * SECONDS_PER_HOUR, label=f"{n:g} rpm")
    ax.set_xlabel("engine operating time [h]")
    ax.set_ylabel("mean worn-width rate [m/h]")
    ax.set_title("Running-in: average ring wear rate")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def coefficient_comparison(table: dict) -> Figure:
    """Table 4: alpha, beta, gamma per speed against the thesis' average +- error."""
    fig = Figure(figsize=(10.0, 3.2), layout="constrained")
    axes = fig.subplots(1, 3)
    speeds = table["speeds_rpm"]
    units = {"alpha": "m^2/N", "beta": "1/m", "gamma": "m^2/N"}
    x = np.arange(len(speeds))
    for ax, name in zip(axes, ("alpha", "beta", "gamma"), strict=True):
        values = [table["per_speed"][str(s)][name] for s in speeds]
        avg = table["average"][name]
        ax.bar(x, values, color="tab:blue", alpha=0.8)
        lo, hi = avg["thesis_mean"] - avg["thesis_error"], avg["thesis_mean"] + avg["thesis_error"]
        ax.axhspan(lo, hi, color="tab:orange", alpha=0.25, label="thesis mean +- error")
        ax.axhline(avg["thesis_mean"], color="tab:orange")
        ax.set_xticks(x, [f"{s:g}" for s in speeds])
        ax.set_xlabel("speed [rpm]")
        ax.set_title(f"{name} [{units[name]}]")
        ax.grid(alpha=0.3, axis="y")
    axes[0].legend(fontsize="small")
    return fig


def fire_ring_figures(wear: DieselWear) -> dict[str, Callable[[], Figure]]:
    """Figure factories of a fire ring's wear (stem -> zero-argument function).

    The wear rate over a cycle, the worn width and the mean wear rate against engine hours,
    and the fitted coefficients beside the thesis's Table 4.
    """
    cycle, hours = wear.cycle_dataset(), wear.hours_dataset()
    return {
        "wear_rate_cycle": lambda: wear_rate_over_cycle(cycle),
        "worn_width_hours": lambda: worn_width_vs_hours(hours, wear.limit),
        "wear_rate_hours": lambda: mean_wear_rate_vs_hours(hours),
        "wear_coefficients": lambda: coefficient_comparison(wear.summary["coefficient_table"]),
    }
