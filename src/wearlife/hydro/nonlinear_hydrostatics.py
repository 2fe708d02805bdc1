r"""Exact (nonlinear) hydrostatics of a sphere in heave: spherical-cap volume, centre, waterplane.

Conventions: heave positive up; the sphere of radius r has its centre at height z above the
still-water level, and a local free-surface elevation :math:`\eta` at the body's axis. The
centre's height above the local surface is :math:`s = z - \eta`, and the submerged depth of
the sphere (the height of the wet spherical cap) is

.. math:: d = \min(\max(r - s, 0), 2r).

Closed forms of the spherical cap (e.g. Harris & Stöcker, "Handbook of Mathematics and
Computational Science", sec. 4.6.3 "spherical segment"):

.. math:: V(d) = \frac{\pi d^2 (3r - d)}{3},\qquad
          z_B - z = -\frac{3 (2r - d)^2}{4 (3r - d)},\qquad
          A_{wp} = \pi (r^2 - s^2)\ \ (|s| < r,\ 0\ \text{otherwise}),

so that :math:`dV/ds = -A_{wp}`. The nonlinear hydrostatic heave force is

.. math:: F_{hs}(z, \eta) = \rho g V(d) - m g,

and its linearisation about the floating equator (s = 0, a hemisphere submerged, as the paper's
buoy: Yang, Hals & Moan, sec. 2.1) is :math:`F \approx \rho g V_0 - m g - C s`,
:math:`C = \rho g \pi r^2`.

In the long-wavelength limit (k r -> 0) the incident-wave pressure is hydrostatic about the
raised surface, :math:`p = \rho g (\eta - z')`, so :math:`F_{hs}(z, \eta)` with the local
:math:`\eta` is then also the exact hydrostatic plus Froude-Krylov heave force (see
:mod:`wearlife.hydro.froude_krylov` for finite wavelengths).

The kernels are numba ufuncs (``@vectorize``): they take scalars or arrays and can be called
from compiled code inside a time-stepping loop.
"""

from __future__ import annotations

import math

import numpy as np
from numba import vectorize

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import check_positive

_SIG = ["float64(float64, float64)"]


@vectorize(_SIG, cache=True)
def submerged_depth(radius: float, height: float) -> float:
    """Depth d [m] of the wet cap of a sphere whose centre is ``height`` [m] above the surface."""
    return min(max(radius - height, 0.0), 2.0 * radius)


@vectorize(_SIG, cache=True)
def sphere_submerged_volume(radius: float, height: float) -> float:
    r"""Submerged volume :math:`V = \pi d^2 (3r - d)/3` [m^3] of the sphere (cap of depth d)."""
    d = min(max(radius - height, 0.0), 2.0 * radius)
    return math.pi * d * d * (3.0 * radius - d) / 3.0


@vectorize(_SIG, cache=True)
def sphere_buoyancy_centre(radius: float, height: float) -> float:
    r"""Centre of buoyancy relative to the sphere's centre, :math:`-3(2r-d)^2/(4(3r-d))` [m].

    -3r/8 for the hemisphere (d = r), 0 fully submerged, -r (the lowest point) fully emerged.
    """
    d = min(max(radius - height, 0.0), 2.0 * radius)
    return -3.0 * (2.0 * radius - d) ** 2 / (4.0 * (3.0 * radius - d))


@vectorize(_SIG, cache=True)
def sphere_waterplane_area(radius: float, height: float) -> float:
    r"""Instantaneous waterplane area :math:`\pi (r^2 - s^2)` [m^2] for |s| < r, else 0."""
    if abs(height) >= radius:
        return 0.0
    return math.pi * (radius * radius - height * height)


@vectorize(["float64(float64, float64, float64, float64)"], cache=True)
def sphere_hydrostatic_correction(radius: float, height: float, rho: float, g: float) -> float:
    r"""Nonlinear part of the restoring force about the floating equator [N].

    .. math:: \Delta F(s) = \rho g\,[V(s) - V(0)] + C s
              \;=\; \rho g \pi s^3 / 3 \quad (|s| < r),

    with s = z - eta the centre's height above the local surface. Added to a linear model
    (BEM excitation whole, restoring -C z) it makes the hydrostatics exact about the local
    elevation while leaving the small-motion limit (and the linear FK) unchanged.
    """
    d = min(max(radius - height, 0.0), 2.0 * radius)
    volume = math.pi * d * d * (3.0 * radius - d) / 3.0
    return rho * g * (volume - 2.0 * math.pi * radius**3 / 3.0 + math.pi * radius**2 * height)


def sphere_hydrostatic_force(
    radius: float,
    position: np.ndarray | float,
    mass: float,
    *,
    surface: np.ndarray | float = 0.0,
    rho: float = RHO_SEAWATER,
    g: float = G,
) -> np.ndarray:
    r"""Nonlinear hydrostatic heave force :math:`\rho g V(z - \eta) - m g` [N].

    Parameters
    ----------
    radius : float
        Sphere radius r [m].
    position : float or numpy.ndarray
        Heave z of the centre above the still-water level [m].
    mass : float
        Body mass m [kg] (weight m g acts down).
    surface : float or numpy.ndarray
        Local free-surface elevation eta at the body's axis [m].
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].
    """
    radius = check_positive("radius", radius, "m")
    check_positive("mass", mass, "kg")
    height = np.asarray(position, dtype=float) - np.asarray(surface, dtype=float)
    return rho * g * sphere_submerged_volume(radius, height) - mass * g


def sphere_linear_stiffness(radius: float, *, rho: float = RHO_SEAWATER, g: float = G) -> float:
    r"""Linearised heave stiffness at the floating equator :math:`C = \rho g \pi r^2` [N/m]."""
    return rho * g * math.pi * check_positive("radius", radius, "m") ** 2
