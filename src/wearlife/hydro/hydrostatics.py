"""Hydrostatics of the floating hemisphere (Yang, Hals & Moan sec. 2.1: linear restoring force)."""

from __future__ import annotations

import math

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import check_positive


def heave_stiffness(radius: float, rho: float = RHO_SEAWATER, g: float = G) -> float:
    r"""Linear heave restoring coefficient :math:`C = \rho g \pi r^2` [N/m] (waterplane area)."""
    return rho * g * math.pi * check_positive("radius", radius, "m") ** 2


def displaced_mass(radius: float, rho: float = RHO_SEAWATER) -> float:
    r"""Mass of the displaced water of a hemisphere :math:`\rho \frac{2}{3}\pi r^3` [kg].

    Yang, Hals & Moan: 2.7e5 kg for r = 5 m (2.68e5 kg at rho = 1025 kg/m^3).
    """
    return rho * 2.0 / 3.0 * math.pi * check_positive("radius", radius, "m") ** 3
