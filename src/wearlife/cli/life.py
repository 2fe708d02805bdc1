"""``wearlife life``: time to the wear limit from K, p, v and Delta h (Yang, Hals & Moan eq. 24).

The command's body imports the library it calls, so ``wearlife life --help`` (which reads
only the signature) loads none of the numerical stack.
"""

from __future__ import annotations

import math

import typer

from wearlife.cli import options
from wearlife.cli.app import app, console
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.formatting import format_number


@app.command()
def life(
    wear_coefficient: float = options.WEAR_COEFFICIENT,
    contact_pressure: float = options.CONTACT_PRESSURE,
    sliding_speed: float = typer.Option(
        ..., "--sliding-speed", help="Mean sliding speed v = E[s]*nu [m/s], > 0."
    ),
    allowed_wear: float = options.ALLOWED_WEAR,
    running_in_hours: float = options.RUNNING_IN_HOURS,
    as_json: bool = typer.Option(
        False, "--json", help="Print hours, seconds and wear rate as JSON."
    ),
) -> None:
    """Print the time to the wear limit t_max = Delta h / (K p v) + t0 in hours."""
    from wearlife.config.guards import check_plausible
    from wearlife.reliability.life import time_to_wear_limit
    from wearlife.results import dumps_strict

    for field, value in (  # named as the library names them in its own errors
        ("wear_coefficient", wear_coefficient),
        ("contact_pressure", contact_pressure),
        ("sliding_speed", sliding_speed),
        ("allowed_wear", allowed_wear),
        ("running_in_hours", running_in_hours),
    ):
        if math.isfinite(value):
            check_plausible(field, value)
    estimate = time_to_wear_limit(
        allowed_wear=allowed_wear,
        wear_coefficient=wear_coefficient,
        contact_pressure=contact_pressure,
        sliding_speed=sliding_speed,
        running_in_time=running_in_hours * SECONDS_PER_HOUR,
    )
    if as_json:
        typer.echo(dumps_strict(estimate.as_dict()))
    else:
        console.print(
            f"{format_number(estimate.hours)} h  "
            f"(wear rate {format_number(estimate.wear_rate_m_per_h)} m/h)",
            highlight=False,
        )
