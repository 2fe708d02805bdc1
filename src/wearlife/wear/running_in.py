"""Running-in wear of the fire ring from the friction over one engine cycle (MSU thesis, ch. 5).

The wear law (MSU thesis, eqs. 5.13-5.15; the OCR prints the exponent and the product garbled, read
here from the dimensions and from eq. 5.20):

.. math::

    \\delta V_w = \\left[\\alpha\\,e^{-\\beta U_p t} + \\gamma\\right] |F_f\\,U_p|\\,\\delta t
    \\quad (\\lambda < \\lambda_h), \\qquad \\delta V_w = 0 \\quad (\\lambda \\ge \\lambda_h),

with the friction force :math:`F_f` [N] and the piston (ring sliding) velocity :math:`U_p`
[m/s], so :math:`|F_f U_p|\\,\\delta t` is the friction work [J] and :math:`\\alpha, \\gamma`
are specific wear rates [m^2/N = m^3/J]; :math:`\\beta` [1/m] multiplies a sliding distance.
Wear happens only where the film parameter :math:`\\lambda = h/\\sigma` is below the
hydrodynamic limit :math:`\\lambda_h = 5` (mixed and boundary lubrication, seed assumption 4).
The worn volume is spread over the ring face, eq. (5.19), :math:`V_w = \\pi D_r T_r W_w`, so
the worn width (radial wear of the face) grows as eq. (5.20):

.. math:: \\frac{\\delta W_w}{\\delta t} = \\frac{[\\alpha e^{-\\beta U_p t} + \\gamma]
          |F_f U_p|}{\\pi D_r T_r} .

**How the cycle enters the hours.** In eq. (5.13) the exponent is :math:`\\beta S` with
:math:`S` the ring's sliding distance; eq. (5.14) writes it :math:`\\beta U_p t`, and eq. (5.22),
:math:`\\beta = b / U_p`, maps it to Schneider's time constant with the *mean* piston speed. We
therefore take :math:`S(t) = \\bar U_p t` with :math:`\\bar U_p = \\oint |U_p| dt / T_c` (the
mean piston speed, :math:`2 s n`), counting all sliding (the running-in of the face is a
function of distance travelled, not of the lubrication regime). One cycle slides
:math:`4 \\times` stroke = 0.64 m against :math:`1/\\beta \\approx 2\\times10^6` m, so the
exponential is constant over a cycle to 1 part in :math:`3\\times10^{6}` and the cycle-averaged
law is exact to that order:

.. math:: \\dot V_w(t) = [\\alpha e^{-\\beta \\bar U_p t} + \\gamma]\\,\\bar P_w, \\qquad
          V_w(t) = \\bar P_w \\left[\\frac{\\alpha}{\\beta \\bar U_p}
          \\left(1 - e^{-\\beta \\bar U_p t}\\right) + \\gamma t\\right],

where :math:`\\bar P_w = \\oint_{\\lambda<\\lambda_h} |F_f U_p|\\,dt / T_c` [W] is the mean
wear-active friction power of the cycle. The cycle is run once; the hours are analytic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_nonnegative, check_positive

__all__ = [
    "CycleWearIntegrals",
    "RingGeometry",
    "RunningInCoefficients",
    "accumulated_worn_width",
    "cycle_period",
    "cycle_wear_integrals",
    "integrals_of_cycle",
    "mean_worn_width_rate",
    "time_to_worn_width",
    "wear_active",
    "wear_friction",
    "worn_width_closed_form",
    "worn_width_rate_over_cycle",
]

#: Film parameter at and above which the ring is fully hydrodynamic (MSU thesis, section 4.5).
LAMBDA_HYDRODYNAMIC = 5.0


@dataclass(frozen=True, kw_only=True)
class RunningInCoefficients:
    """Coefficients of the running-in wear law, eq. (5.14).

    Attributes
    ----------
    alpha : float
        Running-in (initial excess) specific wear rate [m^2/N].
    beta : float
        Decay of the excess per sliding distance [1/m].
    gamma : float
        Steady specific wear rate after running-in [m^2/N].
    """

    alpha: float
    beta: float
    gamma: float

    def __post_init__(self) -> None:
        check_nonnegative("alpha", self.alpha, "m^2/N")
        check_nonnegative("beta", self.beta, "1/m")
        check_nonnegative("gamma", self.gamma, "m^2/N")

    def as_dict(self) -> dict[str, float]:
        """``{"alpha": ..., "beta": ..., "gamma": ...}`` in SI units."""
        return {"alpha": self.alpha, "beta": self.beta, "gamma": self.gamma}


@dataclass(frozen=True, kw_only=True)
class RingGeometry:
    """Ring dimensions that carry the worn volume, eq. (5.19).

    Attributes
    ----------
    diameter : float
        Ring (bore) diameter :math:`D_r` [m].
    thickness : float
        Axial height of the ring face :math:`T_r` [m].
    """

    diameter: float
    thickness: float

    def __post_init__(self) -> None:
        check_positive("ring.diameter", self.diameter, "m")
        check_positive("ring.thickness", self.thickness, "m")

    @property
    def face_area(self) -> float:
        """Area of the ring face :math:`\\pi D_r T_r` [m^2] over which the volume is worn."""
        return math.pi * self.diameter * self.thickness


@dataclass(frozen=True, kw_only=True)
class CycleWearIntegrals:
    """What one engine cycle contributes to the wear, independent of the coefficients.

    Attributes
    ----------
    period : float
        Cycle period :math:`T_c` [s] (720 crank degrees).
    wear_work : float
        Friction work done while :math:`\\lambda < \\lambda_h`,
        :math:`\\oint_{\\lambda<\\lambda_h} |F_f U_p|\\,dt` [J per cycle].
    sliding_distance : float
        :math:`\\oint |U_p|\\,dt` [m per cycle].
    """

    period: float
    wear_work: float
    sliding_distance: float

    def __post_init__(self) -> None:
        check_positive("period", self.period, "s")
        check_nonnegative("wear_work", self.wear_work, "J")
        check_positive("sliding_distance", self.sliding_distance, "m")

    @property
    def mean_wear_power(self) -> float:
        """Mean wear-active friction power :math:`\\bar P_w` [W]."""
        return self.wear_work / self.period

    @property
    def mean_sliding_speed(self) -> float:
        """Mean piston speed :math:`\\bar U_p` [m/s]."""
        return self.sliding_distance / self.period

    @property
    def mean_wear_friction(self) -> float:
        """Friction force that gives :math:`\\bar P_w` at :math:`\\bar U_p` [N] (eq. 5.21's Ff)."""
        return self.mean_wear_power / self.mean_sliding_speed


def cycle_period(speed_rpm: float, *, strokes: int = 4) -> float:
    """Period of one engine cycle [s]: 720 crank degrees for a four-stroke engine."""
    n = check_positive("speed_rpm", speed_rpm, "rpm")
    if strokes not in (2, 4):
        raise InputError("strokes", strokes, "must be 2 or 4")
    return 60.0 / n * strokes / 2


def wear_active(
    film_parameter: np.ndarray, lambda_hydrodynamic: float = LAMBDA_HYDRODYNAMIC
) -> np.ndarray:
    """Mask of the samples in mixed or boundary lubrication, :math:`\\lambda < \\lambda_h`."""
    lam = _finite_array("film_parameter", film_parameter)
    if np.any(lam < 0.0):
        raise InputError("film_parameter", float(lam.min()), "must be >= 0")
    check_positive("lambda_hydrodynamic", lambda_hydrodynamic)
    return lam < lambda_hydrodynamic


def worn_width_rate_over_cycle(
    *,
    piston_velocity: np.ndarray,
    friction_force: np.ndarray,
    film_parameter: np.ndarray,
    coefficients: RunningInCoefficients,
    geometry: RingGeometry,
    sliding_distance: float = 0.0,
    lambda_hydrodynamic: float = LAMBDA_HYDRODYNAMIC,
) -> np.ndarray:
    """Instantaneous worn-width rate over a cycle, eq. (5.20) [m/s] (thesis Figs. 5.2-5.5).

    Parameters
    ----------
    piston_velocity, friction_force, film_parameter : numpy.ndarray
        :math:`U_p` [m/s], :math:`F_f` [N] and :math:`\\lambda` [-] at the cycle's samples.
    coefficients : RunningInCoefficients
        :math:`\\alpha, \\beta, \\gamma`.
    geometry : RingGeometry
        :math:`D_r, T_r`.
    sliding_distance : float, default 0
        Distance already slid :math:`S = \\bar U_p t` [m] (0: a new ring; large: steady state).
    """
    u, ff = _pair(piston_velocity, friction_force)
    mask = wear_active(film_parameter, lambda_hydrodynamic)
    if mask.shape != u.shape:
        raise InputError("film_parameter", mask.shape, f"must have the shape {u.shape}")
    s = check_nonnegative("sliding_distance", sliding_distance, "m")
    k = coefficients.alpha * math.exp(-coefficients.beta * s) + coefficients.gamma
    return np.where(mask, k * np.abs(ff * u), 0.0) / geometry.face_area


def cycle_wear_integrals(
    *,
    time: np.ndarray,
    piston_velocity: np.ndarray,
    friction_force: np.ndarray,
    film_parameter: np.ndarray,
    period: float,
    lambda_hydrodynamic: float = LAMBDA_HYDRODYNAMIC,
) -> CycleWearIntegrals:
    """Friction work in mixed/boundary lubrication and sliding distance of one cycle.

    Trapezoidal rule over the samples. When the samples stop one step short of a full period
    (a periodic grid without its end point), the first sample closes the cycle.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], increasing, spanning one cycle.
    piston_velocity, friction_force, film_parameter : numpy.ndarray
        :math:`U_p` [m/s], :math:`F_f` [N], :math:`\\lambda` [-].
    period : float
        Cycle period [s] (see :func:`cycle_period`).
    """
    t = _finite_array("time", time)
    u, ff = _pair(piston_velocity, friction_force)
    mask = wear_active(film_parameter, lambda_hydrodynamic)
    if not (t.shape == u.shape == mask.shape) or t.size < 3:
        raise InputError("time", t.shape, "time, velocity, friction and film must share a shape")
    if np.any(np.diff(t) <= 0.0):
        raise InputError("time", "non-increasing values", "must increase [s]")
    tc = check_positive("period", period, "s")
    span = t[-1] - t[0]
    if span > tc * (1.0 + 1e-9):
        raise InputError("time", span, f"must span at most one cycle of {tc:g} s")
    power = np.where(mask, np.abs(ff * u), 0.0)
    speed = np.abs(u)
    if span < tc * (1.0 - 1e-9):  # periodic grid without its end point: close the cycle
        t = np.append(t, t[0] + tc)
        power = np.append(power, power[0])
        speed = np.append(speed, speed[0])
    return CycleWearIntegrals(
        period=tc,
        wear_work=float(np.trapezoid(power, t)),
        sliding_distance=float(np.trapezoid(speed, t)),
    )


def integrals_of_cycle(
    cycle: object, *, lambda_hydrodynamic: float = LAMBDA_HYDRODYNAMIC
) -> CycleWearIntegrals:
    """:func:`cycle_wear_integrals` of a four-stroke cycle result.

    ``cycle`` is any record with ``time``, ``piston_velocity``, ``friction_force``,
    ``film_parameter`` and ``speed_rpm`` (the engine model's ``CycleResult``, the synthetic
    stand-in cycle); the period is :func:`cycle_period` of its speed. The friction is
    :func:`wear_friction` of the cycle.
    """
    return cycle_wear_integrals(
        time=cycle.time,
        piston_velocity=cycle.piston_velocity,
        friction_force=wear_friction(cycle),
        film_parameter=cycle.film_parameter,
        period=cycle_period(cycle.speed_rpm),
        lambda_hydrodynamic=lambda_hydrodynamic,
    )


def wear_friction(cycle: object) -> np.ndarray:
    """The friction of a cycle record whose work wears the ring [N].

    ``wear_friction_force`` where the record names one (the engine model's load-sharing
    friction: its asperity part), else ``friction_force`` (the thesis' eq. 5.13).
    """
    return getattr(cycle, "wear_friction_force", cycle.friction_force)


def accumulated_worn_width(
    hours: np.ndarray | float,
    *,
    integrals: CycleWearIntegrals,
    coefficients: RunningInCoefficients,
    geometry: RingGeometry,
) -> np.ndarray:
    """Worn width after ``hours`` of operation at one speed [m] (closed form, module docstring).

    :math:`W_w(t) = \\frac{\\bar P_w}{\\pi D_r T_r}\\left[\\alpha \\frac{1 - e^{-\\beta \\bar
    U_p t}}{\\beta \\bar U_p} + \\gamma t\\right]`; for :math:`\\beta = 0` the bracket is
    :math:`(\\alpha + \\gamma) t`.
    """
    return worn_width_closed_form(
        _hours_to_seconds(hours),
        alpha=coefficients.alpha,
        beta=coefficients.beta,
        gamma=coefficients.gamma,
        mean_wear_power=integrals.mean_wear_power,
        mean_sliding_speed=integrals.mean_sliding_speed,
        face_area=geometry.face_area,
    )


def worn_width_closed_form(
    seconds: np.ndarray | float,
    *,
    alpha: np.ndarray | float,
    beta: np.ndarray | float,
    gamma: np.ndarray | float,
    mean_wear_power: np.ndarray | float,
    mean_sliding_speed: np.ndarray | float,
    face_area: np.ndarray | float,
) -> np.ndarray:
    """The closed form of :func:`accumulated_worn_width` on broadcastable arrays [m].

    ``seconds`` is the engine time [s]; the other arguments are as in the module docstring
    (SI). Used directly by the Monte Carlo propagation, one sample per array element.
    """
    t = np.asarray(seconds, dtype=float)
    x = np.asarray(beta, dtype=float) * np.asarray(mean_sliding_speed, dtype=float) * t
    safe = np.where(x > 1e-12, x, 1.0)
    # t (1 - exp(-x)) / x, continuous at x = 0 (beta = 0 gives alpha + gamma acting for t)
    decay = t * np.where(x > 1e-12, -np.expm1(-safe) / safe, 1.0 - 0.5 * x)
    return mean_wear_power * (alpha * decay + gamma * t) / face_area


def mean_worn_width_rate(
    hours: np.ndarray | float,
    *,
    integrals: CycleWearIntegrals,
    coefficients: RunningInCoefficients,
    geometry: RingGeometry,
) -> np.ndarray:
    """Cycle-mean worn-width rate after ``hours`` [m/s]: the derivative of the accumulated wear."""
    t = _hours_to_seconds(hours)
    k = (
        coefficients.alpha * np.exp(-coefficients.beta * integrals.mean_sliding_speed * t)
        + coefficients.gamma
    )
    return k * integrals.mean_wear_power / geometry.face_area


def time_to_worn_width(
    limit: float,
    *,
    integrals: CycleWearIntegrals,
    coefficients: RunningInCoefficients,
    geometry: RingGeometry,
    max_hours: float = 1.0e7,
) -> float:
    """Engine hours until the worn width reaches ``limit`` [h] (Brent's method).

    Raises
    ------
    InputError
        If the limit is not reached within ``max_hours`` (for instance no mixed or boundary
        friction in the cycle, or :math:`\\gamma = 0` with a running-in wear below the limit).
    """
    w_lim = check_positive("limit", limit, "m")
    h_max = check_positive("max_hours", max_hours, "h")

    def width(h: float) -> float:
        return float(
            accumulated_worn_width(
                h, integrals=integrals, coefficients=coefficients, geometry=geometry
            )
        )

    reached = width(h_max)
    if reached < w_lim:
        raise InputError(
            "limit",
            w_lim,
            f"never reached: worn width after {h_max:g} h is {reached:.3g} m "
            "(no mixed/boundary friction, or gamma = 0 and running-in wear below the limit)",
        )
    return float(
        optimize.brentq(lambda h: width(h) - w_lim, 0.0, h_max, xtol=1e-12, rtol=1e-12, maxiter=200)
    )


def _hours_to_seconds(hours: np.ndarray | float) -> np.ndarray:
    h = _finite_array("hours", hours)
    if np.any(h < 0.0):
        raise InputError("hours", float(h.min()), "must be >= 0 h")
    return h * SECONDS_PER_HOUR


def _finite_array(field: str, values: np.ndarray | float) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise InputError(field, "non-finite values", "must be finite numbers")
    return arr


def _pair(piston_velocity: np.ndarray, friction_force: np.ndarray) -> tuple[np.ndarray, ...]:
    u = _finite_array("piston_velocity", piston_velocity)
    ff = _finite_array("friction_force", friction_force)
    if u.shape != ff.shape:
        raise InputError("friction_force", ff.shape, f"must have the shape {u.shape}")
    return u, ff
