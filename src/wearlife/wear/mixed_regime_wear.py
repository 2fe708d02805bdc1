"""Continuous fire-ring wear across the mixed regime: asperity-contact wear plus a floor.

The thesis's law (:mod:`wearlife.wear.running_in`) charges the whole friction work while
:math:`\\lambda < \\lambda_h` and nothing above: a step at :math:`\\lambda_h`. Fed back on a
worn face that flattens until the minimum film is :math:`\\lambda_h \\sigma`, it stops wearing
for good, and small changes of the inputs flip it to a flat face that runs away. The
continuous law (``[wear] wear_law = "continuous"``) keeps the thesis's coefficients and its
calibration but splits the steady rate in two parts:

* **asperity-contact wear**, Archard's law (Archard, "Contact and rubbing of flat surfaces",
  1953) on the load the asperities carry, :math:`\\dot V = k\\,W_a |U_p|`. With the boundary
  friction :math:`F_b = f_b W_a` this is the boundary (metal-contact) friction power
  :math:`\\bar P_b = \\oint |F_b U_p|\\,dt / T_c` times :math:`k/f_b`. :math:`F_b` falls
  continuously with :math:`\\lambda`: the Stribeck blend's metal fraction
  :math:`(\\lambda_h - \\lambda)/(\\lambda_h - \\lambda_b)` under the thesis friction rule,
  the Greenwood-Tripp asperity load :math:`W_a(\\lambda)` under load sharing;
* a **floor**, a share :math:`\\phi` of the steady rate that does not depend on the film
  (abrasive wear by particles carried in the oil, corrosive wear by acid condensate).

Calibration. On the new face both parts together reproduce the thesis's measured steady rate
:math:`c`, i.e. the thesis's law on the new face's wear-active power :math:`\\bar P_w(0)`,
here the power of the friction's metal-contact part (:func:`wear_integrals`: the film's
viscous shear wears nothing).
On a face worn to depth :math:`d` the power of the steady term is

.. math:: \\bar P_s(d) = \\bar P_w(0)\\left[\\phi + (1 - \\phi)
          \\frac{\\bar P_b(d)}{\\bar P_b(0)}\\right],

so the steady rate :math:`\\gamma \\bar P_s / (\\pi D_r T_r)` is :math:`c` on the new face,
at least :math:`\\phi c` on any worn face, and follows the asperity contact in between. The
running-in term :math:`\\alpha e^{-\\beta S}` stays on :math:`\\bar P_w(0)`: it was fitted to
rings whose face edges wore away as they ran in, so it already contains that change of
geometry (:mod:`wearlife.wear.worn_profile`). Without feedback the continuous law is the
thesis's law on the metal-contact work (on the bundled, fully flooded case within 0.3 % of
the printed law's work).

:math:`\\phi` is not in the thesis (its Table 4 gives one steady coefficient); 0.5 is an
assumption, varied in the sensitivity table (``scripts/diesel_sensitivity.py``).
"""

from __future__ import annotations

import numpy as np

from wearlife.errors import InputError, check_nonnegative
from wearlife.wear.running_in import (
    CycleWearIntegrals,
    cycle_period,
    cycle_wear_integrals,
    integrals_of_cycle,
)

__all__ = [
    "WEAR_LAWS",
    "contact_power",
    "steady_power",
    "wear_integrals",
    "worn_width_rate_continuous",
]

#: ``[wear] wear_law`` values.
WEAR_LAWS = ("continuous", "thesis")


def wear_integrals(
    cycle: object, *, wear_law: str, lambda_hydrodynamic: float
) -> CycleWearIntegrals:
    """Wear-active friction work of one cycle under ``wear_law``.

    ``thesis``: the whole friction force while :math:`\\lambda < \\lambda_h` (the thesis's
    eq. 5.14 as printed, :func:`wearlife.wear.running_in.integrals_of_cycle`).
    ``continuous``: only its metal-contact part, the boundary friction :math:`F_b` (thesis
    rule: :math:`\\alpha(\\lambda) f_b F_n`; load sharing: :math:`f_b W_a`), where the
    record has one. The film's viscous shear :math:`(1 - \\alpha) F_{hyd}` removes no metal
    (the thesis's eq. 5.15 and its assumption that wear occurs only where the film breaks
    down), yet the printed law charges it as wear work wherever :math:`\\lambda < \\lambda_h`:
    a starved film that stays just below :math:`\\lambda_h` over the whole stroke (a 1 um oil
    layer, :math:`\\lambda \\approx 4.8`) then wears the ring by its shear at full piston
    speed. On a fully flooded film the two differ by the shear near the reversals only
    (< 0.3 % on the bundled case).
    """
    if wear_law not in WEAR_LAWS:
        raise InputError("wear.wear_law", wear_law, f"must be one of {WEAR_LAWS}")
    if wear_law == "thesis" or not hasattr(cycle, "boundary_friction"):
        return integrals_of_cycle(cycle, lambda_hydrodynamic=lambda_hydrodynamic)
    return cycle_wear_integrals(
        time=cycle.time,
        piston_velocity=cycle.piston_velocity,
        friction_force=cycle.boundary_friction,
        film_parameter=cycle.film_parameter,
        period=cycle_period(cycle.speed_rpm),
        lambda_hydrodynamic=lambda_hydrodynamic,
    )


def contact_power(cycle: object) -> float:
    """Cycle-mean asperity-contact (boundary) friction power :math:`\\bar P_b` [W].

    ``cycle`` is a record with ``piston_velocity`` [m/s] and ``boundary_friction`` [N] (the
    engine model's ``CycleResult``) on a periodic grid of equal steps.
    """
    u = np.asarray(cycle.piston_velocity, dtype=float)
    fb = np.asarray(cycle.boundary_friction, dtype=float)
    if fb.shape != u.shape or not np.all(np.isfinite(fb * u)):
        raise InputError("boundary_friction", fb.shape, f"must be finite with the shape {u.shape}")
    return float(np.mean(np.abs(fb * u)))


def steady_power(
    *, wear_power_new: float, contact_new: float, contact_worn: float, floor_share: float
) -> float:
    """Power of the steady term on a worn face, :math:`\\bar P_s(d)` [W] (module docstring).

    Parameters
    ----------
    wear_power_new : float
        :math:`\\bar P_w(0)`, the thesis's wear-active power of the new face [W].
    contact_new, contact_worn : float
        :math:`\\bar P_b(0)`, :math:`\\bar P_b(d)` [W]. With no contact on the new face the
        contact part is taken as zero (only the floor wears).
    floor_share : float
        :math:`\\phi` in [0, 1].
    """
    p0 = check_nonnegative("wear_power_new", wear_power_new, "W")
    b0 = check_nonnegative("contact_new", contact_new, "W")
    bd = check_nonnegative("contact_worn", contact_worn, "W")
    phi = _share(floor_share)
    ratio = bd / b0 if b0 > 0.0 else 0.0
    return p0 * (phi + (1.0 - phi) * ratio)


def worn_width_rate_continuous(
    *,
    piston_velocity: np.ndarray,
    boundary_friction: np.ndarray,
    wear_power_new: float,
    coefficient: float,
    face_area: float,
    floor_share: float,
) -> np.ndarray:
    """Instantaneous worn-width rate over a cycle of the new face, continuous law [m/s].

    :math:`\\dot W = \\frac{k}{\\pi D_r T_r}\\left[(1 - \\phi)\\frac{\\bar P_w(0)}{\\bar P_b(0)}
    |F_b U_p| + \\phi \\bar P_w(0)\\right]`, with :math:`k` the law's coefficient at that time
    (:math:`\\alpha e^{-\\beta S} + \\gamma`): the contact part where the asperities carry
    load, the floor spread evenly; its cycle mean is :math:`k \\bar P_w(0)/(\\pi D_r T_r)`,
    the thesis's mean rate.
    """
    u = np.asarray(piston_velocity, dtype=float)
    contact = np.abs(np.asarray(boundary_friction, dtype=float) * u)
    phi = _share(floor_share)
    b0 = float(np.mean(contact))
    scale = wear_power_new / b0 if b0 > 0.0 else 0.0
    return coefficient * ((1.0 - phi) * scale * contact + phi * wear_power_new) / face_area


def _share(floor_share: float) -> float:
    phi = float(floor_share)
    if not 0.0 <= phi <= 1.0:
        raise InputError("wear.floor_share", floor_share, "must lie in [0, 1]")
    return phi
