"""The buoy's hydrodynamics for a case: coefficients, radiation fit, mass, summary block.

The shipped hemisphere table (:func:`wearlife.hydro.coefficients.hemisphere`) scaled to the
case's radius, its radiation state-space fit (:mod:`wearlife.hydro.state_space`) and the
body mass (default: the displaced mass, :func:`wearlife.hydro.hydrostatics.displaced_mass`).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from wearlife.errors import InputError
from wearlife.hydro.coefficients import HeaveCoefficients, hemisphere
from wearlife.hydro.dataset import heave_coefficients, with_ogilvie_added_mass_inf
from wearlife.hydro.excitation import excitation_harmonics
from wearlife.hydro.fit_quality import check_fits
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.load import load_hydrodynamics
from wearlife.hydro.state_space import (
    AUTO,
    RadiationStateSpace,
    fit_band_top,
    fit_kernel,
    fit_radiation_state_space,
)
from wearlife.waves.sea import ramp_factor
from wearlife.waves.synthesis import WaveComponents

__all__ = [
    "buoy_hydrodynamics",
    "case_hydrodynamics",
    "check_sea_in_table",
    "excitation_force",
    "file_hydrodynamics",
    "hydro_summary",
]


def file_hydrodynamics(
    path: str,
    body: str | None,
    mass: float | None,
    radiation_order: int | str,
    sea: WaveComponents | None,
    omega_max: float,
    *,
    fit_omega_max: float | None = None,
    added_mass_inf: str = "file",
    accept_poor_fit: bool = False,
) -> tuple[HeaveCoefficients, RadiationStateSpace, float]:
    """Heave coefficients, radiation fit and mass of a body of a BEM file.

    ``mass`` defaults to the file's mass of the body (capytaine), or its displaced mass
    rho V (WAMIT), :func:`wearlife.hydro.load.load_hydrodynamics`. The radiation fit is
    :func:`file_fit` (band and order from the fit errors), checked by
    :func:`wearlife.hydro.fit_quality.check_fits` (``accept_poor_fit`` overrides a refusal);
    ``added_mass_inf = "ogilvie"`` replaces the file's A(inf) by Ogilvie's estimate
    (:func:`wearlife.hydro.dataset.with_ogilvie_added_mass_inf`).
    """
    p = Path(path)
    if not p.is_file():
        raise InputError("buoy.hydrodynamics", path, "file not found")
    coeffs, rad, file_mass = _fitted_file(
        str(p), p.stat().st_mtime_ns, body, radiation_order, fit_omega_max, added_mass_inf
    )
    check_fits([(p.name, rad)], accept=accept_poor_fit)
    if sea is not None:
        check_sea_in_table(coeffs, sea, omega_max, p.name)
    return coeffs, rad, mass if mass is not None else file_mass


def file_fit(
    coeffs: HeaveCoefficients, order: int | str = AUTO, omega_max: float | None = None
) -> RadiationStateSpace:
    """Radiation fit of a BEM file's heave kernel: the band where the body radiates.

    The table up to where B(omega) falls below 1 % of its peak
    (:func:`wearlife.hydro.state_space.fit_band_top`), capped by ``omega_max`` [rad/s]; above
    it the radiation is negligible and BEM data least reliable. The order is ``order``, or
    with ``"auto"`` the lowest meeting both error targets
    (:func:`wearlife.hydro.state_space.fit_kernel`).
    """
    top = min(fit_band_top(coeffs.omega, coeffs.damping), omega_max or np.inf)
    return fit_kernel(
        coeffs.omega,
        coeffs.added_mass,
        coeffs.damping,
        coeffs.added_mass_inf,
        order,
        omega_max=top,
    )


@lru_cache(maxsize=8)
def _fitted_file(
    path: str,
    mtime: int,
    body: str | None,
    radiation_order: int | str,
    fit_omega_max: float | None,
    added_mass_inf: str,
) -> tuple[HeaveCoefficients, RadiationStateSpace, float]:
    """The file's heave coefficients, radiation fit and body mass, once per process."""
    ds = load_hydrodynamics(path, body=body)
    if added_mass_inf == "ogilvie":
        ds = with_ogilvie_added_mass_inf(ds)
    bodies = list(ds["body"].values) if "body" in ds.coords else []
    if body is None and len(bodies) > 1:
        raise InputError("buoy.body", None, "the file holds " + ", ".join(map(str, bodies)))
    name = body if body is not None else (str(bodies[0]) if bodies else None)
    coeffs = heave_coefficients(ds, f"{name}__Heave" if name else "Heave")
    mass = float(ds["mass"].sel(body=name)) if name else float(ds["mass"].values.ravel()[0])
    return coeffs, file_fit(coeffs, radiation_order, fit_omega_max), mass


def excitation_force(
    coeffs: HeaveCoefficients, sea: WaveComponents | None, grid: np.ndarray, ramp: float = 0.0
) -> np.ndarray:
    """Heave excitation force [N] of ``sea`` on the grid times [s].

    Zero in still water (``sea = None``); times the cosine ramp over ``ramp`` [s].
    """
    if sea is None:
        return np.zeros(grid.size)
    return excitation_harmonics(coeffs, sea).force(grid) * ramp_factor(grid, ramp)


def buoy_hydrodynamics(
    radius: float,
    mass: float | None,
    radiation_order: int,
    sea: WaveComponents | None,
    omega_max: float,
) -> tuple[HeaveCoefficients, RadiationStateSpace, float]:
    """Hemisphere coefficients, fitted radiation state space and buoy mass for a sea.

    ``mass`` defaults to the displaced mass of the hemisphere. Raises InputError naming
    ``sea_state.omega_max`` when the sea's frequencies leave the coefficient table
    (``sea = None``: no waves, nothing to check).
    """
    coeffs, rad = _fitted_hemisphere(radius, radiation_order)
    if sea is not None:
        check_sea_in_table(coeffs, sea, omega_max, f"r = {radius:g} m")
    return coeffs, rad, mass if mass is not None else displaced_mass(radius)


def check_sea_in_table(
    coeffs: HeaveCoefficients, sea: WaveComponents, omega_max: float, body: str
) -> None:
    """InputError naming ``sea_state.omega_max`` when the sea leaves the coefficient table."""
    if sea.omega[-1] > coeffs.omega[-1] or sea.omega[0] < coeffs.omega[0]:
        raise InputError(
            "sea_state.omega_max",
            omega_max,
            f"the sea must lie inside the coefficient table [{coeffs.omega[0]:.4g}, "
            f"{coeffs.omega[-1]:.4g}] rad/s for {body}",
        )


@lru_cache(maxsize=8)
def _fitted_hemisphere(
    radius: float, radiation_order: int
) -> tuple[HeaveCoefficients, RadiationStateSpace]:
    """Table coefficients and radiation fit of one hemisphere, once per process.

    Every sea state of a sweep uses the same buoy: the table read and the fit (~0.14 s, a
    sixth of a WEC state) are done once. The results are shared: callers must not modify
    their arrays (none does; the compiled kernels need them writable, so they are not locked).
    """
    coeffs = hemisphere(radius)
    return coeffs, fit_radiation_state_space(coeffs, radiation_order)


def hydro_summary(buoy, mass: float, coeffs: HeaveCoefficients, rad: RadiationStateSpace) -> dict:
    """The ``hydro`` block of a buoy case summary: body, hydrostatics and radiation fit.

    ``radius`` is the hemisphere's (None for a body from a ``hydrodynamics`` file, named in
    ``file`` and ``body``).
    """
    from_file = buoy.hydrodynamics is not None
    return {
        "radius": None if from_file else buoy.radius,
        **({"file": buoy.hydrodynamics, "body": buoy.body} if from_file else {}),
        "mass": mass,
        "added_mass_inf": coeffs.added_mass_inf,
        "stiffness": coeffs.stiffness,
        "radiation_order": rad.order,
        "fit_frequency_error": rad.frequency_error,
        "fit_time_error": rad.time_error,
    }


def case_hydrodynamics(
    buoy,
    radiation_order: int | str | None,
    sea: WaveComponents | None,
    omega_max: float,
    fit=None,
) -> tuple[HeaveCoefficients, RadiationStateSpace, float]:
    """Coefficients, radiation fit and mass of a case's ``[buoy]``.

    From its BEM file, if given (``fit``: the case's ``[hydrodynamics]`` fit settings), else
    from the shipped hemisphere of its radius. ``radiation_order`` None is 5 for the
    hemisphere table and ``"auto"`` for a file.
    """
    if buoy.hydrodynamics is not None:
        return file_hydrodynamics(
            buoy.hydrodynamics,
            buoy.body,
            buoy.mass,
            AUTO if radiation_order is None else radiation_order,
            sea,
            omega_max,
            fit_omega_max=None if fit is None else fit.fit_omega_max,
            added_mass_inf="file" if fit is None else fit.added_mass_inf,
            accept_poor_fit=False if fit is None else fit.accept_poor_fit,
        )
    order = 5 if radiation_order is None else radiation_order
    return buoy_hydrodynamics(buoy.radius, buoy.mass, order, sea, omega_max)
