"""Radioactive-ion-implantation (RII) wear measurement calculator (MSU thesis, appendix A).

How much to implant, how long to count, and the smallest wear the measurement can see.

A ring face is implanted with a radionuclide (e.g. 22Na, 7Be) uniformly to a depth
:math:`d_0`; the gamma rays are counted through the liner before and after running, and the
lost activity is the worn depth. SI inside: activity in becquerel [Bq = 1/s], times in seconds,
depths in metres; the branching ratio (gammas per decay) and the detector efficiency are
fractions in (0, 1] (the thesis writes "y (%)" but its constants only hold for fractions).

Equations as reconstructed from the OCR:

* (A.1)-(A.2) :math:`N = N_0 e^{-\\lambda t}`, :math:`\\lambda = \\ln 2 / t_{1/2}`.
* (A.3) gamma rate of :math:`\\alpha` µCi: :math:`R = 3.7\\times10^{4}\\,y\\,\\alpha` [1/s].
* (A.4) particles to implant. The activity of :math:`N` nuclei is :math:`A = \\lambda N`
  whatever the branching ratio, so :math:`N = A/\\lambda = A\\,t_{1/2}/\\ln 2
  = 5.34\\times10^{4}\\,\\alpha[\\mu Ci]\\,t_{1/2}[s]` (implemented); :math:`y` enters only the
  gammas counted (A.5). The thesis prints :math:`N = R/\\lambda = 5.34\\times10^{4}\\,y\\,\\alpha\\,
  t_{1/2}`, dividing the *gamma* rate R of (A.3) by :math:`\\lambda`: that undercounts the
  nuclei by the factor :math:`y` (1 µCi of 7Be, y = 0.1044, :math:`t_{1/2}` = 53.22 d: 2.45e11
  nuclei, the printed formula 2.56e10). :func:`particles_as_printed` gives the printed value
  for comparison.
* (A.5) mean count rate :math:`C_m = \\varepsilon\\,3.7\\times10^4\\,y\\,\\alpha` [counts/s].
* (A.6) counting time :math:`t_d = C_d / C_m = C_d / (3.7\\times10^{4}\\,y\\,\\alpha\\,
  \\varepsilon)`. The thesis's text (as OCR'd) prints the constant as
  :math:`2.70\\times10^{5}`; the mantissa is :math:`1/3.7 = 0.270`, and
  :math:`1/(3.7\\times10^4) = 2.70\\times10^{-5}` s µCi: most likely the minus sign of the
  exponent was lost in the OCR (with :math:`10^{5}`, 10^4 counts at 1 µCi and 1 % efficiency would
  take 8600 years instead of 27 s).
* (A.7)-(A.9) removed counts :math:`C = C_i - C_f`, removed activity
  :math:`\\alpha_{rm} = \\alpha_0 (C_i - C_f)/C_i`, removed depth
  :math:`d_{rm} = d_0\\,\\alpha_{rm}/\\alpha_0` (uniform dose-depth profile).
* (A.10)-(A.13) Poisson counts, :math:`\\sigma = \\sqrt{C}`; at 95 % (2 sigma)
  :math:`C_{rm} = (C_i - C_f) \\pm 2(\\sqrt{C_i} + \\sqrt{C_f})`, the two errors summed
  linearly as the thesis does (an upper bound); the two counts are independent, so their
  errors also combine in quadrature, :math:`\\pm 2\\sqrt{C_i + C_f}` (``combine =
  "quadrature"``).
* Decay between the counts (not in the appendix). Counted :math:`\\Delta t` apart, the final
  count has lost the share :math:`1 - e^{-\\lambda \\Delta t}` to decay, not wear
  (7Be, :math:`t_{1/2}` = 53.22 d: 5.3 % per 100 h, above a 0.4 % detection limit after about
  7 h); :func:`removed_depth` with ``elapsed`` and ``half_life`` corrects it,
  :math:`C_f \\to C_f e^{\\lambda \\Delta t}`.
* (A.14)-(A.17) measurable only if :math:`C_i - C_f \\ge 2(\\sqrt{C_i} + \\sqrt{C_f})`, i.e.
  :math:`\\sqrt{C_i} - \\sqrt{C_f} \\ge 2`, i.e. :math:`C_f \\le (\\sqrt{C_i} - 2)^2`.
* (A.18)-(A.21) efficiency :math:`\\varepsilon = C_d/C_t` with 95 % error
  :math:`\\delta\\varepsilon/\\varepsilon = 2(\\sqrt{1/C_d} + \\sqrt{1/C_t})`.

Minimum detectable wear (derived here from A.9 and A.17): the smallest removal that passes
(A.17) leaves :math:`C_f = (\\sqrt{C_i} - 2)^2`, so
:math:`(C_i - C_f)/C_i = 4(\\sqrt{C_i} - 1)/C_i \\approx 4/\\sqrt{C_i}` and
:math:`d_{min} = d_0\\,4(\\sqrt{C_i} - 1)/C_i` with :math:`C_i = \\varepsilon\\,y\\,A\\,t_c`
counted for :math:`t_c`. The final count is taken decay-corrected (or the half-life long
against the test), as in the appendix. Fewer than 4 initial counts can never show wear.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from wearlife.constants import MICROCURIE
from wearlife.errors import InputError, check_nonnegative, check_positive, check_range

__all__ = [
    "COUNT_TIME_CONSTANT",
    "ERROR_COMBINATIONS",
    "PARTICLES_CONSTANT",
    "DetectableWear",
    "counting_time",
    "decay_constant",
    "efficiency_with_error",
    "max_final_count",
    "mean_count_rate",
    "minimum_detectable_wear",
    "particles_as_printed",
    "particles_to_implant",
    "removal_is_measurable",
    "removed_counts",
    "removed_depth",
]

#: Constant of eq. (A.4): nuclei per (µCi x second of half-life), 3.7e4 / ln 2 = 5.338e4
#: (seed: 5.34e4, printed with a factor y that does not belong there; module docstring).
PARTICLES_CONSTANT = MICROCURIE / math.log(2.0)
#: Constant of eq. (A.6): seconds per (count / (branching ratio x µCi x efficiency)),
#: 1 / 3.7e4 = 2.70e-5 (the thesis prints 2.70e5: exponent sign lost).
COUNT_TIME_CONSTANT = 1.0 / MICROCURIE


def _fraction(field: str, value: float) -> float:
    value = check_range(field, value, -math.inf, math.inf)  # a finite number
    if not 0.0 < value <= 1.0:
        raise InputError(field, value, "must lie in (0, 1]")
    return value


def decay_constant(half_life: float) -> float:
    """Decay constant :math:`\\lambda = \\ln 2 / t_{1/2}` [1/s], eq. (A.2)."""
    return math.log(2.0) / check_positive("half_life", half_life, "s")


def particles_to_implant(activity: float, half_life: float) -> float:
    """Number of radioactive nuclei to implant for an activity, eq. (A.4) corrected.

    :math:`N = A / \\lambda = A\\,t_{1/2} / \\ln 2`: the activity (decays per second) of
    :math:`N` nuclei is :math:`\\lambda N` whatever share :math:`y` of the decays emits the
    counted gamma (see the module docstring for the thesis' printed form).

    Parameters
    ----------
    activity : float
        Activity limit :math:`A` [Bq] (the thesis' :math:`\\alpha` µCi times 3.7e4 Bq/µCi).
    half_life : float
        Half-life :math:`t_{1/2}` [s].
    """
    a = check_positive("activity", activity, "Bq")
    return a / decay_constant(half_life)


def particles_as_printed(activity: float, half_life: float, branching_ratio: float) -> float:
    """Eq. (A.4) as the thesis prints it, :math:`N = y A / \\lambda` (``y`` times too few).

    Kept to report beside :func:`particles_to_implant`; not used for any result.
    """
    y = _fraction("branching_ratio", branching_ratio)
    return y * particles_to_implant(activity, half_life)


def mean_count_rate(activity: float, branching_ratio: float, efficiency: float) -> float:
    """Mean detector count rate :math:`C_m = \\varepsilon\\,y\\,A` [counts/s], eq. (A.5)."""
    a = check_positive("activity", activity, "Bq")
    return _fraction("efficiency", efficiency) * _fraction("branching_ratio", branching_ratio) * a


def counting_time(
    counts: float, activity: float, branching_ratio: float, efficiency: float
) -> float:
    """Time to collect ``counts`` detector counts :math:`t_d = C_d / C_m` [s], eq. (A.6)."""
    c = check_positive("counts", counts)
    return c / mean_count_rate(activity, branching_ratio, efficiency)


def max_final_count(initial_counts: float) -> float:
    """Largest final count that still shows wear at 95 %, :math:`(\\sqrt{C_i} - 2)^2`, (A.17).

    Raises
    ------
    InputError
        If :math:`C_i < 4`: no final count can then differ from it at 95 %.
    """
    ci = check_nonnegative("initial_counts", initial_counts)
    if ci < 4.0:
        raise InputError("initial_counts", ci, "must be >= 4 for any wear to be detectable")
    return (math.sqrt(ci) - 2.0) ** 2


#: How the two counts' 95 % errors combine: the thesis's linear sum or in quadrature.
ERROR_COMBINATIONS = ("linear", "quadrature")


def removed_counts(
    initial_counts: float, final_counts: float, combine: str = "linear"
) -> tuple[float, float]:
    """Removed counts and their 95 % half width, eq. (A.13).

    Returns :math:`(C_i - C_f,\\; 2(\\sqrt{C_i} + \\sqrt{C_f}))` (``combine = "linear"``,
    the thesis) or :math:`(C_i - C_f,\\; 2\\sqrt{C_i + C_f})` (``"quadrature"``: the
    independent Poisson errors added in quadrature).
    """
    ci = check_nonnegative("initial_counts", initial_counts)
    cf = check_nonnegative("final_counts", final_counts)
    if combine == "linear":
        return ci - cf, 2.0 * (math.sqrt(ci) + math.sqrt(cf))
    if combine == "quadrature":
        return ci - cf, 2.0 * math.sqrt(ci + cf)
    raise InputError("combine", combine, f"must be one of {ERROR_COMBINATIONS}")


def removal_is_measurable(initial_counts: float, final_counts: float) -> bool:
    """Eq. (A.14): the removal exceeds its 95 % error, :math:`C_f \\le (\\sqrt{C_i} - 2)^2`."""
    removed, half = removed_counts(initial_counts, final_counts)
    return removed >= half


def removed_depth(
    initial_counts: float,
    final_counts: float,
    implant_depth: float,
    *,
    elapsed: float = 0.0,
    half_life: float | None = None,
) -> float:
    """Worn depth from the counts, eqs. (A.8)-(A.9): :math:`d_0 (C_i - C_f') / C_i` [m].

    :math:`C_f' = C_f e^{\\lambda \\Delta t}` is the final count corrected for the decay over
    the ``elapsed`` time :math:`\\Delta t` [s] between the two counts (``half_life`` [s]; no
    correction when it is None or ``elapsed`` is 0, as in the appendix).
    """
    ci = check_positive("initial_counts", initial_counts)
    cf = check_nonnegative("final_counts", final_counts)
    dt = check_nonnegative("elapsed", elapsed, "s")
    if half_life is not None:
        cf *= math.exp(decay_constant(half_life) * dt)
    elif dt > 0.0:
        raise InputError("half_life", half_life, "must be given [s] to correct the decay")
    if cf > ci:
        corrected = "" if half_life is None else f" (decay-corrected {cf:.6g})"
        raise InputError(
            "final_counts", final_counts, f"must be <= initial_counts = {ci:g}{corrected}"
        )
    return check_positive("implant_depth", implant_depth, "m") * (ci - cf) / ci


def efficiency_with_error(detector_counts: float, true_counts: float) -> tuple[float, float]:
    """Detector efficiency and its 95 % error, eqs. (A.18)-(A.21).

    Returns :math:`(\\varepsilon, \\delta\\varepsilon)` with :math:`\\varepsilon = C_d/C_t`
    and :math:`\\delta\\varepsilon = 2\\varepsilon(\\sqrt{1/C_d} + \\sqrt{1/C_t})`.
    """
    cd = check_positive("detector_counts", detector_counts)
    ct = check_positive("true_counts", true_counts)
    if cd > ct:
        raise InputError("detector_counts", cd, f"must be <= true_counts = {ct:g}")
    eps = cd / ct
    return eps, 2.0 * eps * (math.sqrt(1.0 / cd) + math.sqrt(1.0 / ct))


@dataclass(frozen=True, kw_only=True)
class DetectableWear:
    """Sensitivity of one RII measurement.

    Attributes
    ----------
    initial_counts : float
        Expected initial count :math:`C_i = \\varepsilon y A t_c`.
    max_final_counts : float
        :math:`(\\sqrt{C_i} - 2)^2`, eq. (A.17).
    depth_fraction : float
        Smallest detectable share of the implanted depth, :math:`4(\\sqrt{C_i} - 1)/C_i`.
    depth : float
        Minimum detectable worn depth [m].
    """

    initial_counts: float
    max_final_counts: float
    depth_fraction: float
    depth: float

    def as_dict(self) -> dict[str, float]:
        """JSON-ready fields (SI)."""
        return {
            "initial_counts": self.initial_counts,
            "max_final_counts": self.max_final_counts,
            "depth_fraction": self.depth_fraction,
            "depth_m": self.depth,
        }


def minimum_detectable_wear(
    *,
    implant_depth: float,
    activity: float,
    branching_ratio: float,
    efficiency: float,
    count_time: float,
) -> DetectableWear:
    """Smallest worn depth an RII measurement resolves at 95 % (module docstring).

    Parameters
    ----------
    implant_depth : float
        Depth of the uniform implanted layer :math:`d_0` [m].
    activity : float
        Implanted activity [Bq].
    branching_ratio, efficiency : float
        Gammas per decay and detector efficiency, in (0, 1].
    count_time : float
        Counting time of each of the two measurements [s].
    """
    d0 = check_positive("implant_depth", implant_depth, "m")
    tc = check_positive("count_time", count_time, "s")
    ci = mean_count_rate(activity, branching_ratio, efficiency) * tc
    if ci < 4.0:
        raise InputError(
            "count_time",
            tc,
            f"gives C_i = {ci:.3g} < 4 counts: no wear is detectable at 95 % "
            "(count longer or implant more activity)",
        )
    cf_max = max_final_count(ci)
    fraction = (ci - cf_max) / ci
    return DetectableWear(
        initial_counts=ci, max_final_counts=cf_max, depth_fraction=fraction, depth=d0 * fraction
    )
