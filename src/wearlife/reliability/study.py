"""The probabilistic life of a finished sweep: sums, phase-seed scatter, analysis, budget.

One function, :func:`reliability_study`, joins the pieces ``wearlife reliability`` runs:

1. the exact sums :math:`V_1, V_2` over the sweep's states (:mod:`.aggregation`), with the wear
   coefficient by lubrication regime when ``[reliability.wear_regime] apply = true``, or
   (``response_surface = true``, a continuous climate) the means of a response surface over the
   climate, refused when its leave-one-out rms error exceeds
   ``response_surface_max_loo_error`` (:mod:`.response_surface`);
2. the phase-seed c.o.v. of the wear rate from the sweep's records;
3. Monte Carlo, FORM, R(t) and maintenance (:mod:`.probabilistic`);
4. the uncertainty budget (:mod:`.budget`);
5. in a machine of several seals, each seal's life and the machine's as a series system at the
   same input samples (:mod:`.series`), from the sweep's states.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from wearlife.config.long_term import ReliabilitySection
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.reliability.aggregation import (
    PhaseSeedScatter,
    aggregates,
    phase_seed_scatter,
    regime_factors,
    seal_aggregates,
    window_neighbours,
)
from wearlife.reliability.budget import uncertainty_budget
from wearlife.reliability.long_term import StateResult
from wearlife.reliability.probabilistic import LifeFunction, ReliabilityResult, analyse
from wearlife.reliability.response_surface import (
    fit_response_surface,
    sample_climate,
    surface_aggregates,
)
from wearlife.reliability.series import series_system
from wearlife.waves.scatter import ScatterDiagram, load_joint_model


@dataclass(frozen=True, kw_only=True)
class ReliabilityStudy:
    """Outcome of :func:`reliability_study`."""

    life: LifeFunction
    result: ReliabilityResult
    aggregates: dict
    scatter: PhaseSeedScatter
    budget: list[dict]
    seals: dict | None = None

    def summary(self, spec: ReliabilitySection) -> dict:
        """``reliability`` block of ``summary.json`` (``seals`` in a machine of several)."""
        return {
            **self.result.summary(spec),
            "phase_seed": self.scatter.summary(),
            "uncertainty_budget": self.budget,
            **({} if self.seals is None else {"seals": self.seals}),
        }


def _seals(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    factors: np.ndarray,
    life: LifeFunction,
    result: ReliabilityResult,
    spec: ReliabilitySection,
) -> dict | None:
    """The series system of a machine of several seals at the analysis' own input samples.

    Each seal's life function has its own sums from the sweep's states and the first seal's
    running-in time and phase-seed c.o.v.; None with one seal.
    """
    sums = seal_aggregates(diagram, results, factors)
    if sums is None:
        return None
    lives = {
        name: LifeFunction(
            sliding=v1,
            sealed_sliding=v2,
            running_in_time=life.running_in_time,
            phase_seed_cov=life.phase_seed_cov,
        ).hours(result.inputs)
        for name, (v1, v2) in sums.items()
    }
    out = series_system(lives, spec.times_hours, spec.target_reliability)
    for name, (v1, v2) in sums.items():
        out["by_component"][name] |= {"sliding": v1, "sealed_sliding": v2}
    return {"source": "sweep states", "samples": int(result.inputs.shape[0]), **out}


def _surface(
    cfg: Any,
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    spec: ReliabilitySection,
    resolve: Callable[[str], Path],
) -> tuple[float, float, dict]:
    if spec.wear_regime is not None and spec.wear_regime.apply:
        raise InputError(
            "reliability.response_surface",
            True,
            "cannot be combined with wear_regime.apply = true (the surface fits v and P v only)",
        )
    if cfg.long_term.survival_motion != "locked":
        raise InputError(
            "reliability.response_surface",
            True,
            'covers the operating states only: with survival_motion = "sliding" use the '
            "sweep's states (response_surface = false)",
        )
    surface = fit_response_surface(diagram, results, degree=spec.response_surface_degree)
    if surface.loo_rms_relative_error > spec.response_surface_max_loo_error:
        raise InputError(
            "reliability.response_surface",
            True,
            f"the surface's leave-one-out rms error {surface.loo_rms_relative_error:.3g} exceeds "
            f"response_surface_max_loo_error = {spec.response_surface_max_loo_error:g}: use the "
            "sweep's states (response_surface = false), another degree or a finer sweep",
        )
    lt = cfg.long_term
    joint = None
    if lt.joint_model is not None:
        joint = load_joint_model(None if lt.joint_model == "example" else resolve(lt.joint_model))
    rng = np.random.default_rng(spec.seed)
    hs, period = sample_climate(rng, spec.response_surface_samples, diagram, joint)
    v1, v2 = surface_aggregates(
        surface, hs, period, cut_in_hs=lt.cut_in_hs, survival_hs=lt.survival_hs
    )
    info = {
        "source": f"response surface fitted to the sweep (degree {surface.degree} in ln Hs, "
        "ln T), sampled over "
        + ("the joint model" if joint is not None else "the diagram's cells"),
        "surface_states_fitted": surface.states,
        "surface_degree": surface.degree,
        "surface_max_relative_error": surface.max_relative_error,
        "surface_rms_relative_error": surface.rms_relative_error,
        "surface_loo_max_relative_error": surface.loo_max_relative_error,
        "surface_loo_rms_relative_error": surface.loo_rms_relative_error,
        "surface_samples": spec.response_surface_samples,
    }
    return v1, v2, info


def reliability_study(
    cfg: Any,
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    resolve: Callable[[str], Path],
) -> ReliabilityStudy:
    """Probabilistic life and its uncertainty budget for a case and its finished sweep."""
    spec: ReliabilitySection = cfg.reliability
    t0 = cfg.wear.running_in_hours * SECONDS_PER_HOUR
    regime = spec.wear_regime
    ones = np.ones(len(results))
    by_regime = regime_factors(results, regime) if regime is not None else ones
    factors = by_regime if regime is not None and regime.apply else ones
    v1, v2 = aggregates(diagram, results, factors)
    info: dict = {"source": "sweep states", "sliding": v1, "sealed_sliding": v2}
    if regime is not None:
        q = diagram.probability
        w = np.array([r.wear_rate for r in results])
        info["wear_regime_applied"] = regime.apply
        info["wear_regime_mean_factor"] = (
            float(np.sum(q * w * by_regime) / np.sum(q * w)) if np.sum(q * w) > 0 else None
        )
    scatter = phase_seed_scatter(
        diagram,
        results,
        preload_pressure=spec.preload_pressure.nominal,
        pressure_coefficient=spec.pressure_coefficient.nominal,
        factors=factors,
    )
    cov = scatter.cov or 0.0
    states_life = LifeFunction(
        sliding=v1, sealed_sliding=v2, running_in_time=t0, phase_seed_cov=cov
    )
    life = states_life
    alternatives: dict[str, tuple[str, LifeFunction | None, str]] = {}
    if spec.response_surface:
        s1, s2, surface_info = _surface(cfg, diagram, results, spec, resolve)
        info = {
            **info,
            **surface_info,
            "sliding": s1,
            "sealed_sliding": s2,
            "sweep_sliding": v1,
            "sweep_sealed_sliding": v2,
        }
        life = LifeFunction(sliding=s1, sealed_sliding=s2, running_in_time=t0, phase_seed_cov=cov)
        alternatives["response surface"] = (
            "sensitivity",
            states_life,
            "exact sums minus surface",
        )
    result = analyse(life, spec)
    for name, keep in window_neighbours(diagram, results).items():
        a1, a2 = aggregates(diagram, results, factors, keep)
        alternatives[f"operating window: {name}"] = (
            "sensitivity",
            LifeFunction(sliding=a1, sealed_sliding=a2, running_in_time=t0, phase_seed_cov=cov)
            if a1 > 0 or a2 > 0
            else None,
            "that Hs bin left out of the sums",
        )
    alternatives["operating window: wider (survival one bin higher, cut-in one lower)"] = (
        "sensitivity",
        None,
        "not simulated: sweep with the wider window",
    )
    if regime is None:
        alternatives["wear-coefficient model"] = (
            "sensitivity",
            None,
            "one K everywhere; give [reliability.wear_regime]",
        )
    else:
        o1, o2 = aggregates(diagram, results, ones if regime.apply else by_regime)
        alternatives["wear-coefficient model"] = (
            "sensitivity",
            LifeFunction(sliding=o1, sealed_sliding=o2, running_in_time=t0, phase_seed_cov=cov),
            "one boundary K minus K by regime"
            if regime.apply
            else "K by lubrication regime minus one boundary K",
        )
    budget = uncertainty_budget(life, spec, result, alternatives=alternatives)
    return ReliabilityStudy(
        life=life,
        result=result,
        aggregates=info,
        scatter=scatter,
        budget=budget,
        seals=_seals(diagram, results, factors, life, result, spec),
    )
