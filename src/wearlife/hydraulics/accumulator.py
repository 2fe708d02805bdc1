r"""Gas (bladder) accumulators, isentropic gas law (Yang, Hals & Moan eqs. 13–15).

.. math:: P V_g^\gamma = P_0 V_0^\gamma, \qquad \dot V_g = -Q_{in}

with P_0 the precharge pressure and V_0 the gas volume at precharge (the accumulator's gas
capacity). Stored gas energy :math:`E = P V_g/(\gamma - 1)` (so :math:`\dot E = P Q_{in}`).
"""

from __future__ import annotations

from dataclasses import dataclass

from numba import njit

from wearlife.errors import InputError, SimulationError, check_positive

#: Ratio of specific heats of the (nitrogen/air) charge gas, Yang, Hals & Moan after eq. (13).
GAMMA = 1.4


@dataclass(frozen=True, kw_only=True)
class Accumulator:
    """Gas accumulator.

    Attributes
    ----------
    precharge_pressure : float
        P_0, absolute gas pressure with no oil inside [Pa].
    gas_volume : float
        V_0, gas volume at precharge (nominal size) [m³].
    initial_pressure : float
        Pressure at t = 0 [Pa]; >= precharge (the accumulator holds oil).
    gamma : float
        Isentropic exponent [-].
    """

    precharge_pressure: float
    gas_volume: float
    initial_pressure: float
    gamma: float = GAMMA

    def __post_init__(self) -> None:
        check_positive("accumulator.precharge_pressure", self.precharge_pressure, "Pa")
        check_positive("accumulator.gas_volume", self.gas_volume, "m^3")
        check_positive("accumulator.gamma", self.gamma)
        if self.initial_pressure < self.precharge_pressure:
            raise InputError(
                "accumulator.initial_pressure",
                self.initial_pressure,
                f"must be >= precharge_pressure = {self.precharge_pressure:g} Pa",
            )

    @property
    def initial_gas_volume(self) -> float:
        """Gas volume at ``initial_pressure`` [m³] (eq. 13 solved for V)."""
        return gas_volume_at(
            self.initial_pressure, self.precharge_pressure, self.gas_volume, self.gamma
        )


@njit(cache=True)
def gas_pressure(vg, p0, v0, gamma):
    r"""Isentropic pressure :math:`P_0 (V_0/V_g)^\gamma` [Pa] (eq. 15)."""
    return p0 * (v0 / vg) ** gamma


@njit(cache=True)
def gas_energy(vg, p, gamma):
    r"""Stored gas energy :math:`P V_g/(\gamma-1)` [J]."""
    return p * vg / (gamma - 1.0)


def gas_volume_at(pressure: float, p0: float, v0: float, gamma: float = GAMMA) -> float:
    """Gas volume [m³] at ``pressure`` [Pa] on the isentrope through (p0, v0)."""
    return v0 * (p0 / pressure) ** (1.0 / gamma)


def pressure_after_inflow(accumulator: Accumulator, inflow_volume: float) -> float:
    """Closed-form pressure [Pa] after ``inflow_volume`` [m³] of oil entered from t = 0 (eq. 15).

    Raises
    ------
    SimulationError
        If the gas volume would reach zero.
    """
    vg = accumulator.initial_gas_volume - inflow_volume
    if vg <= 0.0:
        raise SimulationError(
            f"accumulator gas volume would be {vg:g} m^3 <= 0 after {inflow_volume:g} m^3 inflow"
        )
    return gas_pressure(
        vg, accumulator.precharge_pressure, accumulator.gas_volume, accumulator.gamma
    )
