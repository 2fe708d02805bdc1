"""Linear dispersion in water of finite depth, group velocity and the energy flux of a sea.

Airy waves of angular frequency :math:`\\omega` in water of depth :math:`h` have the wave
number :math:`k` of the dispersion relation

.. math:: \\omega^2 = g k \\tanh(k h),

solved here by Newton's method from Fenton & McKee's explicit approximation ("On calculating
the lengths of water waves", Coastal Engineering 14, 1990); deep water (:math:`h = \\infty`,
the default) is :math:`k = \\omega^2/g`. The group velocity is

.. math:: c_g = \\frac{\\omega}{2k}\\left(1 + \\frac{2kh}{\\sinh 2kh}\\right),

:math:`g/(2\\omega)` in deep water and :math:`\\sqrt{gh}` in the shallow limit (Dean &
Dalrymple, "Water Wave Mechanics for Engineers and Scientists", ch. 4). The energy flux of an
irregular sea of spectrum :math:`S(\\omega)` is
:math:`J = \\rho g \\int S(\\omega)\\,c_g\\,d\\omega` (IEC TS 62600-101),
which in deep water is :math:`\\rho g^2 H_s^2 T_e / (64\\pi)`.
"""

from __future__ import annotations

import numpy as np

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import check_positive


def _depth(depth: float | None) -> float:
    return np.inf if depth is None else check_positive("water_depth", depth, "m")


def wavenumber(omega: np.ndarray | float, depth: float | None = None) -> np.ndarray:
    """Wave number :math:`k` [rad/m] of ``omega`` [rad/s] in ``depth`` [m] (None: deep)."""
    w = np.asarray(omega, dtype=float)
    h = _depth(depth)
    k0 = w**2 / G
    if np.isinf(h):
        return k0
    x0 = k0 * h
    # Fenton & McKee's explicit form, then Newton on f(k) = g k tanh(kh) - omega^2
    k = np.where(x0 > 0.0, k0 / np.tanh(x0**0.75) ** (2.0 / 3.0), 0.0)
    for _ in range(50):
        th = np.tanh(k * h)
        f = G * k * th - w**2
        df = G * th + G * k * h * (1.0 - th**2)
        step = np.divide(f, df, out=np.zeros_like(k), where=df > 0.0)
        k = k - step
        if np.all(np.abs(step) <= 1e-14 * np.maximum(k, 1e-300)):
            break
    return k


def group_velocity(omega: np.ndarray | float, depth: float | None = None) -> np.ndarray:
    """Group velocity :math:`c_g` [m/s] (module docstring); ``depth`` None is deep water."""
    w = np.asarray(omega, dtype=float)
    h = _depth(depth)
    k = wavenumber(w, depth)
    phase = np.divide(w, k, out=np.zeros_like(w), where=k > 0.0)
    if np.isinf(h):
        return 0.5 * phase
    kh2 = np.minimum(2.0 * k * h, 700.0)  # sinh overflows beyond; the factor is then 1
    ratio = np.divide(kh2, np.sinh(kh2), out=np.ones_like(kh2), where=kh2 > 0.0)
    return 0.5 * phase * (1.0 + ratio)


def energy_flux(
    omega: np.ndarray, density: np.ndarray, depth: float | None = None, rho: float = RHO_SEAWATER
) -> float:
    """:math:`J = \\rho g \\int S(\\omega) c_g d\\omega` [W/m] of a spectrum on a grid."""
    w = np.asarray(omega, dtype=float)
    return float(rho * G * np.trapezoid(np.asarray(density) * group_velocity(w, depth), w))


__all__ = ["energy_flux", "group_velocity", "wavenumber"]
