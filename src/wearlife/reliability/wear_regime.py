"""Wear coefficient by lubrication regime: the share of the sliding done in asperity contact.

Yang, Hals & Moan apply one boundary Archard coefficient :math:`K` to every sea state.
A lubricated reciprocating seal, however, builds an oil film that grows with the sliding speed;
only the asperities that reach through the film wear the seal. Published seal-wear models apply
Archard's law to the solid-contact pressure alone, the film carrying the rest (IFAS, RWTH
Aachen, "Simulation and experimental validation of translational hydraulic seal wear": Reynolds
film plus Persson's solid contact; mixed lubrication of rod seals: Schmidt, André & Poll,
Tribology International 43, 2010; review: Nikas, "Eighty years of research on hydraulic
reciprocating seals", Proc. IMechE J 224, 2010); the wear rate of PTFE seals on rods follows the
number of asperities penetrating the film ("Topographic investigation of the wear resistance of
PTFE seals in sliding contact with ceramic materials"); film formation of coaxial PTFE piston
seals: Deaconescu & Deaconescu, "Tribological behavior of hydraulic cylinder coaxial sealing
systems made from PTFE and PTFE compounds", Polymers 12, 155, 2020.

Film thickness, inverse hydrodynamic lubrication (Blok 1963; Müller & Nau, "Fluid Sealing
Technology", Marcel Dekker 1998, the film under the seal lip):

.. math:: h(u) = \\sqrt{\\frac{8\\,\\eta\\,u}{9\\,w}}, \\qquad w = f_w\\,\\frac{p}{b},

with :math:`\\eta` the oil viscosity, :math:`u` the sliding speed, :math:`w` the largest
contact-pressure gradient, here :math:`f_w p/b` for a contact of width :math:`b` and mean
pressure :math:`p` (:math:`f_w = 2`: a triangular profile peaking mid-width, an assumption).
Film parameter :math:`\\lambda = h/\\sigma` with the composite roughness :math:`\\sigma`;
asperity share falling linearly from 1 at :math:`\\lambda_b` to 0 at :math:`\\lambda_h`, the
same blend as the piston-ring thesis's mixed friction (:mod:`wearlife.tribology.mixed_friction`;
:math:`\\lambda < 1` boundary, :math:`\\lambda > 3` full film is the usual classification,
Hamrock, Schmid & Jacobson, "Fundamentals of Fluid Film Lubrication", ch. 1):

.. math:: \\alpha(\\lambda) = \\mathrm{clip}\\left(\\frac{\\lambda_h - \\lambda}
          {\\lambda_h - \\lambda_b}, 0, 1\\right), \\qquad
          K(u) = K\\,[\\alpha + r\\,(1 - \\alpha)] ,

:math:`r` the full-film over the boundary coefficient (0 in the solid-contact Archard models
above; > 0 stands for wear mechanisms the film does not stop, an assumption). In a sea state
the speed is taken as Gaussian, :math:`u = |V|` with :math:`V \\sim N(0, s^2)` and
:math:`s = \\bar v\\sqrt{\\pi/2}` from the state's mean sliding speed :math:`\\bar v`, and the
state's coefficient is the sliding-weighted mean, with :math:`x = u^2/(2 s^2)`,

.. math:: K_i = \\frac{E[u\\,K(u)]}{E[u]} = K \\int_0^\\infty e^{-x}
          \\left[\\alpha + r(1-\\alpha)\\right]_{u = s\\sqrt{2x}}\\,dx .

This is a model choice, not a calibration: its effect on the life is reported in the
uncertainty budget (source ``wear-coefficient model``).
"""

from __future__ import annotations

import numpy as np

from wearlife.config.long_term import WearRegimeSection

#: Quadrature grid of x = u^2 / (2 s^2) on [0, 60] (e^-60 ~ 1e-26 neglected).
_X = np.linspace(0.0, 60.0, 60001)


def film_thickness(
    speed: np.ndarray, contact_pressure: float, regime: WearRegimeSection
) -> np.ndarray:
    """Inverse-hydrodynamic film :math:`h = \\sqrt{8 \\eta u / (9 w)}` [m] (module docstring)."""
    w = regime.pressure_gradient_factor * contact_pressure / regime.contact_width
    return np.sqrt(8.0 * regime.viscosity * np.asarray(speed, dtype=float) / (9.0 * w))


def asperity_share(film_parameter: np.ndarray, regime: WearRegimeSection) -> np.ndarray:
    """:math:`\\alpha(\\lambda)` in [0, 1]: 1 in boundary, 0 in full film, linear between."""
    span = regime.lambda_full_film - regime.lambda_boundary
    lam = np.asarray(film_parameter, dtype=float)
    return np.clip((regime.lambda_full_film - lam) / span, 0.0, 1.0)


def coefficient_ratio(
    speed: np.ndarray, contact_pressure: float, regime: WearRegimeSection
) -> np.ndarray:
    """:math:`K(u)/K = \\alpha + r (1 - \\alpha)` at sliding speed ``speed`` [m/s]."""
    alpha = asperity_share(
        film_thickness(speed, contact_pressure, regime) / regime.roughness, regime
    )
    return alpha + regime.full_film_ratio * (1.0 - alpha)


def state_factor(mean_speed: float, contact_pressure: float, regime: WearRegimeSection) -> float:
    """:math:`K_i/K` of a state with mean sliding speed [m/s] and contact pressure [Pa].

    1 for a state that does not slide or has no contact pressure (no film can form).
    """
    if not (mean_speed > 0.0 and contact_pressure > 0.0):
        return 1.0
    s = mean_speed * np.sqrt(np.pi / 2.0)
    ratio = coefficient_ratio(s * np.sqrt(2.0 * _X), contact_pressure, regime)
    return float(np.trapezoid(np.exp(-_X) * ratio, _X))
