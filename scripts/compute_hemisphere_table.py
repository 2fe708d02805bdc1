"""Regenerate the shipped hemisphere heave coefficients ``src/wearlife/data/hemisphere_heave.nc``.

Floating hemisphere (equator at the still-water line) of radius r = 1 m, deep water, heave,
solved with capytaine (``pip install -e ".[hydro]"``). The table is non-dimensional, so one
table serves any radius by Froude scaling (see :mod:`wearlife.hydro.coefficients`):

    nu = omega sqrt(r/g),  A/(rho r^3),  B/(rho r^3 omega),  |F|/(rho g r^2),  phase(F).

What the script shows (printed, and in ``--plot`` PNGs):

1. Irregular frequencies: without a lid the hemisphere's BEM solution is spoilt near its first
   irregular frequency (nu ~ 1.6, i.e. ~2.25 rad/s for r = 5 m, at the top of the paper's band).
   A rotation-symmetric lid at z = -0.01 r (``wearlife.hydro.bem.truncated_sphere``) removes
   it; the table is computed with the lid, and the script prints, with and without lid, the
   largest deviation of B from a smooth (quadratic) trend over nu = 1.3-1.7.
2. Mesh convergence: three resolutions (24, 36, 48 panels along the quarter meridian, twice as
   many around) on a subset of frequencies; printed as the largest relative difference of each
   coefficient against the finest mesh. The shipped table uses the finest.
3. Infinite-frequency added mass (capytaine solves omega = inf directly), against half the
   displaced mass (Yang, Hals & Moan: 1.35e5 kg for r = 5 m).

Excitation phase convention: capytaine uses exp(-i omega t); the table stores the phase for
exp(+i omega t), i.e. F(t) = |F| a cos(omega t + phase) for an incident wave
eta(0, t) = a cos(omega t) at the body's axis.

Run: ``python scripts/compute_hemisphere_table.py [--plot DIR]`` (about 3 min on 2 cores).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.constants import RHO_SEAWATER, G
from wearlife.hydro import bem

RHO, R = RHO_SEAWATER, 1.0
RESOLUTIONS = (24, 36, 48)
OUT = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data" / "hemisphere_heave.nc"


def solve(n_meridian: int, nu: np.ndarray, *, lid: bool = True) -> dict[str, np.ndarray]:
    """Non-dimensional heave coefficients of the r = 1 m hemisphere at nu = omega sqrt(r/g)."""
    omega = nu * np.sqrt(G / R)
    body = bem.truncated_sphere(R, R, n_meridian, lid=lid)
    c = bem.heave_coefficients(body, omega, waterplane_area=np.pi * R**2, rho=RHO, g=G)
    return {
        "added_mass": c.added_mass / (RHO * R**3),
        "damping": c.damping / (RHO * R**3 * omega),
        "excitation_magnitude": np.abs(c.excitation) / (RHO * G * R**2),
        "excitation_phase": np.angle(c.excitation),
        "added_mass_inf": np.array(c.added_mass_inf / (RHO * R**3)),
    }


def table_grid() -> np.ndarray:
    """nu grid: dense over the paper's band (0.18-1.61 for r = 5 m), coarser up to nu = 4."""
    return np.concatenate([np.arange(0.02, 2.5, 0.02), np.arange(2.5, 4.0 + 1e-9, 0.1)])


def main() -> None:
    import capytaine as cpt

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=Path, help="folder for the check plots (PNG)")
    parser.add_argument("--output", type=Path, default=OUT)
    args = parser.parse_args()
    cpt.set_logging("ERROR")

    # 1. irregular frequency: dense sweep around nu = 1.5, with and without lid
    nu_irr = np.linspace(1.30, 1.70, 41)
    t0 = time.time()
    with_lid = solve(24, nu_irr)
    no_lid = solve(24, nu_irr, lid=False)
    jump = {}
    for name, res in (("lid", with_lid), ("no lid", no_lid)):
        b = res["damping"]
        # largest deviation from a smooth (quadratic) trend over the sweep
        trend = np.polyval(np.polyfit(nu_irr, b, 2), nu_irr)
        jump[name] = float(np.max(np.abs(b - trend) / np.max(np.abs(b))))
        print(
            f"irregular-frequency check ({name}): max |B - smooth fit| / max B = {jump[name]:.4f}"
        )
    print(f"  ({time.time() - t0:.0f} s)")

    # 2. mesh convergence on a subset
    nu_conv = np.array([0.1, 0.3, 0.5, 0.7, 0.9, 1.1, 1.3, 1.5, 1.7, 2.0, 2.5, 3.0, 4.0])
    conv = {n: solve(n, nu_conv) for n in RESOLUTIONS}
    finest = conv[RESOLUTIONS[-1]]
    conv_report = {}
    for n in RESOLUTIONS[:-1]:
        for key in ("added_mass", "damping", "excitation_magnitude"):
            scale = np.max(np.abs(finest[key]))
            diff = float(np.max(np.abs(conv[n][key] - finest[key])) / scale)
            conv_report[f"{key}_{n}_vs_{RESOLUTIONS[-1]}"] = diff
            print(f"mesh {n:2d} vs {RESOLUTIONS[-1]}: {key:22s} max rel. diff {diff:.4f}")
        dinf = float(conv[n]["added_mass_inf"] / finest["added_mass_inf"] - 1.0)
        conv_report[f"added_mass_inf_{n}_vs_{RESOLUTIONS[-1]}"] = dinf
        print(f"mesh {n:2d} vs {RESOLUTIONS[-1]}: added_mass_inf          rel. diff {dinf:+.4f}")

    # 3. the table, finest mesh, with lid
    nu = table_grid()
    t0 = time.time()
    table = solve(RESOLUTIONS[-1], nu)
    print(f"table: {nu.size} frequencies in {time.time() - t0:.0f} s")
    half = 2.0 / 3.0 * np.pi / 2.0
    a_inf = float(table["added_mass_inf"])
    print(
        f"A_inf / (rho r^3) = {a_inf:.4f}  (half displaced: {half:.4f}; ratio {a_inf / half:.4f})"
    )
    print(f"r = 5 m: A_inf = {a_inf * RHO * 125:.4g} kg (Yang, Hals & Moan: 1.35e5 kg)")

    ds = xr.Dataset(
        {
            "added_mass_nd": ("nu", table["added_mass"]),
            "damping_nd": ("nu", table["damping"]),
            "excitation_magnitude_nd": ("nu", table["excitation_magnitude"]),
            "excitation_phase": ("nu", table["excitation_phase"]),
            "added_mass_inf_nd": ((), a_inf),
        },
        coords={"nu": nu},
        attrs={
            "title": "floating hemisphere, heave, deep water; capytaine BEM with lid",
            "capytaine_version": cpt.__version__,
            "panels_meridian": RESOLUTIONS[-1],
            "panels_around": 2 * RESOLUTIONS[-1],
            "lid_z_over_r": bem.LID_DEPTH,
            "phase_convention": "exp(+i omega t); F(t) = |F| a cos(omega t + phase)",
            "irregular_check_lid": jump["lid"],
            "irregular_check_no_lid": jump["no lid"],
            **{f"convergence_{k}": v for k, v in conv_report.items()},
        },
    )
    ds["nu"].attrs.update(long_name="omega sqrt(r/g)", units="1")
    ds["added_mass_nd"].attrs.update(long_name="A / (rho r^3)", units="1")
    ds["damping_nd"].attrs.update(long_name="B / (rho r^3 omega)", units="1")
    ds["excitation_magnitude_nd"].attrs.update(long_name="|F| / (rho g r^2)", units="1")
    ds["excitation_phase"].attrs.update(long_name="phase of F, exp(+i omega t)", units="rad")
    ds["added_mass_inf_nd"].attrs.update(long_name="A(inf) / (rho r^3)", units="1")
    ds.to_netcdf(args.output, engine="h5netcdf")
    print(f"wrote {args.output}")

    if args.plot:
        from matplotlib.figure import Figure

        args.plot.mkdir(parents=True, exist_ok=True)
        fig = Figure(figsize=(7, 4), layout="constrained")
        ax = fig.add_subplot()
        ax.plot(nu_irr, no_lid["damping"], "r.-", label="no lid")
        ax.plot(nu_irr, with_lid["damping"], "k.-", label="lid at z = -0.01 r")
        ax.set(
            xlabel="omega sqrt(r/g)",
            ylabel="B / (rho r^3 omega)",
            title="first irregular frequency nu ~ 1.6 (2.25 rad/s at r = 5 m)",
        )
        ax.legend()
        fig.savefig(args.plot / "irregular_frequency.png", dpi=120)
        fig = Figure(figsize=(9, 6), layout="constrained")
        axes = fig.subplots(2, 2).ravel()
        for n in RESOLUTIONS:
            for ax, key in zip(
                axes, ("added_mass", "damping", "excitation_magnitude"), strict=False
            ):
                ax.plot(nu_conv, conv[n][key], ".-", label=f"{n} x {2 * n}")
                ax.set(xlabel="omega sqrt(r/g)", ylabel=key)
        axes[0].legend()
        axes[3].plot(nu, table["excitation_phase"], "k-")
        axes[3].set(xlabel="omega sqrt(r/g)", ylabel="excitation phase [rad]")
        fig.savefig(args.plot / "mesh_convergence.png", dpi=120)


if __name__ == "__main__":
    main()
