"""Sensitivity table of the fire-ring wear: worn width after the hours and life per variant.

Runs the Diesel case (default: the bundled one) and each variant of
:data:`wearlife.sweep.diesel_sensitivity.VARIANTS`, and prints a markdown table of the worn
width [um] and life [h] at every speed with the factor to the case's worn width, then the
largest factor. ``--law thesis`` runs the same table with the thesis's wear law,
``--no-feedback`` on the new face (no worn-profile feedback), ``--only TEXT`` only the
variants whose name contains TEXT. Usage::

    python scripts/diesel_sensitivity.py [case.toml] [--law continuous|thesis] [--no-feedback]
        [--only TEXT]
"""

from __future__ import annotations

import argparse
import time
import tomllib
from pathlib import Path

from wearlife.config import parse_case
from wearlife.sweep.diesel_sensitivity import VARIANTS, sensitivity

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"


def _cell(row: dict) -> str:
    life = "none" if row["life_hours"] is None else f"{row['life_hours']:.0f}"
    ratio = f" ({row['width_ratio']:.2f}x)" if "width_ratio" in row else ""
    return f"{row['worn_width'] * 1e6:.3g}{ratio} / {life}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=str(CASE))
    parser.add_argument("--law", choices=("continuous", "thesis"), default=None)
    parser.add_argument("--no-feedback", action="store_true", help="new face only")
    parser.add_argument("--only", default="", help="variants whose name contains this")
    args = parser.parse_args()
    path = Path(args.case)
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    if args.law is not None:
        data.setdefault("wear", {})["wear_law"] = args.law
    if args.no_feedback:
        data.setdefault("wear", {})["feedback"] = False
    loaded = parse_case(data, path)
    start = time.perf_counter()
    variants = tuple(v for v in VARIANTS if args.only in v.name)
    out = sensitivity(loaded, variants, data=data)
    speeds = list(out["case"])
    hours = loaded.config.wear.hours
    fed = "with" if loaded.config.wear.feedback else "without"
    law = loaded.config.wear.wear_law
    print(f"wear law {law}, {fed} feedback; cells: worn width after {hours:g} h [um]")
    print("(factor to the case) / life to the limit [h]\n")
    print("| variant | " + " | ".join(f"{s} rpm" for s in speeds) + " |")
    print("|---|" + "---|" * len(speeds))
    print("| case as given | " + " | ".join(_cell(out["case"][s]) for s in speeds) + " |")
    for name, rows in out["variants"].items():
        print(f"| {name} | " + " | ".join(_cell(rows[s]) for s in speeds) + " |")
    print(
        f"\nlargest factor between a variant's worn width and the case's: "
        f"{out['max_width_ratio']:.2f} ({time.perf_counter() - start:.0f} s)"
    )


if __name__ == "__main__":
    main()
