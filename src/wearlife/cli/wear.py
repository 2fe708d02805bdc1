"""``wearlife wear``: the wear-and-life chain on a motion record file.

The command's body imports the case runner, so ``wearlife wear --help`` loads none of the
numerical stack.
"""

from __future__ import annotations

from pathlib import Path

import typer

from wearlife.cli import options
from wearlife.cli.app import app


@app.command()
def wear(
    record: Path = typer.Argument(
        ...,
        metavar="RECORD",
        help="Motion record: CSV with columns time [s], position [m]; or NetCDF.",
    ),
    output: Path = options.OUTPUT,
    wear_coefficient: float = options.WEAR_COEFFICIENT,
    contact_pressure: float = options.CONTACT_PRESSURE,
    allowed_wear: float = options.ALLOWED_WEAR,
    running_in_hours: float = options.RUNNING_IN_HOURS,
    threshold: float = typer.Option(
        1e-4, "--threshold", help="Turning-point hysteresis [m] that drops numerical noise."
    ),
    window: tuple[float, float] | None = typer.Option(
        None, "--window", help="Statistics window START STOP [s]; whole record by default."
    ),
    overwrite: bool = options.OVERWRITE,
) -> None:
    """Sliding statistics, wear depth vs time and life from a motion record."""
    from wearlife.cli.run import execute_parsed
    from wearlife.config import parse_case

    data: dict = {
        "case": {"kind": "wear_record", "name": record.stem},
        "record": {"path": str(record.resolve())},
        "wear": {
            "wear_coefficient": wear_coefficient,
            "contact_pressure": contact_pressure,
            "allowed_wear": allowed_wear,
            "running_in_hours": running_in_hours,
            "amplitude_threshold": threshold,
        },
    }
    if window is not None:
        data["analysis"] = {"window": list(window)}
    execute_parsed(parse_case(data, Path.cwd() / "wear-command.toml"), output, overwrite)
