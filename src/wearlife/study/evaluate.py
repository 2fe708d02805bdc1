"""Every design of a study over the climate: its sea states, then its metrics.

The sea states of all designs run as one map (:func:`wearlife.sweep.engine.run_sweep`), one
file per state and record, ``states/design_DDD_state_NNNNN.json``: the same tasks, seeds and
fingerprints as ``wearlife sweep`` of the design's case (:func:`wearlife.sweep.states.
state_task`), so a killed study loses only the states that were running and a resumed one
recomputes none of the others. With ``seeds_per_state > 1`` a second pass adds the further
records of each design's largest contributors, as the sweep does.

:func:`design_metrics` is the one place that turns a design's states into its metrics, with
the functions ``wearlife sweep`` and ``wearlife reliability`` call: survival motion and
infeasible states (:mod:`wearlife.reliability.infeasible`), the long-term life (Yang, Hals &
Moan eq. 24 over the climate, :mod:`wearlife.reliability.long_term`), end-stop contacts per
year (:mod:`wearlife.reliability.extremes`) and the probabilistic life
(:func:`wearlife.reliability.study.reliability_study`). The climate-mean power of state
powers :math:`P_i` (zero outside the operating window) is :math:`\\bar P = \\sum_i q_i P_i` and
the annual energy :math:`E = \\bar P\\,T_{year}` (Julian year).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wearlife.constants import SECONDS_PER_HOUR, SECONDS_PER_YEAR
from wearlife.errors import InputError
from wearlife.reliability.extremes import climate_extremes
from wearlife.reliability.infeasible import declare_infeasible
from wearlife.reliability.long_term import (
    StateResult,
    combine_replicates,
    long_term_life,
    operates,
)
from wearlife.reliability.operating_window import survival_result, with_survival_motion
from wearlife.reliability.probabilistic import life_quantile
from wearlife.reliability.study import reliability_study
from wearlife.study.designs import Design
from wearlife.sweep.engine import SweepTask, run_sweep, shared_cluster
from wearlife.sweep.registry import state_model_for
from wearlife.sweep.states import (
    STATES_DIR,
    evaluate_state,
    replicated_indices,
    state_task,
    swept_config,
)
from wearlife.waves.scatter import ScatterDiagram

#: State-result extras of the mean absorbed and generator power [W].
POWER_EXTRAS = {"absorbed_power": "absorbed_mean_power", "generator_power": "generator_mean_power"}
#: Reliability the ``life_r90_hours`` metric is the life at.
R90 = 0.9


@dataclass(frozen=True)
class DesignStates:
    """The states of one design, as :func:`wearlife.sweep.states.sweep_sea_states` gives them.

    Attributes
    ----------
    results : list of StateResult
        One per sea state (mean over its records).
    seconds : float
        Model time of the design's records [s] (as stored).
    computed : int
        Records computed in this call (the rest were resumed).
    records : int
        Records of the design in all.
    """

    results: list[StateResult]
    seconds: float
    computed: int
    records: int


def _tasks(design: Design, diagram: ScatterDiagram, replicate: int, states: Sequence[int]):
    cfg = design.case.config
    lt = cfg.long_term
    config = swept_config(cfg, lt.random_spacing) if lt.random_spacing is not None else cfg
    model = state_model_for(design.case.kind)
    sea_states = list(diagram.states())
    for i in states:
        ss = sea_states[i]
        on = replicate > 0 or operates(ss.hs, lt.cut_in_hs, lt.survival_hs)
        t = state_task(model, config, ss, index=i, replicate=replicate, seed=lt.seed, operating=on)
        yield (
            i,
            SweepTask(key=f"{design.key}_{t.key}", payload=t.payload, fingerprint=t.fingerprint),
        )


def sweep_designs(
    designs: Sequence[Design],
    diagrams: Sequence[ScatterDiagram],
    outdir: Path,
    *,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
) -> list[DesignStates]:
    """Run every sea state of every design; per-record files in ``outdir/states``."""
    folder = outdir / STATES_DIR
    kw = dict(workers=workers, scheduler=scheduler, resume=resume, progress=progress)
    first_tasks = [
        list(_tasks(d, diagram, 0, range(diagram.size)))
        for d, diagram in zip(designs, diagrams, strict=True)
    ]
    with shared_cluster(workers) as cluster:
        first = run_sweep(
            evaluate_state,
            [t for tasks in first_tasks for _, t in tasks],
            folder,
            description="designs x sea states",
            cluster=cluster,
            **kw,
        )
        firsts = [
            [StateResult.from_dict(first[t.key]["result"]) for _, t in tasks]
            for tasks in first_tasks
        ]
        extra_tasks = []
        for d, diagram, results in zip(designs, diagrams, firsts, strict=True):
            lt = d.case.config.long_term
            chosen = (
                replicated_indices(diagram, results, lt.replicated_states)
                if lt.seeds_per_state > 1
                else []
            )
            extra_tasks.append(
                [it for j in range(1, lt.seeds_per_state) for it in _tasks(d, diagram, j, chosen)]
            )
        flat = [t for tasks in extra_tasks for _, t in tasks]
        more = (
            run_sweep(evaluate_state, flat, folder, description="more seeds", cluster=cluster, **kw)
            if flat
            else {}
        )
    out = []
    for tasks, extra, results in zip(first_tasks, extra_tasks, firsts, strict=True):
        by_state = {i: [r] for i, r in enumerate(results)}
        records = [first[t.key] for _, t in tasks]
        for i, t in extra:
            by_state[i].append(StateResult.from_dict(more[t.key]["result"]))
            records.append(more[t.key])
        out.append(
            DesignStates(
                results=[combine_replicates(by_state[i]) for i in range(len(results))],
                seconds=float(sum(r["elapsed_s"] for r in records)),
                computed=sum(bool(r["computed"]) for r in records),
                records=len(records),
            )
        )
    return out


def _climate_power(
    diagram: ScatterDiagram, results: Sequence[StateResult], extra: str, kind: str
) -> float:
    """:math:`\\sum_i q_i P_i` over the operating states [W]."""
    powers = []
    for r in results:
        if not r.operating:
            powers.append(0.0)
        elif extra in r.extras:
            powers.append(r.extras[extra])
        else:
            raise InputError(
                "case.kind", kind, f"its state model reports no {extra!r}: no energy objectives"
            )
    return float(np.sum(diagram.probability * np.array(powers)))


def design_metrics(
    design: Design, diagram: ScatterDiagram, results: Sequence[StateResult]
) -> dict[str, float | None]:
    """The metrics of :data:`wearlife.study.spec.METRICS` of one design from its states.

    None for a metric the case cannot give (no end-stop tails, no service interval).
    """
    loaded = design.case
    cfg = loaded.config
    lt = cfg.long_term
    k = cfg.wear.wear_coefficient
    operated = with_survival_motion(diagram, results, lt, k)
    declared = declare_infeasible(
        operated,
        policy=lt.infeasible_policy,
        seal_pressure_rating=lt.seal_pressure_rating,
        survival=survival_result(lt, k),
    )
    counted = list(declared.results)
    life = long_term_life(
        diagram,
        counted,
        allowed_wear=cfg.wear.allowed_wear,
        running_in_time=cfg.wear.running_in_hours * SECONDS_PER_HOUR,
    )
    extremes = climate_extremes(diagram, list(life.results), lt.state_duration)
    spec = getattr(cfg, "reliability", None)
    if spec is None:
        raise InputError("reliability", None, "a study needs the case's [reliability] table")
    study = reliability_study(cfg, diagram, counted, loaded.resolve)
    service = (study.result.maintenance or {}).get("service")
    generator = _climate_power(diagram, counted, POWER_EXTRAS["generator_power"], loaded.kind)
    pressures = [r.mean_sealed_pressure for r in results if r.operating]
    return {
        "absorbed_power": _climate_power(
            diagram, counted, POWER_EXTRAS["absorbed_power"], loaded.kind
        ),
        "generator_power": generator,
        "annual_energy": generator * SECONDS_PER_YEAR,
        "life_hours": float(life.life.hours),
        "life_r90_hours": float(life_quantile(study.result.lives, 1.0 - R90, spec.confidence)[0]),
        "failure_probability_service": None
        if service is None
        else float(service["monte_carlo"]["probability"]),
        "max_pressure": float(max(pressures)) if pressures else 0.0,
        "end_stop_contacts_per_year": None
        if extremes is None
        else float(extremes["contacts_per_year"]),
    }
