"""Characteristic wave periods of a Pierson-Moskowitz sea and their conversion.

The (modified) Pierson-Moskowitz spectrum for significant wave height :math:`H_s` and peak
frequency :math:`\\omega_p = 2\\pi/T_p` (ISSC/ITTC form, DNV-RP-C205 eq. 3.5.5.1) is

.. math:: S(\\omega) = \\frac{5}{16} H_s^2 \\omega_p^4 \\omega^{-5}
          \\exp\\left[-\\frac{5}{4}\\left(\\frac{\\omega_p}{\\omega}\\right)^4\\right] .

Its spectral moments :math:`m_n = \\int_0^\\infty \\omega^n S(\\omega)\\,d\\omega` follow with
:math:`u = \\tfrac54 (\\omega_p/\\omega)^4` in closed form,

.. math:: \\frac{m_n}{m_0} = \\left(\\tfrac54\\right)^{n/4} \\omega_p^n\\, \\Gamma(1 - n/4),
          \\qquad n < 4 ,

so the period ratios to :math:`T_p` are fixed numbers:

* mean zero-crossing period :math:`T_z = T_2 = 2\\pi\\sqrt{m_0/m_2}
  = T_p / [(5/4)^{1/4} \\Gamma(1/2)^{1/2}] = 0.7104\\,T_p`,
* mean period :math:`T_1 = 2\\pi\\, m_0/m_1 = T_p / [(5/4)^{1/4}\\Gamma(3/4)] = 0.7718\\,T_p`,
* energy period :math:`T_e = T_{-10} = 2\\pi\\, m_{-1}/m_0 = T_p\\,(5/4)^{-1/4}\\Gamma(5/4)
  = 0.8572\\,T_p`.

These agree with the ratios quoted for the North Sea joint model of Haver et al. (0.710, 0.772) and
DNV-RP-C205 sec. 3.5.5; the tests check them against numerical moments of the spectrum.
"""

from __future__ import annotations

import math

import numpy as np

from wearlife.errors import InputError, check_positive
from wearlife.waves.spectra import modified_pierson_moskowitz

#: Period kinds a scatter diagram may use.
PERIOD_KINDS: tuple[str, ...] = ("Tp", "Tz", "T1", "Te")


def pm_moment_ratio(n: float) -> float:
    """PM moment ratio :math:`m_n / (m_0 \\omega_p^n) = (5/4)^{n/4}\\,\\Gamma(1 - n/4)`, n < 4."""
    if not n < 4:
        raise InputError("n", n, "spectral moment order must be < 4 for the PM spectrum")
    return (1.25 ** (n / 4.0)) * math.gamma(1.0 - n / 4.0)


#: Period / Tp for a Pierson-Moskowitz spectrum, from the closed-form moments above.
PM_PERIOD_RATIOS: dict[str, float] = {
    "Tp": 1.0,
    "Tz": 1.0 / math.sqrt(pm_moment_ratio(2)),
    "T1": 1.0 / pm_moment_ratio(1),
    "Te": pm_moment_ratio(-1),
}


def check_period_kind(kind: str, field: str = "period_kind") -> str:
    """Return ``kind`` if it is one of :data:`PERIOD_KINDS`, else raise InputError."""
    if kind not in PERIOD_KINDS:
        raise InputError(field, kind, "must be one of " + ", ".join(PERIOD_KINDS))
    return kind


def convert_period(period: float | np.ndarray, from_kind: str, to_kind: str) -> np.ndarray:
    """Convert a characteristic period between kinds for a Pierson-Moskowitz sea [s].

    Parameters
    ----------
    period : float or numpy.ndarray
        Period(s) of kind ``from_kind`` [s].
    from_kind, to_kind : {"Tp", "Tz", "T1", "Te"}
        Period kinds (peak, zero-crossing = T2, mean = T1 = T01, energy = T-10).
    """
    check_period_kind(from_kind, "from_kind")
    check_period_kind(to_kind, "to_kind")
    factor = PM_PERIOD_RATIOS[to_kind] / PM_PERIOD_RATIOS[from_kind]
    return np.asarray(period, dtype=float) * factor


def pierson_moskowitz(omega: np.ndarray, hs: float, tp: float) -> np.ndarray:
    """Pierson-Moskowitz spectral density :math:`S(\\omega)` [m^2 s/rad] in (Hs, Tp).

    The spectrum of the module docstring, evaluated by
    :func:`wearlife.waves.spectra.modified_pierson_moskowitz` with :math:`T_1 = 0.7718\\,T_p`.

    Parameters
    ----------
    omega : numpy.ndarray
        Angular frequencies [rad/s], > 0.
    hs : float
        Significant wave height :math:`H_s = 4\\sqrt{m_0}` [m].
    tp : float
        Peak period [s].
    """
    check_positive("hs", hs, "m")
    check_positive("tp", tp, "s")
    w = np.asarray(omega, dtype=float)
    if np.any(w <= 0.0):
        raise InputError("omega", "values <= 0", "angular frequencies must be > 0 rad/s")
    t1 = float(convert_period(tp, "Tp", "T1"))
    return modified_pierson_moskowitz(w, hs, t1, period_definition="T01")
