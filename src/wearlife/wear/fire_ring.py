"""Fire-ring wear of the Diesel case: from one cycle per speed to wear over engine hours.

cycle per speed (U_p, F_f, lambda) -> per-cycle integrals -> running-in law with Table 4
coefficients -> wear rate over one cycle (thesis Figs. 5.2-5.5), worn width and mean rate vs
hours (figs. 5.6-5.7), time to a worn-width limit, coefficient table (Table 4) and the
uncertainty of alpha, beta, gamma and of the wear (eqs. 5.24-5.32).

:func:`diesel_wear` takes any objects with the attributes of the engine model's
``CycleResult`` (``time`` [s], ``piston_velocity`` [m/s], ``friction_force`` [N],
``film_parameter`` [-], ``speed_rpm``); it does not import the engine model.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np
import xarray as xr

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.wear.calibration import (
    calibrate,
    read_wear_rate_history,
    recalibrate,
    schneider_from_coefficients,
)
from wearlife.wear.mixed_regime_wear import (
    WEAR_LAWS,
    wear_integrals,
    worn_width_rate_continuous,
)
from wearlife.wear.running_in import (
    LAMBDA_HYDRODYNAMIC,
    CycleWearIntegrals,
    RingGeometry,
    RunningInCoefficients,
    accumulated_worn_width,
    mean_worn_width_rate,
    time_to_worn_width,
    wear_friction,
    worn_width_rate_over_cycle,
)
from wearlife.wear.uncertainty import propagate

if TYPE_CHECKING:  # pragma: no cover
    from wearlife.config.diesel import DieselCase

__all__ = [
    "COEFFICIENT_MODES",
    "TABLE4",
    "TABLE4_AVERAGE",
    "CycleLike",
    "DieselWear",
    "PerSpeedTrendWarning",
    "average_coefficients",
    "coefficient_table",
    "diesel_wear",
    "per_speed_trend",
    "ring_geometry",
    "wear_from_case",
]

#: The MSU thesis, Table 4: running-in coefficients per engine speed [rpm] (alpha, gamma [m^2/N];
#: beta [1/m]).
TABLE4: dict[int, RunningInCoefficients] = {
    1200: RunningInCoefficients(alpha=6.2e-16, beta=5.2e-7, gamma=1.3e-16),
    1500: RunningInCoefficients(alpha=7.7e-16, beta=6.2e-7, gamma=1.7e-16),
    1800: RunningInCoefficients(alpha=9.5e-16, beta=3.2e-7, gamma=2.6e-16),
    2100: RunningInCoefficients(alpha=22e-16, beta=4.9e-7, gamma=5.2e-16),
}
#: The MSU thesis, Table 4, "average coefficient" row: (mean, +- error) per coefficient [SI].
TABLE4_AVERAGE: dict[str, tuple[float, float]] = {
    "alpha": (11.3e-16, 5.7e-16),
    "beta": (4.9e-7, 1.0e-7),
    "gamma": (2.71e-16, 1.4e-16),
}
#: Fire ring of the 12.7 L Diesel (MSU thesis; bore 0.130 m, ring axial height 3.91 mm).
FIRE_RING = RingGeometry(diameter=0.130, thickness=3.91e-3)


class CycleLike(Protocol):
    """What the wear step reads from one simulated engine cycle."""

    time: np.ndarray
    piston_velocity: np.ndarray
    friction_force: np.ndarray
    film_parameter: np.ndarray
    speed_rpm: float


def coefficient_table(
    coefficients: Mapping[int, RunningInCoefficients] = TABLE4,
) -> dict:
    """Table 4 and its averages: per speed, recomputed mean and spread, the thesis' row.

    The thesis' errors (5.7, 1.0, 1.4) lie near the population standard deviation of the four
    speeds (6.3, 1.1, 1.5); both spreads are reported with the thesis' numbers beside them, and
    each speed is flagged inside/outside the thesis' band mean +- error.
    """
    speeds = sorted(coefficients)
    out: dict = {"speeds_rpm": speeds, "per_speed": {}, "average": {}}
    for s in speeds:
        out["per_speed"][str(s)] = coefficients[s].as_dict()
    for name in ("alpha", "beta", "gamma"):
        values = np.array([getattr(coefficients[s], name) for s in speeds])
        thesis_mean, thesis_err = TABLE4_AVERAGE[name]
        out["average"][name] = {
            "mean": float(values.mean()),
            "std_population": float(values.std(ddof=0)),
            "std_sample": float(values.std(ddof=1)) if values.size > 1 else 0.0,
            "thesis_mean": thesis_mean,
            "thesis_error": thesis_err,
            "inside_thesis_band": {
                str(s): bool(abs(v - thesis_mean) <= thesis_err)
                for s, v in zip(speeds, values, strict=True)
            },
        }
    return out


@dataclass(frozen=True, kw_only=True)
class SpeedWear:
    """Wear results of one engine speed."""

    speed_rpm: float
    coefficients: RunningInCoefficients
    integrals: CycleWearIntegrals
    crank_angle: np.ndarray  # [rad], the cycle's own samples
    rate_new: np.ndarray  # worn-width rate over the cycle, new ring [m/s]
    rate_steady: np.ndarray  # after running-in (gamma only) [m/s]
    life_hours: float | None  # None: limit not reached within the search horizon


@dataclass(frozen=True, kw_only=True)
class DieselWear:
    """Wear of the fire ring at every speed: summary numbers, a dataset and figures."""

    speeds: list[SpeedWear]
    geometry: RingGeometry
    hours: float
    limit: float
    hour_grid: np.ndarray
    summary: dict = field(repr=False)

    def cycle_dataset(self) -> xr.Dataset:
        """Worn-width rate over one cycle per speed, on (speed, crank_angle) [m/s].

        Same coordinates as the engine case's ``timeseries`` (the first cycle's crank angles;
        other speeds are interpolated onto them when their grids differ), so it merges there.
        """
        theta = self.speeds[0].crank_angle

        def on_grid(w: SpeedWear, values: np.ndarray) -> np.ndarray:
            if w.crank_angle.shape == theta.shape and np.allclose(w.crank_angle, theta):
                return values
            return np.interp(theta, w.crank_angle, values)

        dims = ("speed", "crank_angle")
        return xr.Dataset(
            {
                "worn_width_rate_new": (
                    dims,
                    np.array([on_grid(w, w.rate_new) for w in self.speeds]),
                ),
                "worn_width_rate_steady": (
                    dims,
                    np.array([on_grid(w, w.rate_steady) for w in self.speeds]),
                ),
            },
            coords={"speed": [w.speed_rpm for w in self.speeds], "crank_angle": theta},
        )

    def hours_dataset(self) -> xr.Dataset:
        """Worn width [m] and cycle-mean worn-width rate [m/s] on (speed, engine_hours)."""
        curves = {
            "worn_width": accumulated_worn_width,
            "mean_worn_width_rate": mean_worn_width_rate,
        }
        return xr.Dataset(
            {
                name: (
                    ("speed", "engine_hours"),
                    np.array(
                        [
                            curve(
                                self.hour_grid,
                                integrals=w.integrals,
                                coefficients=w.coefficients,
                                geometry=self.geometry,
                            )
                            for w in self.speeds
                        ]
                    ),
                )
                for name, curve in curves.items()
            },
            coords={"speed": [w.speed_rpm for w in self.speeds], "engine_hours": self.hour_grid},
        )


def _lookup(speed: float, table: Mapping, field: str):
    for s, value in table.items():
        if math.isclose(float(s), float(speed), rel_tol=1e-9):
            return value
    raise InputError(field, speed, f"no entry for this speed [rpm]; have {sorted(table)}")


def _coefficients_for(
    speed: float, coefficients: Mapping[int, RunningInCoefficients]
) -> RunningInCoefficients:
    return _lookup(speed, coefficients, "wear.alpha")


#: ``[wear] coefficients``: the thesis evaluates every speed with the average row of Table 4.
COEFFICIENT_MODES = ("average", "per_speed")


def average_coefficients(
    coefficients: Mapping[float, RunningInCoefficients],
) -> RunningInCoefficients:
    """One set for every speed: Table 4's printed average row, else the mean over the speeds.

    The MSU thesis (after eq. 5.32): "Ring wear rate at each engine speed is evaluated with the
    average coefficients shown in this table".
    """
    if coefficients is TABLE4:
        return RunningInCoefficients(**{k: v[0] for k, v in TABLE4_AVERAGE.items()})
    values = list(coefficients.values())
    return RunningInCoefficients(
        **{k: float(np.mean([getattr(c, k) for c in values])) for k in ("alpha", "beta", "gamma")}
    )


def _recalibration(
    speeds: list[float],
    per_speed: dict[float, RunningInCoefficients],
    calibrated_on: Mapping[float, CycleWearIntegrals],
    integrals: dict[float, CycleWearIntegrals],
    geometry: RingGeometry,
) -> tuple[dict[float, RunningInCoefficients], dict]:
    """Per-speed coefficients moved onto this model's friction work (same measured history)."""
    out: dict[float, RunningInCoefficients] = {}
    report: dict[str, dict] = {}
    per_h = SECONDS_PER_HOUR
    for n in speeds:
        source = _lookup(n, calibrated_on, "wear.calibrated_on")
        fit = schneider_from_coefficients(per_speed[n], integrals=source, geometry=geometry)
        out[n] = recalibrate(
            per_speed[n], calibrated_on=source, target=integrals[n], geometry=geometry
        )
        report[f"{n:g}"] = {
            "measured_fit": {
                "a_m_per_h": fit.a * per_h,
                "b_per_h": fit.b * per_h,
                "c_m_per_h": fit.c * per_h,
            },
            "calibrated_on_wear_power_W": source.mean_wear_power,
            "model_wear_power_W": integrals[n].mean_wear_power,
            "table_coefficients": per_speed[n].as_dict(),
            "recalibrated": out[n].as_dict(),
        }
    return out, report


class PerSpeedTrendWarning(UserWarning):
    """Per-speed coefficients give a steady wear rate that does not fall with speed."""


def per_speed_trend(
    per_speed: Mapping[float, RunningInCoefficients],
    integrals: Mapping[float, CycleWearIntegrals],
    geometry: RingGeometry,
) -> dict:
    """Steady rates of the per-speed coefficient sets and what a falling trend needs.

    Each per-speed set was fitted to the measured steady rate at its speed,
    :math:`c_i = \\gamma_i \\bar P_{w,i}/(\\pi D_r T_r)` (the thesis's eq. 5.23), and the
    measured rates fall with speed (the thesis's Fig. 5.8). On this model's wear power
    :math:`\\bar P_{w,i}` the rate falls from speed i to the next only if
    :math:`\\bar P_{w,i}/\\bar P_{w,i+1} > \\gamma_{i+1}/\\gamma_i`. Per step the wear-power
    ratio the model has, the ratio the coefficients need, and whether the rate falls.
    """
    speeds = sorted(integrals)
    rate = {
        n: per_speed[n].gamma * integrals[n].mean_wear_power / geometry.face_area for n in speeds
    }
    steps = []
    for a, b in itertools.pairwise(speeds):
        pa, pb = integrals[a].mean_wear_power, integrals[b].mean_wear_power
        steps.append(
            {
                "speeds_rpm": [a, b],
                "wear_power_ratio": pa / pb if pb > 0.0 else None,
                "needed_ratio": per_speed[b].gamma / per_speed[a].gamma
                if per_speed[a].gamma > 0.0
                else None,
                "falls": bool(rate[b] < rate[a]),
            }
        )
    return {
        "steady_rate_m_per_h": {f"{n:g}": rate[n] * SECONDS_PER_HOUR for n in speeds},
        "steps": steps,
        "falls_with_speed": all(s["falls"] for s in steps),
    }


def _warn_per_speed(trend: dict) -> None:
    """:class:`PerSpeedTrendWarning` when the per-speed steady rate does not fall with speed."""
    if trend["falls_with_speed"]:
        return
    rates = " / ".join(f"{r * 1e9:.3g}" for r in trend["steady_rate_m_per_h"].values())
    bad = [s for s in trend["steps"] if not s["falls"]]
    detail = "; ".join(
        f"{s['speeds_rpm'][0]:g} -> {s['speeds_rpm'][1]:g} rpm: wear power ratio "
        f"{s['wear_power_ratio']:.3g}, the gamma rows need more than {s['needed_ratio']:.3g}"
        for s in bad
        if s["wear_power_ratio"] is not None and s["needed_ratio"] is not None
    )
    warnings.warn(
        f"per-speed coefficients: the steady wear rate ({rates} nm/h over the speeds) does not "
        "fall with speed as the measured rates they were fitted to do; this model's friction "
        f"work falls too slowly ({detail}); coefficients = 'average' is the thesis's own "
        "evaluation (docs/diesel.md, section 3.3)",
        PerSpeedTrendWarning,
        stacklevel=3,
    )


def diesel_wear(
    cycles: Iterable[CycleLike],
    *,
    coefficients: Mapping[int, RunningInCoefficients] = TABLE4,
    mode: str = "average",
    calibrated_on: Mapping[float, CycleWearIntegrals] | None = None,
    geometry: RingGeometry = FIRE_RING,
    hours: float = 500.0,
    limit: float = 0.1e-3,
    lambda_hydrodynamic: float = LAMBDA_HYDRODYNAMIC,
    relative_uncertainty: float = 0.1,
    samples: int = 20_000,
    seed: int = 0,
    max_hours: float = 1.0e6,
    histories: Mapping[float, tuple[np.ndarray, np.ndarray]] | None = None,
    confidence: float = 0.95,
    wear_law: str = "continuous",
    floor_share: float = 0.5,
) -> DieselWear:
    """Fire-ring wear at every simulated speed.

    Parameters
    ----------
    cycles : iterable of CycleLike
        One simulated cycle per speed.
    coefficients : mapping
        Speed [rpm] -> running-in coefficients (default: the MSU thesis Table 4).
    mode : {"average", "per_speed"}
        ``average`` (the thesis' evaluation): every speed uses one set, Table 4's average row
        (or the mean of the per-speed sets); ``per_speed``: each speed its own set.
    calibrated_on : mapping, optional
        Speed [rpm] -> wear integrals of the friction work ``coefficients`` were calibrated on
        (Table 4: the thesis' friction rule on the same cycles). When the cycles carry another
        friction model, each speed's coefficients are recalibrated onto it so that both
        reproduce the same measured wear-rate history (:func:`wearlife.wear.calibration.
        recalibrate`), before averaging; the summary then has a ``recalibration`` block.
    geometry : RingGeometry
        Fire-ring diameter and axial height [m].
    hours : float
        Engine hours for ``wear_after_hours`` [h] and the end of the hour grid.
    limit : float
        Worn-width limit for ``life_hours`` [m] (assumed 0.1 mm by default: radial face wear
        that opens the ring gap by 2 pi x 0.1 mm = 0.63 mm; set it for the engine at hand).
    lambda_hydrodynamic : float
        Film parameter at and above which there is no wear [-].
    relative_uncertainty : float
        Relative error of every calibration input for the uncertainty block (seed: 10 %).
    samples, seed : int
        Monte Carlo samples and numpy seed.
    max_hours : float
        Horizon of the life search [h]; beyond it ``life_hours`` is null.
    histories : mapping, optional
        Speed [rpm] -> (time [s], worn-width rate [m/s]) measured at that speed. When given,
        the coefficients are fitted on each speed's cycle (eqs. 5.18, 5.21-5.23) instead of
        taken from ``coefficients``; the summary then has a ``calibration`` block per speed.
    confidence : float
        Level of the fitted intervals.
    wear_law : {"continuous", "thesis"}
        How the rate over one cycle is spread (:mod:`wearlife.wear.mixed_regime_wear`):
        ``continuous`` on the asperity contact plus a floor share ``floor_share``, ``thesis``
        on the friction work while :math:`\\lambda < \\lambda_h`. Both give the same cycle
        mean of their wear-active work (:func:`wearlife.wear.mixed_regime_wear.
        wear_integrals`: the continuous law's is the metal-contact part only).
    floor_share : float
        Film-independent share :math:`\\phi` of the steady rate (continuous law) [-].
    """
    if wear_law not in WEAR_LAWS:
        raise InputError("wear.wear_law", wear_law, f"must be one of {WEAR_LAWS}")
    if mode not in COEFFICIENT_MODES:
        raise InputError("wear.coefficients", mode, f"must be one of {COEFFICIENT_MODES}")
    cycles = list(cycles)
    if not cycles:
        raise InputError("cycles", [], "need at least one simulated cycle")
    integrals = {
        float(c.speed_rpm): wear_integrals(
            c, wear_law=wear_law, lambda_hydrodynamic=lambda_hydrodynamic
        )
        for c in cycles
    }
    speeds = list(integrals)
    calibrations: dict[str, dict] = {}
    per_speed: dict[float, RunningInCoefficients] = {}
    for n in speeds:
        if histories is None:
            per_speed[n] = _coefficients_for(n, coefficients)
            continue
        t, y = _lookup(n, histories, "wear.histories")
        cal = calibrate(t, y, integrals=integrals[n], geometry=geometry, confidence=confidence)
        per_speed[n] = cal.fitted
        calibrations[f"{n:g}"] = cal.as_dict()
    recalibration = None
    if calibrated_on is not None and histories is None:
        per_speed, recalibration = _recalibration(
            speeds, per_speed, calibrated_on, integrals, geometry
        )
    trend = per_speed_trend(per_speed, integrals, geometry) if len(speeds) > 1 else None
    if mode == "per_speed" and trend is not None:
        _warn_per_speed(trend)
    if mode == "average":  # over the whole table given, else over the speeds' own sets
        source = coefficients if histories is None and recalibration is None else per_speed
        used = dict.fromkeys(speeds, average_coefficients(source))
    else:
        used = per_speed
    results: list[SpeedWear] = []
    summaries: dict[str, dict] = {}
    for cycle in cycles:
        n = float(cycle.speed_rpm)
        coef = used[n]
        common_args = dict(
            piston_velocity=cycle.piston_velocity,
            friction_force=wear_friction(cycle),
            film_parameter=cycle.film_parameter,
            geometry=geometry,
            lambda_hydrodynamic=lambda_hydrodynamic,
        )
        if wear_law == "continuous" and hasattr(cycle, "boundary_friction"):
            spread = dict(
                piston_velocity=cycle.piston_velocity,
                boundary_friction=cycle.boundary_friction,
                wear_power_new=integrals[n].mean_wear_power,
                face_area=geometry.face_area,
                floor_share=floor_share,
            )
            rate_new = worn_width_rate_continuous(coefficient=coef.alpha + coef.gamma, **spread)
            rate_steady = worn_width_rate_continuous(coefficient=coef.gamma, **spread)
        else:
            rate_new = worn_width_rate_over_cycle(coefficients=coef, **common_args)
            steady = RunningInCoefficients(alpha=0.0, beta=coef.beta, gamma=coef.gamma)
            rate_steady = worn_width_rate_over_cycle(coefficients=steady, **common_args)
        try:
            life = time_to_worn_width(
                limit,
                integrals=integrals[n],
                coefficients=coef,
                geometry=geometry,
                max_hours=max_hours,
            )
        except InputError as exc:
            if exc.field != "limit" or "never reached" not in exc.allowed:
                raise
            life = None
        theta = getattr(cycle, "crank_angle", None)
        if theta is None:
            theta = (np.asarray(cycle.time) - cycle.time[0]) * 2.0 * math.pi * n / 60.0
        wear = SpeedWear(
            speed_rpm=n,
            coefficients=coef,
            integrals=integrals[n],
            crank_angle=np.asarray(theta, dtype=float),
            rate_new=rate_new,
            rate_steady=rate_steady,
            life_hours=life,
        )
        results.append(wear)
        summaries[f"{n:g}"] = _speed_summary(
            wear, geometry, hours, relative_uncertainty, samples, seed
        )
        if f"{n:g}" in calibrations:
            summaries[f"{n:g}"]["calibration"] = calibrations[f"{n:g}"]
    results.sort(key=lambda w: w.speed_rpm)
    if histories is not None:
        source = "fitted to wear-rate histories"
    elif coefficients is TABLE4:
        source = "Table 4 of the thesis"
    else:
        source = "case file"
    summary = {
        "hours": hours,
        "worn_width_limit": limit,
        "lambda_hydrodynamic": lambda_hydrodynamic,
        "ring": {"diameter": geometry.diameter, "thickness": geometry.thickness},
        "speeds": summaries,
        "coefficient_source": source,
        "wear_law": wear_law,
        "floor_share": floor_share,
        "coefficient_mode": mode,
        "coefficient_table": coefficient_table(per_speed),
        "table4": coefficient_table(TABLE4),
    }
    if trend is not None:
        summary["per_speed_trend"] = trend
    if recalibration is not None:
        summary["recalibration"] = recalibration
    return DieselWear(
        speeds=results,
        geometry=geometry,
        hours=hours,
        limit=limit,
        hour_grid=np.linspace(0.0, hours, 201),
        summary=summary,
    )


def _speed_summary(
    w: SpeedWear,
    geometry: RingGeometry,
    hours: float,
    relative: float,
    samples: int,
    seed: int,
) -> dict:
    kw = dict(integrals=w.integrals, coefficients=w.coefficients, geometry=geometry)
    width = float(accumulated_worn_width(hours, **kw))
    per_h = SECONDS_PER_HOUR
    steady_per_cycle = w.coefficients.gamma * w.integrals.wear_work / geometry.face_area
    out = {
        **w.coefficients.as_dict(),
        "wear_after_hours": {
            "hours": hours,
            "worn_width": width,
            "worn_volume": width * geometry.face_area,
        },
        "life_hours": w.life_hours,
        "cycle": {
            "period": w.integrals.period,
            "wear_work_per_cycle": w.integrals.wear_work,
            "mean_wear_power": w.integrals.mean_wear_power,
            "mean_piston_speed": w.integrals.mean_sliding_speed,
            "worn_width_per_cycle_steady": steady_per_cycle,
        },
        "worn_width_rate_m_per_h": {
            "cycle_peak_new": float(w.rate_new.max()) * per_h,
            "cycle_peak_steady": float(w.rate_steady.max()) * per_h,
            "mean_at_0h": float(mean_worn_width_rate(0.0, **kw)) * per_h,
            "mean_at_hours": float(mean_worn_width_rate(hours, **kw)) * per_h,
            "steady": w.coefficients.gamma
            * w.integrals.mean_wear_power
            / geometry.face_area
            * per_h,
        },
    }
    if w.life_hours is None:
        steady = out["worn_width_rate_m_per_h"]["steady"]
        out["life_not_reached"] = {
            "reason": (
                f"the worn width stays below the limit: steady rate {steady * 1e9:.3g} nm/h "
                f"(mean wear-active friction power {w.integrals.mean_wear_power:.3g} W)"
            ),
            "steady_rate_m_per_h": steady,
        }
    c = w.coefficients
    if w.integrals.mean_wear_power > 0.0 and min(c.alpha, c.beta, c.gamma) > 0.0 and relative > 0:
        out["uncertainty"] = propagate(
            c,
            integrals=w.integrals,
            geometry=geometry,
            hours=hours,
            relative=relative,
            samples=samples,
            seed=seed,
        )
    return out


def wear_from_case(
    cfg: DieselCase,
    cycles: list[CycleLike],
    resolve,
    *,
    calibrated_on: Mapping[float, CycleWearIntegrals] | None = None,
    uncertainty: bool = True,
) -> DieselWear:
    """The wear block of a validated ``diesel`` case from its simulated cycles.

    ``resolve`` turns a path in the case file into an absolute path
    (``LoadedCase.resolve``). ``calibrated_on``: the thesis-rule wear integrals of the same
    cycles when they carry another friction model (see :func:`diesel_wear`);
    ``uncertainty=False`` skips the Monte Carlo block.
    """
    w = cfg.wear
    speeds = cfg.engine.speeds_rpm
    coefficients: Mapping[float, RunningInCoefficients] = TABLE4
    if w.alpha is not None:
        coefficients = {
            s: RunningInCoefficients(alpha=a, beta=b, gamma=g)
            for s, a, b, g in zip(speeds, w.alpha, w.beta, w.gamma, strict=True)
        }
    histories = None
    if w.histories is not None:
        histories = {
            s: read_wear_rate_history(resolve(p)) for s, p in zip(speeds, w.histories, strict=True)
        }
    return diesel_wear(
        cycles,
        coefficients=coefficients,
        mode=w.coefficients,
        calibrated_on=calibrated_on,
        geometry=ring_geometry(cfg),
        hours=w.hours,
        limit=w.worn_width_limit,
        lambda_hydrodynamic=cfg.lubrication.lambda_hydrodynamic,
        relative_uncertainty=w.relative_uncertainty if uncertainty else 0.0,
        samples=w.monte_carlo_samples,
        seed=w.seed,
        max_hours=w.max_hours,
        histories=histories,
        confidence=w.confidence,
        wear_law=w.wear_law,
        floor_share=w.floor_share,
    )


def ring_geometry(cfg: DieselCase) -> RingGeometry:
    """Face that carries the worn volume (eq. 5.19): bore and fire-ring axial height."""
    return RingGeometry(diameter=cfg.engine.bore, thickness=cfg.fire_ring.height)
