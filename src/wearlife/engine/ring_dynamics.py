"""Axial motion of the fire ring in its groove (MSU thesis eqs. 3.37-3.41).

Ring position z in the groove [m]: 0 = seated on the bottom (lower) flank, c = seated on the
top flank, c the side clearance. The downward force on the ring (eqs. 3.39-3.41)

.. math:: F = \\frac{\\pi D_r W_r}{2}\\,(P_1 - P_2) - m_r\\,\\ddot s

with s the piston position (positive down, :mod:`wearlife.engine.kinematics`). Sign note: the
thesis prints ``+ m_r a_p``; in the piston's frame the inertia (d'Alembert) force is
-m_r a_p, which lifts the ring to the top flank near TDC where the piston decelerates upward,
as the thesis' Figs. 3.9-3.12 show. Groove oil damping and wall friction are neglected, as in the
thesis. The ring moves freely between the flanks (m_r z'' = -F) and stops, without rebound, on
the flank it hits, staying there while F presses it on.

Pressure behind the ring: P1 when it seats on the bottom flank (the groove's back is open to
the cylinder above), P2 on the top flank, and linear in z/c while it is in transit (an
assumption: the thesis only gives the two seated states).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.errors import check_positive


@dataclass(frozen=True, kw_only=True)
class GroovedRing:
    """Fire-ring data for its groove motion (MSU thesis Table 1), SI.

    Attributes
    ----------
    mass : float
        Ring mass m_r [kg].
    radial_width : float
        Radial width W_r [m].
    diameter : float
        Ring (outer) diameter D_r [m], the bore.
    side_clearance : float
        Groove side clearance c [m].
    """

    mass: float
    radial_width: float
    diameter: float
    side_clearance: float

    def __post_init__(self) -> None:
        check_positive("mass", self.mass, "kg")
        check_positive("radial_width", self.radial_width, "m")
        check_positive("diameter", self.diameter, "m")
        check_positive("side_clearance", self.side_clearance, "m")


@njit(cache=True)
def ring_groove_motion(p1, p2, acc, dt, mass, area_half, clearance, z0, substeps, z_out, f_out):
    """March z over the samples (``substeps`` semi-implicit Euler steps per interval).

    ``area_half`` = pi D_r W_r / 2. Forces linear between samples. Fills z_out, f_out (net
    downward force [N]); returns the final velocity.
    """
    n = p1.shape[0]
    z = z0
    v = 0.0
    h = dt / substeps
    for k in range(n):
        f = area_half * (p1[k] - p2[k]) - mass * acc[k]
        z_out[k] = z
        f_out[k] = f
        if k == n - 1:
            break
        f1 = area_half * (p1[k + 1] - p2[k + 1]) - mass * acc[k + 1]
        for j in range(substeps):
            w = (j + 0.5) / substeps
            fj = (1.0 - w) * f + w * f1
            v -= fj / mass * h
            z += v * h
            if z <= 0.0:
                z = 0.0
                v = 0.0 if v < 0.0 else v
            elif z >= clearance:
                z = clearance
                v = 0.0 if v > 0.0 else v
    return v


@dataclass(frozen=True, kw_only=True)
class RingMotion:
    """Fire-ring position in its groove over the cycle.

    Attributes
    ----------
    position : numpy.ndarray
        z [m], 0 = bottom flank, c = top flank.
    force : numpy.ndarray
        Net downward gas + inertia force [N].
    behind_pressure : numpy.ndarray
        Gas pressure behind the ring [Pa].
    """

    position: np.ndarray
    force: np.ndarray
    behind_pressure: np.ndarray


def fire_ring_motion(
    p1: np.ndarray,
    p2: np.ndarray,
    piston_acceleration: np.ndarray,
    dt: float,
    ring: GroovedRing,
    *,
    substeps: int = 20,
    cycles: int = 3,
) -> RingMotion:
    """Ring position and the pressure behind it over one cycle (marched ``cycles`` times).

    Parameters
    ----------
    p1, p2 : numpy.ndarray
        Pressures above and below the ring [Pa], equally spaced in time by ``dt`` [s].
    piston_acceleration : numpy.ndarray
        d^2 s/dt^2 [m/s^2] (positive down).
    """
    p1 = np.ascontiguousarray(p1, dtype=float)
    p2 = np.ascontiguousarray(p2, dtype=float)
    acc = np.ascontiguousarray(piston_acceleration, dtype=float)
    n = p1.size
    z, f = np.empty(n), np.empty(n)
    area_half = math.pi * ring.diameter * ring.radial_width / 2.0
    z0 = 0.0
    for _ in range(cycles):
        ring_groove_motion(
            p1, p2, acc, dt, ring.mass, area_half, ring.side_clearance, z0, substeps, z, f
        )
        z0 = z[-1]
    share = z / ring.side_clearance
    return RingMotion(
        position=z.copy(), force=f.copy(), behind_pressure=(1.0 - share) * p1 + share * p2
    )
