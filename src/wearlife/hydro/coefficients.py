r"""Frequency-domain heave coefficients: added mass, radiation damping, excitation force.

Time convention exp(+i omega t): a harmonic quantity X means Re(X e^{i omega t}), so the
excitation force of an incident wave eta(0, t) = a cos(omega t) is |F| a cos(omega t + arg F).

The shipped table ``data/hemisphere_heave.nc`` (capytaine BEM with lid, r = 1 m, made by
``scripts/compute_hemisphere_table.py``) is non-dimensional and serves any radius by Froude
scaling:

.. math:: \nu = \omega\sqrt{r/g},\quad A = \rho r^3 \hat A(\nu),\quad
          B = \rho r^3 \omega \hat B(\nu),\quad F = \rho g r^2 \hat F(\nu).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from importlib.resources import as_file, files

import numpy as np
import xarray as xr

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import InputError, check_positive
from wearlife.hydro.hydrostatics import heave_stiffness

TABLE = "hemisphere_heave.nc"


@dataclass(frozen=True, kw_only=True)
class HeaveCoefficients:
    """Heave hydrodynamic coefficients of one body on a frequency grid.

    Attributes
    ----------
    omega : numpy.ndarray
        Angular frequencies [rad/s], increasing.
    added_mass : numpy.ndarray
        A(omega) [kg].
    damping : numpy.ndarray
        Radiation damping B(omega) [kg/s].
    excitation : numpy.ndarray
        Complex excitation force per unit wave amplitude F(omega) [N/m], exp(+i omega t).
    added_mass_inf : float
        A(infinity) [kg].
    stiffness : float
        Hydrostatic stiffness C [N/m].
    source : str
        Where the coefficients came from.
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    excitation: np.ndarray
    added_mass_inf: float
    stiffness: float
    source: str = ""

    def at(self, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A [kg], B [kg/s] and complex F [N/m] interpolated at ``omega`` [rad/s].

        Magnitude and unwrapped phase of F are interpolated separately. Frequencies outside
        the table raise :class:`InputError`.
        """
        w = np.asarray(omega, dtype=float)
        if np.any(w < self.omega[0] * (1 - 1e-9)) or np.any(w > self.omega[-1] * (1 + 1e-9)):
            raise InputError(
                "omega",
                f"[{w.min():g}, {w.max():g}]",
                f"must lie inside the coefficient table [{self.omega[0]:.4g}, "
                f"{self.omega[-1]:.4g}] rad/s",
            )
        phase = np.unwrap(np.angle(self.excitation))
        mag = np.interp(w, self.omega, np.abs(self.excitation))
        return (
            np.interp(w, self.omega, self.added_mass),
            np.interp(w, self.omega, self.damping),
            mag * np.exp(1j * np.interp(w, self.omega, phase)),
        )

    def to_dataset(self) -> xr.Dataset:
        """The coefficients as an xarray Dataset (annotate before writing)."""
        return xr.Dataset(
            {
                "added_mass": ("omega", self.added_mass),
                "radiation_damping": ("omega", self.damping),
                "excitation_magnitude": ("omega", np.abs(self.excitation)),
                "excitation_phase": ("omega", np.angle(self.excitation)),
                "added_mass_inf": ((), self.added_mass_inf),
                "hydrostatic_stiffness": ((), self.stiffness),
            },
            coords={"omega": self.omega},
            attrs={"coefficient_source": self.source},
        )


@cache
def _table() -> xr.Dataset:
    with as_file(files("wearlife") / "data" / TABLE) as path:
        return xr.load_dataset(path, engine="h5netcdf")


def hemisphere(radius: float, *, rho: float = RHO_SEAWATER, g: float = G) -> HeaveCoefficients:
    """Heave coefficients of a floating hemisphere of ``radius`` [m] from the shipped table.

    The table covers nu = omega sqrt(r/g) in [0.02, 4] (0.028-5.6 rad/s at r = 5 m, the paper's
    band 0.25-2.25 rad/s with margin) and gives A(inf) from capytaine's infinite-frequency
    solve.
    """
    radius = check_positive("radius", radius, "m")
    tab = _table()
    nu = tab["nu"].values
    omega = nu * math.sqrt(g / radius)
    force = tab["excitation_magnitude_nd"].values * np.exp(1j * tab["excitation_phase"].values)
    return HeaveCoefficients(
        omega=omega,
        added_mass=rho * radius**3 * tab["added_mass_nd"].values,
        damping=rho * radius**3 * omega * tab["damping_nd"].values,
        excitation=rho * g * radius**2 * force,
        added_mass_inf=float(rho * radius**3 * tab["added_mass_inf_nd"].values),
        stiffness=heave_stiffness(radius, rho, g),
        source=f"shipped table {TABLE} ({tab.attrs.get('title', '')}), Froude-scaled to r = "
        f"{radius:g} m",
    )
