"""``wearlife study``: a design study of a case over its climate, the energy-life front."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer
from rich.markup import escape
from rich.table import Table

from wearlife.cli import options
from wearlife.cli.app import app, console, print_table
from wearlife.study.run import StudyOutcome, load_study, run_study
from wearlife.study.spec import METRICS
from wearlife.sweep.run import check_sweep_options

#: Display scale of a metric in the table: (factor, unit shown).
_SHOWN = {"annual_energy": (1.0 / 3.6e9, "MWh"), "max_pressure": (1e-6, "MPa")}


def _cell(name: str, value: float) -> str:
    if not np.isfinite(value):
        return "-"
    factor, _ = _SHOWN.get(name, (1.0, ""))
    return f"{value * factor:.4g}"


def _value(value: object) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _feasibility(outcome: StudyOutcome, i: int) -> str:
    if not outcome.summary["designs"][i]["time_domain"]:
        return "screened out"
    return "yes" if outcome.feasible[i] else "no"


def _print_best(outcome: StudyOutcome) -> None:
    study = outcome.study
    spec = study.spec
    m = outcome.metrics
    first = spec.objectives[0]
    sign = 1.0 if METRICS[first].sense == "max" else -1.0
    order = sorted(
        range(len(study.designs)),
        key=lambda i: (not outcome.feasible[i], -sign * np.nan_to_num(m[first][i], nan=-np.inf)),
    )[: spec.best]
    shown = list(dict.fromkeys([*spec.objectives, *(c.metric for c in spec.parsed_constraints())]))
    table = Table(
        title=f"best designs by {first} ({int(outcome.feasible.sum())} of "
        f"{len(study.designs)} feasible; * non-dominated, > current design)"
    )
    table.add_column("design", justify="right")
    for key in study.designs[0].values:
        table.add_column(escape(key), justify="right")
    for name in shown:
        unit = _SHOWN.get(name, (1.0, METRICS[name].unit))[1]
        table.add_column(escape(f"{name} [{unit}]"), justify="right")
    table.add_column("feasible")
    for i in order:
        d = study.designs[i]
        mark = ("*" if outcome.front[i] else "") + (">" if d.current else "")
        table.add_row(
            f"{mark}{d.index}",
            *(_value(v) for v in d.values.values()),
            *(_cell(name, m[name][i]) for name in shown),
            _feasibility(outcome, i),
        )
    print_table(console, table)


@app.command()
def study(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file with [study]."),
    output: Path = options.OUTPUT,
    workers: int = options.WORKERS,
    scheduler: str | None = options.SCHEDULER,
    resume: bool = options.RESUME,
    overwrite: bool = options.OVERWRITE,
    progress: bool = options.PROGRESS,
    connect_timeout: float = options.CONNECT_TIMEOUT,
    worker_timeout: float = options.WORKER_TIMEOUT,
    force: bool = options.FORCE,
) -> None:
    """Run every design of the case's [study] over its climate; write the energy-life front."""
    check_sweep_options(
        workers=workers,
        scheduler=scheduler,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
    )
    loaded = load_study(case_file)
    outcome = run_study(
        loaded,
        output,
        workers=workers,
        scheduler=scheduler,
        resume=resume,
        overwrite=overwrite,
        progress=progress,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
        force=force,
        announce=lambda text: console.print(escape(text), highlight=False),
    )
    _print_best(outcome)
    s = outcome.summary
    best = s["best"]
    if best is None:
        console.print("[yellow]no design meets the constraints[/yellow]")
    else:
        gain = best["gain_over_current"]
        values = ", ".join(f"{k} = {_value(v)}" for k, v in best["values"].items())
        console.print(
            escape(
                f"best feasible design by {best['objective']}: design {best['design']} ({values})"
                + ("" if gain is None else f", {gain:+.1%} over the current design")
            ),
            highlight=False,
        )
    st = s["study"]
    console.print(
        f"[green]{st['records_computed']} of {st['records']} records computed "
        f"({st['state_time_s_mean']:.3g} s per record); results in {output}[/green]"
    )
