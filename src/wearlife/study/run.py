"""``wearlife study``: load a study, check its cost, run its designs, write its outputs.

Layout of a study folder::

    <dir>/states/design_DDD_state_NNNNN.json   one per design and sea state, as each finishes
    <dir>/scatter.csv                          the diagram of the case (the current design)
    <dir>/study.csv                            one row per design: variables, metrics, flags
    <dir>/study.nc                             the same, design x metric, variables as coords
    <dir>/pareto.png                           the first two objectives, the front
    <dir>/summary.json                         written last: its presence marks a finished study
"""

from __future__ import annotations

import csv
import io
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.config import STUDY_TABLE, LoadedCase, case_inputs, parse_case, read_case_file
from wearlife.config.guards import check_cost, estimate_cost
from wearlife.errors import InputError
from wearlife.outdir import claim_output
from wearlife.plots import study as plots
from wearlife.results import CaseResult, atomic_write_text
from wearlife.study.designs import Design, study_designs
from wearlife.study.evaluate import DesignStates, design_metrics, sweep_designs
from wearlife.study.front import feasible, non_dominated
from wearlife.study.screening import SCREENED, screen_design, screening_error
from wearlife.study.spec import METRICS, SCREENING_OF, StudySection, study_section
from wearlife.sweep.run import check_sweep_options, check_sweepable, dask_timeouts
from wearlife.sweep.states import SCATTER_FILE, STATES_DIR, diagram_for_case
from wearlife.waves.scatter import ScatterDiagram, write_scatter

CSV_FILE = "study.csv"


@dataclass(frozen=True)
class Study:
    """A validated study: the case (current design), the ``[study]`` table, the designs."""

    base: LoadedCase
    spec: StudySection
    designs: list[Design]


def _check_sweepable(loaded: LoadedCase) -> None:
    """The case runs in ``wearlife sweep`` and ``wearlife reliability`` (same refusals)."""
    check_sweepable(loaded, "study")
    if getattr(loaded.config, "reliability", None) is None:
        raise InputError("reliability", None, "a study needs a [reliability] table")


def load_study(path: str | Path) -> Study:
    """Read a case file with ``[study]``; validate the table and the case of every design."""
    data = read_case_file(path)
    spec = study_section(data.get(STUDY_TABLE))
    case_data = {k: v for k, v in data.items() if k != STUDY_TABLE}
    base = parse_case(case_data, Path(path))
    _check_sweepable(base)
    wanted = {*spec.objectives, *(c.metric for c in spec.parsed_constraints())}
    if (
        "failure_probability_service" in wanted
        and base.config.reliability.service_interval_hours is None
    ):
        raise InputError(
            "study.objectives",
            "failure_probability_service",
            "needs reliability.service_interval_hours in the case",
        )
    return Study(base=base, spec=spec, designs=study_designs(case_data, base, spec))


def estimate_seconds(designs: list[Design], diagrams: list[ScatterDiagram]) -> float | None:
    """Estimated computing time of the designs' states [s] (one worker); None: no model."""
    total = 0.0
    for d, diagram in zip(designs, diagrams, strict=True):
        cost = estimate_cost(d.case.kind, d.case.config, runs=diagram.size, swept=True)
        if cost is None:
            return None
        total += cost.seconds
    return total


@dataclass(frozen=True)
class StudyOutcome:
    """What :func:`run_study` computed, for the terminal."""

    study: Study
    metrics: dict[str, np.ndarray]
    feasible: np.ndarray
    front: np.ndarray
    states: list[DesignStates]
    summary: dict


@dataclass(frozen=True)
class Screened:
    """Screening metrics of every design and the time they took [s]."""

    values: dict[str, np.ndarray]
    seconds: float


def screen_designs(study: Study, diagrams: list[ScatterDiagram]) -> Screened:
    """The frequency-domain estimate of every design (:mod:`wearlife.study.screening`)."""
    start = time.perf_counter()
    rows = [screen_design(d, g) for d, g in zip(study.designs, diagrams, strict=True)]
    values = {name: np.array([r[name] for r in rows], dtype=float) for name in SCREENED}
    return Screened(values=values, seconds=time.perf_counter() - start)


def _time_domain(study: Study, screened: Screened | None) -> np.ndarray:
    """Which designs run in the time domain: all, or the current and the screen_top best."""
    n = len(study.designs)
    top = study.spec.screen_top
    if screened is None or top is None or top >= n:
        return np.ones(n, dtype=bool)
    score = screened.values[SCREENING_OF[study.spec.objectives[0]]]
    ran = np.zeros(n, dtype=bool)
    ran[np.argsort(-score, kind="stable")[:top]] = True
    ran[[i for i, d in enumerate(study.designs) if d.current]] = True
    return ran


def _screening_line(study: Study, screened: Screened) -> str:
    power = screened.values["screening_absorbed_power"]
    life = screened.values["screening_life_hours"]
    order = np.argsort(-power, kind="stable")[:3]
    best = "; ".join(
        f"design {study.designs[i].index}: {power[i] / 1e3:.3g} kW, {life[i]:.4g} h" for i in order
    )
    return (
        f"screening ({screened.seconds:.3g} s, frequency domain, unlatched): most absorbed "
        f"power {best}"
    )


def _metric_arrays(rows: list[dict[str, float | None]]) -> dict[str, np.ndarray]:
    return {
        name: np.array([np.nan if r[name] is None else r[name] for r in rows], dtype=float)
        for name in METRICS
    }


def _check_available(spec: StudySection, metrics: dict[str, np.ndarray], ran: np.ndarray) -> None:
    for name in {*spec.objectives, *(c.metric for c in spec.parsed_constraints())}:
        if not np.all(np.isfinite(metrics[name][ran])):
            raise InputError(
                "study.objectives",
                name,
                "this case gives no value of it (no end stops reporting contacts?); "
                "leave it out of the objectives and constraints",
            )


def _best(spec: StudySection, metrics: dict[str, np.ndarray], ok: np.ndarray) -> int | None:
    """The feasible design best in the first objective (None when none is feasible)."""
    first = spec.objectives[0]
    values = metrics[first] * (1.0 if METRICS[first].sense == "max" else -1.0)
    candidates = np.flatnonzero(ok)
    return None if candidates.size == 0 else int(candidates[np.argmax(values[candidates])])


def _dataset(
    study: Study, metrics: dict, ok: np.ndarray, front: np.ndarray, ran: np.ndarray
) -> xr.Dataset:
    designs = study.designs
    coords: dict = {"design": [d.index for d in designs]}
    for key in designs[0].values:  # the variables and their linked keys
        coords[key] = ("design", [d.values[key] for d in designs])
    coords["current"] = ("design", np.array([d.current for d in designs], dtype=np.int8))
    data = {
        name: xr.Variable(
            "design", metrics[name], attrs={"units": m.unit, "long_name": m.description}
        )
        for name, m in METRICS.items()
    }
    for name, target in SCREENED.items():
        if name in metrics:
            attrs = {"units": METRICS[target].unit, "long_name": f"screening estimate of {target}"}
            data[name] = xr.Variable("design", metrics[name], attrs=attrs)
    data["feasible"] = xr.Variable("design", ok.astype(np.int8))
    data["non_dominated"] = xr.Variable("design", front.astype(np.int8))
    data["time_domain"] = xr.Variable("design", ran.astype(np.int8))
    attrs = {
        "design_kind": study.spec.design,
        "objectives": ", ".join(study.spec.objectives),
        "constraints": "; ".join(study.spec.constraints),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _finite(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def _number(value: float) -> str:
    return repr(float(value)) if np.isfinite(value) else ""


def _csv_text(
    study: Study, metrics: dict, ok: np.ndarray, front: np.ndarray, ran: np.ndarray
) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    keys = list(study.designs[0].values)
    names = [*METRICS, *(n for n in SCREENED if n in metrics)]
    flags = ["feasible", "non_dominated", "current", "time_domain"]
    writer.writerow(["design", *keys, *names, *flags])
    for i, d in enumerate(study.designs):
        values = [_number(metrics[m][i]) for m in names]
        marks = [int(ok[i]), int(front[i]), int(d.current), int(ran[i])]
        writer.writerow([d.index, *(d.values[k] for k in keys), *values, *marks])
    return out.getvalue()


def _row(study: Study, metrics: dict, i: int, ran: np.ndarray) -> dict:
    d = study.designs[i]
    return {
        "design": d.index,
        "values": dict(d.values),
        "current": d.current,
        "time_domain": bool(ran[i]),
        "metrics": {m: _finite(metrics[m][i]) for m in METRICS},
    }


def run_study(
    study: Study,
    output: Path,
    *,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = True,
    connect_timeout: float = 10.0,
    worker_timeout: float = 60.0,
    force: bool = False,
    announce: Callable[[str], None] | None = None,
) -> StudyOutcome:
    """Run every design's states, compute the metrics, write the study folder.

    ``workers``, ``scheduler``, ``connect_timeout`` and ``worker_timeout`` are those of
    :func:`wearlife.sweep.run.run_sweep`. ``announce(text)`` receives the cost estimate
    before any work.
    """
    check_sweep_options(
        workers=workers,
        scheduler=scheduler,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
    )
    start = time.perf_counter()
    base = study.base
    everyone = [diagram_for_case(d.case.config.long_term, d.case.resolve) for d in study.designs]
    screened = screen_designs(study, everyone) if study.spec.screening else None
    if screened is not None and announce is not None:
        announce(_screening_line(study, screened))
    ran = _time_domain(study, screened)
    designs = [d for d, r in zip(study.designs, ran, strict=True) if r]
    diagrams = [g for g, r in zip(everyone, ran, strict=True) if r]
    states = sum(d.size for d in diagrams)
    check_cost(base.kind, base.config, runs=states, concurrent=workers, force=force, swept=True)
    estimate = estimate_seconds(designs, diagrams)
    if announce is not None:
        where = "the scheduler's workers" if scheduler is not None else f"{workers} worker(s)"
        guess = (
            ""
            if estimate is None or scheduler is not None
            else f", about {estimate / workers / 60:.3g} min by the case's cost model"
        )
        announce(
            f"study: {len(designs)} of {len(study.designs)} designs in the time domain x "
            f"{diagrams[0].size} sea states = {states} states on {where}{guess}"
        )
    with claim_output(
        output,
        command="study",
        kind=base.kind,
        overwrite=overwrite,
        resume=resume,
        folders=(STATES_DIR,),
        inputs=case_inputs(base),
    ) as folder:
        folder.replace_contents()
        write_scatter(output / SCATTER_FILE, diagrams[0])
        folder.record([output / SCATTER_FILE])
        with dask_timeouts(workers > 1 or scheduler is not None, connect_timeout, worker_timeout):
            swept = sweep_designs(
                designs,
                diagrams,
                output,
                workers=workers,
                scheduler=scheduler,
                resume=resume,
                progress=progress,
            )
        by_design = {
            d.index: design_metrics(d, diagram, s.results)
            for d, diagram, s in zip(designs, diagrams, swept, strict=True)
        }
        missing = dict.fromkeys(METRICS)
        metrics = _metric_arrays([by_design.get(d.index, missing) for d in study.designs])
        spec = study.spec
        _check_available(spec, metrics, ran)
        ok = feasible(metrics, spec.parsed_constraints()) & ran
        front = non_dominated(metrics, spec.objectives, ok)
        best = _best(spec, metrics, ok)
        current = next(i for i, d in enumerate(study.designs) if d.current)
        first = spec.objectives[0]
        seconds = [s.seconds for s in swept]
        records = sum(s.records for s in swept)
        summary = {
            "case": {"kind": base.kind, "name": base.config.case.name, "file": str(base.path)},
            "study": {
                **spec.model_dump(mode="json"),
                "designs": len(study.designs),
                "time_domain_designs": [d.index for d in designs],
                "states_per_design": diagrams[0].size,
                "records": records,
                "records_computed": sum(s.computed for s in swept),
                "wall_time_s": time.perf_counter() - start,
                "estimated_time_s": estimate,
                "state_time_s_total": float(sum(seconds)),
                "state_time_s_mean": float(sum(seconds) / records),
                "feasible_designs": int(ok.sum()),
                "non_dominated": [int(i) for i in np.flatnonzero(front)],
            },
            "current": _row(study, metrics, current, ran),
            "best": None
            if best is None
            else {
                **_row(study, metrics, best, ran),
                "objective": first,
                "gain_over_current": float(metrics[first][best] / metrics[first][current] - 1.0)
                if metrics[first][current] != 0
                else None,
            },
            "designs": [_row(study, metrics, i, ran) for i in range(len(study.designs))],
        }
        if screened is not None:
            metrics = {**metrics, **screened.values}
            summary["screening"] = {
                "wall_time_s": screened.seconds,
                "error": screening_error(screened.values, metrics, ran),
                "estimates": {k: v.tolist() for k, v in screened.values.items()},
            }
        x_name, y_name = spec.objectives[1], spec.objectives[0]
        result = CaseResult(
            summary=summary,
            datasets={"study": _dataset(study, metrics, ok, front, ran)},
            figures={
                "pareto": lambda: plots.pareto_front(
                    metrics[x_name],
                    metrics[y_name],
                    feasible=ok,
                    front=front,
                    current=np.array([d.current for d in study.designs]),
                    x_label=f"{x_name} [{METRICS[x_name].unit}]",
                    y_label=f"{y_name} [{METRICS[y_name].unit}]",
                    title=f"{len(study.designs)} designs, {int(ok.sum())} feasible",
                )
            },
        )
        atomic_write_text(output / CSV_FILE, _csv_text(study, metrics, ok, front, ran))
        folder.write(result, extra=[output / CSV_FILE])
    return StudyOutcome(
        study=study, metrics=metrics, feasible=ok, front=front, states=swept, summary=summary
    )
