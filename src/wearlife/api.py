"""The public Python API: run a case, a sweep or a reliability analysis from Python.

These are the steps the ``wearlife run``, ``wearlife sweep`` and ``wearlife reliability``
commands take, as functions returning objects instead of printing::

    import wearlife
    result = wearlife.run("examples/wear_record.toml")
    result.summary["life"]["hours"]          # numbers, as in summary.json
    result.timeseries                        # xarray.Dataset, as in timeseries.nc
    result.write("out")                      # summary.json, NetCDF and PNG files

A sweep and a reliability analysis work on folders (a sweep writes each sea state as it
finishes, so that it can resume), so :func:`sweep` and :func:`reliability` take the output
folder and return what they wrote.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import xarray as xr
from matplotlib.figure import Figure

from wearlife.cases import run_case
from wearlife.config import LoadedCase, case_inputs, load_case
from wearlife.config.guards import check_cost
from wearlife.errors import InputError
from wearlife.outdir import claim_output
from wearlife.residuals import check_residuals
from wearlife.results import CaseResult
from wearlife.sweep.run import run_reliability, run_sweep

__all__ = [
    "ReliabilityResult",
    "Result",
    "SweepResult",
    "load_case",
    "reliability",
    "run",
    "sweep",
]


def _loaded(case: str | Path | LoadedCase) -> LoadedCase:
    if isinstance(case, LoadedCase):
        return case
    _check_type("CASE", case, (str, Path), "must be a case file (str or pathlib.Path) or a case")
    return load_case(case)


def _check_type(name: str, value: Any, types: tuple[type, ...], allowed: str) -> None:
    """Refuse an argument of the wrong type as the CLI refuses its option (InputError)."""
    wrong = not isinstance(value, types) or (isinstance(value, bool) and bool not in types)
    if wrong:
        raise InputError(name, value, allowed)


def _check_folder(name: str, value: Any) -> Path:
    _check_type(name, value, (str, Path), "must be a folder path (str or pathlib.Path)")
    return Path(value)


def _check_flags(**flags: Any) -> None:
    for name, value in flags.items():
        _check_type(f"--{name.replace('_', '-')}", value, (bool,), "must be True or False")


@dataclass(frozen=True)
class Result:
    """The result of one case run, before (or without) writing it.

    Attributes
    ----------
    case : LoadedCase
        The validated case that ran.
    raw : CaseResult
        Everything the run produced (summary, datasets, figure factories, terminal table).
    """

    case: LoadedCase
    raw: CaseResult

    @property
    def summary(self) -> dict[str, Any]:
        """The numbers of ``summary.json`` (SI units; keys in docs/outputs.md)."""
        return self.raw.summary

    @property
    def timeseries(self) -> xr.Dataset:
        """The time series of ``timeseries.nc``: every variable with ``units`` and ``long_name``."""
        return self.raw.datasets["timeseries"]

    @property
    def datasets(self) -> dict[str, xr.Dataset]:
        """Every dataset the run writes, by file stem (``timeseries``, ``spectra``, ...)."""
        return dict(self.raw.datasets)

    def plots(self) -> dict[str, Figure]:
        """The run's figures as matplotlib ``Figure`` objects, by file stem (no pyplot)."""
        return {name: make() for name, make in self.raw.figures.items()}

    def write(self, folder: str | Path, *, overwrite: bool = False) -> list[Path]:
        """Write the files of ``wearlife run`` into ``folder``; return their paths.

        A non-empty folder is refused (:class:`wearlife.errors.InputError`) unless
        ``overwrite``.
        """
        _check_flags(overwrite=overwrite)
        with claim_output(
            _check_folder("--output", folder),
            command="run",
            kind=self.case.kind,
            overwrite=overwrite,
            inputs=case_inputs(self.case),
        ) as claimed:
            claimed.replace_contents()
            return claimed.write(self.raw)


def run(case: str | Path | LoadedCase, *, force: bool = False) -> Result:
    """Validate (if given a path) and run one case; nothing is written.

    The same checks as ``wearlife run``: a case estimated to need more than the machine's
    memory or a day is refused unless ``force``; a run whose solver residuals (energy balance,
    oil volume) exceed their limits raises instead of returning a result.

    Parameters
    ----------
    case : str, Path or LoadedCase
        A case file (TOML) or a case from :func:`load_case`.
    force : bool, default False
        Run a case above the cost limits anyway.
    """
    _check_flags(force=force)
    loaded = _loaded(case)
    check_cost(loaded.kind, loaded.config, force=force)
    raw = run_case(loaded)
    check_residuals(raw.summary)
    return Result(case=loaded, raw=raw)


@dataclass(frozen=True)
class SweepResult:
    """A finished long-term sweep and the folder that holds it."""

    folder: Path

    @property
    def summary(self) -> dict[str, Any]:
        """The sweep's ``summary.json`` (``long_term.life.hours`` is the long-term life)."""
        return json.loads((self.folder / "summary.json").read_text(encoding="utf-8"))

    @property
    def states(self) -> xr.Dataset:
        """Per sea state results (``states.nc``): Hs, period, probability, sliding, wear."""
        return xr.load_dataset(self.folder / "states.nc", engine="h5netcdf")


@dataclass(frozen=True)
class ReliabilityResult:
    """A finished probabilistic life analysis and the folder that holds it."""

    folder: Path

    @property
    def summary(self) -> dict[str, Any]:
        """The analysis' ``summary.json`` (``reliability.life_at_target_hours``, FORM, MC)."""
        return json.loads((self.folder / "summary.json").read_text(encoding="utf-8"))

    @property
    def curve(self) -> xr.Dataset:
        """R(t) with its confidence band over ``time_hours`` (``reliability.nc``)."""
        return xr.load_dataset(self.folder / "reliability.nc", engine="h5netcdf")


def sweep(
    case: str | Path | LoadedCase,
    folder: str | Path,
    *,
    scatter: str | Path | None = None,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    overwrite: bool = False,
) -> SweepResult:
    """Run the case's per-sea-state model over its scatter diagram (``wearlife sweep``).

    Writes the sweep folder (``states/``, ``states.nc``, plots, ``summary.json``) exactly as
    the command does and returns it. A case from :func:`load_case` (or :func:`parse_case`)
    runs as it is in memory, edits included; the file it came from is not read again.

    The solver residuals of every record of every state are checked; the records above their
    limits are listed in ``summary["sweep"]["residual_failures"]``.

    Raises
    ------
    InputError
        An argument of the wrong type or value, with the message of the command's option.
    """
    _check_type("--workers", workers, (int,), "must be an integer >= 1")
    if scheduler is not None:
        _check_type("--scheduler", scheduler, (str,), "must be an address (str)")
    if scatter is not None:
        scatter = Path(_check_folder("--scatter", scatter))
    _check_flags(resume=resume, overwrite=overwrite)
    output = _check_folder("--output", folder)
    run_sweep(
        _loaded(case),
        output,
        scatter=scatter,
        workers=workers,
        scheduler=scheduler,
        resume=resume,
        overwrite=overwrite,
    )
    return SweepResult(folder=output)


def reliability(
    case: str | Path | LoadedCase,
    sweep_folder: str | Path | SweepResult,
    folder: str | Path,
    *,
    overwrite: bool = False,
) -> ReliabilityResult:
    """Probabilistic life from a finished sweep (``wearlife reliability``; extra ``reliability``).

    Writes ``reliability.nc``, ``reliability_curve.png`` and ``summary.json`` into ``folder``.
    """
    if isinstance(sweep_folder, SweepResult):
        source = sweep_folder.folder
    else:
        source = _check_folder("--from", sweep_folder)
    _check_flags(overwrite=overwrite)
    output = _check_folder("--output", folder)
    run_reliability(_loaded(case), source, output, overwrite=overwrite)
    return ReliabilityResult(folder=output)
