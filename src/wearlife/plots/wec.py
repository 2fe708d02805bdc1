"""Plots of the WEC chain: sea, buoy motion, spectra, hydrodynamic coefficients, radiation fit.

``matplotlib.figure.Figure`` only (no pyplot); every function returns a Figure.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from wearlife.plots import single_axes


def wave_elevation(ds: xr.Dataset) -> Figure:
    """Wave elevation at the buoy axis vs time."""
    fig, ax = single_axes(9, 3.5)
    ax.plot(ds["time"].values, ds["wave_elevation"].values, lw=0.6)
    ax.set(xlabel="time [s]", ylabel="wave elevation eta [m]", title="incident wave at x = 0")
    ax.grid(alpha=0.3)
    return fig


def heave_motion(ds: xr.Dataset) -> Figure:
    """Heave position and velocity vs time."""
    fig = Figure(figsize=(9, 5.5), layout="constrained")
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    ax1.plot(ds["time"].values, ds["position"].values, lw=0.6)
    ax1.set(ylabel="heave X [m]", title="buoy heave")
    ax2.plot(ds["time"].values, ds["velocity"].values, lw=0.6, color="tab:orange")
    ax2.set(xlabel="time [s]", ylabel="heave velocity [m/s]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    return fig


def spectra(ds: xr.Dataset, peaks: dict[str, float]) -> Figure:
    """Welch spectra of wave elevation and heave, with the input spectrum and the peaks."""
    fig, ax = single_axes(8, 4.5)
    w = ds["omega"].values
    ax.plot(w, ds["wave_spectrum"].values, label=f"wave (peak {peaks['wave']:.3f} rad/s)")
    ax.plot(w, ds["heave_spectrum"].values, label=f"heave (peak {peaks['heave']:.3f} rad/s)")
    if "input_spectrum" in ds:
        ax.plot(w, ds["input_spectrum"].values, "k--", lw=0.8, label="input spectrum")
    ax.set(xlabel="omega [rad/s]", ylabel="spectral density [m^2 s/rad]", xlim=(0, 2.5))
    ax.set_title("spectra over the statistics window (Welch)")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def coefficients(ds: xr.Dataset) -> Figure:
    """Added mass, radiation damping and excitation force magnitude and phase vs omega."""
    fig = Figure(figsize=(9, 6.5), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True).ravel()
    w = ds["omega"].values
    axes[0].plot(w, ds["added_mass"].values)
    axes[0].axhline(float(ds["added_mass_inf"]), ls="--", color="k", lw=0.8, label="A(inf)")
    axes[0].set(ylabel="added mass A [kg]")
    axes[0].legend()
    axes[1].plot(w, ds["radiation_damping"].values)
    axes[1].set(ylabel="radiation damping B [kg/s]")
    axes[2].plot(w, ds["excitation_magnitude"].values)
    axes[2].set(xlabel="omega [rad/s]", ylabel="|F| [N/m]")
    axes[3].plot(w, ds["excitation_phase"].values)
    axes[3].set(xlabel="omega [rad/s]", ylabel="phase of F [rad]")
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig


def retardation(ds: xr.Dataset, errors: dict[str, float]) -> Figure:
    """K(t) from eq. 2 against the state-space impulse response."""
    fig, ax = single_axes(8, 4)
    ax.plot(ds["lag"].values, ds["retardation"].values, "k-", label="K(t), eq. 2")
    ax.plot(
        ds["lag"].values,
        ds["retardation_fit"].values,
        "r--",
        label=f"state space (rel. RMS {errors['time']:.2%})",
    )
    ax.set(xlabel="t [s]", ylabel="K(t) [kg/s^2]", title="retardation function")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def state_space_fit(ds: xr.Dataset, errors: dict[str, float]) -> Figure:
    """B(omega) and omega (A - A_inf) against the state-space K-hat(i omega)."""
    fig, ax = single_axes(8, 4.5)
    w = ds["omega"].values
    ax.plot(w, ds["memory_real"].values, "k-", label="B(omega)")
    ax.plot(w, ds["memory_imag"].values, "b-", label="omega (A - A_inf)")
    ax.plot(w, ds["memory_fit_real"].values, "r--", label="fit, real")
    ax.plot(w, ds["memory_fit_imag"].values, "m--", label="fit, imaginary")
    ax.set(xlabel="omega [rad/s]", ylabel="K-hat(i omega) [kg/s]")
    ax.set_title(f"radiation state-space fit (rel. RMS {errors['frequency']:.2%})")
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def velocity_spectrum(
    omega: np.ndarray, spectrum: np.ndarray, velocity: np.ndarray, *, title: str
) -> Figure:
    """Wave spectrum S(ω) and the piston-velocity spectrum S_v(ω) = ω²|RAO|² S(ω) of one state."""
    fig, ax = single_axes(8.0, 4.0)
    ax.plot(omega, spectrum, label="wave S(ω) [m² s]")
    ax.plot(omega, velocity, label="piston velocity S_v(ω) [m² s⁻¹]")
    ax.set_xlabel("angular frequency ω [rad/s]")
    ax.set_ylabel("spectral density")
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3)
    return fig


def bodies_motion(ds: xr.Dataset) -> Figure:
    """Motion of every body (``position(body, time)``) and the PTO stroke vs time.

    The axes' units are the variables' own (``units``: m, or rad for a hinge angle).
    """
    fig = Figure(figsize=(9, 5.5), layout="constrained")
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    t = ds["time"].values
    for name in ds["body"].values:
        ax1.plot(t, ds["position"].sel(body=name).values, lw=0.7, label=str(name))
    ax1.set(ylabel=f"position [{ds['position'].attrs.get('units', 'm')}]", title="bodies")
    ax1.legend()
    ax2.plot(t, ds["relative_position"].values, lw=0.7, color="tab:green")
    unit = ds["relative_position"].attrs.get("units", "m")
    ax2.set(xlabel="time [s]", ylabel=f"stroke [{unit}]", title="PTO stroke")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    return fig
