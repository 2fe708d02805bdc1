"""Running-in coefficients from a measured wear-rate history (MSU thesis, eqs. 5.18, 5.21-5.23).

Schneider et al. fitted the fire-ring wear rate they measured (SLA) with eq. (5.18),

.. math:: \\dot W(t) = a\\,e^{-b t} + c ,

:math:`a` the excess rate at 0 h, :math:`b` the running-in decay [1/time], :math:`c` the
steady rate. Averaging eq. (5.20) over a cycle (see :mod:`wearlife.wear.running_in`) gives
:math:`\\dot W_w = [\\alpha e^{-\\beta \\bar U_p t} + \\gamma]\\,\\bar P_w / (\\pi D_r T_r)`, and
matching term by term gives eqs. (5.21)-(5.23) (read from the dimensions; the OCR prints
:math:`a \\pi D_r T_r / (F_f U_p)` as "mpg“, /(FfUP)"):

.. math:: \\alpha = \\frac{a\\,\\pi D_r T_r}{F_f U_p}, \\qquad
          \\beta = \\frac{b}{U_p}, \\qquad
          \\gamma = \\frac{c\\,\\pi D_r T_r}{F_f U_p},

with :math:`F_f U_p = \\bar P_w` the mean wear-active friction power of the modelled cycle
and :math:`U_p = \\bar U_p` the mean piston speed. The mapping is linear in :math:`a, b, c`,
so the covariance of a least-squares fit of eq. (5.18) maps exactly onto
:math:`\\alpha, \\beta, \\gamma`.

Two estimates are offered and reported side by side:

* :func:`fit_schneider` — nonlinear least squares of eq. (5.18) (``scipy.optimize.curve_fit``)
  with the parameter covariance and Student-t confidence intervals on ``n - 3`` degrees of
  freedom;
* :func:`point_schneider` — the thesis' point mapping (its procedure, steps 1-3 after eq. 5.32):
  the steady rate :math:`c` from the end of the history (quasi-static equilibrium), the
  running-in excess from its start, and the decay :math:`b` from the area under the excess
  (:math:`\\int (\\dot W - c)\\,dt = a/b`); no interval.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import optimize
from scipy import stats as sps

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_range
from wearlife.wear.running_in import CycleWearIntegrals, RingGeometry, RunningInCoefficients

__all__ = [
    "CoefficientCalibration",
    "SchneiderFit",
    "calibrate",
    "coefficients_from_schneider",
    "fit_schneider",
    "point_schneider",
    "read_wear_rate_history",
    "recalibrate",
    "schneider_from_coefficients",
    "schneider_rate",
]

_NAMES = ("a", "b", "c")


def schneider_rate(time: np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    """Schneider's wear-rate law, eq. (5.18): :math:`a e^{-b t} + c` (units of a and c)."""
    return a * np.exp(-b * np.asarray(time, dtype=float)) + c


@dataclass(frozen=True, kw_only=True)
class SchneiderFit:
    """Coefficients of eq. (5.18) in SI units, with their covariance when fitted.

    Attributes
    ----------
    a, c : float
        Excess rate at t = 0 and steady rate [m/s] (worn width per second).
    b : float
        Running-in decay rate [1/s].
    covariance : numpy.ndarray or None
        3x3 covariance of (a, b, c) [SI]; None for a point estimate.
    dof : int
        Residual degrees of freedom (samples - 3).
    confidence : float
        Level of :meth:`intervals`.
    """

    a: float
    b: float
    c: float
    covariance: np.ndarray | None = None
    dof: int = 0
    confidence: float = 0.95

    @property
    def values(self) -> np.ndarray:
        """``[a, b, c]``."""
        return np.array([self.a, self.b, self.c])

    def std(self) -> np.ndarray:
        """Standard errors of ``[a, b, c]`` (zeros for a point estimate)."""
        if self.covariance is None:
            return np.zeros(3)
        return np.sqrt(np.diag(self.covariance))

    def half_widths(self) -> np.ndarray:
        """Half widths of the Student-t confidence intervals of ``[a, b, c]``."""
        if self.covariance is None or self.dof < 1:
            return np.zeros(3)
        return sps.t.ppf(0.5 + self.confidence / 2.0, self.dof) * self.std()


@dataclass(frozen=True, kw_only=True)
class CoefficientCalibration:
    """Running-in coefficients of one speed, fitted and by the thesis' point mapping.

    Attributes
    ----------
    fitted : RunningInCoefficients
        From the least-squares fit of eq. (5.18) through eqs. (5.21)-(5.23).
    intervals : dict
        ``{"alpha": (lo, hi), "beta": ..., "gamma": ...}`` at ``confidence`` [SI].
    std : dict
        Standard errors of the fitted coefficients [SI].
    point : RunningInCoefficients
        The thesis' point mapping (:func:`point_schneider`, then eqs. 5.21-5.23).
    schneider_fit, schneider_point : SchneiderFit
        The underlying (a, b, c) estimates.
    confidence : float
        Level of ``intervals``.
    """

    fitted: RunningInCoefficients
    intervals: dict[str, tuple[float, float]]
    std: dict[str, float]
    point: RunningInCoefficients
    schneider_fit: SchneiderFit
    schneider_point: SchneiderFit
    confidence: float

    def as_dict(self) -> dict:
        """JSON-ready summary: both estimates and the intervals, SI units."""
        return {
            "fitted": self.fitted.as_dict(),
            "std": dict(self.std),
            "intervals": {k: list(v) for k, v in self.intervals.items()},
            "confidence": self.confidence,
            "point_mapping": self.point.as_dict(),
            "schneider_fit": {
                "a": self.schneider_fit.a,
                "b": self.schneider_fit.b,
                "c": self.schneider_fit.c,
            },
            "schneider_point": {
                "a": self.schneider_point.a,
                "b": self.schneider_point.b,
                "c": self.schneider_point.c,
            },
        }


def _history(time: np.ndarray, rate: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(time, dtype=float)
    y = np.asarray(rate, dtype=float)
    if t.ndim != 1 or t.shape != y.shape:
        raise InputError("rate", y.shape, f"must be 1-D with the shape of time {t.shape}")
    if t.size < 5:
        raise InputError("time", t.size, "need at least 5 samples to fit a, b, c")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(y))):
        raise InputError("rate", "non-finite values", "time and rate must be finite")
    if np.any(np.diff(t) <= 0.0) or t[0] < 0.0:
        raise InputError("time", "non-increasing or negative values", "must increase from >= 0")
    return t, y


def point_schneider(
    time: np.ndarray, rate: np.ndarray, *, tail_fraction: float = 0.25
) -> SchneiderFit:
    """The thesis' point estimate of (a, b, c) from a wear-rate history (no interval).

    :math:`c` = mean rate over the last ``tail_fraction`` of the samples (steady state);
    the excess at the first sample :math:`e_0 = \\dot W(t_0) - c`;
    :math:`b = e_0 / \\int_{t_0} (\\dot W - c)\\,dt` (area of an exponential);
    :math:`a = e_0\\,e^{b t_0}` (back to t = 0).

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], increasing, >= 0.
    rate : numpy.ndarray
        Wear rate [m/s].
    tail_fraction : float
        Share of the last samples taken as steady state, in (0, 0.5].
    """
    t, y = _history(time, rate)
    frac = check_range("tail_fraction", tail_fraction, 0.0, 0.5, closed=False)
    tail = max(2, round(frac * t.size))
    c = float(np.mean(y[-tail:]))
    excess0 = float(y[0] - c)
    area = float(np.trapezoid(y - c, t))
    if excess0 <= 0.0 or area <= 0.0:
        raise InputError(
            "rate",
            excess0,
            "shows no running-in: the first rate must exceed the steady (tail) rate",
        )
    b = excess0 / area
    return SchneiderFit(a=excess0 * float(np.exp(b * t[0])), b=b, c=c)


def fit_schneider(
    time: np.ndarray,
    rate: np.ndarray,
    *,
    sigma: np.ndarray | float | None = None,
    confidence: float = 0.95,
) -> SchneiderFit:
    """Nonlinear least-squares fit of eq. (5.18) with covariance and t-based intervals.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], increasing, >= 0.
    rate : numpy.ndarray
        Measured wear rate [m/s].
    sigma : array or float, optional
        Standard deviation of each rate [m/s]. When given, the covariance uses it as absolute;
        otherwise it is scaled by the residual variance (``absolute_sigma=False``).
    confidence : float
        Level of the intervals, in (0, 1).
    """
    t, y = _history(time, rate)
    level = check_range("confidence", confidence, 0.0, 1.0, closed=False)
    t_scale = float(t[-1])
    y_scale = float(np.max(np.abs(y)))
    if t_scale <= 0.0 or y_scale <= 0.0:
        raise InputError("rate", y_scale, "must not be all zero")
    ts, ys = t / t_scale, y / y_scale
    try:
        start = point_schneider(ts, ys)
        p0 = [start.a, start.b, start.c]
    except InputError:
        p0 = [float(ys[0] - ys[-1]), 3.0, float(ys[-1])]
    if sigma is None:
        sig, absolute = None, False
    else:
        sig = np.broadcast_to(np.asarray(sigma, dtype=float), y.shape) / y_scale
        if np.any(sig <= 0.0) or not np.all(np.isfinite(sig)):
            raise InputError("sigma", "non-positive values", "must be > 0 m/s")
        absolute = True
    try:
        popt, pcov = optimize.curve_fit(
            schneider_rate, ts, ys, p0=p0, sigma=sig, absolute_sigma=absolute, maxfev=20000
        )
    except RuntimeError as exc:
        raise InputError("rate", "history", f"eq. (5.18) fit did not converge ({exc})") from None
    if not np.all(np.isfinite(pcov)):
        raise InputError("rate", "history", "does not determine a, b and c (no running-in?)")
    scale = np.array([y_scale, 1.0 / t_scale, y_scale])
    return SchneiderFit(
        a=float(popt[0] * scale[0]),
        b=float(popt[1] * scale[1]),
        c=float(popt[2] * scale[2]),
        covariance=pcov * np.outer(scale, scale),
        dof=t.size - 3,
        confidence=level,
    )


def _mapping(integrals: CycleWearIntegrals, geometry: RingGeometry) -> np.ndarray:
    """Factors of eqs. (5.21)-(5.23): [alpha/a, beta/b, gamma/c]."""
    if integrals.mean_wear_power <= 0.0:
        raise InputError(
            "cycle", 0.0, "has no mixed/boundary friction work: alpha and gamma are undefined"
        )
    k = geometry.face_area / integrals.mean_wear_power
    return np.array([k, 1.0 / integrals.mean_sliding_speed, k])


def coefficients_from_schneider(
    fit: SchneiderFit, *, integrals: CycleWearIntegrals, geometry: RingGeometry
) -> RunningInCoefficients:
    """Eqs. (5.21)-(5.23): map Schneider's (a, b, c) [SI] onto (alpha, beta, gamma)."""
    alpha, beta, gamma = (float(v) for v in _mapping(integrals, geometry) * fit.values)
    return RunningInCoefficients(alpha=alpha, beta=beta, gamma=gamma)


def schneider_from_coefficients(
    coefficients: RunningInCoefficients, *, integrals: CycleWearIntegrals, geometry: RingGeometry
) -> SchneiderFit:
    """Eqs. (5.21)-(5.23) inverted: the measured-rate fit (a, b, c) [SI] behind coefficients.

    :math:`a = \\alpha \\bar P_w / (\\pi D_r T_r)`, :math:`b = \\beta \\bar U_p`,
    :math:`c = \\gamma \\bar P_w / (\\pi D_r T_r)` with the friction work ``integrals`` the
    coefficients were calibrated on (a point estimate: no covariance).
    """
    a, b, c = (
        float(v)
        for v in np.array(list(coefficients.as_dict().values())) / _mapping(integrals, geometry)
    )
    return SchneiderFit(a=a, b=b, c=c)


def recalibrate(
    coefficients: RunningInCoefficients,
    *,
    calibrated_on: CycleWearIntegrals,
    target: CycleWearIntegrals,
    geometry: RingGeometry,
) -> RunningInCoefficients:
    """Coefficients that reproduce the same measured wear-rate history on other friction work.

    The history (a, b, c) behind ``coefficients`` is recovered on the friction work they were
    calibrated on (:func:`schneider_from_coefficients`) and mapped back through eqs.
    (5.21)-(5.23) on ``target``: alpha and gamma scale by the ratio of the two mean wear-active
    friction powers, beta by the ratio of the mean piston speeds (1 on the same cycle).
    """
    fit = schneider_from_coefficients(coefficients, integrals=calibrated_on, geometry=geometry)
    return coefficients_from_schneider(fit, integrals=target, geometry=geometry)


def calibrate(
    time: np.ndarray,
    rate: np.ndarray,
    *,
    integrals: CycleWearIntegrals,
    geometry: RingGeometry,
    sigma: np.ndarray | float | None = None,
    confidence: float = 0.95,
) -> CoefficientCalibration:
    """Both estimates of (alpha, beta, gamma) for one speed from a worn-width-rate history.

    Parameters
    ----------
    time, rate : numpy.ndarray
        Engine time [s] and measured worn-width rate [m/s] at that speed.
    integrals : CycleWearIntegrals
        The modelled cycle at the same speed (its wear-active friction power and mean speed).
    geometry : RingGeometry
        Ring diameter and thickness.
    sigma, confidence
        As in :func:`fit_schneider`.
    """
    fit = fit_schneider(time, rate, sigma=sigma, confidence=confidence)
    point = point_schneider(time, rate)
    factors = _mapping(integrals, geometry)
    fitted = coefficients_from_schneider(fit, integrals=integrals, geometry=geometry)
    centre = fitted.as_dict()
    half = fit.half_widths() * factors
    std = fit.std() * factors
    names = ("alpha", "beta", "gamma")
    return CoefficientCalibration(
        fitted=fitted,
        intervals={
            n: (centre[n] - float(h), centre[n] + float(h))
            for n, h in zip(names, half, strict=True)
        },
        std={n: float(s) for n, s in zip(names, std, strict=True)},
        point=coefficients_from_schneider(point, integrals=integrals, geometry=geometry),
        schneider_fit=fit,
        schneider_point=point,
        confidence=fit.confidence,
    )


def read_wear_rate_history(
    path: str | Path, *, field: str = "history"
) -> tuple[np.ndarray, np.ndarray]:
    """Read a CSV with header ``hours,wear_rate_m_per_h``; return time [s] and rate [m/s].

    Lines starting with ``#`` are comments. ``field`` names the input in error messages.
    """
    p = Path(path)
    try:
        with p.open(newline="", encoding="utf-8-sig") as fh:
            rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    except FileNotFoundError:
        raise InputError(field, str(p), "file not found") from None
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(
            field, str(p), f"is not a readable CSV text file ({exc.__class__.__name__})"
        ) from None
    header = [h.strip() for h in rows[0]] if rows else []
    if header[:2] != ["hours", "wear_rate_m_per_h"]:
        raise InputError(field, str(p), "CSV header must be 'hours,wear_rate_m_per_h'")
    try:
        data = np.array([[float(r[0]), float(r[1])] for r in rows[1:]])
    except (ValueError, IndexError):
        raise InputError(field, str(p), "every row needs two numbers: hours, m/h") from None
    if data.size == 0:
        raise InputError(field, str(p), "has no data rows")
    return data[:, 0] * SECONDS_PER_HOUR, data[:, 1] / SECONDS_PER_HOUR
