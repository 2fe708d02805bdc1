"""Command-line options shared by several commands (one definition, one help text)."""

from __future__ import annotations

import typer

OUTPUT = typer.Option(..., "--output", "-o", help="Output folder for the results.")
OVERWRITE = typer.Option(False, "--overwrite", help="Replace the files in a non-empty folder.")
WEAR_COEFFICIENT = typer.Option(
    ..., "--wear-coefficient", help="Archard wear coefficient K [m^2/N], > 0."
)
CONTACT_PRESSURE = typer.Option(..., "--contact-pressure", help="Contact pressure p [Pa], > 0.")
ALLOWED_WEAR = typer.Option(
    ..., "--allowed-wear", help="Allowed wear depth beyond running-in, Delta h [m], > 0."
)
RUNNING_IN_HOURS = typer.Option(0.0, "--running-in-hours", help="End of running-in t0 [h], >= 0.")
FORCE = typer.Option(
    False,
    "--force",
    help="Run a case whose estimated memory or time is beyond this machine's limits.",
)

# the options of the commands that run sea states (sweep, study): one definition, one help
# text; sweep.run.check_sweep_options checks their values with these option names
WORKERS = typer.Option(1, "--workers", help="Dask LocalCluster workers (1: serial), >= 1.")
SCHEDULER = typer.Option(
    None, "--scheduler", help="Address of a running dask scheduler (tcp://host:port)."
)
RESUME = typer.Option(
    False, "--resume", help="Keep finished sea states in the output folder; compute the rest."
)
PROGRESS = typer.Option(True, "--progress/--no-progress", help="Show a progress bar.")
CONNECT_TIMEOUT = typer.Option(
    10.0, "--connect-timeout", help="Seconds to wait for the scheduler to answer [s], > 0."
)
WORKER_TIMEOUT = typer.Option(
    60.0,
    "--worker-timeout",
    help="Seconds a run waits with no dask worker before it fails [s], > 0.",
)
