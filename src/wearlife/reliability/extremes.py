"""Extremes of a sea state over its real duration, from the peaks of a shorter record.

A record of a stationary sea state, of length :math:`T_{rec}`, gives the peaks of the motion
about its mean :math:`m`: the largest excursion :math:`y` of each half cycle above
(``upper``) and below (``lower``) the mean. Each side's peaks are taken as Weibull,

.. math:: P(Y > y) = \\exp[-(y/\\lambda)^k],

fitted to the upper half of the peaks (the tail that matters), by least squares of
:math:`\\ln(-\\ln \\hat P) = k \\ln y - k \\ln \\lambda` with Hazen's plotting positions
:math:`\\hat P_j = (n - j + 0.5)/n` of the peaks sorted ascending, :math:`j = 1 \\ldots n`
(the largest of the record at :math:`0.5/n`). A narrow-band Gaussian motion has
Rayleigh peaks, :math:`k = 2` and :math:`\\lambda = \\sqrt 2\\,\\sigma` (Ochi, "Ocean Waves: the
stochastic approach", ch. 3); latching, end stops and nonlinear restoring move :math:`k`.

With :math:`\\nu = n / T_{rec}` peaks per second, a state lasting :math:`D` (3 h by default)
has :math:`N = \\nu D` peaks on each side, so

* the expected number of peaks beyond a level :math:`a` (an end stop at :math:`m + a`) is
  :math:`\\nu D \\exp[-(a/\\lambda)^k]`;
* the most probable largest peak is :math:`y_{mp} = \\lambda (\\ln N)^{1/k}` (the mode of the
  largest of :math:`N` independent Weibull peaks, for large :math:`N`).

Over a climate of states of probability :math:`q_i`, each lasting :math:`D`, the expected
contacts per year are :math:`\\sum_i q_i\\,n_i\\,(1\\,\\mathrm{yr}/D)` with :math:`n_i` the
expected contacts of state :math:`i` in :math:`D`. Where a record's peaks reach a stop it caps
them: the tail is fitted to the peaks short of the stops, the capped ones kept in the ranks
(right-censored observations), so that it is the tail of the motion without stops; the
largest excursion is that of the free motion (a bound of the stroke the stops must absorb),
and the contacts are those of the peaks that reach a stop.

Impacts: the speed at which a stationary Gaussian motion crosses any level is Rayleigh
distributed with the velocity's standard deviation :math:`\\sigma_v`,
:math:`p(v) = (v/\\sigma_v^2)\\,e^{-v^2/2\\sigma_v^2}` (Rice, "Mathematical analysis of random
noise", Bell Syst. Tech. J. 24, 1945), and the stop takes each contact as a single
impact of the body's M + A_inf (:func:`wearlife.dynamics.end_stops.single_impact`: peak force
:math:`F(v)`, dissipated energy :math:`E(v)`). For the :math:`n` expected contacts of a state:

* the most probable largest impact speed is :math:`\\sigma_v\\sqrt{2\\ln n}` (none for
  :math:`n \\le 1`), with its force :math:`F`;
* the expected energy the stops dissipate is
  :math:`n \\int_0^\\infty E(v)\\,p(v)\\,dv
  = n \\int_0^\\infty E(\\sigma_v\\sqrt{2z})\\,e^{-z}\\,dz`,
  by Gauss-Laguerre quadrature (:data:`LAGUERRE_NODES` nodes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wearlife.constants import SECONDS_PER_YEAR
from wearlife.dynamics.end_stops import LAWS, EndStops, single_impact
from wearlife.errors import InputError, check_positive
from wearlife.reliability.long_term import StateResult
from wearlife.waves.scatter import ScatterDiagram

#: Fewest peaks of one side whose tail is fitted.
MIN_PEAKS = 10

#: Fewest peaks of the upper half short of the stop (not censored) in a fit.
MIN_FREE = 5

#: Gauss-Laguerre nodes of the expected end-stop energy (module docstring).
LAGUERRE_NODES = 16

#: ``extremes.*`` extras of the stops a state model reports beside the peak tails.
STOP_KEYS = ("lower", "upper", "stiffness", "damping", "exponent", "law")


@dataclass(frozen=True, kw_only=True)
class PeakTail:
    """Weibull tail of one side's peaks: ``rate`` [1/s], ``scale`` lambda [m], ``shape`` k."""

    rate: float
    scale: float
    shape: float

    def exceedances(self, level: float, duration: float) -> float:
        """Expected number of peaks beyond ``level`` [m from the mean] in ``duration`` [s]."""
        if level <= 0.0:
            return self.rate * duration
        return self.rate * duration * float(np.exp(-((level / self.scale) ** self.shape)))

    def most_probable_largest(self, duration: float) -> float:
        """:math:`\\lambda (\\ln \\nu D)^{1/k}` [m from the mean]; 0 for fewer than e peaks."""
        n = self.rate * duration
        return self.scale * float(np.log(n)) ** (1.0 / self.shape) if n > np.e else 0.0

    def largest_quantile(self, duration: float, probability: float) -> float:
        """Level [m from the mean] the largest peak in ``duration`` stays below at ``probability``.

        With the :math:`N = \\nu D` peaks independent,
        :math:`P(\\max \\le y) = [1 - e^{-(y/\\lambda)^k}]^N
        \\approx \\exp[-N e^{-(y/\\lambda)^k}]`,
        so :math:`y_p = \\lambda [\\ln N - \\ln(-\\ln p)]^{1/k}`: the median at
        :math:`p = 1/2`, the most probable largest at :math:`p = 1/e`.
        """
        z = float(np.log(self.rate * duration) - np.log(-np.log(probability)))
        return self.scale * max(z, 0.0) ** (1.0 / self.shape)


def half_cycle_peaks(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Largest excursion above and below the mean of each complete half cycle of ``x``.

    Returns ``(upper, lower, mean)``: the peaks of :math:`x - m` of each excursion above the
    mean and of :math:`m - x` of each one below it, both > 0 [unit of x]; the partial
    excursions at the ends of the record are left out.
    """
    x = np.asarray(x, dtype=float)
    m = float(np.mean(x))
    s = x - m
    above = s > 0.0
    cuts = np.flatnonzero(above[1:] != above[:-1]) + 1
    segments = np.split(s, cuts)[1:-1]
    upper = np.array([seg.max() for seg in segments if seg[0] > 0.0])
    lower = np.array([-seg.min() for seg in segments if seg[0] <= 0.0])
    return upper, lower, m


def fit_tail(peaks: np.ndarray, record_length: float, limit: float = np.inf) -> PeakTail:
    """Weibull tail fitted to the upper half of ``peaks`` of a record (module docstring).

    Peaks at or beyond ``limit`` (a stop, from the mean) are censored: they keep their ranks
    in the plotting positions and are left out of the fit.

    Raises
    ------
    InputError
        With fewer than :data:`MIN_PEAKS` peaks (no tail to fit).
    """
    t = check_positive("record_length", record_length, "s")
    y = np.sort(np.asarray(peaks, dtype=float))
    n = y.size
    if n < MIN_PEAKS:
        raise InputError(
            "peaks", n, f"need at least {MIN_PEAKS} half-cycle peaks to fit their tail"
        )
    p = (n - np.arange(1, n + 1) + 0.5) / n
    tail = slice(n // 2, n)
    yy, pp = y[tail], p[tail]
    keep = (yy > 0.0) & (yy < limit)
    if np.count_nonzero(keep) < MIN_FREE:
        raise InputError(
            "peaks",
            int(np.count_nonzero(keep)),
            f"need at least {MIN_FREE} peaks of the upper half short of the stop to fit the tail",
        )
    shape, intercept = np.polyfit(np.log(yy[keep]), np.log(-np.log(pp[keep])), 1)
    return PeakTail(rate=n / t, scale=float(np.exp(-intercept / shape)), shape=float(shape))


def peak_extras(
    x: np.ndarray, record_length: float, stops: tuple[float, float] = (-np.inf, np.inf)
) -> dict[str, float]:
    """``extremes.*`` floats of a state's record: the mean and both sides' tails.

    ``stops``: the (lower, upper) positions that cap the peaks (:func:`fit_tail`'s limits).
    Empty when a side has fewer than :data:`MIN_PEAKS` peaks (a record too short for a tail)
    or fewer than :data:`MIN_FREE` of its upper half short of the stop (a record whose motion
    the stops bound).
    """
    upper, lower, m = half_cycle_peaks(x)
    if min(upper.size, lower.size) < MIN_PEAKS:
        return {}
    limits = {"upper": stops[1] - m, "lower": m - stops[0]}
    for side, peaks in (("upper", upper), ("lower", lower)):
        half = np.sort(peaks)[peaks.size // 2 :]
        if np.count_nonzero(half < limits[side]) < MIN_FREE:
            return {}
    out = {"extremes.mean": m}
    for side, peaks in (("upper", upper), ("lower", lower)):
        tail = fit_tail(peaks, record_length, limits[side])
        out[f"extremes.{side}_rate"] = tail.rate
        out[f"extremes.{side}_scale"] = tail.scale
        out[f"extremes.{side}_shape"] = tail.shape
    return out


def tails_of(extras: dict[str, float]) -> tuple[float, PeakTail, PeakTail] | None:
    """``(mean, upper, lower)`` from :func:`peak_extras` floats; None when absent."""
    if "extremes.mean" not in extras:
        return None
    upper, lower = (
        PeakTail(
            rate=extras[f"extremes.{side}_rate"],
            scale=extras[f"extremes.{side}_scale"],
            shape=extras[f"extremes.{side}_shape"],
        )
        for side in ("upper", "lower")
    )
    return extras["extremes.mean"], upper, lower


def impacts(
    contacts: float, velocity_std: float, stops: EndStops, mass: float
) -> tuple[float, float, float]:
    """Impacts of ``contacts`` expected stop contacts of a motion of ``velocity_std`` [m/s].

    ``(speed, force, energy)``: the most probable largest impact speed [m/s] (0 for one
    contact or fewer) and its peak force [N], and the expected energy dissipated in the stops
    [J] (module docstring); ``mass`` [kg] is the impacting mass.
    """
    sv = check_positive("velocity_std", velocity_std, "m/s")
    z, w = np.polynomial.laguerre.laggauss(LAGUERRE_NODES)
    largest = sv * float(np.sqrt(2.0 * np.log(contacts))) if contacts > 1.0 else 0.0
    force, energy = single_impact(stops, mass, np.concatenate([[largest], sv * np.sqrt(2 * z)]))
    return largest, float(force[0]), contacts * float(np.sum(w * energy[1:]))


def stop_extras(stops: EndStops, mass: float, velocity_std: float) -> dict[str, float]:
    """``extremes.*`` extras of a state's stops, impacting mass [kg] and velocity std [m/s]."""
    lower, upper, k, c, n, law = stops.kernel_args()
    values = dict(zip(STOP_KEYS, (lower, upper, k, c, n, float(law)), strict=True))
    return {
        **{f"extremes.stop_{key}": v for key, v in values.items()},
        "extremes.impact_mass": mass,
        "extremes.velocity_std": velocity_std,
    }


def _stops_of(extras: dict[str, float]) -> EndStops:
    """The :class:`EndStops` of :func:`stop_extras`."""
    law = {code: name for name, code in LAWS.items()}[int(extras["extremes.stop_law"])]
    return EndStops(
        lower=extras["extremes.stop_lower"],
        upper=extras["extremes.stop_upper"],
        stiffness=extras["extremes.stop_stiffness"],
        damping=extras["extremes.stop_damping"],
        exponent=extras["extremes.stop_exponent"],
        law=law,
    )


def state_extremes(extras: dict[str, float], *, duration: float) -> dict[str, float] | None:
    """A state's extremes in ``duration`` [s] from its :func:`peak_extras` and :func:`stop_extras`.

    ``contacts``: expected peaks beyond either stop; ``largest_upper`` / ``largest_lower``:
    most probable largest position above / below [m, positions, lower < 0 < upper];
    ``largest_impact_speed`` [m/s] and ``largest_impact_force`` [N] of the most probable
    largest impact, ``end_stop_energy``: expected energy dissipated in both stops [J]
    (:func:`impacts`). None when the state has no peak tails.
    """
    tails = tails_of(extras)
    if tails is None:
        return None
    m, up, low = tails
    stops = _stops_of(extras)
    contacts = up.exceedances(stops.upper - m, duration) + low.exceedances(
        m - stops.lower, duration
    )
    speed, force, energy = impacts(
        contacts, extras["extremes.velocity_std"], stops, extras["extremes.impact_mass"]
    )
    return {
        "contacts": contacts,
        "largest_upper": m + up.most_probable_largest(duration),
        "largest_lower": m - low.most_probable_largest(duration),
        "largest_impact_speed": speed,
        "largest_impact_force": force,
        "end_stop_energy": energy,
    }


def climate_extremes(
    diagram: ScatterDiagram, results: list[StateResult], duration: float, top: int = 10
) -> dict | None:
    """``long_term.extremes`` of ``summary.json``: contacts per year and the states behind them.

    None when no state reports peak tails (a model without them, or a case without stops).
    """
    d = check_positive("long_term.state_duration", duration, "s")
    per_state = [state_extremes(r.extras, duration=d) if r.operating else None for r in results]
    reporting = [i for i, e in enumerate(per_state) if e is not None]
    if not reporting:
        return None
    q = diagram.probability
    yearly = {i: float(q[i] * per_state[i]["contacts"] * SECONDS_PER_YEAR / d) for i in reporting}
    total = sum(yearly.values())
    order = sorted(reporting, key=lambda i: -yearly[i])[:top]
    return {
        "state_duration": d,
        "reporting": len(reporting),
        "contacts_per_year": total,
        "states_with_contacts": sum(per_state[i]["contacts"] >= 0.5 for i in reporting),
        "largest_heave": max(
            max(per_state[i]["largest_upper"], -per_state[i]["largest_lower"]) for i in reporting
        ),
        "largest_impact_speed": max(per_state[i]["largest_impact_speed"] for i in reporting),
        "largest_impact_force": max(per_state[i]["largest_impact_force"] for i in reporting),
        "end_stop_energy_per_year": sum(
            float(q[i] * per_state[i]["end_stop_energy"] * SECONDS_PER_YEAR / d) for i in reporting
        ),
        "top_states": [
            {
                "index": i,
                "hs": float(diagram.hs[i]),
                "period": float(diagram.period[i]),
                "probability": float(q[i]),
                "contacts_per_state": per_state[i]["contacts"],
                "contacts_per_year": yearly[i],
                "share": yearly[i] / total if total > 0 else 0.0,
                "largest_upper": per_state[i]["largest_upper"],
                "largest_lower": per_state[i]["largest_lower"],
                "largest_impact_speed": per_state[i]["largest_impact_speed"],
                "largest_impact_force": per_state[i]["largest_impact_force"],
                "end_stop_energy_per_state": per_state[i]["end_stop_energy"],
            }
            for i in order
        ],
    }


__all__ = [
    "LAGUERRE_NODES",
    "MIN_FREE",
    "MIN_PEAKS",
    "STOP_KEYS",
    "PeakTail",
    "climate_extremes",
    "fit_tail",
    "half_cycle_peaks",
    "impacts",
    "peak_extras",
    "state_extremes",
    "stop_extras",
    "tails_of",
]
