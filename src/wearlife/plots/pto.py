"""Hydraulic PTO plots: seal normal force, pressures, latching (Yang, Hals & Moan Figs 6-8).

``matplotlib.figure.Figure`` only (no pyplot); every function returns a Figure.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wearlife.hydraulics.check_valve import CheckValve, valve_characteristic
from wearlife.plots import single_axes


def normal_force(ds: xr.Dataset) -> Figure:
    """Seal normal force vs time (Yang, Hals & Moan Fig. 6)."""
    fig, ax = single_axes(9, 3.5)
    ax.plot(ds["time"].values, ds["normal_force"].values, lw=0.6)
    ax.set(
        xlabel="time [s]",
        ylabel="normal force N [N]",
        title="interface force between ring and cylinder",
    )
    ax.grid(alpha=0.3)
    return fig


def velocity_and_position(ds: xr.Dataset) -> Figure:
    """Relative sliding velocity and ring position vs time (Figs 7–8).

    With a ``latched`` variable, a thin third row below the two marks the latched spans, so the
    shading covers no data.
    """
    latched = ds["latched"].values.astype(bool) if "latched" in ds else None
    rows = 2 if latched is None else 3
    ratios = [1.0, 1.0] if latched is None else [1.0, 1.0, 0.12]
    fig = Figure(figsize=(9, 5.5 if latched is None else 6.0), layout="constrained")
    axes = fig.subplots(rows, 1, sharex=True, gridspec_kw={"height_ratios": ratios})
    ax1, ax2 = axes[0], axes[1]
    t = ds["time"].values
    ax1.plot(t, ds["velocity"].values, lw=0.6)
    ax1.set(ylabel="relative velocity [m/s]", title="ring velocity and position")
    ax2.plot(t, ds["position"].values, lw=0.6, color="tab:orange")
    ax2.set(ylabel="position X [m]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    if latched is not None:
        band = axes[2]
        band.fill_between(t, 0.0, 1.0, where=latched, color="0.45", step="mid", lw=0)
        band.set_ylim(0.0, 1.0)
        band.set_yticks([])
        band.set_ylabel("latched", rotation=0, ha="right", va="center")
    axes[-1].set_xlabel("time [s]")
    return fig


def pressures(ds: xr.Dataset) -> Figure:
    """Chamber and accumulator pressures vs time."""
    fig, ax = single_axes(9, 4.5)
    t = ds["time"].values
    for name, label, style in (
        ("pressure_a", "chamber A", "-"),
        ("pressure_b", "chamber B", "-"),
        ("pressure_hp", "HP accumulator", "k-"),
        ("pressure_lp", "LP accumulator", "k--"),
    ):
        ax.plot(t, ds[name].values / 1e6, style, lw=0.6, label=label)
    ax.set(xlabel="time [s]", ylabel="pressure [MPa]", title="PTO pressures")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)  # off the data
    ax.grid(alpha=0.3)
    return fig


def valve_characteristic_figure(valve: CheckValve, *, rho: float, nu: float) -> Figure:
    """Yang, Hals & Moan Fig. 4: flow vs pressure drop, eqs. 11 and 12, full range and a zoom."""
    lam = nu * valve.transition_reynolds / (2.0 * valve.discharge_coefficient * valve.diameter)
    dp_transition = 0.5 * rho * lam * lam  # drop at which the laminar term equals the turbulent
    fig = Figure(figsize=(7.0, 6.5), layout="constrained")
    axes = fig.subplots(2, 1)
    for ax, span in zip(axes, (2.0e5, 40.0 * dp_transition), strict=True):
        curves = valve_characteristic(valve, np.linspace(-span, span, 801), rho=rho, nu=nu)
        ax.plot(curves["pressure_drop"], curves["borutzky"] * 1e3, "b-.", label="Borutzky, eq. 12")
        ax.plot(curves["pressure_drop"], curves["orifice"] * 1e3, "g-", label="orifice, eq. 11")
        ax.set_xlabel("pressure drop ΔP [Pa]")
        ax.set_ylabel("flow rate Q [L/s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_title(
        f"valve characteristic: c_d = {valve.discharge_coefficient:g}, "
        f"R_t = {valve.transition_reynolds:g}, D = {valve.diameter:g} m, ν = {nu:.2g} m²/s"
    )
    axes[0].legend()
    axes[1].set_title(f"zoom near zero drop (laminar region, ΔP_t ≈ {dp_transition:.2g} Pa)")
    return fig
