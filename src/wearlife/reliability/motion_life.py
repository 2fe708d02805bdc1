"""Sliding, contact pressure, wear and life of a ring/seal motion record (Yang, Hals & Moan).

record (time, position[, normal force]) -> sliding statistics (turning points, E[s], nu)
-> contact pressure -> Archard wear depth vs time -> time to the wear limit (eq. 24).

:func:`analyse_motion` is the analysis every case that produces a ring motion ends with (the
WEC simulations, the ``wear_record`` case of a measured record).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from wearlife.config.record import AnalysisSection, WearSection
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.plots import motion as plots
from wearlife.reliability.life import LifeEstimate, time_to_wear_limit
from wearlife.reliability.long_term import SEAL_WEAR_RATE, StateResult
from wearlife.results import annotate
from wearlife.stats import moments
from wearlife.wear.archard import wear_depth_history
from wearlife.wear.cycles import (
    SlidingStatistics,
    cumulative_sliding_distance,
    select_window,
    sliding_statistics,
    turning_points,
)
from wearlife.wear.motion import SlidingFit, fit_sliding_speed

__all__ = ["SEAL_WEAR_RATE", "MotionWearAnalysis", "analyse_motion", "seals_summary"]


@dataclass(frozen=True, kw_only=True)
class MotionWearAnalysis:
    """Sliding statistics, wear history and life of one motion record."""

    sliding: SlidingStatistics
    fit: SlidingFit
    life: LifeEstimate
    contact_pressure: float
    mean_abs_velocity: float
    statistics: dict[str, dict[str, float]]
    timeseries: xr.Dataset
    wear: WearSection

    def summary(self) -> dict:
        """Summary numbers (see the README's summary.json keys)."""
        s = self.sliding
        ds = self.timeseries
        return {
            "sliding": {
                "mean_speed": s.mean_speed,
                "turning_points": s.turning_points,
                "mean_amplitude": s.mean_amplitude,
                "mean_frequency": s.mean_frequency,
                "sliding_distance": s.sliding_distance,
                "distance_rate": s.distance_rate,
                "mean_abs_velocity": self.mean_abs_velocity,
                "fit_speed": self.fit.slope,
                "fit_speed_ci": list(self.fit.slope_ci),
                "fit_confidence": self.fit.confidence,
                "amplitude_threshold": self.wear.amplitude_threshold,
            },
            "statistics": self.statistics,
            "wear": {
                "wear_coefficient": self.wear.wear_coefficient,
                "contact_pressure": self.contact_pressure,
                "wear_rate_m_per_s": self.life.wear_rate,
                "depth_over_window": float(
                    ds["wear_depth"].values[-1] - ds["wear_depth"].values[0]
                ),
            },
            "life": {
                **self.life.as_dict(),
                "allowed_wear": self.wear.allowed_wear,
                "running_in_hours": self.wear.running_in_hours,
                "sliding_speed_used": s.mean_speed,
            },
        }

    def state_result(self, *, mean_sealed_pressure: float = 0.0) -> StateResult:
        """The per-sea-state result of this record, for long-term sweeps.

        Parameters
        ----------
        mean_sealed_pressure : float, default 0
            Sealed pressure P [Pa] with p = p_pre + c P, for the probabilistic life.
        """
        return StateResult(
            mean_sliding_speed=self.sliding.mean_speed,
            mean_contact_pressure=self.contact_pressure,
            wear_rate=self.life.wear_rate,
            mean_sealed_pressure=mean_sealed_pressure,
            extras={
                "mean_abs_velocity": self.mean_abs_velocity,
                "turning_points": float(self.sliding.turning_points),
                "fit_speed": self.fit.slope,
            },
        )

    def figures(self) -> dict:
        """Figure factories for the standard wear plots."""
        ds = self.timeseries
        return {
            "position_turning_points": lambda: plots.position_with_turning_points(ds),
            "sliding_distance_fit": lambda: plots.sliding_distance_fit(self.fit),
            "amplitude_histogram": lambda: plots.amplitude_histogram(self.sliding.amplitudes),
            "wear_depth": lambda: plots.wear_depth(ds),
        }


def analyse_motion(
    time: np.ndarray,
    position: np.ndarray,
    wear: WearSection,
    analysis: AnalysisSection,
    *,
    normal_force: np.ndarray | None = None,
    velocity: np.ndarray | None = None,
) -> MotionWearAnalysis:
    """Run the wear-and-life chain on a motion record over the statistics window.

    Parameters
    ----------
    time, position : numpy.ndarray
        Record [s], [m].
    wear, analysis : WearSection, AnalysisSection
        Validated wear and analysis settings.
    normal_force : numpy.ndarray, optional
        Seal normal force per sample [N]; with ``wear.contact_area`` it gives p(t) = N(t)/A.
    velocity : numpy.ndarray, optional
        Sliding velocity per sample [m/s]; differentiated from position when absent.
    """
    stats = sliding_statistics(
        time, position, threshold=wear.amplitude_threshold, window=analysis.window
    )
    sel = select_window(np.asarray(time, dtype=float), analysis.window)
    t = np.asarray(time, dtype=float)[sel]
    x = np.asarray(position, dtype=float)[sel]
    v = np.gradient(x, t) if velocity is None else np.asarray(velocity, dtype=float)[sel]
    force = None if normal_force is None else np.asarray(normal_force, dtype=float)[sel]
    if force is None and wear.normal_force is not None:
        force = np.full_like(t, wear.normal_force)

    if wear.contact_pressure is not None:
        pressure = np.full_like(t, wear.contact_pressure)
    else:
        if force is None:
            raise InputError(
                "wear.normal_force",
                None,
                "required with contact_area when the record has no normal-force column [N]",
            )
        pressure = force / wear.contact_area
    distance = cumulative_sliding_distance(x, wear.amplitude_threshold)
    depth = wear_depth_history(
        distance, wear.wear_coefficient, pressure, initial_depth=wear.running_in_depth
    )
    mean_pressure = float(np.mean(pressure))
    life = time_to_wear_limit(
        allowed_wear=wear.allowed_wear,
        wear_coefficient=wear.wear_coefficient,
        contact_pressure=mean_pressure,
        sliding_speed=stats.mean_speed,
        running_in_time=wear.running_in_hours * SECONDS_PER_HOUR,
    )
    fit = fit_sliding_speed(
        t, distance, interval=analysis.fit_interval, confidence=analysis.fit_confidence
    )
    marks = np.zeros(t.size, dtype=np.int8)
    marks[turning_points(x, wear.amplitude_threshold)] = 1
    data = {
        "position": ("time", x),
        "velocity": ("time", v),
        "sliding_distance": ("time", distance),
        "wear_depth": ("time", depth),
        "contact_pressure": ("time", pressure),
        "turning_point": ("time", marks),
    }
    # no CoV for the oscillating position and velocity (mean ~ 0): std / |mean| means nothing
    statistics = {"position": moments(x, with_cov=False), "velocity": moments(v, with_cov=False)}
    if force is not None:
        data["normal_force"] = ("time", force)
        statistics["normal_force"] = moments(force)
    ds = annotate(xr.Dataset(data, coords={"time": t}))
    return MotionWearAnalysis(
        sliding=stats,
        fit=fit,
        life=life,
        contact_pressure=mean_pressure,
        mean_abs_velocity=float(np.mean(np.abs(v))),
        statistics=statistics,
        timeseries=ds,
        wear=wear,
    )


def seals_summary(analyses: dict[str, MotionWearAnalysis]) -> dict:
    r"""Sliding, normal force, wear rate and life of each seal of a machine; its life the shortest.

    A machine of several cylinders wears out when its first seal reaches the wear limit, so its
    life is :math:`\min_k T_k` over the seals' lives :math:`T_k = \Delta h / (K p_k v_k) + t_0`
    (Yang, Hals & Moan eq. 24, each on its own cylinder's stroke).

    Parameters
    ----------
    analyses : dict of str to MotionWearAnalysis
        One per seal, keyed by the component that carries it (at least one).
    """
    if not analyses:
        raise InputError("wear", None, "no component of the machine carries a seal")
    by = {
        name: {
            "mean_sliding_speed": a.sliding.mean_speed,
            "mean_abs_velocity": a.mean_abs_velocity,
            "turning_points": a.sliding.turning_points,
            "normal_force": {k: a.statistics["normal_force"][k] for k in ("mean", "std", "max")}
            if "normal_force" in a.statistics
            else None,
            "contact_pressure": a.contact_pressure,
            "wear_rate_m_per_s": a.life.wear_rate,
            "life_hours": a.life.hours,
        }
        for name, a in analyses.items()
    }
    limiting = min(by, key=lambda n: by[n]["life_hours"])
    return {
        "by_component": by,
        "machine_life_hours": by[limiting]["life_hours"],
        "limiting_component": limiting,
    }
