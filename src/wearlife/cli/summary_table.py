"""The table ``wearlife run`` prints after a case, and the checks printed with it.

* The published column (Yang, Hals & Moan, Table 1) appears only when the case is that
  paper's case (:func:`wearlife.published.differences` is empty), with a verdict per band;
  otherwise a note names what differs. Each ``OUT`` row is explained under the table.
* A ``wec`` run without ``[end_stops]`` whose heave leaves the cylinder's half-stroke gets a
  warning: without that table the model has no end stops, so such a run is outside the PTO's
  range.
"""

from __future__ import annotations

import numpy as np
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from wearlife import published
from wearlife.cli.app import print_table
from wearlife.config import LoadedCase
from wearlife.formatting import format_number
from wearlife.results import CaseResult, summary_unit


def print_summary(console: Console, err: Console, loaded: LoadedCase, result: CaseResult) -> None:
    """Print the run's numbers, with the published column only for the published case."""
    rows = list(result.table)
    if not rows:
        for section in ("hydro", "motion", "sliding", "wear", "life", "seals"):
            for key, value in result.summary.get(section, {}).items():
                if isinstance(value, float | int) and not isinstance(value, bool):
                    rows.append((f"{section}.{key}", value, None))
    # the published column is Yang, Hals & Moan's Table 1: only a wec case can be that case
    has_reference = loaded.kind == "wec" and any(ref is not None for _, _, ref in rows)
    differs = published.differences(loaded) if has_reference else []
    with_reference = has_reference and not differs
    title = "wearlife vs Yang, Hals & Moan, Table 1" if with_reference else "wearlife summary"
    table = Table(title=title, show_header=True)
    table.add_column("quantity")
    table.add_column("wearlife", justify="right")
    if with_reference:
        table.add_column("paper", justify="right")
        table.add_column("diff.", justify="right")
        table.add_column("band", justify="right")
    for name, value, ref in rows:
        label = published.LABELS.get(name, name) if with_reference else labelled(name)
        cells = [escape(label), format_number(value)]
        if with_reference:
            cells += (
                ["", "", ""]
                if ref is None
                else [
                    f"{ref:.4g}",
                    published.difference(name, value, ref),
                    published.verdict(name, value, ref),
                ]
            )
        table.add_row(*cells)
    print_table(console, table)
    if with_reference:
        for label, reason in published.out_reasons(rows):
            console.print(f"OUT {escape(label)}: {escape(reason)}", highlight=False)
    if has_reference and differs:
        shown = ", ".join(differs[:4]) + (" ..." if len(differs) > 4 else "")
        console.print(
            "no comparison with Yang, Hals & Moan Table 1: this case differs from the paper's "
            f"sea state and PTO in {escape(shown)}",
            highlight=False,
        )
    _warn_stroke(err, loaded, result)


def labelled(key: str) -> str:
    """``key [unit]`` from the summary-unit registry (``[-]`` for a dimensionless number)."""
    unit = summary_unit(key)
    if unit is None:
        return key
    return f"{key} [{'-' if unit == '1' else unit}]"


def _warn_stroke(err: Console, loaded: LoadedCase, result: CaseResult) -> None:
    """Warn when a ``wec`` run without end stops exceeded the cylinder's half-stroke."""
    if loaded.kind != "wec" or "timeseries" not in result.datasets:
        return
    if loaded.config.end_stops is not None:
        return
    half = 0.5 * loaded.config.pto.cylinder.stroke
    peak = float(np.max(np.abs(result.datasets["timeseries"]["position"].values)))
    if peak > half:
        err.print(
            f"[yellow]warning:[/yellow] the heave reached {peak:.3g} m, beyond the half-stroke "
            f"{half:.3g} m of pto.cylinder.stroke = {2 * half:g} m: the piston would hit its "
            "end stop, which this case does not model (it has no end_stops table); results past "
            "it are not physical "
            "(lower the sea state or lengthen the stroke)",
            highlight=False,
        )
