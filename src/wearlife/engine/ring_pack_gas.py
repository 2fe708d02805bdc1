"""Gas flow through the ring pack: the orifice-volume model (MSU thesis eqs. 3.15-3.36).

Four pressures (Fig. 3.2): P1 cylinder (given), P2 between the upper and lower compression
rings, P3 between the lower compression ring and the oil ring, P4 crankcase (atmospheric).
The three ring gaps are orifices; each inter-ring region is a volume at the temperature of its
land (isothermal, assumption of the MSU thesis Sec. 3.1). Mass flow through a gap (eqs. 3.15, 3.23,
3.29), upstream u, downstream d, x = P_d/P_u:

.. math:: \\dot m = C_d A P_u \\sqrt{\\frac{2\\gamma}{R(\\gamma-1)T_u}}
          \\sqrt{x^{2/\\gamma} - x^{(\\gamma+1)/\\gamma}},\\qquad x \\leftarrow \\max(x, x_c),
          \\quad x_c = \\left(\\frac{2}{\\gamma+1}\\right)^{\\gamma/(\\gamma-1)}

(x_c = 0.546 for gamma = 1.3, eq. 3.22). The flow is continuous at the choking switch because
the un-choked expression has its maximum at x_c. Pressures follow (eqs. 3.33-3.34)

.. math:: \\frac{dP_2}{dt} = \\frac{R T_2}{V_2}(\\dot m_1 - \\dot m_2),\\qquad
          \\frac{dP_3}{dt} = \\frac{R T_3}{V_3}(\\dot m_2 - \\dot m_3)

marched with the trapezoidal predictor-corrector of eqs. 3.35-3.36 around the 720-degree cycle
and repeated until the cycle is periodic. The thesis writes the rates per crank angle
(d/d theta = (1/omega) d/dt); this module works in time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.constants import P_ATM
from wearlife.errors import InputError, SimulationError, check_positive

#: Gas constant of air / lean Diesel combustion gas [J/(kg K)].
R_GAS = 287.0


@dataclass(frozen=True, kw_only=True)
class RingPack:
    """Ring-pack gas-flow parameters (MSU thesis Table 1), SI.

    Attributes
    ----------
    gap_areas : tuple of 3 floats
        Gap areas of the upper, lower compression and oil ring A1, A2, A3 [m^2].
    volumes : tuple of 2 floats
        Inter-ring volumes V1 (between rings 1 and 2) and V2 (between rings 2 and 3) [m^3].
    temperatures : tuple of 4 floats
        Gas temperatures T1 (gas entering the top-ring gap), T2, T3 (lands), T4 (crankcase)
        [K].
    discharge_coefficient : float
        C_d of a square-edged orifice [-] (0.65, eq. 3.29).
    gamma : float
        Ratio of specific heats [-] (1.3).
    gas_constant : float
        R [J/(kg K)].
    crankcase_pressure : float
        P4 [Pa] (atmospheric).
    """

    gap_areas: tuple[float, float, float]
    volumes: tuple[float, float]
    temperatures: tuple[float, float, float, float]
    discharge_coefficient: float = 0.65
    gamma: float = 1.3
    gas_constant: float = R_GAS
    crankcase_pressure: float = P_ATM

    def __post_init__(self) -> None:
        for i, a in enumerate(self.gap_areas):
            check_positive(f"gap_areas[{i}]", a, "m^2")
        for i, v in enumerate(self.volumes):
            check_positive(f"volumes[{i}]", v, "m^3")
        for i, t in enumerate(self.temperatures):
            check_positive(f"temperatures[{i}]", t, "K")
        if not 0.0 < self.discharge_coefficient <= 1.0:
            raise InputError(
                "discharge_coefficient", self.discharge_coefficient, "must lie in (0, 1]"
            )
        if not 1.0 < self.gamma < 1.7:
            raise InputError("gamma", self.gamma, "must lie in (1, 1.7)")

    @property
    def critical_ratio(self) -> float:
        """Critical pressure ratio x_c = (2/(gamma+1))^(gamma/(gamma-1)) [-] (eq. 3.22)."""
        return (2.0 / (self.gamma + 1.0)) ** (self.gamma / (self.gamma - 1.0))


@njit(cache=True)
def orifice_flow(
    p_a: float,
    p_b: float,
    t_a: float,
    t_b: float,
    area: float,
    cd: float,
    gamma: float,
    r_gas: float,
) -> float:
    """Signed mass flow from side a to side b [kg/s] (eqs. 3.15-3.29)."""
    if p_a >= p_b:
        p_u, p_d, t_u, sign = p_a, p_b, t_a, 1.0
    else:
        p_u, p_d, t_u, sign = p_b, p_a, t_b, -1.0
    x_c = (2.0 / (gamma + 1.0)) ** (gamma / (gamma - 1.0))
    x = max(p_d / p_u, x_c)
    k1 = math.sqrt(2.0 * gamma / (r_gas * (gamma - 1.0) * t_u))
    psi = x ** (2.0 / gamma) - x ** ((gamma + 1.0) / gamma)
    return sign * cd * area * p_u * k1 * math.sqrt(max(psi, 0.0))


@njit(cache=True)
def _rates(p1, p2, p3, p4, a, t, vol, cd, gamma, r_gas):
    m1 = orifice_flow(p1, p2, t[0], t[1], a[0], cd, gamma, r_gas)
    m2 = orifice_flow(p2, p3, t[1], t[2], a[1], cd, gamma, r_gas)
    m3 = orifice_flow(p3, p4, t[2], t[3], a[2], cd, gamma, r_gas)
    d2 = r_gas * t[1] / vol[0] * (m1 - m2)
    d3 = r_gas * t[2] / vol[1] * (m2 - m3)
    return d2, d3, m1, m2, m3


@njit(cache=True)
def march_cycle(p1, dt, p2_0, p3_0, p4, a, t, vol, cd, gamma, r_gas, p2, p3, mdot):
    """One cycle of eqs. 3.33-3.36 (trapezoidal predictor-corrector) into p2, p3, mdot.

    ``p1`` has n + 1 samples (the last closes the cycle); outputs are filled at all n + 1.
    """
    n = p1.shape[0]
    p2[0] = p2_0
    p3[0] = p3_0
    d2, d3, m1, m2, m3 = _rates(p1[0], p2_0, p3_0, p4, a, t, vol, cd, gamma, r_gas)
    mdot[0, 0], mdot[0, 1], mdot[0, 2] = m1, m2, m3
    for k in range(n - 1):
        q2 = p2[k] + dt * d2
        q3 = p3[k] + dt * d3
        e2, e3, _, _, _ = _rates(p1[k + 1], q2, q3, p4, a, t, vol, cd, gamma, r_gas)
        p2[k + 1] = p2[k] + 0.5 * dt * (d2 + e2)
        p3[k + 1] = p3[k] + 0.5 * dt * (d3 + e3)
        d2, d3, m1, m2, m3 = _rates(
            p1[k + 1], p2[k + 1], p3[k + 1], p4, a, t, vol, cd, gamma, r_gas
        )
        mdot[k + 1, 0], mdot[k + 1, 1], mdot[k + 1, 2] = m1, m2, m3


@dataclass(frozen=True, kw_only=True)
class GasFlowResult:
    """Periodic ring-pack gas flow over one cycle (n + 1 samples, the last closes the cycle).

    Attributes
    ----------
    p2, p3 : numpy.ndarray
        Inter-ring pressures [Pa].
    mass_flow : numpy.ndarray
        Shape (n + 1, 3): flow through the gaps of rings 1, 2, 3 [kg/s], positive down.
    residual : float
        max |P_i(cycle k) - P_i(cycle k-1)| / max P1 over the last cycle [-].
    cycles : int
        Number of cycles marched.
    blowby : float
        Mean mass flow into the crankcase [kg/s].
    """

    p2: np.ndarray
    p3: np.ndarray
    mass_flow: np.ndarray
    residual: float
    cycles: int
    blowby: float


def periodic_gas_flow(
    p1: np.ndarray, dt: float, pack: RingPack, *, tol: float = 1e-7, max_cycles: int = 400
) -> GasFlowResult:
    """March the ring pack around the cycle until the inter-ring pressures are periodic.

    Parameters
    ----------
    p1 : numpy.ndarray
        Cylinder pressure [Pa] at n + 1 equally spaced instants spanning one cycle (the last
        sample equals the first).
    dt : float
        Time step [s] between samples.
    """
    p1 = np.ascontiguousarray(p1, dtype=float)
    check_positive("dt", dt, "s")
    if p1.ndim != 1 or p1.size < 3 or not np.all(np.isfinite(p1)) or np.any(p1 <= 0.0):
        raise InputError("p1", "array", "cylinder pressure must be finite, > 0 Pa, >= 3 samples")
    a = np.array(pack.gap_areas, dtype=float)
    t = np.array(pack.temperatures, dtype=float)
    vol = np.array(pack.volumes, dtype=float)
    n = p1.size
    p2, p3 = np.empty(n), np.empty(n)
    mdot = np.empty((n, 3))
    prev2 = np.full(n, pack.crankcase_pressure)
    prev3 = prev2.copy()
    scale = float(p1.max())
    residual = math.inf
    cycles = 0
    p2_0 = p3_0 = pack.crankcase_pressure
    while cycles < max_cycles:
        march_cycle(
            p1,
            dt,
            p2_0,
            p3_0,
            pack.crankcase_pressure,
            a,
            t,
            vol,
            pack.discharge_coefficient,
            pack.gamma,
            pack.gas_constant,
            p2,
            p3,
            mdot,
        )
        cycles += 1
        residual = max(np.max(np.abs(p2 - prev2)), np.max(np.abs(p3 - prev3))) / scale
        if not (np.all(np.isfinite(p2)) and np.all(np.isfinite(p3))):
            raise SimulationError(f"ring-pack gas flow diverged in cycle {cycles}")
        if residual < tol:
            break
        prev2, prev3 = p2.copy(), p3.copy()
        p2_0, p3_0 = p2[-1], p3[-1]
    period = dt * (n - 1)
    blowby = float(np.trapezoid(mdot[:, 2], dx=dt) / period)
    return GasFlowResult(
        p2=p2.copy(),
        p3=p3.copy(),
        mass_flow=mdot.copy(),
        residual=residual,
        cycles=cycles,
        blowby=blowby,
    )
