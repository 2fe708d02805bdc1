"""``wearlife calibrate``: running-in coefficients from a wear history (MSU thesis eqs. 5.18-5.23).

The cycle enters through two numbers of the simulated cycle at the history's speed (in the
diesel case's ``summary.json``: ``speeds.<rpm>.cycle.mean_wear_power`` and
``mean_piston_speed``). The command's body imports the library it calls, so
``wearlife calibrate --help`` loads none of the numerical stack.
"""

from __future__ import annotations

from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from wearlife.cli.app import app, console, print_table
from wearlife.errors import InputError, check_positive


@app.command()
def calibrate(
    history: Path = typer.Argument(
        ..., help="CSV with header hours,wear_rate_m_per_h: worn-width rate [m/h] vs time [h]."
    ),
    mean_wear_power: float = typer.Option(
        ...,
        "--mean-wear-power-w",
        help="Mean friction power of the cycle while lambda < 5, P_w [W], > 0.",
    ),
    mean_piston_speed: float = typer.Option(
        ..., "--mean-piston-speed", help="Mean piston speed 2 s n [m/s], > 0."
    ),
    ring_diameter: float = typer.Option(0.130, "--ring-diameter", help="Ring diameter D_r [m]."),
    ring_thickness: float = typer.Option(
        3.91e-3, "--ring-thickness", help="Ring axial height T_r [m]."
    ),
    confidence: float = typer.Option(
        0.95, "--confidence", help="Level of the fitted intervals [-], in (0, 1)."
    ),
    relative_error: float = typer.Option(
        0.1, "--relative-error", help="Input error for the thesis' linear propagation [-]."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the result as JSON (SI units)."),
) -> None:
    """Fit alpha, beta, gamma (least squares with intervals) and the MSU thesis' point mapping."""
    from wearlife.results import dumps_strict
    from wearlife.wear.calibration import calibrate as calibrate_history
    from wearlife.wear.calibration import read_wear_rate_history
    from wearlife.wear.running_in import CycleWearIntegrals, RingGeometry
    from wearlife.wear.uncertainty import seed_relative_errors

    power = check_positive("--mean-wear-power-w", mean_wear_power, "W")
    speed = check_positive("--mean-piston-speed", mean_piston_speed, "m/s")
    try:
        geometry = RingGeometry(diameter=ring_diameter, thickness=ring_thickness)
    except InputError as exc:
        option = "--ring-diameter" if "diameter" in exc.field else "--ring-thickness"
        raise InputError(option, exc.value, exc.allowed) from None
    if not 0.0 < confidence < 1.0:
        raise InputError("--confidence", confidence, "must lie in (0, 1)")
    integrals = CycleWearIntegrals(period=1.0, wear_work=power, sliding_distance=speed)
    t, y = read_wear_rate_history(history, field="HISTORY")
    cal = calibrate_history(t, y, integrals=integrals, geometry=geometry, confidence=confidence)
    seed = seed_relative_errors(relative_error)
    if as_json:
        typer.echo(dumps_strict({**cal.as_dict(), "thesis_linear_relative_error": seed}))
        return
    table = Table(title=f"running-in coefficients from {history.name}")
    for column in (
        "",
        "least squares",
        f"{100 * confidence:g} % interval",
        "point mapping",
        f"thesis, +-{100 * relative_error:g} % inputs",
    ):
        table.add_column(column, justify="right")
    for name, unit in (("alpha", "m^2/N"), ("beta", "1/m"), ("gamma", "m^2/N")):
        lo, hi = cal.intervals[name]
        table.add_row(
            escape(f"{name} [{unit}]"),
            f"{getattr(cal.fitted, name):.4g}",
            f"{lo:.4g} .. {hi:.4g}",
            f"{getattr(cal.point, name):.4g}",
            f"+-{seed[name]:.2g} (relative)",
        )
    print_table(console, table)
