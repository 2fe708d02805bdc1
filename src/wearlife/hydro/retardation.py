r"""Retardation (memory) function of the radiation force (Yang, Hals & Moan eq. 2).

.. math:: K(t) = \frac{2}{\pi}\int_0^\infty B(\omega)\cos(\omega t)\,d\omega

B(omega) is known on the table [omega_1, omega_N] only. Below omega_1 it is taken linear to
B(0) = 0 (B vanishes at zero frequency in deep water). Above omega_N it is continued by the
power law B_N (omega_N/omega)^p, with p fitted (log-log) to the last quarter of the table and
at least 2, up to 20 omega_N; the tail's share of K(0) is reported by :func:`tail_share`. The
integral is the trapezoidal rule on a uniform fine grid fine enough for the largest time
(d omega * t_max <= pi / 8).
"""

from __future__ import annotations

import math

import numpy as np

from wearlife.errors import InputError

TAIL_EXTENT = 20.0  # tail continued up to TAIL_EXTENT * omega_N


def extended_damping(omega: np.ndarray, damping: np.ndarray, d_omega: float):
    """B(omega) on a uniform grid 0..TAIL_EXTENT*omega_N, with the low and high tails.

    Returns
    -------
    grid, values, exponent : numpy.ndarray, numpy.ndarray, float
        The grid [rad/s], B on it [kg/s] and the tail exponent p.
    """
    w = np.asarray(omega, dtype=float)
    b = np.asarray(damping, dtype=float)
    if w.size < 4 or np.any(np.diff(w) <= 0):
        raise InputError("omega", w.size, "needs >= 4 increasing frequencies")
    top = w[-1]
    last = w >= w[0] + 0.75 * (top - w[0])
    positive = last & (b > 0)
    exponent = 2.0
    if np.count_nonzero(positive) >= 2:
        slope = np.polyfit(np.log(w[positive]), np.log(b[positive]), 1)[0]
        exponent = max(2.0, -float(slope))
    grid = np.arange(0.0, TAIL_EXTENT * top + d_omega, d_omega)
    values = np.interp(grid, np.concatenate([[0.0], w]), np.concatenate([[0.0], b]))
    high = grid > top
    values[high] = b[-1] * (top / grid[high]) ** exponent
    return grid, values, exponent


def retardation_function(omega: np.ndarray, damping: np.ndarray, time: np.ndarray) -> np.ndarray:
    """K(t) [N/(m/s)/s = kg/s^2] at ``time`` [s] from B(omega) [kg/s] (Yang, Hals & Moan eq. 2)."""
    t = np.asarray(time, dtype=float)
    t_max = max(float(np.max(np.abs(t))), 1.0)
    d_omega = min(math.pi / 8.0 / t_max, float(np.min(np.diff(omega))) / 4.0)
    grid, values, _ = extended_damping(omega, damping, d_omega)
    weights = np.full(grid.size, d_omega)
    weights[[0, -1]] *= 0.5
    out = np.empty(t.size)
    for start in range(0, t.size, 256):  # bounded memory
        chunk = t[start : start + 256]
        out[start : start + 256] = np.cos(np.outer(chunk, grid)) @ (weights * values)
    return 2.0 / math.pi * out


def tail_share(omega: np.ndarray, damping: np.ndarray) -> float:
    """Share of K(0) = (2/pi) int B d omega carried by the extrapolated tail above omega_N."""
    d_omega = float(np.min(np.diff(omega))) / 4.0
    grid, values, _ = extended_damping(omega, damping, d_omega)
    total = np.trapezoid(values, grid)
    return float(np.trapezoid(values[grid > omega[-1]], grid[grid > omega[-1]]) / total)
