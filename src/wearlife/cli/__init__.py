"""Command-line interface: ``wearlife ...`` (typer + rich).

:func:`main` is the one error boundary of the command line: every exception becomes one line on
stderr and an exit status (:mod:`wearlife.cli.boundary`): 2 for what the user caused (bad input,
a file that cannot be read or written, an unreachable scheduler, a missing optional extra, a
case too large for the machine), 1 for an internal fault ("rerun with --debug"), 130 for Ctrl-C,
143 for SIGTERM (:mod:`wearlife.interrupts`).
``--debug``, anywhere on the command line, shows the traceback instead.

A command imports only the module that defines it (:mod:`wearlife.cli.commands`), inside
:func:`main`, so an interrupt while numpy, xarray or matplotlib load is handled like any other,
and ``--version`` or ``--help`` import none of them.
"""

from __future__ import annotations

import sys
from typing import Any

from wearlife import interrupts
from wearlife.cli.boundary import DEBUG_FLAG, INTERRUPTED
from wearlife.cli.boundary import report as report_error


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``wearlife`` command; returns the exit status."""
    args = sys.argv[1:] if argv is None else list(argv)
    end = args.index("--") if "--" in args else len(args)
    debug = DEBUG_FLAG in args[:end]
    args = [a for a in args[:end] if a != DEBUG_FLAG] + args[end:]
    with interrupts.handling():
        try:
            from wearlife.cli.app import state

            state.debug = debug
            return _invoke(args)
        except BaseException as exc:  # the boundary: every exception ends here
            if debug and not isinstance(exc, SystemExit):
                raise
            return report_error(exc)


def _invoke(args: list[str]) -> int:
    import typer

    from wearlife.cli import commands
    from wearlife.cli.app import app

    name = commands.command_name(args) or ""
    if commands.load(name) or commands.registered(app, name):
        command_app = app
    else:  # --help, --version, no command or an unknown one: nothing heavy to import
        command_app = commands.listing(app)
    try:
        result = command_app(args=args, prog_name="wearlife", standalone_mode=False)
    except typer.Exit as exc:
        return exc.exit_code
    if result == INTERRUPTED:  # typer returns Ctrl-C in a command as status 130, silently
        raise KeyboardInterrupt
    return int(result) if isinstance(result, int) else 0


def __getattr__(name: str) -> Any:
    if name == "app":
        from wearlife.cli.app import app

        return app
    raise AttributeError(name)


__all__ = ["app", "main"]
