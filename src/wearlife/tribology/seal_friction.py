r"""Piston-seal friction, Yang, Hals & Moan eq. (10) (the 20-sim piston–cylinder friction model).

.. math::
    F_f = F_n\{\mu_c + [\mu_s|\tanh(k v)| - \mu_c] e^{-(v/v_{st})^2}\}\,\mathrm{sign}(v)
          + F_n \mu_v v

with sign(v) regularised as tanh(v/v_ε) (and |tanh(kv)| sign(v) = tanh(kv) exactly), so

.. math::
    F_f = F_n\{\mu_c \tanh(v/v_\epsilon)
          + [\mu_s \tanh(k v) - \mu_c\tanh(v/v_\epsilon)] e^{-(v/v_{st})^2} + \mu_v v\}.

Normal force (Yang, Hals & Moan after eq. 10): preload from the seal squeeze plus a part
proportional to
the sealed pressure, here the pressure difference across the piston,
:math:`F_n = F_{pre} + k_p\,|P_A - P_B|`, with |x| regularised as x tanh(x/δ_p). The same
F_n is the normal force of the Archard wear model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from wearlife.errors import check_nonnegative, check_positive


@dataclass(frozen=True, kw_only=True)
class SealFriction:
    """Seal friction and normal-force parameters.

    Attributes
    ----------
    preload : float
        F_pre, normal force from the seal squeeze [N].
    pressure_coefficient : float
        k_p, normal force per Pa of sealed pressure [N/Pa = m²].
    coulomb : float
        μ_c [-].
    static : float
        μ_s [-].
    viscous : float
        μ_v [s/m].
    stribeck_velocity : float
        v_st [m/s].
    static_sharpness : float
        k of tanh(k v) [s/m].
    velocity_regularisation : float
        v_ε of the regularised sign [m/s].
    pressure_regularisation : float
        δ_p of the regularised |ΔP| [Pa].
    """

    preload: float
    pressure_coefficient: float
    coulomb: float = 0.10
    static: float = 0.15
    viscous: float = 0.02
    stribeck_velocity: float = 0.01
    static_sharpness: float = 1.0e3
    velocity_regularisation: float = 1.0e-3
    pressure_regularisation: float = 1.0e4

    def __post_init__(self) -> None:
        check_positive("pto.seal.preload", self.preload, "N")
        check_nonnegative("pto.seal.pressure_coefficient", self.pressure_coefficient, "m^2")
        check_nonnegative("pto.seal.coulomb", self.coulomb)
        check_nonnegative("pto.seal.static", self.static)
        check_nonnegative("pto.seal.viscous", self.viscous, "s/m")
        check_positive("pto.seal.stribeck_velocity", self.stribeck_velocity, "m/s")
        check_positive("pto.seal.static_sharpness", self.static_sharpness, "s/m")
        check_positive("pto.seal.velocity_regularisation", self.velocity_regularisation, "m/s")
        check_positive("pto.seal.pressure_regularisation", self.pressure_regularisation, "Pa")

    def tightened(self, factor: float) -> SealFriction:
        """Copy with the regularisations sharpened by ``factor``."""
        return replace(
            self,
            static_sharpness=self.static_sharpness * factor,
            velocity_regularisation=self.velocity_regularisation / factor,
            pressure_regularisation=self.pressure_regularisation / factor,
        )


@njit(cache=True)
def seal_normal_force(dp, preload, kp, delta_p):
    """F_n = F_pre + k_p |ΔP| [N], |ΔP| regularised as ΔP tanh(ΔP/δ_p)."""
    return preload + kp * dp * math.tanh(dp / delta_p)


def mean_sealed_pressure(dp: np.ndarray, delta_p: float) -> float:
    r"""Mean regularised sealed pressure :math:`P = E[\Delta p \tanh(\Delta p/\delta_p)]` [Pa].

    With :func:`seal_normal_force` the mean contact pressure of a seal of contact area
    :math:`A_{con}` is exactly :math:`F_{pre}/A_{con} + (k_p/A_{con}) P` (the ``p_pre + c P``
    of the probabilistic life; Yang, Hals & Moan after eq. 10).
    """
    dp = np.asarray(dp, dtype=float)
    return float(np.mean(dp * np.tanh(dp / delta_p)))


@njit(cache=True)
def seal_friction_force(v, fn, mu_c, mu_s, mu_v, v_st, k, v_eps):
    """Friction force [N] of eq. (10), opposing ``v`` (returned with the sign of v)."""
    coulomb = mu_c * math.tanh(v / v_eps)
    stribeck = (mu_s * math.tanh(k * v) - coulomb) * math.exp(-((v / v_st) ** 2))
    return fn * (coulomb + stribeck + mu_v * v)
