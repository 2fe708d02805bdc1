"""``wearlife hydro response FILE``: heave RAOs of the bodies of a BEM file with a linear PTO.

The command's body imports the library it calls, so ``wearlife hydro --help`` loads none of the
numerical stack.
"""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from wearlife.cli.app import console, print_table
from wearlife.cli.hydro import hydro_app
from wearlife.errors import InputError, check_positive

#: the name of the sea bed as the PTO's second end (a case file's ``FIXED`` body name)
SEA_BED = "fixed"


@hydro_app.command("response")
def response(
    path: Path = typer.Argument(..., help="BEM file: capytaine .nc or WAMIT .out."),
    period: list[float] = typer.Option(..., "--period", help="Wave period T [s]; repeatable."),
    between: tuple[str, str] | None = typer.Option(
        None,
        "--between",
        help=f"The PTO's two bodies A B (stroke x_A - x_B); B = '{SEA_BED}' is the sea bed. "
        "Default: the file's one body and the sea bed.",
    ),
    pto_damping: float = typer.Option(0.0, "--pto-damping", help="PTO damping [N s/m]."),
    pto_stiffness: float = typer.Option(0.0, "--pto-stiffness", help="PTO stiffness [N/m]."),
    height: float | None = typer.Option(
        None, "--height", help="Wave height H [m]: amplitudes and power at a = H/2."
    ),
    rho: float | None = typer.Option(
        None, "--rho", help="Water density [kg/m^3]; WAMIT default 1025, capytaine the file's."
    ),
    no_coupling: bool = typer.Option(
        False, "--no-coupling", help="Drop the hydrodynamic terms between different bodies."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the result as JSON (SI units)."),
) -> None:
    """Heave RAOs of every body, the PTO stroke and its mean power (frequency domain)."""
    import numpy as np

    from wearlife.config.bodies import FIXED
    from wearlife.config.guards import check_steepness
    from wearlife.hydro.dataset import bodies, dof_name
    from wearlife.hydro.frequency_response import LinearPTO, frequency_response
    from wearlife.hydro.load import load_hydrodynamics

    if not path.is_file():
        raise InputError("FILE", str(path), "file not found")
    ds = load_hydrodynamics(path, rho=rho)
    names = bodies(ds)
    if between is None:
        if len(names) > 1:
            raise InputError("--between", None, f"{path.name} holds several: {', '.join(names)}")
        between = (names[0], FIXED)
    a, b = between
    pto = LinearPTO(a, None if b == FIXED else b, damping=pto_damping, stiffness=pto_stiffness)
    for end in (a, b):
        if end != FIXED and end not in names:
            raise InputError("--between", end, f"must be one of {', '.join(names)} or '{FIXED}'")
    periods = np.array([check_positive("--period", t, "s") for t in period])
    amplitude = 1.0 if height is None else check_positive("--height", height, "m") / 2
    if height is not None:  # linear wave theory ends where the wave breaks
        for t in periods:
            check_steepness("--height", height, float(t))
    fr = frequency_response(ds, 2 * np.pi / periods, ptos=[pto], coupling=not no_coupling)
    rows = []
    for k, t in enumerate(periods):
        row = {"period": float(t), "omega": float(fr.omega[k])}
        for body in names:
            x = fr.rao(dof_name(body, "Heave"))[k]
            row[body] = {
                "amplitude": abs(x) * amplitude,
                "phase_deg": float(np.degrees(np.angle(x))),
            }
        rel = fr.relative(pto)[k]
        row["relative"] = {
            "amplitude": abs(rel) * amplitude,
            "phase_deg": float(np.degrees(np.angle(rel))),
        }
        row["mean_power"] = float(fr.pto_power(pto)[k]) * amplitude**2
        rows.append(row)
    unit = "m/m" if height is None else "m"
    if as_json:
        head = {
            "file": str(path),
            "between": [a, b],
            "pto_damping": pto_damping,
            "pto_stiffness": pto_stiffness,
            "wave_amplitude": amplitude if height is not None else None,
            "coupling": not no_coupling,
            "units": {"amplitude": unit, "mean_power": "W" if height else "W/m^2"},
        }
        console.print_json(json.dumps({**head, "periods": rows}))
        return
    scale = "per unit wave amplitude" if height is None else f"H = {height:g} m"
    table = Table(title=escape(f"heave response, {path.name}, PTO {a}-{b}, {scale}"))
    table.add_column(escape("T [s]"), justify="right")  # "[s]" would read as rich markup
    for body in [*names, "relative"]:
        table.add_column(escape(f"|x| {body} [{unit}]"), justify="right")
        table.add_column(escape("phase [deg]"), justify="right")
    table.add_column(escape("power [kW]" if height else "power/a^2 [kW/m^2]"), justify="right")
    for row in rows:
        cells = [f"{row['period']:g}"]
        for body in [*names, "relative"]:
            cells += [f"{row[body]['amplitude']:.4g}", f"{row[body]['phase_deg']:.1f}"]
        cells.append(f"{row['mean_power'] / 1e3:.4g}")
        table.add_row(*cells)
    print_table(console, table)
