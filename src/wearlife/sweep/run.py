"""A long-term sweep and a probabilistic life of one case, into a folder: what the CLI and API run.

:func:`run_sweep` is ``wearlife sweep`` and :func:`wearlife.api.sweep`: the case's state model
in every sea state of its scatter diagram (serial or dask, resumable per state), the long-term
life, operating window, infeasible states and end-stop extremes, and the sweep folder written
(``states/``, ``scatter.csv``, ``states.nc``, plots, ``summary.json`` last). The solver
residuals of every record of every state are checked against their limits
(:func:`wearlife.residuals.state_residual_failures`) and the failures reported in the summary
(``sweep.residual_failures``). :func:`run_reliability` is ``wearlife reliability`` and
:func:`wearlife.api.reliability`: MC and FORM P(T < t) from a finished sweep.

Both take a validated case in memory (:class:`wearlife.config.LoadedCase`; the file it came
from is not read again) and return what they computed beside the folder; they print nothing
(the command prints its tables from the returned objects).
"""

from __future__ import annotations

import importlib
import json
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from wearlife.config import LoadedCase, case_inputs
from wearlife.config.guards import check_cost
from wearlife.config.long_term import LongTermSection
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_positive
from wearlife.outdir import OutputFolder, claim_output
from wearlife.plots import reliability as plots
from wearlife.reliability.extremes import climate_extremes
from wearlife.reliability.infeasible import InfeasibleStates, declare_infeasible
from wearlife.reliability.long_term import LongTermLife, StateResult, long_term_life, seal_lives
from wearlife.reliability.operating_window import (
    OperatingWindow,
    operating_window,
    survival_result,
    with_survival_motion,
)
from wearlife.reliability.probabilistic import INPUTS
from wearlife.reliability.study import ReliabilityStudy, reliability_study
from wearlife.residuals import state_residual_failures
from wearlife.results import CaseResult, annotate
from wearlife.sweep.engine import check_scheduler_address
from wearlife.sweep.registry import state_model_for
from wearlife.sweep.states import (
    SCATTER_FILE,
    STATES_DIR,
    StateSweep,
    case_fingerprints,
    diagram_for_case,
    read_sweep,
    sweep_sea_states,
)
from wearlife.waves.scatter import ScatterDiagram, read_scatter, write_scatter

__all__ = ["ReliabilityRun", "SweepRun", "run_reliability", "run_sweep"]


@dataclass(frozen=True)
class SweepRun:
    """A finished sweep: its folder and what its summary was made from.

    Attributes
    ----------
    folder : Path
        The sweep folder.
    summary : dict
        Its ``summary.json``.
    diagram : ScatterDiagram
        The diagram swept.
    long_term : LongTermLife
        The long-term life over the operated states.
    window : OperatingWindow
        Operating window (probability, energy and wear shares per mode).
    declared : dict
        The infeasible operating states and the policy applied (summary form).
    extremes : dict or None
        Expected end-stop contacts over the climate (None without end stops).
    computed, records, records_computed : int
        States computed (not resumed); further random-phase records and how many computed.
    residual_failures : list of dict
        The records whose solver residual exceeds its limit (``index``, ``replicate``, ``hs``,
        ``period``, ``residual``, ``value``, ``limit``); empty when every record closes.
    """

    folder: Path
    summary: dict
    diagram: ScatterDiagram
    long_term: LongTermLife
    window: OperatingWindow
    declared: dict
    extremes: dict | None
    computed: int
    records: int
    records_computed: int
    residual_failures: list[dict]


@dataclass(frozen=True)
class ReliabilityRun:
    """A finished probabilistic life: its folder, summary and the study behind them."""

    folder: Path
    summary: dict
    study: ReliabilityStudy
    spec: Any


def require_extra(module: str, field: str, value: object, extra: str) -> None:
    """One-line user error (exit 2) when an optional dependency is missing."""
    try:
        importlib.import_module(module)
    except ImportError:
        raise InputError(
            field, value, f"needs {module}: install the {extra!r} extra of wearlife with pip"
        ) from None


def check_sweep_options(
    *, workers: int, scheduler: str | None, connect_timeout: float, worker_timeout: float
) -> None:
    """The checks of the sweep's options, with the command's option names (InputError)."""
    check_positive("--connect-timeout", connect_timeout, "s")
    check_positive("--worker-timeout", worker_timeout, "s")
    if workers < 1:
        raise InputError("--workers", workers, "must be >= 1")
    if scheduler is not None:
        check_scheduler_address(scheduler)


def check_sweepable(loaded: LoadedCase, purpose: str = "sweep") -> Callable[..., StateResult]:
    """The case's per-sea-state model; refuses a case that cannot be swept (one line).

    A swept case needs an irregular sea state (each state sets its Hs and period) and a
    ``[wear]`` table; ``purpose`` names the command in the message (``"sweep"``, ``"study"``).
    """
    model = state_model_for(loaded.kind)
    cfg = loaded.config
    sea_kind = getattr(getattr(cfg, "sea_state", None), "kind", "irregular")
    if sea_kind != "irregular":
        raise InputError(
            "sea_state.kind",
            sea_kind,
            f"a {purpose} needs an irregular sea state (each state sets its Hs and period)",
        )
    if getattr(cfg, "wear", None) is None:
        raise InputError(
            "wear", None, f"a {purpose} needs a [wear] table (the seal's wear and life)"
        )
    return model


def run_sweep(
    loaded: LoadedCase,
    folder: Path,
    *,
    scatter: Path | None = None,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = False,
    connect_timeout: float = 10.0,
    worker_timeout: float = 60.0,
    force: bool = False,
) -> SweepRun:
    """Run the case's state model in every sea state and write the sweep folder.

    Parameters
    ----------
    loaded : LoadedCase
        The validated case, as it is in memory.
    folder : Path
        Output folder; a non-empty one is refused unless ``overwrite`` or ``resume``.
    scatter : Path, optional
        Scatter diagram CSV instead of the case's ``[long_term]`` source.
    workers, scheduler : int, str
        Dask LocalCluster workers (1: serial) or the address of a running scheduler.
    resume : bool
        Keep the finished states of ``folder`` (same diagram, same inputs); compute the rest.
    progress : bool
        Show a progress bar on the terminal.
    connect_timeout, worker_timeout : float
        Seconds to wait for the scheduler, and with no dask worker [s].
    force : bool
        Run a sweep above the cost limits (memory, time) anyway.
    """
    check_sweep_options(
        workers=workers,
        scheduler=scheduler,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
    )
    start = time.perf_counter()
    cfg = loaded.config
    model = check_sweepable(loaded)
    diagram = diagram_for_case(cfg.long_term, loaded.resolve, scatter)
    check_cost(loaded.kind, cfg, runs=diagram.size, concurrent=workers, force=force, swept=True)
    if workers > 1 or scheduler is not None:
        require_extra("dask.distributed", "--workers", workers, "sweep")
    with claim_output(
        folder,
        command="sweep",
        kind=loaded.kind,
        overwrite=overwrite,
        resume=resume,
        folders=(STATES_DIR,),
        inputs=[*case_inputs(loaded), *([] if scatter is None else [scatter])],
    ) as claimed:
        if resume:
            _check_same_diagram(folder / SCATTER_FILE, diagram)
        claimed.replace_contents()
        write_scatter(folder / SCATTER_FILE, diagram)
        claimed.record([folder / SCATTER_FILE])
        lt_cfg = cfg.long_term
        with dask_timeouts(workers > 1 or scheduler is not None, connect_timeout, worker_timeout):
            swept = sweep_sea_states(
                model,
                cfg,
                diagram,
                folder,
                seed=lt_cfg.seed,
                cut_in_hs=lt_cfg.cut_in_hs,
                survival_hs=lt_cfg.survival_hs,
                seeds_per_state=lt_cfg.seeds_per_state,
                replicated_states=lt_cfg.replicated_states,
                random_spacing=lt_cfg.random_spacing,
                workers=workers,
                scheduler=scheduler,
                resume=resume,
                progress=progress,
            )
        return _finish_sweep(loaded, diagram, swept, claimed, workers, scheduler, start)


def residual_failures(diagram: ScatterDiagram, results: list[StateResult]) -> list[dict]:
    """Every record of every state whose solver residual exceeds its limit."""
    failures = []
    for index, result in enumerate(results):
        records = result.replicates or (result,)
        for replicate, record in enumerate(records):
            for name, value, limit in state_residual_failures(record.extras):
                failures.append(
                    {
                        "index": index,
                        "replicate": replicate,
                        "hs": float(diagram.hs[index]),
                        "period": float(diagram.period[index]),
                        "residual": name,
                        "value": value,
                        "limit": limit,
                    }
                )
    return failures


def _case_meta(loaded: LoadedCase) -> dict:
    return {"kind": loaded.kind, "name": loaded.config.case.name, "file": str(loaded.path)}


def _states_dataset(lt: LongTermLife) -> xr.Dataset:
    d = lt.diagram
    r = lt.results
    data = {
        "significant_wave_height": ("sea_state", d.hs),
        "wave_period": ("sea_state", d.period),
        "state_probability": ("sea_state", d.probability),
        "state_sliding_speed": ("sea_state", [x.mean_sliding_speed for x in r]),
        "state_contact_pressure": ("sea_state", [x.mean_contact_pressure for x in r]),
        "state_sealed_pressure": ("sea_state", [x.mean_sealed_pressure for x in r]),
        "state_wear_rate": ("sea_state", [x.wear_rate for x in r]),
        "damage_contribution": ("sea_state", lt.contribution),
        "state_operating": ("sea_state", np.array([x.operating for x in r], dtype=np.int8)),
        "state_records": ("sea_state", [max(1, len(x.replicates)) for x in r]),
    }
    ds = xr.Dataset(data, coords={"sea_state": np.arange(d.size)})
    return annotate(ds, period_kind=d.period_kind, scatter_source=d.source)


def _declared(
    results: list, long_term: LongTermSection, wear_coefficient: float
) -> InfeasibleStates:
    """The infeasible operating states under the case's declared policy."""
    return declare_infeasible(
        results,
        policy=long_term.infeasible_policy,
        seal_pressure_rating=long_term.seal_pressure_rating,
        survival=survival_result(long_term, wear_coefficient),
    )


def _check_same_diagram(path: Path, diagram: ScatterDiagram) -> None:
    """Refuse to resume a sweep folder that holds another scatter diagram."""
    if not path.is_file():
        return
    old = read_scatter(path)
    same = (
        old.size == diagram.size
        and old.period_kind == diagram.period_kind
        and np.array_equal(old.hs, diagram.hs)
        and np.array_equal(old.period, diagram.period)
        and np.allclose(old.probability, diagram.probability, rtol=1e-12, atol=0.0)
    )
    if not same:
        raise InputError(
            "--resume", str(path), "the folder holds a sweep of another scatter diagram"
        )


@contextmanager
def dask_timeouts(parallel: bool, connect: float, workers: float) -> Iterator[None]:
    """Connection and no-worker timeouts of a dask sweep, as dask configuration."""
    if not parallel:
        yield
        return
    import dask

    with dask.config.set(
        {
            "distributed.comm.timeouts.connect": f"{connect}s",
            "wearlife.worker-timeout": f"{workers}s",
        }
    ):
        yield


def _finish_sweep(
    loaded: LoadedCase,
    diagram: ScatterDiagram,
    swept: StateSweep,
    folder: OutputFolder,
    workers: int,
    scheduler: str | None,
    start: float,
) -> SweepRun:
    cfg = loaded.config
    lt_cfg = cfg.long_term
    computed = swept.computed
    operated = with_survival_motion(diagram, swept.results, lt_cfg, cfg.wear.wear_coefficient)
    infeasible = _declared(operated, lt_cfg, cfg.wear.wear_coefficient)
    lt = long_term_life(
        diagram,
        infeasible.results,
        allowed_wear=cfg.wear.allowed_wear,
        running_in_time=cfg.wear.running_in_hours * SECONDS_PER_HOUR,
    )
    moved = infeasible.indices if infeasible.policy == "survival" else []
    window = operating_window(lt, lt_cfg, moved)
    declared = infeasible.summary(diagram, operated)
    extremes = climate_extremes(
        diagram, list(lt.results), lt_cfg.state_duration, lt_cfg.top_contributors
    )
    failures = residual_failures(diagram, swept.results)
    summary = {
        "case": _case_meta(loaded),
        "scatter": {
            "source": diagram.source,
            "states": diagram.size,
            "period_kind": diagram.period_kind,
            "truncated_probability": diagram.truncated_probability,
            "cut_in_hs": lt_cfg.cut_in_hs,
            "survival_hs": lt_cfg.survival_hs,
            "survival_motion": lt_cfg.survival_motion,
            "water_depth": lt_cfg.water_depth,
        },
        "sweep": {
            "seed": lt_cfg.seed,
            "seeds_per_state": lt_cfg.seeds_per_state,
            "replicated_states": sum(len(r.replicates) > 1 for r in swept.results),
            "random_spacing": lt_cfg.random_spacing,
            "workers": swept.workers,
            "workers_requested": None if scheduler is not None else workers,
            "scheduler": scheduler,
            "computed_states": computed,
            "resumed_states": diagram.size - computed,
            "further_records": swept.records,
            "further_records_computed": swept.records_computed,
            "residual_failures": failures,
            "wall_time_s": time.perf_counter() - start,
            "state_time_s_total": float(sum(swept.state_seconds)),
            "state_time_s_mean": float(sum(swept.state_seconds) / diagram.size),
            "state_time_s_max": float(max(swept.state_seconds)),
        },
        "long_term": {
            **lt.summary(lt_cfg.top_contributors),
            **window.summary(diagram),
            **_seals(lt, cfg.wear),
            "infeasible_states": declared,
            "extremes": extremes,
        },
    }
    result = CaseResult(
        summary=summary,
        datasets={"states": _states_dataset(lt)},
        figures={
            "scatter_diagram": lambda: plots.scatter_diagram(diagram),
            "damage_contribution": lambda: plots.damage_contribution(diagram, lt.contribution),
        },
    )
    folder.write(result)
    return SweepRun(
        folder=folder.path,
        summary=summary,
        diagram=diagram,
        long_term=lt,
        window=window,
        declared=declared,
        extremes=extremes,
        computed=computed,
        records=swept.records,
        records_computed=swept.records_computed,
        residual_failures=failures,
    )


def _seals(lt: LongTermLife, wear: Any) -> dict:
    """``seals``: each seal's long-term life in a machine of several (none with one seal)."""
    seals = seal_lives(
        lt,
        allowed_wear=wear.allowed_wear,
        running_in_time=wear.running_in_hours * SECONDS_PER_HOUR,
    )
    return {} if seals is None else {"seals": seals}


def _check_sweep_kind(folder: Path, kind: str) -> None:
    """Refuse a sweep folder whose summary names another case kind."""
    try:
        data = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
        swept = data["case"]["kind"]
    except (OSError, ValueError, KeyError, TypeError):
        return  # read_sweep names the unreadable folder
    if "sweep" not in data:
        return  # read_sweep says it is no sweep folder
    if swept != kind:
        raise InputError(
            "--from", str(folder), f"is a sweep of a {swept!r} case, not of this {kind!r} case"
        )


def run_reliability(
    loaded: LoadedCase, sweep_folder: Path, folder: Path, *, overwrite: bool = False
) -> ReliabilityRun:
    """Probabilistic life of a case from its finished sweep, written into ``folder``.

    ``reliability.nc`` (R(t) with its confidence band), ``reliability_curve.png`` and
    ``summary.json``. The sweep must be of this case (same kind, same inputs: the state
    fingerprints are checked).
    """
    cfg = loaded.config
    spec = getattr(cfg, "reliability", None)
    if spec is None:
        raise InputError("reliability", None, "the case needs a [reliability] table")
    require_extra("openturns", "reliability", "openturns", "reliability")
    _check_sweep_kind(sweep_folder, loaded.kind)
    expected = case_fingerprints(state_model_for(loaded.kind), cfg)
    sweep_summary, diagram, results = read_sweep(sweep_folder, expected)
    with claim_output(
        folder,
        command="reliability",
        kind=loaded.kind,
        overwrite=overwrite,
        inputs=[*case_inputs(loaded), sweep_folder],
    ) as claimed:
        return _reliability(loaded, spec, sweep_folder, sweep_summary, diagram, results, claimed)


def _reliability(
    loaded: LoadedCase,
    spec: Any,
    sweep_dir: Path,
    sweep_summary: dict,
    diagram: ScatterDiagram,
    results: list,
    folder: OutputFolder,
) -> ReliabilityRun:
    cfg = loaded.config
    results = with_survival_motion(diagram, results, cfg.long_term, cfg.wear.wear_coefficient)
    results = list(_declared(results, cfg.long_term, cfg.wear.wear_coefficient).results)
    study = reliability_study(cfg, diagram, results, loaded.resolve)
    res, info = study.result, study.aggregates
    nominal = np.array([[getattr(spec, n).nominal for n in INPUTS]])
    summary = {
        "case": _case_meta(loaded),
        "sweep": {
            "folder": str(sweep_dir.resolve()),
            "states": diagram.size,
            "life_hours": sweep_summary["long_term"]["life"]["hours"],
        },
        "aggregates": info,
        "nominal_life_hours": float(study.life.hours(nominal)[0]),
        "reliability": study.summary(spec),
    }
    ds = annotate(
        xr.Dataset(
            {
                "reliability": ("time_hours", res.reliability),
                "reliability_lower": ("time_hours", res.band[0]),
                "reliability_upper": ("time_hours", res.band[1]),
            },
            coords={"time_hours": res.hours},
        ),
        confidence=spec.confidence,
        aggregates_source=info["source"],
    )
    pts = res.points
    t = np.array([p["t_hours"] for p in pts])
    mc = np.array([p["monte_carlo"]["probability"] for p in pts])
    fm = np.array(
        [np.nan if p["form"]["probability"] is None else p["form"]["probability"] for p in pts]
    )
    result = CaseResult(
        summary=summary,
        datasets={"reliability": ds},
        figures={
            "reliability_curve": lambda: plots.reliability_curve(
                res.hours,
                res.reliability,
                res.band,
                confidence=spec.confidence,
                target=(res.target_life, spec.target_reliability),
                points=(t, mc, fm),
            )
        },
    )
    folder.replace_contents()
    folder.write(result)
    return ReliabilityRun(folder=folder.path, summary=summary, study=study, spec=spec)
