"""The typer application, its global options and the console the commands print to."""

from __future__ import annotations

import io
from dataclasses import dataclass

import typer
from rich.console import Console
from rich.table import Table

from wearlife import __version__


@dataclass
class State:
    """Global options of one invocation."""

    debug: bool = False


state = State()
console = Console()
err_console = Console(stderr=True)

app = typer.Typer(
    name="wearlife",
    help="Wear life of seals and piston rings from the dynamics that wear them (SI units).",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    add_completion=False,
)


def print_table(console: Console, table: Table) -> None:
    """Print ``table`` whole: wider than the console where its cells need it, no word cut."""
    probe = Console(file=io.StringIO(), width=10_000, color_system=None)
    probe.print(table)
    natural = max(map(len, probe.file.getvalue().splitlines()), default=0)
    width = console.width
    console.width = max(width, natural)  # rich caps a print at the console's width
    try:
        console.print(table, crop=False)
    finally:
        console.width = width


def _version(value: bool) -> None:
    if value:
        console.print(f"wearlife {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    ctx: typer.Context,
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
    debug: bool = typer.Option(False, "--debug", help="Show full tracebacks on errors."),
    verbose: bool = typer.Option(
        False, "--verbose", "-v", help="Log wearlife's progress (not other libraries' debug)."
    ),
) -> None:
    """Wear life of seals and piston rings from the dynamics that wear them (SI units)."""
    from wearlife.cli import diagnostics  # not needed by --version and --help

    state.debug = state.debug or debug
    diagnostics.configure(err_console, verbose=verbose)
    ctx.call_on_close(diagnostics.summarise)
