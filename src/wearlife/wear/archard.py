"""Archard sliding wear (Yang, Hals & Moan, eqs. 16-18 and 23).

.. math::

    V_w = K\\,N\\,x, \\qquad N = p\\,A_{con}, \\qquad h = \\frac{V_w}{A_{con}} = K\\,p\\,x ,

with wear coefficient :math:`K` [m^2/N] (dimensional, volume per normal force and sliding
distance), normal load :math:`N` [N], sliding distance :math:`x` [m], contact pressure
:math:`p` [Pa] and wear depth :math:`h` [m]. After a running-in that ends at :math:`t_0` with
depth :math:`h_0`, eq. (23): :math:`h(t) = h_0 + K p v (t - t_0)`.
"""

from __future__ import annotations

import numpy as np

from wearlife.errors import InputError, check_nonnegative, check_positive


def wear_volume(wear_coefficient: float, normal_force: float, sliding_distance: float) -> float:
    """Archard wear volume :math:`V_w = K N x` [m^3] (eq. 16)."""
    k = check_positive("wear_coefficient", wear_coefficient, "m^2/N")
    n = check_nonnegative("normal_force", normal_force, "N")
    x = check_nonnegative("sliding_distance", sliding_distance, "m")
    return k * n * x


def contact_pressure(normal_force: float, contact_area: float) -> float:
    """Mean contact pressure :math:`p = N / A_{con}` [Pa] (eq. 17)."""
    n = check_nonnegative("normal_force", normal_force, "N")
    a = check_positive("contact_area", contact_area, "m^2")
    return n / a


def wear_depth(wear_coefficient: float, pressure: float, sliding_distance: float) -> float:
    """Archard wear depth :math:`h = K p x` [m] (eq. 18)."""
    k = check_positive("wear_coefficient", wear_coefficient, "m^2/N")
    p = check_nonnegative("contact_pressure", pressure, "Pa")
    x = check_nonnegative("sliding_distance", sliding_distance, "m")
    return k * p * x


def wear_rate(wear_coefficient: float, pressure: float, sliding_speed: float) -> float:
    """Steady wear rate :math:`\\dot h = K p v` [m/s] (the damage intensity of eq. 21)."""
    k = check_positive("wear_coefficient", wear_coefficient, "m^2/N")
    p = check_nonnegative("contact_pressure", pressure, "Pa")
    v = check_nonnegative("sliding_speed", sliding_speed, "m/s")
    return k * p * v


def wear_depth_history(
    sliding_distance: np.ndarray,
    wear_coefficient: float,
    pressure: float | np.ndarray,
    *,
    initial_depth: float = 0.0,
) -> np.ndarray:
    """Wear depth along a record, :math:`h(t) = h_0 + \\int K\\,p\\,dx` [m].

    Parameters
    ----------
    sliding_distance : numpy.ndarray
        Cumulative sliding distance [m], non-decreasing.
    wear_coefficient : float
        Archard coefficient :math:`K` [m^2/N].
    pressure : float or numpy.ndarray
        Contact pressure [Pa], constant or one value per sample (integrated with the
        trapezoidal rule over the sliding distance).
    initial_depth : float, default 0
        Depth :math:`h_0` at the first sample [m], e.g. the running-in wear.
    """
    x = np.asarray(sliding_distance, dtype=float)
    k = check_positive("wear_coefficient", wear_coefficient, "m^2/N")
    h0 = check_nonnegative("initial_depth", initial_depth, "m")
    if x.size and np.any(np.diff(x) < 0.0):
        raise InputError("sliding_distance", "decreasing values", "must be non-decreasing [m]")
    p = np.broadcast_to(np.asarray(pressure, dtype=float), x.shape)
    if np.any(p < 0.0) or not np.all(np.isfinite(p)):
        raise InputError("contact_pressure", "negative or non-finite values", "must be >= 0 Pa")
    increments = 0.5 * (p[1:] + p[:-1]) * np.diff(x)
    return h0 + k * np.concatenate(([0.0], np.cumsum(increments)))
