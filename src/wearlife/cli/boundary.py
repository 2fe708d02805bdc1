"""How an exception leaving a command becomes one line on stderr and an exit status.

======================================================  ======  ================================
condition                                               status  line
======================================================  ======  ================================
:class:`~wearlife.errors.WearlifeError` (bad input)     2       ``error: <field> = <value>: ...``
usage error of the command line (typer/click)           2       ``error: <message>``, one line
``OSError`` (file unreadable/unwritable, scheduler      2       ``error: <file>: <reason>``
unreachable, time-out)
``ImportError`` of an optional extra                    2       ``error: needs <module>: pip ...``
``MemoryError``                                         2       ``error: not enough memory ...``
``KeyboardInterrupt`` (Ctrl-C, SIGINT)                  130     ``interrupted``
SIGTERM (:class:`~wearlife.interrupts.Terminated`)      143     ``terminated``
anything else (a fault of wearlife)                     1       ``internal error: ... --debug``
======================================================  ======  ================================
"""

from __future__ import annotations

import sys

#: Exit status of an interrupted command (128 + SIGINT).
INTERRUPTED = 130

#: The global option that shows tracebacks; accepted anywhere on the command line.
DEBUG_FLAG = "--debug"

#: Options of ``wearlife`` itself, accepted before the command only (``--debug`` anywhere).
GLOBAL_OPTIONS = frozenset({"--verbose", "-v", "--version"})

#: Top-level module of an optional dependency -> the wearlife extra that installs it.
EXTRAS = {
    "capytaine": "hydro",
    "openturns": "reliability",
    "dask": "sweep",
    "distributed": "sweep",
}

_MAX_CHARS = 400


def one_line(text: str) -> str:
    """``text`` on a single line (newlines and runs of blanks collapsed), at most 400 chars."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= _MAX_CHARS else flat[: _MAX_CHARS - 3] + "..."


def classify(exc: BaseException) -> tuple[int, str]:
    """Exit status and the one-line message for ``exc`` (see the module table)."""
    from wearlife.errors import WearlifeError
    from wearlife.interrupts import TERMINATED, Terminated

    usage_errors, aborts = _framework_exceptions()
    signalled = _interrupt_in_chain(exc)
    if isinstance(signalled, Terminated):
        return TERMINATED, "terminated"
    if signalled is not None or isinstance(exc, aborts):
        return INTERRUPTED, "interrupted"
    if isinstance(exc, SystemExit):
        code = exc.code
        return (code if isinstance(code, int) else (0 if code is None else 1)), ""
    if isinstance(exc, WearlifeError):
        return 2, f"error: {exc}"
    if isinstance(exc, usage_errors):
        return 2, f"error: {_usage_message(exc)}"
    if isinstance(exc, ImportError):
        return 2, f"error: {_missing_extra(exc)}"
    if isinstance(exc, MemoryError):
        return 2, (
            "error: not enough memory for this case; reduce its size (duration, harmonics, "
            "output samples) or check the estimate with --debug"
        )
    if isinstance(exc, OSError):
        return 2, f"error: {_os_error(exc)}"
    where = _innermost_frame(exc)
    return 1, (
        f"internal error: {type(exc).__name__}: {exc}{where} "
        "(a fault of wearlife, not of the input; rerun with --debug for the traceback)"
    )


def _framework_exceptions() -> tuple[tuple[type[BaseException], ...], ...]:
    """(usage-error bases, abort classes) of the command-line framework that is loaded.

    typer >= 0.29 raises its own bundled copy of click's exceptions (bases
    ``typer.exceptions.TyperException`` and ``typer.exceptions.Abort``); older typer and
    plain click raise ``click.exceptions.ClickException`` and ``click.exceptions.Abort``.
    A module that is not imported raised nothing, so only loaded ones are consulted.
    """
    usage: list[type[BaseException]] = []
    aborts: list[type[BaseException]] = []
    typer_exceptions = sys.modules.get("typer.exceptions")
    if typer_exceptions is not None:
        usage.append(typer_exceptions.TyperException)
        aborts.append(typer_exceptions.Abort)
    click_exceptions = sys.modules.get("click.exceptions")
    if click_exceptions is not None:
        usage.append(click_exceptions.ClickException)
        aborts.append(click_exceptions.Abort)
    return tuple(usage), tuple(aborts)


def _usage_message(exc: BaseException) -> str:
    """The framework's message; a global option after the command says where it belongs."""
    option = getattr(exc, "option_name", None)
    if option in GLOBAL_OPTIONS:
        return (
            f"{option} is an option of wearlife itself, not of the command: "
            f"put it before the command (wearlife {option} COMMAND ...)"
        )
    return exc.format_message()  # type: ignore[attr-defined]


def report(exc: BaseException) -> int:
    """Print the one line for ``exc`` on stderr; return the exit status."""
    status, message = classify(exc)
    if message:
        _print(one_line(message))
    return status


def _print(line: str) -> None:
    try:
        from rich.markup import escape

        from wearlife.cli.app import err_console

        head, _, rest = line.partition(": ")
        if head in {"error", "internal error"}:
            err_console.print(f"[red]{head}:[/red] {escape(rest)}", highlight=False, soft_wrap=True)
        else:
            err_console.print(escape(line), highlight=False, soft_wrap=True)
    except BaseException:  # an interrupt while rich loads must still print
        print(line, file=sys.stderr)


def _interrupt_in_chain(exc: BaseException) -> BaseException | None:
    """The interrupt (Ctrl-C, SIGTERM) that ``exc`` is or was raised from, if any.

    Compiled code that a signal interrupts reports it as a ``SystemError`` ("returned a
    result with an exception set") whose context is the interrupt.
    """
    from wearlife.interrupts import Terminated

    seen: set[int] = set()
    current: BaseException | None = exc
    while current is not None and id(current) not in seen:
        if isinstance(current, KeyboardInterrupt | Terminated):
            return current
        if not isinstance(current, SystemError):
            return None
        seen.add(id(current))
        current = current.__cause__ or current.__context__
    return None


def _missing_extra(exc: ImportError) -> str:
    name = (exc.name or "").split(".")[0]
    extra = EXTRAS.get(name)
    if extra is None:
        for module, candidate in EXTRAS.items():
            if module in str(exc):
                name, extra = module, candidate
                break
    if extra is None:
        return f"a required package cannot be imported ({exc})"
    return f"needs the optional package {name}: pip install 'wearlife[{extra}]'"


def _os_error(exc: OSError) -> str:
    reason = exc.strerror or str(exc) or type(exc).__name__
    if exc.filename is not None:
        target = f"{exc.filename} -> {exc.filename2}" if exc.filename2 else str(exc.filename)
        return f"{target}: {reason}"
    return f"{reason} ({type(exc).__name__})" if exc.strerror is None else reason


def _innermost_frame(exc: BaseException) -> str:
    tb = exc.__traceback__
    if tb is None:
        return ""
    while tb.tb_next is not None:
        tb = tb.tb_next
    code = tb.tb_frame.f_code
    return f" in {code.co_name} ({code.co_filename.rsplit('/', 1)[-1]}:{tb.tb_lineno})"
