"""Mixed lubrication of the ring: the thesis' Stribeck blend and a load-sharing alternative.

Two friction models (``[lubrication] friction_model``):

``thesis`` (MSU thesis eqs. 4.22, 4.26, kept for reproduction):

Film parameter lambda = h_min / sigma with the composite roughness
sigma = sqrt(sigma_ring^2 + sigma_bore^2). Boundary lubrication at or below lambda_b = 1,
hydrodynamic at or above lambda_h = 5 (MSU thesis Table 1), mixed between with the metal-to-metal
fraction alpha falling linearly in lambda (the thesis only fixes the end points):

.. math:: \\alpha = \\mathrm{clip}\\left(\\frac{\\lambda_h - \\lambda}{\\lambda_h - \\lambda_b},
          0, 1\\right),\\qquad f = \\alpha f_b + (1 - \\alpha) f_h

Friction force on the ring (eq. 4.26 for the boundary part):
F_f = alpha f_b F_n (-sign U) + (1 - alpha) F_hyd, with F_n the radial ring load and F_hyd the
viscous force from the Reynolds solution. It charges f_b on the *whole* radial load (13.9 kN at
1200 rpm) although the asperities of the same film balance carry at most a few hundred newtons.

``load_sharing`` (the load split of Johnson, Greenwood and Poon 1972, as used for rings by
Gulwadi and by Arcoumanis et al.): the radial load is shared between the asperities and the
film, W = W_a + W_h, as the film balance already solves it (asperity pressure p_a of
Greenwood and Tripp, :mod:`wearlife.tribology.asperity_contact`). Each share makes its own
friction,

.. math:: F_f = -\\mathrm{sign}(U)\\,f_b\\,W_a + F_{hyd},\\qquad
          W_a = \\pi D \\int_0^{T_r} p_a\\!\\left(\\frac{h(x)}{\\sigma}\\right) dx ,

with the boundary coefficient f_b acting on the asperity load only, and F_hyd the viscous
shear of the film that carries W_h = W - W_a (eq. 4.23 integrated over the face). Wetted width:
the shear acts on the full-film part of the face as the Reynolds solution gives it (the
ruptured part, p < p_cav, carries no shear: the film solver's own treatment), with the whole
face width T_r as the film's extent (fully flooded). No blending weight: at large lambda W_a
vanishes (p_a = 0 for lambda >= 4) and F_f is the hydrodynamic shear; at small lambda the
asperity term dominates because W_a grows to the load the film cannot carry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wearlife.errors import InputError, check_positive
from wearlife.tribology.asperity_contact import AsperityContact, asperity_pressure_field
from wearlife.tribology.ring_film import RingFace, face_profile

#: ``[lubrication] friction_model`` values.
FRICTION_MODELS = ("thesis", "load_sharing")


def composite_roughness(sigma_ring: float, sigma_bore: float) -> float:
    """Sigma = sqrt(sigma_1^2 + sigma_2^2) [m]."""
    check_positive("sigma_ring", sigma_ring, "m")
    check_positive("sigma_bore", sigma_bore, "m")
    return math.hypot(sigma_ring, sigma_bore)


@dataclass(frozen=True, kw_only=True)
class MixedFriction:
    """Stribeck blend parameters.

    Attributes
    ----------
    boundary_coefficient : float
        f_b [-] (0.1).
    lambda_boundary, lambda_hydrodynamic : float
        lambda at or below which contact is boundary, at or above which hydrodynamic [-].
    roughness : float
        Composite roughness sigma [m].
    """

    boundary_coefficient: float
    lambda_boundary: float
    lambda_hydrodynamic: float
    roughness: float

    def __post_init__(self) -> None:
        check_positive("boundary_coefficient", self.boundary_coefficient)
        check_positive("lambda_boundary", self.lambda_boundary)
        check_positive("roughness", self.roughness, "m")
        if not self.lambda_hydrodynamic > self.lambda_boundary:
            raise InputError(
                "lambda_hydrodynamic",
                self.lambda_hydrodynamic,
                f"must exceed lambda_boundary = {self.lambda_boundary}",
            )

    def film_parameter(self, h_min: np.ndarray) -> np.ndarray:
        """Lambda = h_min / sigma [-]."""
        return np.asarray(h_min, dtype=float) / self.roughness

    def boundary_fraction(self, lam: np.ndarray) -> np.ndarray:
        """Metal-to-metal fraction alpha(lambda) in [0, 1]."""
        lam = np.asarray(lam, dtype=float)
        span = self.lambda_hydrodynamic - self.lambda_boundary
        return np.clip((self.lambda_hydrodynamic - lam) / span, 0.0, 1.0)

    def coefficient(self, lam: np.ndarray, f_hydro: np.ndarray) -> np.ndarray:
        """Friction coefficient f = alpha f_b + (1 - alpha) f_h [-] (eq. 4.22)."""
        alpha = self.boundary_fraction(lam)
        return alpha * self.boundary_coefficient + (1.0 - alpha) * np.asarray(f_hydro)

    def friction_force(
        self,
        lam: np.ndarray,
        normal_load: np.ndarray,
        velocity: np.ndarray,
        hydrodynamic_force: np.ndarray,
    ) -> np.ndarray:
        """Friction force on the ring along +x [N] (down, the axis of ``velocity``)."""
        alpha = self.boundary_fraction(lam)
        boundary = -np.sign(velocity) * self.boundary_coefficient * np.asarray(normal_load)
        return alpha * boundary + (1.0 - alpha) * np.asarray(hydrodynamic_force)


def asperity_load(
    min_film_thickness: np.ndarray,
    *,
    face: RingFace,
    roughness: float,
    asperities: AsperityContact,
    nodes: int = 201,
) -> np.ndarray:
    """Asperity share of the radial load W_a = pi D int p_a(h(x)/sigma) dx [N] per sample.

    ``face`` gives the profile h(x) = h_0 + shape(x) (:func:`wearlife.tribology.ring_film.
    face_profile`, worn land included); trapezoidal rule on ``nodes`` points across T_r, as the
    film balance integrates it.
    """
    check_positive("roughness", roughness, "m")
    x = np.linspace(0.0, face.height, nodes)
    shape = face_profile(x, face, 0.0)
    h0 = np.asarray(min_film_thickness, dtype=float)
    lam = (h0[..., None] + shape) / roughness
    p = asperity_pressure_field(lam, asperities.scale)
    return math.pi * face.bore * np.trapezoid(p, x, axis=-1)


def load_sharing_friction(
    *,
    asperity_load: np.ndarray,
    velocity: np.ndarray,
    hydrodynamic_force: np.ndarray,
    boundary_coefficient: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Load-sharing friction along +x [N]: (total, boundary part) (module docstring).

    Boundary part -sign(U) f_b W_a; total adds the film's viscous force F_hyd.
    """
    check_positive("boundary_coefficient", boundary_coefficient)
    w_a = np.asarray(asperity_load, dtype=float)
    if np.any(w_a < 0.0):
        raise InputError("asperity_load", float(w_a.min()), "must be >= 0 N")
    boundary = -np.sign(velocity) * boundary_coefficient * w_a
    return boundary + np.asarray(hydrodynamic_force, dtype=float), boundary
