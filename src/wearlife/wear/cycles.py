"""Turning points, motion amplitudes and sliding statistics of a reciprocating motion record.

Yang, Hals & Moan (Yang, Hals & Moan), eqs. (19)-(20): the sliding distance of a ring over a time
:math:`T_w` is

.. math:: x = N_T\\,E[s] = T_w\\,E[s]\\,\\nu ,

where the motion amplitudes :math:`s` are the distances travelled between adjacent turning
points (local extremes) of the position, :math:`N_T` is the number of amplitudes and
:math:`\\nu = N_T / T_w` their mean frequency. :math:`E[s]\\,\\nu` is the mean sliding speed.

Conventions
-----------
* A *turning point* is an interior reversal of the position confirmed by a hysteresis of
  ``threshold`` metres: the motion must come back by more than ``threshold`` from a candidate
  extreme before that extreme counts. ``threshold = 0`` keeps every strict reversal, which is
  what ``rainflow.reversals`` returns (without its first and last point).
* The first and last samples are never turning points: the path from the first sample to the
  first turning point and from the last turning point to the last sample are *partial*
  amplitudes. They count in the sliding distance but not in :math:`E[s]` and :math:`\\nu`,
  which use complete amplitudes only (between the first and last turning point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.errors import InputError, check_nonnegative


@njit(cache=True)
def _turning_point_kernel(x: np.ndarray, threshold: float) -> np.ndarray:  # pragma: no cover
    n = x.size
    out = np.empty(n, dtype=np.int64)
    count = 0
    if n < 3:
        return out[:0]
    imin = 0
    imax = 0
    direction = 0  # +1 rising towards a maximum, -1 falling towards a minimum
    cand = 0
    for i in range(1, n):
        xi = x[i]
        if direction == 0:
            if xi > x[imax]:
                imax = i
            if xi < x[imin]:
                imin = i
            if x[imax] - x[imin] > threshold:
                # the extreme reached first is where the motion started; if it is interior
                # and the motion reversed from it, it is a turning point
                if imin < imax:
                    first = imin
                    direction = 1
                    cand = imax
                else:
                    first = imax
                    direction = -1
                    cand = imin
                if first > 0:
                    out[count] = first
                    count += 1
        elif direction == 1:
            if xi > x[cand]:
                cand = i
            elif x[cand] - xi > threshold:
                out[count] = cand
                count += 1
                direction = -1
                cand = i
        else:
            if xi < x[cand]:
                cand = i
            elif xi - x[cand] > threshold:
                out[count] = cand
                count += 1
                direction = 1
                cand = i
    return out[:count]


@njit(cache=True)
def _cumulative_distance_kernel(
    x: np.ndarray, anchors: np.ndarray
) -> np.ndarray:  # pragma: no cover
    n = x.size
    dist = np.zeros(n)
    for k in range(anchors.size - 1):
        a = anchors[k]
        b = anchors[k + 1]
        seg = abs(x[b] - x[a])
        running = 0.0
        for j in range(a + 1, b + 1):
            d = abs(x[j] - x[a])
            if d > seg:
                d = seg
            if d > running:
                running = d
            dist[j] = dist[a] + running
    return dist


def _as_record(position: np.ndarray, name: str = "position") -> np.ndarray:
    x = np.asarray(position, dtype=float)
    if x.ndim != 1:
        raise InputError(name, f"array of shape {x.shape}", "must be one-dimensional")
    if not np.all(np.isfinite(x)):
        bad = int(np.flatnonzero(~np.isfinite(x))[0])
        raise InputError(f"{name}[{bad}]", float(x[bad]), "must be finite (no NaN or inf)")
    return np.ascontiguousarray(x)


def turning_points(position: np.ndarray, threshold: float = 0.0) -> np.ndarray:
    """Indices of the interior turning points of a position record.

    Parameters
    ----------
    position : numpy.ndarray
        Position samples [m], one-dimensional.
    threshold : float, default 0
        Hysteresis [m]: a reversal counts only once the motion has come back by more than this
        from the candidate extreme. Use it to drop numerical noise.

    Returns
    -------
    numpy.ndarray of int
        Increasing indices into ``position``; alternately maxima and minima.
    """
    x = _as_record(position)
    thr = check_nonnegative("threshold", threshold, "m")
    return _turning_point_kernel(x, thr)


def motion_amplitudes(position: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """Motion amplitudes :math:`s_k = |X(t_{k+1}) - X(t_k)|` between adjacent turning points [m]."""
    x = _as_record(position)
    return np.abs(np.diff(x[np.asarray(indices, dtype=np.int64)]))


def cumulative_sliding_distance(position: np.ndarray, threshold: float = 0.0) -> np.ndarray:
    """Sliding distance accumulated from the first sample to each sample [m].

    The path is taken as monotone between the record's end points and its turning points
    (found with ``threshold``), so noise below the threshold adds no distance. With
    ``threshold = 0`` the result is the cumulative total variation of the record.
    """
    x = _as_record(position)
    tp = turning_points(x, threshold)
    anchors = np.concatenate(([0], tp, [x.size - 1])).astype(np.int64)
    return _cumulative_distance_kernel(x, anchors)


@dataclass(frozen=True, kw_only=True)
class SlidingStatistics:
    """Sliding statistics of a motion record over a time window (Yang, Hals & Moan, eqs. 19-20).

    Attributes
    ----------
    duration : float
        Length of the analysed window :math:`T_w` [s].
    sliding_distance : float
        Distance slid in the window [m] (including the partial amplitudes at its ends).
    turning_points : int
        Number of interior turning points in the window.
    mean_amplitude : float
        :math:`E[s]`, mean complete motion amplitude [m].
    mean_frequency : float
        :math:`\\nu`, amplitudes (half cycles) per second [1/s].
    mean_speed : float
        :math:`E[s]\\,\\nu`, mean sliding speed [m/s] (eq. 20).
    distance_rate : float
        ``sliding_distance / duration`` [m/s]; equals ``mean_speed`` up to end effects.
    amplitudes : numpy.ndarray
        The complete motion amplitudes :math:`s` [m].
    """

    duration: float
    sliding_distance: float
    turning_points: int
    mean_amplitude: float
    mean_frequency: float
    mean_speed: float
    distance_rate: float
    amplitudes: np.ndarray


def _as_time(time: np.ndarray, n: int) -> np.ndarray:
    t = np.asarray(time, dtype=float)
    if t.shape != (n,):
        raise InputError(
            "time", f"array of shape {t.shape}", f"must have the shape ({n},) of position"
        )
    if not np.all(np.isfinite(t)):
        raise InputError("time", "non-finite values", "must be finite")
    steps = np.diff(t)
    if steps.size and np.min(steps) <= 0.0:
        bad = int(np.argmin(steps))
        raise InputError(f"time[{bad + 1}]", float(t[bad + 1]), "time must increase strictly")
    return t


def select_window(time: np.ndarray, window: tuple[float, float] | None) -> slice:
    """Slice of samples with ``window[0] <= t <= window[1]`` (the whole record when None)."""
    if window is None:
        return slice(0, time.size)
    start, stop = float(window[0]), float(window[1])
    if not stop > start:
        raise InputError("window", (start, stop), "must be (start, stop) with stop > start [s]")
    if start < time[0] - 1e-9 or stop > time[-1] + 1e-9:
        raise InputError(
            "window", (start, stop), f"must lie inside the record [{time[0]:g}, {time[-1]:g}] s"
        )
    i0 = int(np.searchsorted(time, start, side="left"))
    i1 = int(np.searchsorted(time, stop, side="right"))
    return slice(i0, i1)


def sliding_statistics(
    time: np.ndarray,
    position: np.ndarray,
    *,
    threshold: float = 0.0,
    window: tuple[float, float] | None = None,
) -> SlidingStatistics:
    """Turning-point statistics and mean sliding speed of a motion record.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], strictly increasing (need not be uniform).
    position : numpy.ndarray
        Ring position relative to the bore [m].
    threshold : float, default 0
        Turning-point hysteresis [m], see :func:`turning_points`.
    window : (float, float), optional
        Analyse only ``window[0] <= t <= window[1]`` [s] (Yang, Hals & Moan uses 200-1400 s).

    Returns
    -------
    SlidingStatistics

    Raises
    ------
    InputError
        If the record is malformed, or has fewer than two turning points in the window (no
        complete amplitude, so :math:`E[s]` and :math:`\\nu` are undefined).
    """
    x_all = _as_record(position)
    t_all = _as_time(time, x_all.size)
    sel = select_window(t_all, window)
    t, x = t_all[sel], x_all[sel]
    if x.size < 3:
        raise InputError("window", window, "must contain at least 3 samples")
    tp = turning_points(x, threshold)
    if tp.size < 2:
        raise InputError(
            "position",
            f"{tp.size} turning point(s)",
            "the record needs at least two turning points above the amplitude threshold "
            f"({threshold:g} m) to define a motion amplitude",
        )
    s = motion_amplitudes(x, tp)
    anchors = np.concatenate(([0], tp, [x.size - 1]))
    distance = float(np.sum(np.abs(np.diff(x[anchors]))))
    duration = float(t[-1] - t[0])
    mean_amplitude = float(np.mean(s))
    mean_frequency = float(s.size / (t[tp[-1]] - t[tp[0]]))
    return SlidingStatistics(
        duration=duration,
        sliding_distance=distance,
        turning_points=int(tp.size),
        mean_amplitude=mean_amplitude,
        mean_frequency=mean_frequency,
        mean_speed=mean_amplitude * mean_frequency,
        distance_rate=distance / duration,
        amplitudes=s,
    )
