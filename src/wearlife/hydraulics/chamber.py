r"""Double-acting cylinder: two compressible oil volumes (Yang, Hals & Moan eqs. 5–9).

Each chamber's state is its oil *mass* expressed as a volume at the reference density,
:math:`U = m/\rho_r` [m³]. Integrating eq. (5), :math:`d\rho/\rho = dP/\beta`, exactly gives
:math:`\rho = \rho_r e^{P/\beta}` (reference state P = 0 absolute), hence

.. math:: P = \beta \ln(U / V), \qquad \dot U = Q_{net}

with V the geometric chamber volume. Differentiating, :math:`\dot P = \beta(Q_{net} V/U - \dot
V)/V`, i.e. Yang, Hals & Moan eq. (8) with the net flow measured at the chamber's own density; the
formulation conserves oil mass exactly (the sum of all U and accumulator oil volumes is a
linear invariant of the network, which the BDF2 solver of :mod:`wearlife.wec.solver`
preserves to round-off).

Energy: the oil's stored compression energy is the state function
:math:`E = \beta U - (P + \beta) V` (from :math:`de = P\,d\rho/\rho^2`), and an oil flow
:math:`Q` (reference volume per second) carries enthalpy at the rate :math:`\Pi(P) Q` with
:math:`\Pi(P) = \beta(1 - e^{-P/\beta}) = \beta(1 - V/U)`, so that
:math:`\dot E = -P\dot V + \Pi(P)\,Q_{net}` exactly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit

from wearlife.errors import InputError, check_positive


@dataclass(frozen=True, kw_only=True)
class Cylinder:
    """Double-acting single-rod cylinder.

    Chamber A (cap side, area ``piston_area``) grows when the piston moves up (+X); chamber B
    (rod side, annulus ``piston_area - rod_area``) shrinks. At X = 0 the piston is mid-stroke.

    Attributes
    ----------
    piston_area : float
        Piston (cap-side) area A_A [m²].
    rod_area : float
        Rod cross-section [m²]; 0 for a through-rod (symmetric) cylinder.
    stroke : float
        Full stroke [m]; the piston must stay within ±stroke/2.
    dead_volume : float
        Minimum oil volume of each chamber at its end of stroke (ports, hoses) [m³]; keeps the
        hydraulic capacitance V/β of every node > 0.
    """

    piston_area: float
    rod_area: float = 0.0
    stroke: float
    dead_volume: float

    def __post_init__(self) -> None:
        check_positive("pto.cylinder.piston_area", self.piston_area, "m^2")
        check_positive("pto.cylinder.stroke", self.stroke, "m")
        check_positive("pto.cylinder.dead_volume", self.dead_volume, "m^3")
        if not 0.0 <= self.rod_area < self.piston_area:
            raise InputError(
                "pto.cylinder.rod_area", self.rod_area, "must lie in [0, piston_area) m^2"
            )

    @property
    def annulus_area(self) -> float:
        """Rod-side effective area A_B = A_A - A_rod [m²]."""
        return self.piston_area - self.rod_area


@njit(cache=True)
def chamber_volumes(x, area_a, area_b, half_stroke, dead_volume):
    """Geometric volumes (V_A, V_B) [m³] at piston position ``x`` [m]."""
    va = dead_volume + area_a * (half_stroke + x)
    vb = dead_volume + area_b * (half_stroke - x)
    return va, vb


@njit(cache=True)
def chamber_pressure(u, v, beta):
    r"""Pressure :math:`P = \beta \ln(U/V)` [Pa] of oil mass U (reference volume) in volume V."""
    return beta * math.log(u / v)


@njit(cache=True)
def chamber_energy(u, v, p, beta):
    r"""Stored compression energy :math:`\beta U - (P+\beta) V` [J]."""
    return beta * u - (p + beta) * v


@njit(cache=True)
def compressibility_exchange(u, v, p, beta):
    r""":math:`P - \Pi(P) = P - \beta(1 - V/U)` [Pa]: enthalpy deficit of compressed oil.

    Multiplied by the chamber's net inflow it is the energy exchanged at the ports between
    the compressible chamber oil and the (incompressible) oil of valves and accumulators.
    """
    return p - beta * (1.0 - v / u)


def initial_oil(volume: float, pressure: float, beta: float) -> float:
    """Oil reference volume U [m³] that fills ``volume`` at ``pressure``: U = V e^{P/β}."""
    return volume * math.exp(pressure / beta)
