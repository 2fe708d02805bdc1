"""The typer application, its global options and the console the commands print to."""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

import typer
from rich.console import Console

from wearlife import __version__
from wearlife.cli import diagnostics
from wearlife.errors import InputError


@dataclass
class State:
    """Global options of one invocation."""

    debug: bool = False


class _Console(Console):
    """A rich console whose closed output is an :class:`~wearlife.errors.InputError`.

    rich's own default (and click's, for an ``EPIPE``) is a silent exit 1; the error fails the
    command like any other, so it removes its output and says why in one line on stderr. The
    closed stream is pointed at /dev/null first, so that the exit's flush does not fail again.
    """

    def on_broken_pipe(self) -> None:
        self.quiet = True
        stream = sys.stderr if self.stderr else sys.stdout
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
        except (OSError, ValueError, AttributeError):  # not a real file (captured output)
            pass
        name = "stderr" if self.stderr else "stdout"
        raise InputError(name, "closed", "its reader closed it (broken pipe); nothing was kept")


state = State()
console = _Console()
err_console = _Console(stderr=True)

app = typer.Typer(
    name="wearlife",
    help="Wear life of seals and piston rings from the dynamics that wear them (SI units).",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    add_completion=False,
)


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
    state.debug = state.debug or debug
    diagnostics.configure(err_console, verbose=verbose)
    ctx.call_on_close(diagnostics.summarise)
