r"""Hydraulic motor with volumetric and mechanical losses, compliant shaft, linear generator.

Motor (Wilson's loss model in the McCandlish & Dorey form, the loss structure of Pedersen's
bond-graph motor cited by Yang, Hals & Moan): with displacement D [m³/rad], pressure difference
ΔP = P_H − P_L, speed ω_m and oil dynamic viscosity μ,

.. math::
    Q_m &= D\,\omega_m + C_s \frac{D\,\Delta P}{\mu}
        \quad\text{(ideal flow + laminar slip leakage)}\\
    T_m &= D\,\Delta P - C_v \mu D \omega_m - C_f D |\Delta P| \tanh(\omega_m/\omega_\epsilon)
        \quad\text{(ideal torque − viscous − Coulomb loss)}

Shaft: torsional spring k_s with a small structural damping c_s between motor rotor (inertia
J_m) and generator rotor (J_g). Generator: linear resistor, torque :math:`-c_g\,\omega_g`
(Yang, Hals & Moan: "the generator is considered as a linear resistor").

.. math::
    J_m\dot\omega_m = T_m - T_s,\quad \dot\theta = \omega_m - \omega_g,\quad
    J_g\dot\omega_g = T_s - c_g\omega_g,\quad T_s = k_s\theta + c_s(\omega_m-\omega_g)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from numba import njit

from wearlife.errors import check_nonnegative, check_positive


@dataclass(frozen=True, kw_only=True)
class Motor:
    """Hydraulic motor (Wilson/McCandlish–Dorey loss coefficients).

    Attributes
    ----------
    displacement : float
        D [m³/rad].
    slip_coefficient : float
        C_s [-], laminar leakage Q_L = C_s D ΔP / μ.
    viscous_coefficient : float
        C_v [-], viscous torque C_v μ D ω.
    friction_coefficient : float
        C_f [-], Coulomb torque C_f D |ΔP|.
    speed_regularisation : float
        ω_ε of tanh(ω/ω_ε) in the Coulomb torque [rad/s].
    inertia : float
        Motor rotor inertia J_m [kg m²]; default 0.01, a 40 cm³/rev rotor (the bundled
        case's value).
    """

    displacement: float
    slip_coefficient: float = 1.0e-8
    viscous_coefficient: float = 1.0e5
    friction_coefficient: float = 0.03
    speed_regularisation: float = 1.0
    inertia: float = 0.01

    def __post_init__(self) -> None:
        check_positive("pto.motor.displacement", self.displacement, "m^3/rad")
        check_nonnegative("pto.motor.slip_coefficient", self.slip_coefficient)
        check_nonnegative("pto.motor.viscous_coefficient", self.viscous_coefficient)
        check_nonnegative("pto.motor.friction_coefficient", self.friction_coefficient)
        check_positive("pto.motor.speed_regularisation", self.speed_regularisation, "rad/s")
        check_positive("pto.motor.inertia", self.inertia, "kg m^2")

    def tightened(self, factor: float) -> Motor:
        """Copy with ω_ε divided by ``factor``."""
        return replace(self, speed_regularisation=self.speed_regularisation / factor)

    def efficiencies(self, pressure: float, speed: float, mu: float) -> tuple[float, float]:
        """Steady volumetric and mechanical efficiency at ΔP [Pa], ω [rad/s], μ [Pa s]."""
        d = self.displacement
        q = d * speed + motor_leakage(pressure, d, self.slip_coefficient, mu)
        t = d * pressure - motor_loss_torque(
            speed,
            pressure,
            d,
            self.viscous_coefficient,
            self.friction_coefficient,
            mu,
            self.speed_regularisation,
        )
        return d * speed / q, t / (d * pressure)


@dataclass(frozen=True, kw_only=True)
class Shaft:
    """Torsionally compliant shaft between motor and generator.

    Attributes
    ----------
    stiffness : float
        k_s [N m/rad].
    damping : float
        c_s [N m s/rad].
    """

    stiffness: float
    damping: float = 0.0

    def __post_init__(self) -> None:
        check_positive("pto.shaft.stiffness", self.stiffness, "N m/rad")
        check_nonnegative("pto.shaft.damping", self.damping, "N m s/rad")


@dataclass(frozen=True, kw_only=True)
class Generator:
    """Generator as a linear rotational resistor.

    Attributes
    ----------
    damping : float
        c_g, torque = −c_g ω [N m s/rad].
    inertia : float
        Generator rotor inertia J_g [kg m²].
    """

    damping: float
    inertia: float

    def __post_init__(self) -> None:
        check_positive("pto.generator.damping", self.damping, "N m s/rad")
        check_positive("pto.generator.inertia", self.inertia, "kg m^2")


@njit(cache=True)
def motor_leakage(dp, displacement, slip, mu):
    """Laminar slip leakage C_s D ΔP/μ [m³/s]."""
    return slip * displacement * dp / mu


@njit(cache=True)
def motor_loss_torque(omega, dp, displacement, cv, cf, mu, omega_eps):
    """Viscous + Coulomb loss torque [N m] (signed with ω)."""
    return cv * mu * displacement * omega + cf * displacement * abs(dp) * math.tanh(
        omega / omega_eps
    )
