"""Wave spectra: modified Pierson-Moskowitz in (Hs, T) and JONSWAP in (Hs, Tp, gamma).

All spectra are one-sided in angular frequency, S(omega) [m^2 s/rad], with
m0 = integral S d omega = Hs^2 / 16.

Period convention (Yang, Hals & Moan calls T2 the "mean wave period" without naming the moment):
wearlife reads it by default as the mean period T01 = T1 = 2 pi m0/m1 (ISSC / ITTC form in
T1), because the paper's published wave spectral peak, 0.5522 rad/s, fits T01 = 9 s (analytic
peak 0.539 rad/s) far better than Tz = 9 s (0.496 rad/s), and because over the paper's band
0.25-2.25 rad/s a Tz reading cannot reproduce its own period within 2 % (the omega^-5 tail
above 2.25 rad/s holds ~6 % of m2). ``period_definition = "T02"`` reads it as the mean
zero-crossing period Tz = T02 = 2 pi sqrt(m0/m2) instead (the reference file's reading). For
this spectrum Tp = 1.408 T02 = 1.296 T01.
"""

from __future__ import annotations

import math

import numpy as np

from wearlife.errors import InputError, check_positive

#: Accepted meanings of the mean period of the modified Pierson-Moskowitz spectrum.
PERIOD_DEFINITIONS = ("T01", "T02")


def _pm_b(period: float, definition: str) -> float:
    """B of S = A omega^-5 exp(-B omega^-4) for a given mean period (exact moments).

    With m_n = (A/4) B^((n-4)/4) Gamma(1 - n/4): T02 = 2 pi / (pi B)^(1/4) and
    T01 = 2 pi / (Gamma(3/4) B^(1/4)).
    """
    if definition == "T02":
        return (2.0 * math.pi) ** 4 / (math.pi * period**4)  # = 16 pi^3 / Tz^4
    if definition == "T01":
        return (2.0 * math.pi / (math.gamma(0.75) * period)) ** 4  # = 691 / T1^4
    raise InputError("period_definition", definition, f"must be one of {PERIOD_DEFINITIONS}")


def modified_pierson_moskowitz(
    omega: np.ndarray, hs: float, period: float, *, period_definition: str = "T01"
) -> np.ndarray:
    r"""Modified (ITTC) Pierson-Moskowitz spectrum.

    .. math:: S(\omega) = \frac{H_s^2 B}{4\,\omega^5} \exp(-B/\omega^4),\quad
              B = \frac{16\pi^3}{T_{02}^4}\ \text{or}\ \frac{(2\pi/\Gamma(3/4))^4}{T_{01}^4}

    (ITTC 1978; Yang, Hals & Moan sec. 4 uses it with Hs and the mean period T2.)

    Parameters
    ----------
    omega : numpy.ndarray
        Angular frequencies [rad/s], > 0.
    hs : float
        Significant wave height Hs = 4 sqrt(m0) [m].
    period : float
        Mean period [s], T01 (default) or T02 (zero-crossing) per ``period_definition``.
    period_definition : {"T01", "T02"}
        Which spectral-moment period ``period`` is.
    """
    hs = check_positive("Hs", hs, "m")
    period = check_positive("T2", period, "s")
    b = _pm_b(period, period_definition)
    w = np.asarray(omega, dtype=float)
    out = np.zeros_like(w)
    pos = w > 0
    out[pos] = hs**2 * b / 4.0 / w[pos] ** 5 * np.exp(-b / w[pos] ** 4)
    return out


def pierson_moskowitz_peak(period: float, *, period_definition: str = "T01") -> float:
    """Peak frequency omega_p = (4B/5)^(1/4) [rad/s] of the modified PM spectrum."""
    return (0.8 * _pm_b(check_positive("T2", period, "s"), period_definition)) ** 0.25


def jonswap(omega: np.ndarray, hs: float, tp: float, gamma: float = 3.3) -> np.ndarray:
    r"""JONSWAP spectrum with the DNV normalisation.

    .. math:: S(\omega) = A_\gamma\, S_{PM}(\omega)\, \gamma^{\exp(-(\omega-\omega_p)^2 /
              (2\sigma^2\omega_p^2))},\quad A_\gamma = 1 - 0.287\ln\gamma

    with sigma = 0.07 (omega <= omega_p) or 0.09, and S_PM the Pierson-Moskowitz spectrum of
    the same Hs and peak omega_p = 2 pi / Tp (DNV-RP-C205 sec. 3.5.5). m0 = Hs^2/16 within
    about 1 % for 1 <= gamma <= 7.

    Parameters
    ----------
    omega : numpy.ndarray
        Angular frequencies [rad/s].
    hs : float
        Significant wave height [m].
    tp : float
        Peak period [s].
    gamma : float
        Peak enhancement factor [-], in [1, 7].
    """
    hs = check_positive("Hs", hs, "m")
    tp = check_positive("Tp", tp, "s")
    if not 1.0 <= float(gamma) <= 7.0:
        raise InputError("gamma", gamma, "must lie in [1, 7]")
    wp = 2.0 * math.pi / tp
    w = np.asarray(omega, dtype=float)
    out = np.zeros_like(w)
    pos = w > 0
    wpos = w[pos]
    pm = 5.0 / 16.0 * hs**2 * wp**4 / wpos**5 * np.exp(-1.25 * (wp / wpos) ** 4)
    sigma = np.where(wpos <= wp, 0.07, 0.09)
    peak = gamma ** np.exp(-((wpos - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    out[pos] = (1.0 - 0.287 * math.log(gamma)) * pm * peak
    return out


def spectral_moment(omega: np.ndarray, density: np.ndarray, order: int, d_omega=None) -> float:
    r"""Spectral moment m_n = sum S(omega_i) omega_i^n d_omega_i (discrete sea) [m^2 (rad/s)^n].

    Without ``d_omega`` the trapezoidal rule over ``omega`` is used.
    """
    w = np.asarray(omega, dtype=float)
    s = np.asarray(density, dtype=float)
    if d_omega is None:
        return float(np.trapezoid(s * w**order, w))
    return float(np.sum(s * w**order * np.asarray(d_omega, dtype=float)))


def moment_period(m0: float, m1: float, m2: float, definition: str) -> float:
    """Mean period [s] from moments: T02 = 2 pi sqrt(m0/m2) or T01 = 2 pi m0/m1."""
    if definition == "T02":
        return 2.0 * math.pi * math.sqrt(m0 / m2)
    if definition == "T01":
        return 2.0 * math.pi * m0 / m1
    raise InputError("period_definition", definition, f"must be one of {PERIOD_DEFINITIONS}")
