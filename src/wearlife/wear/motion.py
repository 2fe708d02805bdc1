"""The mean sliding speed of a ring/seal motion record as a fitted line (Yang, Hals & Moan).

The cumulative sliding distance, sampled every ``interval`` seconds, fitted with a straight
line whose slope is the mean sliding speed E[s] nu (the paper's Fig. 10), with a confidence
interval. The whole chain on a record (sliding, pressure, wear, life) is
:func:`wearlife.reliability.motion_life.analyse_motion`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats as sps

from wearlife.errors import InputError

__all__ = ["SlidingFit", "fit_sliding_speed"]


@dataclass(frozen=True, kw_only=True)
class SlidingFit:
    """Linear fit of the sliding distance sampled every ``interval`` s (Yang, Hals & Moan Fig. 10).

    Attributes
    ----------
    times, distances : numpy.ndarray
        The sampled points [s], [m].
    slope : float
        Fitted mean sliding speed [m/s].
    slope_ci : (float, float)
        Confidence interval of the slope [m/s] at ``confidence``.
    confidence : float
        Confidence level of ``slope_ci``.
    """

    times: np.ndarray
    distances: np.ndarray
    intercept: float
    slope: float
    slope_ci: tuple[float, float]
    confidence: float


def fit_sliding_speed(
    time: np.ndarray, distance: np.ndarray, *, interval: float, confidence: float = 0.95
) -> SlidingFit:
    """Least-squares line through the sliding distance at every ``interval`` seconds.

    Raises
    ------
    InputError
        When ``interval`` is shorter than the record's mean sample interval (more fit points
        than samples: no information gained, memory without bound).
    """
    spacing = float(time[-1] - time[0]) / max(time.size - 1, 1)
    if interval < spacing:
        raise InputError(
            "analysis.fit_interval",
            interval,
            f"must be >= the record's sample interval {spacing:.4g} s",
        )
    grid = np.arange(time[0], time[-1] + 1e-9 * interval, interval)
    if grid.size < 3:
        grid = np.linspace(time[0], time[-1], 3)
    sampled = np.interp(grid, time, distance)
    fit = sps.linregress(grid, sampled)
    dof = grid.size - 2
    half = float(sps.t.ppf(0.5 + confidence / 2.0, dof) * fit.stderr) if dof > 0 else 0.0
    return SlidingFit(
        times=grid,
        distances=sampled,
        intercept=float(fit.intercept),
        slope=float(fit.slope),
        slope_ci=(float(fit.slope) - half, float(fit.slope) + half),
        confidence=confidence,
    )
