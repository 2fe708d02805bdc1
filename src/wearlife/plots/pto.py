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
    """Relative sliding velocity and ring position vs time, latched spans shaded (Figs 7–8)."""
    fig = Figure(figsize=(9, 5.5), layout="constrained")
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    t = ds["time"].values
    ax1.plot(t, ds["velocity"].values, lw=0.6)
    ax1.set(ylabel="relative velocity [m/s]", title="ring velocity and position")
    ax2.plot(t, ds["position"].values, lw=0.6, color="tab:orange")
    ax2.set(xlabel="time [s]", ylabel="position X [m]")
    if "latched" in ds:
        latched = ds["latched"].values.astype(bool)
        for ax in (ax1, ax2):
            ax.fill_between(
                t,
                0,
                1,
                where=latched,
                transform=ax.get_xaxis_transform(),
                color="0.85",
                step="mid",
                label="latched",
            )
        ax2.legend(loc="upper right")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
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
    ax.legend(loc="upper right")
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
