"""Asperity contact pressure of rough surfaces (Greenwood and Tripp 1970).

Not in the MSU thesis: its film is carried by oil alone, which near firing TDC (piston at
rest, 8 MPa
behind the ring) lets the squeeze film thin without bound. The asperities carry the load
there instead, keeping the minimum film at a fraction of the roughness:

.. math:: p_a = K E' F_{5/2}(\\lambda),\\quad
          K = \\frac{16\\sqrt 2\\,\\pi}{15}(\\eta\\sigma\\beta)^2\\sqrt{\\sigma/\\beta},\\quad
          F_{5/2}(\\lambda) = 4.4086\\times10^{-5}(4 - \\lambda)^{6.804}\\ (\\lambda < 4)

(curve fit of Hu et al. 1994; roughness parameters eta sigma beta = 0.04, sigma/beta = 0.001,
the values used for ring-liner contact by Arcoumanis et al. 1997). Used in the radial
load balance of the film and, with ``friction_model = "load_sharing"``, as the load on which the
boundary friction acts (:mod:`wearlife.tribology.mixed_friction`).

Limitation: on the fire ring's 14 um crown these parameters carry at most about 2.5 kN per metre
of circumference (lambda -> 0), i.e. 0.6 MPa over the face. Near firing TDC the net load is
larger and it is the squeeze film's time scale, not the asperities, that keeps the minimum film
finite (about 0.3 sigma in the bundled case); a ring held there indefinitely would collapse to
the solver's lower film bound.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numba import float64, njit, vectorize

from wearlife.errors import check_positive

#: Cast-iron ring on cast-iron liner: E = 115 GPa, nu = 0.26, 1/E' = 2 (1 - nu^2)/E [Pa].
CAST_IRON_PAIR_MODULUS = 115e9 / (2.0 * (1.0 - 0.26**2))


@dataclass(frozen=True, kw_only=True)
class AsperityContact:
    """Greenwood-Tripp parameters.

    Attributes
    ----------
    modulus : float
        Composite elastic modulus E' [Pa].
    eta_sigma_beta : float
        Roughness parameter eta sigma beta [-].
    sigma_over_beta : float
        sigma / beta [-].
    """

    modulus: float = CAST_IRON_PAIR_MODULUS
    eta_sigma_beta: float = 0.04
    sigma_over_beta: float = 0.001

    def __post_init__(self) -> None:
        check_positive("modulus", self.modulus, "Pa")
        check_positive("eta_sigma_beta", self.eta_sigma_beta)
        check_positive("sigma_over_beta", self.sigma_over_beta)

    @property
    def scale(self) -> float:
        """K E' [Pa]."""
        k = 16.0 * math.sqrt(2.0) * math.pi / 15.0 * self.eta_sigma_beta**2
        return k * math.sqrt(self.sigma_over_beta) * self.modulus


@njit(cache=True)
def asperity_pressure(lam: float, scale: float) -> float:
    """p_a = K E' F_5/2(lambda) [Pa]; zero for lambda >= 4."""
    if lam >= 4.0:
        return 0.0
    return scale * 4.4086e-5 * (4.0 - lam) ** 6.804


@vectorize([float64(float64, float64)], cache=True)
def asperity_pressure_field(lam, scale):
    """:func:`asperity_pressure` elementwise over an array of lambda [Pa]."""
    return asperity_pressure(lam, scale)
