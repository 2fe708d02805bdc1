"""Slider-crank kinematics of the piston (MSU thesis eqs. 4.1-4.8).

Convention: crank angle theta [rad] with theta = 0 at top dead centre (TDC), piston position
s measured from TDC towards the crankshaft (down), so s(0) = 0 and s(pi) = stroke.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wearlife.errors import InputError, check_positive


@dataclass(frozen=True, kw_only=True)
class CrankGeometry:
    """Cylinder and crank geometry.

    Attributes
    ----------
    bore : float
        Cylinder bore B [m].
    stroke : float
        Piston stroke K = 2a [m] (eq. 4.1).
    conrod_length : float
        Connecting-rod length L [m].
    compression_ratio : float
        r_c = (V_c + V_d) / V_c [-]. The MSU thesis Table 1 does not give it; the bundled case uses
        15.0: the 130 x 160 mm, 12.7 L six is the Detroit Diesel Series 60, whose published
        ratios are 15.0-16.5 (later 17 with EGR), inside Heywood's CI range 12-24 (MSU thesis
        Sec. 4.1). The low end is the one Table 3 allows: with atmospheric intake and
        n = 1.35 the motored peak is p_in r_c^n = 3.9 MPa at 15.0 but 4.25 MPa at 16.0,
        above Table 3's 4.2 MPa peak at 2100 rpm.
    """

    bore: float
    stroke: float
    conrod_length: float
    compression_ratio: float

    def __post_init__(self) -> None:
        check_positive("bore", self.bore, "m")
        check_positive("stroke", self.stroke, "m")
        check_positive("conrod_length", self.conrod_length, "m")
        if not self.conrod_length > self.stroke / 2:
            raise InputError(
                "conrod_length",
                self.conrod_length,
                f"must exceed the crank radius {self.crank_radius} m",
            )
        if not self.compression_ratio > 1.0:
            raise InputError("compression_ratio", self.compression_ratio, "must be > 1")

    @property
    def crank_radius(self) -> float:
        """Crank radius a = K/2 [m] (eq. 4.1)."""
        return self.stroke / 2.0

    @property
    def piston_area(self) -> float:
        """Piston crown area pi B^2/4 [m^2]."""
        return math.pi * self.bore**2 / 4.0

    @property
    def displaced_volume(self) -> float:
        """Swept volume of one cylinder V_d = pi B^2 K / 4 [m^3]."""
        return self.piston_area * self.stroke

    @property
    def clearance_volume(self) -> float:
        """Clearance volume V_c = V_d / (r_c - 1) [m^3]."""
        return self.displaced_volume / (self.compression_ratio - 1.0)


def _root(g: CrankGeometry, theta: np.ndarray) -> np.ndarray:
    a, L = g.crank_radius, g.conrod_length
    return np.sqrt(L**2 - (a * np.sin(theta)) ** 2)


def piston_position(theta: np.ndarray, g: CrankGeometry) -> np.ndarray:
    r"""Piston distance from TDC [m] (eq. 4.2).

    .. math:: s(\theta) = L + a(1 - \cos\theta) - \sqrt{L^2 - a^2\sin^2\theta}
    """
    theta = np.asarray(theta, dtype=float)
    a, L = g.crank_radius, g.conrod_length
    return L + a * (1.0 - np.cos(theta)) - _root(g, theta)


def piston_velocity(theta: np.ndarray, omega: float, g: CrankGeometry) -> np.ndarray:
    r"""Piston velocity ds/dt [m/s], positive down (eq. 4.7).

    .. math:: U_p = \omega\left[a\sin\theta + \frac{a^2\sin\theta\cos\theta}
              {\sqrt{L^2 - a^2\sin^2\theta}}\right]
    """
    theta = np.asarray(theta, dtype=float)
    a = g.crank_radius
    return omega * (a * np.sin(theta) + a**2 * np.sin(theta) * np.cos(theta) / _root(g, theta))


def piston_acceleration(theta: np.ndarray, omega: float, g: CrankGeometry) -> np.ndarray:
    r"""Piston acceleration d^2s/dt^2 [m/s^2] at constant crank speed (eq. 4.8).

    .. math:: a_p = \omega^2\left[a\cos\theta + \frac{a^2\cos 2\theta}{\sqrt{L^2-a^2\sin^2\theta}}
              + \frac{a^4\sin^2\theta\cos^2\theta}{(L^2-a^2\sin^2\theta)^{3/2}}\right]

    (the OCR of eq. 4.8 garbles the exponents; this is the exact derivative of eq. 4.7).
    """
    theta = np.asarray(theta, dtype=float)
    a = g.crank_radius
    root = _root(g, theta)
    s, c = np.sin(theta), np.cos(theta)
    return omega**2 * (a * c + a**2 * np.cos(2 * theta) / root + a**4 * s**2 * c**2 / root**3)


def cylinder_volume(theta: np.ndarray, g: CrankGeometry) -> np.ndarray:
    """Cylinder volume V = V_c + (pi B^2/4) s(theta) [m^3]."""
    return g.clearance_volume + g.piston_area * piston_position(theta, g)


def volume_derivative(theta: np.ndarray, g: CrankGeometry) -> np.ndarray:
    """dV/dtheta [m^3/rad] (the kernel of eq. 4.10)."""
    return g.piston_area * piston_velocity(theta, 1.0, g)


def mean_piston_speed(stroke: float, speed_rpm: float) -> float:
    """Mean piston speed U_mean = 2 K N / 60 [m/s] (eq. 4.6, N in rev/min)."""
    return 2.0 * stroke * speed_rpm / 60.0


def crank_speed(speed_rpm: float) -> float:
    """Crank angular speed omega = 2 pi N / 60 [rad/s] (eq. 4.4)."""
    return 2.0 * math.pi * check_positive("speed_rpm", speed_rpm, "rev/min") / 60.0
