"""``wearlife sweep`` and ``wearlife reliability``: long-term and probabilistic seal life."""

from __future__ import annotations

import importlib
import json
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import typer
import xarray as xr
from rich.markup import escape
from rich.table import Table

from wearlife.cli import options
from wearlife.cli.app import app, console, err_console, print_table
from wearlife.cli.reliability_tables import print_reliability
from wearlife.config import LoadedCase, case_inputs, load_case
from wearlife.config.guards import check_cost
from wearlife.config.long_term import LongTermSection
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_positive
from wearlife.outdir import OutputFolder, claim_output
from wearlife.plots import reliability as plots
from wearlife.reliability.extremes import climate_extremes
from wearlife.reliability.infeasible import InfeasibleStates, declare_infeasible
from wearlife.reliability.long_term import LongTermLife, long_term_life
from wearlife.reliability.operating_window import (
    END_STOP_CONTACTS,
    MODES,
    OperatingWindow,
    operating_window,
    survival_result,
    with_survival_motion,
)
from wearlife.reliability.probabilistic import INPUTS
from wearlife.reliability.study import reliability_study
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


def _require(module: str, field: str, value: object, extra: str) -> None:
    """One-line user error (exit 2) when an optional dependency is missing."""
    try:
        importlib.import_module(module)
    except ImportError:
        raise InputError(
            field, value, f"needs {module}: install the {extra!r} extra of wearlife with pip"
        ) from None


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


def _print_top(lt: LongTermLife, n: int) -> None:
    table = Table(title=f"long-term life {lt.life.hours:.6g} h; top contributors to the wear")
    headers = (
        "Hs [m]",
        f"{lt.diagram.period_kind} [s]",
        "probability",
        "v [m/s]",
        "share",
        "end-stop contacts",
    )
    for name in headers:
        table.add_column(escape(name), justify="right")
    for row in lt.top_contributors(n):
        contacts = lt.results[row["index"]].extras.get(END_STOP_CONTACTS)
        table.add_row(
            f"{row['hs']:.3g}",
            f"{row['period']:.3g}",
            f"{row['probability']:.3g}",
            f"{row['mean_sliding_speed']:.3g}",
            f"{row['contribution']:.1%}",
            "-" if contacts is None else f"{contacts:.3g}",
        )
    print_table(console, table)


def _end_stops_caption(window: OperatingWindow) -> str:
    states = window.end_stop_states()
    if states["engaged"] is None:
        return "end stops: not reported by this case's model"
    others = len(window.end_stops) - states["reporting"]
    rest = f"; the other {others} states (idle or survival: PTO held) report none" if others else ""
    return (
        f"end stops engaged in {states['engaged']} of the {states['reporting']} operating states"
        f"{rest}"
    )


def _print_window(window: OperatingWindow) -> None:
    hi = "" if window.survival_hs is None else f"{window.survival_hs:g} m"
    table = Table(
        title=f"operating window: Hs {window.cut_in_hs:g} m to {hi or 'any'}; survival "
        f"{window.survival_motion}; life {window.life_calendar_hours:.6g} h calendar, "
        f"{window.life_operating_hours:.6g} h operating",
        caption=_end_stops_caption(window),
    )
    for name in ("window", "probability", "energy share", "wear share"):
        table.add_column(name, justify="right")
    for mode in MODES:
        table.add_row(
            mode,
            f"{window.probability[mode]:.3f}",
            f"{window.energy_share[mode]:.1%}",
            f"{window.wear_share[mode]:.1%}",
        )
    print_table(console, table)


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


def _print_extremes(extremes: dict | None, period_kind: str) -> None:
    """One line: expected end-stop contacts per year and the state that carries the most."""
    if extremes is None:
        return
    hours = extremes["state_duration"] / SECONDS_PER_HOUR
    line = (
        f"end stops over {hours:g} h states (peak statistics of the records): "
        f"{extremes['contacts_per_year']:.3g} contacts per year expected, in "
        f"{extremes['states_with_contacts']} states with at least 0.5 per state"
    )
    if extremes["top_states"] and extremes["contacts_per_year"] > 0:
        s = extremes["top_states"][0]
        line += (
            f"; most from Hs {s['hs']:g} m {period_kind} {s['period']:g} s "
            f"({s['contacts_per_state']:.3g} per state, {s['share']:.0%})"
        )
    console.print(escape(line), highlight=False)


def _warn_infeasible(declared: dict, period_kind: str) -> None:
    """One warning naming the infeasible operating states, their time and wear shares."""
    if not declared["count"]:
        return
    states = ", ".join(
        f"Hs {s['hs']:g} m {period_kind} {s['period']:g} s ({'+'.join(s['reasons'])})"
        for s in declared["states"]
    )
    action = (
        "counted as simulated"
        if declared["policy"] == "operate"
        else "moved to survival (their wear left out)"
    )
    err_console.print(
        f"[yellow]warning:[/yellow] {declared['count']} operating states are infeasible "
        f"(probability {declared['probability']:.3g}, {declared['wear_share_operated']:.1%} of "
        f"the wear when operated), {action} by long_term.infeasible_policy = "
        f"{declared['policy']!r}: {escape(states)}",
        highlight=False,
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


@app.command()
def sweep(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file (TOML)."),
    output: Path = typer.Option(..., "--output", "-o", help="Output folder of the sweep."),
    scatter: Path | None = typer.Option(
        None,
        "--scatter",
        help="Scatter diagram CSV; else the source in the case's long_term table.",
    ),
    workers: int = typer.Option(1, "--workers", help="Dask LocalCluster workers (1: serial)."),
    scheduler: str | None = typer.Option(
        None, "--scheduler", help="Address of a running dask scheduler (tcp://host:port)."
    ),
    resume: bool = typer.Option(
        False, "--resume", help="Keep finished sea states in the output folder; compute the rest."
    ),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace a non-empty folder."),
    progress: bool = typer.Option(True, "--progress/--no-progress", help="Show a progress bar."),
    connect_timeout: float = typer.Option(
        10.0, "--connect-timeout", help="Seconds to wait for the scheduler to answer [s], > 0."
    ),
    worker_timeout: float = typer.Option(
        60.0,
        "--worker-timeout",
        help="Seconds a sweep waits with no dask worker before it fails [s], > 0.",
    ),
    force: bool = options.FORCE,
) -> None:
    """Run the case's state model in every sea state; write long-term life and plots."""
    check_positive("--connect-timeout", connect_timeout, "s")
    check_positive("--worker-timeout", worker_timeout, "s")
    if workers < 1:
        raise InputError("--workers", workers, "must be >= 1")
    if scheduler is not None:
        check_scheduler_address(scheduler)
    execute_sweep(
        load_case(case_file),
        output,
        scatter=scatter,
        workers=workers,
        scheduler=scheduler,
        resume=resume,
        overwrite=overwrite,
        progress=progress,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
        force=force,
    )


def execute_sweep(
    loaded: LoadedCase,
    output: Path,
    *,
    scatter: Path | None,
    workers: int,
    scheduler: str | None,
    resume: bool,
    overwrite: bool,
    progress: bool,
    connect_timeout: float,
    worker_timeout: float,
    force: bool,
) -> None:
    """The body of ``wearlife sweep`` for a validated case (the command's options checked)."""
    start = time.perf_counter()
    cfg = loaded.config
    model = state_model_for(loaded.kind)
    sea_kind = getattr(getattr(cfg, "sea_state", None), "kind", "irregular")
    if sea_kind != "irregular":
        raise InputError(
            "sea_state.kind",
            sea_kind,
            "a sweep needs an irregular sea state (each state sets its Hs and period)",
        )
    if getattr(cfg, "wear", None) is None:
        raise InputError("wear", None, "a sweep needs a [wear] table (the seal's wear and life)")
    diagram = diagram_for_case(cfg.long_term, loaded.resolve, scatter)
    check_cost(loaded.kind, cfg, runs=diagram.size, concurrent=workers, force=force, swept=True)
    if workers > 1 or scheduler is not None:
        _require("dask.distributed", "--workers", workers, "sweep")
    with claim_output(
        output,
        command="sweep",
        kind=loaded.kind,
        overwrite=overwrite,
        resume=resume,
        folders=(STATES_DIR,),
        inputs=[*case_inputs(loaded), *([] if scatter is None else [scatter])],
    ) as folder:
        if resume:
            _check_same_diagram(output / SCATTER_FILE, diagram)
        folder.replace_contents()
        write_scatter(output / SCATTER_FILE, diagram)
        folder.record([output / SCATTER_FILE])
        lt_cfg = cfg.long_term
        with _dask_timeouts(workers > 1 or scheduler is not None, connect_timeout, worker_timeout):
            swept = sweep_sea_states(
                model,
                cfg,
                diagram,
                output,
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
        _finish_sweep(loaded, diagram, swept, folder, workers, scheduler, start)


@contextmanager
def _dask_timeouts(parallel: bool, connect: float, workers: float) -> Iterator[None]:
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
) -> None:
    cfg = loaded.config
    lt_cfg = cfg.long_term
    output = folder.path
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
            "wall_time_s": time.perf_counter() - start,
            "state_time_s_total": float(sum(swept.state_seconds)),
            "state_time_s_mean": float(sum(swept.state_seconds) / diagram.size),
            "state_time_s_max": float(max(swept.state_seconds)),
        },
        "long_term": {
            **lt.summary(lt_cfg.top_contributors),
            **window.summary(diagram),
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
    _print_top(lt, min(lt_cfg.top_contributors, 10))
    _print_window(window)
    _warn_infeasible(declared, diagram.period_kind)
    _print_extremes(extremes, diagram.period_kind)
    console.print(
        f"[green]{computed} states computed, {diagram.size - computed} resumed, "
        f"{swept.records_computed} of {swept.records} further records computed; "
        f"results in {output}[/green]"
    )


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


@app.command()
def reliability(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file (TOML)."),
    sweep_dir: Path = typer.Option(..., "--from", help="Folder of a finished `wearlife sweep`."),
    output: Path = typer.Option(..., "--output", "-o", help="Output folder."),
    overwrite: bool = typer.Option(False, "--overwrite", help="Replace a non-empty folder."),
) -> None:
    """Probabilistic life from a finished sweep: MC and FORM P(T < t), R(t), life at target R."""
    execute_reliability(load_case(case_file), sweep_dir, output, overwrite)


def execute_reliability(loaded: LoadedCase, sweep_dir: Path, output: Path, overwrite: bool) -> None:
    """The body of ``wearlife reliability`` for a validated case."""
    cfg = loaded.config
    spec = getattr(cfg, "reliability", None)
    if spec is None:
        raise InputError("reliability", None, "the case needs a [reliability] table")
    _require("openturns", "reliability", "openturns", "reliability")
    _check_sweep_kind(sweep_dir, loaded.kind)
    expected = case_fingerprints(state_model_for(loaded.kind), cfg)
    sweep_summary, diagram, results = read_sweep(sweep_dir, expected)
    with claim_output(
        output,
        command="reliability",
        kind=loaded.kind,
        overwrite=overwrite,
        inputs=[*case_inputs(loaded), sweep_dir],
    ) as folder:
        _reliability(loaded, spec, sweep_dir, sweep_summary, diagram, results, folder)


def _reliability(
    loaded: LoadedCase,
    spec: Any,
    sweep_dir: Path,
    sweep_summary: dict,
    diagram: ScatterDiagram,
    results: list,
    folder: OutputFolder,
) -> None:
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
    outdir = folder.path
    folder.replace_contents()
    folder.write(result)
    print_reliability(study, spec)
    console.print(f"[green]results in {outdir} ({info['source']})[/green]")
