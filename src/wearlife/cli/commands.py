"""Which module defines each command, so a command imports only what it runs.

``wearlife --version``, ``wearlife --help`` and a mistyped command import none of the command
modules (numba, the solver, xarray, matplotlib): :func:`listing` answers them from
:data:`COMMANDS` (name -> defining modules and the first paragraph of the command's help, the
text ``--help`` lists). ``tests/test_cli_startup.py`` checks the table against the commands.
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence

import typer

#: command -> (modules of :mod:`wearlife.cli` that define it, first paragraph of its help)
COMMANDS: dict[str, tuple[tuple[str, ...], str]] = {
    "calibrate": (
        ("calibrate",),
        "Fit alpha, beta, gamma (least squares with intervals) and the MSU thesis' point mapping.",
    ),
    "life": (
        ("life",),
        "Print the time to the wear limit t_max = Delta h / (K p v) + t0 in hours.",
    ),
    "report": (
        ("report",),
        "Write one HTML page: summary tables, figures, energy budget and the PTO bond graph.",
    ),
    "run": (
        ("run",),
        "Run a case file; write summary.json, timeseries.nc and PNG plots to the output folder.",
    ),
    "demo": (
        ("run",),
        "Run the WEC of Yang, Hals & Moan as published (sphere, hydraulic PTO, seal life).",
    ),
    "sweep": (
        ("sweep",),
        "Run the case's state model in every sea state; write long-term life and plots.",
    ),
    "reliability": (
        ("sweep",),
        "Probabilistic life from a finished sweep: MC and FORM P(T < t), R(t), life at target R.",
    ),
    "study": (
        ("study",),
        "Run every design of the case's [study] over its climate; write the energy-life front.",
    ),
    "wear": (
        ("wear",),
        "Sliding statistics, wear depth vs time and life from a motion record.",
    ),
    "hydro": (("hydro", "hydro_response"), "Buoy hydrodynamic coefficients (SI units)."),
    "rii": (
        ("rii",),
        "Radioactive-ion-implantation wear measurement: implant, count time, sensitivity.",
    ),
}

#: Options of ``wearlife`` itself that take no value (they may precede the command name).
_FLAGS = frozenset({"--version", "--debug", "--verbose", "-v", "--help"})


def command_name(args: Sequence[str]) -> str | None:
    """The command an argument list names: its first word that is not a global flag."""
    for arg in args:
        if arg not in _FLAGS:
            return arg
    return None


def load(name: str) -> bool:
    """Import the modules that define command ``name``; False if no command has that name."""
    entry = COMMANDS.get(name)
    if entry is None:
        return False
    for module in entry[0]:
        importlib.import_module(f"wearlife.cli.{module}")
    return True


def registered(app: typer.Typer, name: str) -> bool:
    """Whether ``app`` already holds a command or group ``name`` (one added in-process)."""
    names = {info.name for info in app.registered_commands}
    names |= {info.name for info in app.registered_groups}
    return name in names


def listing(app: typer.Typer) -> typer.Typer:
    """A copy of ``app``'s root (options, callback) whose commands are entries of the listing.

    Used only when no command runs: ``--help``, ``--version``, no arguments, an unknown
    command (its "did you mean" comes from these names).
    """
    info = app.info
    root = typer.Typer(
        name=info.name,
        help=info.help,
        no_args_is_help=info.no_args_is_help,
        pretty_exceptions_enable=False,
        rich_markup_mode=None,
        add_completion=False,
    )
    root.registered_callback = app.registered_callback
    for name, (_, text) in COMMANDS.items():
        root.command(name=name, help=text)(_listed)
    return root


def _listed() -> None:  # pragma: no cover - never invoked: a named command loads the real one
    """An entry of the command listing."""
