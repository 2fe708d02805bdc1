"""``wearlife run`` and ``wearlife demo``: run a case file and write its results.

The case machinery is imported when a case runs, so ``wearlife run --help`` and
``wearlife demo --help`` load none of the numerical stack.
"""

from __future__ import annotations

import logging
import time
from importlib.resources import as_file, files
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from wearlife.cli import options
from wearlife.cli.app import app, console, err_console

if TYPE_CHECKING:
    from wearlife.config import LoadedCase

log = logging.getLogger(__name__)

#: The bundled default case that ``wearlife demo`` runs.
DEMO_CASE = "wec_sphere_published.toml"

#: Printed after the demo's table: what the demo is, and its repeat-period warning.
DEMO_NOTE = (
    "This is the paper's machine as published: potential flow, linear hydrostatics, a 6 m "
    "stroke, no end stops, one sea state. Its sea is the paper's 200 equally spaced "
    "harmonics (d_omega 0.01 rad/s) over 1500 s, so the record repeats after 628 s (the "
    "warning above); it is kept as published. examples/wec_sphere.toml is the climate case: "
    "this machine plus heave drag, nonlinear hydrostatics, a 10 m stroke with end stops and "
    "per-state control, for wearlife sweep."
)


def execute_case(case_file: Path, output: Path, overwrite: bool, force: bool = False) -> None:
    """Validate, run and write one case file; nothing is written if validation or the run fails."""
    from wearlife.config import load_case

    execute_parsed(load_case(case_file), output, overwrite, force)


def execute_parsed(loaded: LoadedCase, output: Path, overwrite: bool, force: bool = False) -> None:
    """Run and write a validated case; nothing is written when the run fails."""
    from wearlife import progress
    from wearlife.cases import run_case
    from wearlife.cli.progress_bar import RichReporter
    from wearlife.cli.summary_table import print_summary
    from wearlife.config import case_inputs
    from wearlife.config.guards import check_cost
    from wearlife.outdir import claim_output
    from wearlife.residuals import check_residuals

    check_cost(loaded.kind, loaded.config, force=force)
    log.info("case %s: kind %s, %s", loaded.path, loaded.kind, loaded.config.case.name)
    with claim_output(
        output, command="run", kind=loaded.kind, overwrite=overwrite, inputs=case_inputs(loaded)
    ) as folder:
        start = time.perf_counter()
        with progress.reporting_to(RichReporter(err_console)):
            result = run_case(loaded)
        log.info("ran in %.2f s; writing %s", time.perf_counter() - start, output)
        check_residuals(result.summary)
        folder.replace_contents()
        written = folder.write(result)
        # inside the claim: a summary that cannot be printed (stdout closed) fails the command
        print_summary(console, err_console, loaded, result)
        console.print(f"[green]wrote {len(written)} files to {folder.path}[/green]")


@app.command()
def run(
    case_file: Path = typer.Argument(..., metavar="CASE.toml", help="Case file (TOML)."),
    output: Path = options.OUTPUT,
    overwrite: bool = options.OVERWRITE,
    force: bool = options.FORCE,
) -> None:
    """Run a case file; write summary.json, timeseries.nc and PNG plots to the output folder."""
    execute_case(case_file, output, overwrite, force)


@app.command()
def demo(
    output: Path = typer.Option(
        Path("demo-output"), "--output", "-o", help="Output folder for the results."
    ),
    overwrite: bool = options.OVERWRITE,
) -> None:
    """Run the WEC of Yang, Hals & Moan as published (sphere, hydraulic PTO, seal life)."""
    with as_file(files("wearlife") / "data" / DEMO_CASE) as case_file:
        execute_case(Path(case_file), output, overwrite)
    console.print(DEMO_NOTE, highlight=False)
