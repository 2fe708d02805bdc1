"""Plots of the engine cycle vs crank angle, in the style of the MSU thesis Figs. 3.5-4.18.

One panel per speed. Built on ``matplotlib.figure.Figure`` (no pyplot, nothing global).
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wearlife.engine.kinematics import CrankGeometry, cylinder_volume


def _panels(ds: xr.Dataset) -> tuple[Figure, list]:
    n = ds.sizes["speed"]
    cols = 2 if n > 1 else 1
    rows = (n + cols - 1) // cols
    fig = Figure(figsize=(5.5 * cols, 3.4 * rows), layout="constrained")
    axes = [fig.add_subplot(rows, cols, i + 1) for i in range(n)]
    return fig, axes


def _degrees(ds: xr.Dataset) -> np.ndarray:
    return np.degrees(ds["crank_angle"].values)


def _finish(ax, speed: float, ylabel: str) -> None:
    ax.set_title(f"{speed:g} rpm")
    ax.set_xlabel("crank angle [deg]")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0, 720)
    ax.set_xticks(range(0, 721, 180))
    ax.grid(alpha=0.3)


def ring_pack_pressures(ds: xr.Dataset) -> Figure:
    """Cylinder, inter-ring and behind-ring pressures (MSU thesis Figs. 3.5-3.8)."""
    fig, axes = _panels(ds)
    deg = _degrees(ds)
    for ax, speed in zip(axes, ds["speed"].values, strict=True):
        sel = ds.sel(speed=speed)
        ax.plot(deg, sel["cylinder_pressure"] / 1e3, lw=1.0, label="P1 cylinder")
        ax.plot(deg, sel["behind_ring_pressure"] / 1e3, ":", lw=1.2, label="P12 behind ring")
        ax.plot(deg, sel["inter_ring_pressure"] / 1e3, lw=1.0, label="P2")
        ax.plot(deg, sel["third_land_pressure"] / 1e3, lw=1.0, label="P3")
        _finish(ax, speed, "gas pressure [kPa]")
    axes[0].legend(loc="upper left", fontsize=8)
    return fig


def _curve_per_speed(
    ds: xr.Dataset, name: str, ylabel: str, log: bool = False
) -> tuple[Figure, list]:
    """One panel per speed of variable ``name`` vs crank angle (log y axis if ``log``)."""
    fig, axes = _panels(ds)
    deg = _degrees(ds)
    for ax, speed in zip(axes, ds["speed"].values, strict=True):
        (ax.semilogy if log else ax.plot)(deg, ds[name].sel(speed=speed), lw=1.0)
        _finish(ax, speed, ylabel)
    return fig, axes


def ring_groove_position(ds: xr.Dataset, side_clearance: float) -> Figure:
    """Fire-ring position in its groove (MSU thesis Figs. 3.9-3.12)."""
    fig, axes = _curve_per_speed(ds, "ring_groove_position", "ring position in groove [m]")
    for ax in axes:
        ax.axhline(side_clearance, color="0.5", lw=0.6, ls="--")
        ax.set_ylim(-0.05 * side_clearance, 1.1 * side_clearance)
    return fig


def film_thickness(ds: xr.Dataset) -> Figure:
    """Minimum oil-film thickness of the fire ring (MSU thesis Figs. 4.11-4.14)."""
    return _curve_per_speed(ds, "film_thickness", "minimum oil film [m]", log=True)[0]


def friction_force(ds: xr.Dataset) -> Figure:
    """Friction force on the fire ring (MSU thesis Figs. 4.15-4.18)."""
    return _curve_per_speed(ds, "friction_force", "friction force, down + [N]")[0]


def pv_diagram(ds: xr.Dataset, crank: CrankGeometry) -> Figure:
    """Cylinder pressure vs volume of one cylinder (MSU thesis Figs. 4.7-4.10)."""
    fig, axes = _panels(ds)
    volume = cylinder_volume(ds["crank_angle"].values, crank)
    for ax, speed in zip(axes, ds["speed"].values, strict=True):
        ax.plot(volume, ds["cylinder_pressure"].sel(speed=speed) / 1e3, lw=1.0)
        ax.set_title(f"{speed:g} rpm")
        ax.set_xlabel("cylinder volume [m^3]")
        ax.set_ylabel("cylinder pressure [kPa]")
        ax.grid(alpha=0.3)
    return fig


def wear_feedback_hours(ds: xr.Dataset, limit: float) -> Figure:
    """Worn width with and without profile feedback, crown height and blow-by vs hours."""
    fig = Figure(figsize=(12.0, 3.6), layout="constrained")
    ax_w, ax_c, ax_b = fig.subplots(1, 3)
    hours = ds["engine_hours"].values
    for k, speed in enumerate(ds["speed"].values):
        sel = ds.sel(speed=speed)
        color = f"C{k}"
        ax_w.plot(hours, sel["worn_width_feedback"] * 1e6, color=color, label=f"{speed:g} rpm")
        ax_w.plot(hours, sel["worn_width"] * 1e6, color=color, ls="--", lw=0.8)
        ax_c.plot(hours, sel["crown_height"] * 1e6, color=color)
        ax_b.plot(hours, sel["blowby"] * 1e3, color=color)
    if limit * 1e6 < ax_w.get_ylim()[1]:
        ax_w.axhline(limit * 1e6, color="0.4", lw=0.6, ls=":")
    ax_w.set_ylabel("worn width [um] (dashed: no feedback)")
    ax_c.set_ylabel("remaining crown height [um]")
    ax_b.set_ylabel("blow-by, one cylinder [g/s]")
    for ax in (ax_w, ax_c, ax_b):
        ax.set_xlabel("engine hours [h]")
        ax.grid(alpha=0.3)
    ax_w.legend(fontsize=8)
    return fig


def worn_ring_cycle(ds: xr.Dataset, hours: float) -> Figure:
    """Film and friction of the new ring (0 h) and the worn ring (after ``hours``) per speed."""
    n = ds.sizes["speed"]
    fig = Figure(figsize=(11.0, 2.6 * n), layout="constrained")
    axes = fig.subplots(n, 2, squeeze=False)
    deg = _degrees(ds)
    for (ax_h, ax_f), speed in zip(axes, ds["speed"].values, strict=True):
        sel = ds.sel(speed=speed)
        ax_h.semilogy(deg, sel["film_thickness_new"], lw=0.9, label="0 h")
        ax_h.semilogy(deg, sel["film_thickness_worn"], lw=0.9, label=f"{hours:g} h")
        ax_f.plot(deg, sel["friction_force_new"], lw=0.9, label="0 h")
        ax_f.plot(deg, sel["friction_force_worn"], lw=0.9, label=f"{hours:g} h")
        _finish(ax_h, speed, "minimum oil film [m]")
        _finish(ax_f, speed, "friction force, down + [N]")
    axes[0, 0].legend(fontsize=8)
    return fig
