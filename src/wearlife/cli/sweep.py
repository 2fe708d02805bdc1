"""``wearlife sweep`` and ``wearlife reliability``: long-term and probabilistic seal life.

The sweep machinery is imported when a command runs, so ``wearlife sweep --help`` and
``wearlife reliability --help`` load none of the numerical stack.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer
from rich.markup import escape
from rich.table import Table

from wearlife.cli import options
from wearlife.cli.app import app, console, err_console, print_table
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.formatting import format_number

if TYPE_CHECKING:
    from wearlife.reliability.long_term import LongTermLife
    from wearlife.reliability.operating_window import OperatingWindow
    from wearlife.sweep.run import SweepRun


def _print_top(lt: LongTermLife, n: int) -> None:
    from wearlife.reliability.operating_window import END_STOP_CONTACTS

    table = Table(
        title=f"long-term life {format_number(lt.life.hours)} h; top contributors to the wear"
    )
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


def _print_seals(seals: dict | None) -> None:
    """Each seal's long-term wear rate and life (several seals); the machine's, the least."""
    if seals is None:
        return
    table = Table(
        title=f"seal lives: the machine's {format_number(seals['machine_life_hours'])} h "
        f"(first to wear out: {escape(seals['limiting_component'])})"
    )
    for name in ("seal", "wear rate [m/s]", "life [h]"):
        table.add_column(escape(name), justify="left" if name == "seal" else "right")
    for name, seal in seals["by_component"].items():
        table.add_row(
            escape(name),
            f"{seal['wear_rate_m_per_s']:.4g}",
            format_number(seal["life"]["hours"]),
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
    from wearlife.reliability.operating_window import MODES

    hi = "" if window.survival_hs is None else f"{window.survival_hs:g} m"
    table = Table(
        title=f"operating window: Hs {window.cut_in_hs:g} m to {hi or 'any'}; survival "
        f"{window.survival_motion}; life {format_number(window.life_calendar_hours)} h calendar, "
        f"{format_number(window.life_operating_hours)} h operating",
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


def _print_extremes(extremes: dict | None, period_kind: str) -> None:
    """One line: expected end-stop contacts per year, the state that carries the most, impacts."""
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
    if extremes["largest_impact_force"] > 0:
        line += (
            f"; largest impact {extremes['largest_impact_force'] / 1e6:.3g} MN at "
            f"{extremes['largest_impact_speed']:.2g} m/s, "
            f"{extremes['end_stop_energy_per_year'] / 1e6:.3g} MJ per year in the stops"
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


@app.command()
def sweep(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file (TOML)."),
    output: Path = options.OUTPUT,
    scatter: Path | None = typer.Option(
        None,
        "--scatter",
        help="Scatter diagram CSV; else the source in the case's long_term table.",
    ),
    workers: int = options.WORKERS,
    scheduler: str | None = options.SCHEDULER,
    resume: bool = options.RESUME,
    overwrite: bool = options.OVERWRITE,
    progress: bool = options.PROGRESS,
    connect_timeout: float = options.CONNECT_TIMEOUT,
    worker_timeout: float = options.WORKER_TIMEOUT,
    force: bool = options.FORCE,
) -> None:
    """Run the case's state model in every sea state; write long-term life and plots."""
    from wearlife.config import load_case
    from wearlife.sweep.run import check_sweep_options, run_sweep

    check_sweep_options(
        workers=workers,
        scheduler=scheduler,
        connect_timeout=connect_timeout,
        worker_timeout=worker_timeout,
    )
    done = run_sweep(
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
    print_sweep(done)


def print_sweep(done: SweepRun) -> None:
    """The terminal report of a finished sweep: contributors, window, warnings, one line."""
    lt, diagram = done.long_term, done.diagram
    _print_top(lt, min(len(done.summary["long_term"]["top_contributors"]), 10))
    _print_seals(done.summary["long_term"].get("seals"))
    _print_window(done.window)
    _warn_infeasible(done.declared, diagram.period_kind)
    _warn_residuals(done.residual_failures, diagram.period_kind)
    _print_extremes(done.extremes, diagram.period_kind)
    console.print(
        f"[green]{done.computed} states computed, {diagram.size - done.computed} resumed, "
        f"{done.records_computed} of {done.records} further records computed; "
        f"results in {done.folder}[/green]"
    )


def _warn_residuals(failures: list[dict], period_kind: str) -> None:
    """One warning naming the sea states whose solver residuals exceed their limits."""
    if not failures:
        return
    states = ", ".join(
        f"Hs {f['hs']:g} m {period_kind} {f['period']:g} s record {f['replicate']} "
        f"({f['residual']} = {f['value']:.3g} > {f['limit']:g})"
        for f in failures
    )
    err_console.print(
        f"[yellow]warning:[/yellow] {len(failures)} records exceed a solver residual limit "
        f"(listed in summary.json sweep.residual_failures; reduce solver.dt): {escape(states)}",
        highlight=False,
    )


@app.command()
def reliability(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file (TOML)."),
    sweep_dir: Path = typer.Option(..., "--from", help="Folder of a finished `wearlife sweep`."),
    output: Path = options.OUTPUT,
    overwrite: bool = options.OVERWRITE,
) -> None:
    """Probabilistic life from a finished sweep: MC and FORM P(T < t), R(t), life at target R."""
    from wearlife.cli.reliability_tables import print_reliability
    from wearlife.config import load_case
    from wearlife.sweep.run import run_reliability

    done = run_reliability(load_case(case_file), sweep_dir, output, overwrite=overwrite)
    print_reliability(done.study, done.spec)
    source = done.summary["aggregates"]["source"]
    console.print(f"[green]results in {done.folder} ({source})[/green]")
