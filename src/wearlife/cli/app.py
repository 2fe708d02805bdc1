"""The typer application, its global options and the console the commands print to."""

from __future__ import annotations

import io
import os
import sys
from dataclasses import dataclass
from typing import Any

import typer
import typer.core
from rich.console import Console
from rich.table import Table

from wearlife import __version__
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


class Command(typer.core.TyperCommand):
    """A command whose usage line names its arguments as click does: ``CASE.toml``, ``[PATH]``.

    typer writes it in braces (``{CASE.toml}``), which reads as a placeholder to fill in or
    as shell brace expansion; an optional argument stays in brackets (``[PATH]``).
    """

    def collect_usage_pieces(self, ctx: typer.Context) -> list[str]:
        """``[OPTIONS]``, then each argument: ``NAME`` when required, else ``[NAME]``."""
        pieces = [self.options_metavar] if self.options_metavar else []
        for param in self.get_params(ctx):
            if isinstance(param, typer.core.TyperArgument):
                name = param.metavar or param.name.upper()
                name = name if param.required else f"[{name}]"
                pieces.append(name + ("..." if param.nargs != 1 else ""))
            else:
                pieces.extend(param.get_usage_pieces(ctx))
        return pieces


class Typer(typer.Typer):
    """The application and its command groups: every command is a :class:`Command`."""

    def command(self, *args: Any, cls: type[Command] | None = None, **kwargs: Any) -> Any:
        """Register a command, of class :class:`Command` unless ``cls`` says otherwise."""
        return super().command(*args, cls=cls or Command, **kwargs)


state = State()
console = _Console()
err_console = _Console(stderr=True)

app = Typer(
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
