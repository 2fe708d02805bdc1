r"""Latching hold per sea state from its period (Budal & Falnes' phase-control rule).

In a regular wave of period T, a body with heave natural period :math:`T_n < T` latched at
each velocity reversal for

.. math:: t_L = \frac{T - T_n}{2}

then swings through its half natural period :math:`T_n/2` and reaches the next reversal half
a wave period later, with its velocity in phase with the excitation force (Budal & Falnes
1980, "Interacting point absorbers with controlled motion", in Power from Sea Waves; Falnes
2002, "Ocean Waves and Oscillating Systems", sec. 6.5; Babarit, Duclos & Clément 2004,
"Comparison of latching control strategies for a heaving wave energy device in random sea",
Applied Ocean Research 26:227, who take T as a representative period of the irregular sea).
In an irregular sea the best fixed hold is shorter than the regular-wave value (reversals
come at the zero-crossing rate, and a long hold misses short waves), so the rule carries a
scale factor :math:`\kappa` calibrated at one tuned state,

.. math:: t_L(T) = \min\!\left(\kappa\,\frac{\max(T - T_n, 0)}{2},\ t_{max}\right),\qquad
          \kappa = \frac{2\,t_{L,ref}}{T_{ref} - T_n}.

For the bundled case the tuned hold is 1.1 s at T01 = 9 s (Tp = 11.7 s); the numbers
it implies are in docs/large_motion.md (``scripts/free_decay_nonlinear.py``).
"""

from __future__ import annotations

from wearlife.errors import InputError, check_positive


def latching_hold(
    period: float, natural_period: float, *, scale: float = 1.0, maximum: float | None = None
) -> float:
    """Hold time t_L [s] for a sea state of representative ``period`` [s] (module docstring).

    Parameters
    ----------
    period : float
        Representative period T of the state [s] (the one ``scale`` was calibrated with).
    natural_period : float
        Heave natural period T_n of the body [s].
    scale : float
        kappa [-], > 0 (1: the regular-wave rule).
    maximum : float, optional
        Upper bound t_max [s] of the hold (none by default).
    """
    period = check_positive("period", period, "s")
    natural_period = check_positive("natural_period", natural_period, "s")
    scale = check_positive("latching.scale", scale)
    hold = scale * max(period - natural_period, 0.0) / 2.0
    if maximum is None:
        return hold
    return min(hold, check_positive("latching.max_duration", maximum, "s"))


def calibrate_latching_scale(hold: float, period: float, natural_period: float) -> float:
    """Scale kappa [-] that makes :func:`latching_hold` return ``hold`` [s] at ``period`` [s]."""
    hold = check_positive("latching.duration", hold, "s")
    period = check_positive("period", period, "s")
    natural_period = check_positive("natural_period", natural_period, "s")
    if period <= natural_period:
        raise InputError(
            "period", period, f"must exceed the natural period {natural_period:.4g} s to calibrate"
        )
    return 2.0 * hold / (period - natural_period)
