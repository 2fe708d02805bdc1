"""Extremes of the top operating row of the climate case: peak statistics against 3 h runs.

For the most probable states of one Hs row of examples/wec_sphere.toml's diagram (default the
top operating row, Hs 4.75 m), the expected end-stop contacts and the most probable largest
heave over a 3 h state from the peak tails of ``--records`` 1500 s records
(:mod:`wearlife.reliability.extremes`, what ``wearlife sweep`` reports), against a direct
simulation of the state's full 3 h (11 000 s with the 200 s ramp and transient), ``--direct``
records of it. Both are simulated as ``wearlife sweep`` simulates them, with the case's
``[long_term] random_spacing`` (equally spaced harmonics repeat after 2 pi / d_omega = 628 s,
so an 11 000 s record of them holds the extremes of 628 s only)::

    PYTHONPATH=src python scripts/extremes_check.py [--hs 4.75] [--states 3] [--records 3]
        [--direct 4]
"""

from __future__ import annotations

import argparse
import copy
import tomllib
import warnings
from pathlib import Path

import numpy as np

from wearlife.cases.wec import state_model
from wearlife.config import parse_case
from wearlife.reliability.extremes import state_extremes
from wearlife.sweep.states import diagram_for_case, swept_config

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "wec_sphere.toml"
DIRECT = 11_000.0  # s: 3 h of statistics after the 200 s start


def _config(data: dict, duration: float):
    data = copy.deepcopy(data)
    data["long_term"].update(duration=duration, stats_window=[200.0, duration])
    cfg = parse_case(data, CASE).config
    return swept_config(cfg, cfg.long_term.random_spacing)


def main() -> None:
    """Print the comparison table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hs", type=float, default=4.75)
    parser.add_argument("--states", type=int, default=3)
    parser.add_argument("--records", type=int, default=3)
    parser.add_argument("--direct", type=int, default=4)
    args = parser.parse_args()
    data = tomllib.loads(CASE.read_text(encoding="utf-8"))
    loaded = parse_case(data, CASE)
    diagram = diagram_for_case(loaded.config.long_term, loaded.resolve)
    row = np.flatnonzero(np.isclose(diagram.hs, args.hs))
    chosen = row[np.argsort(-diagram.probability[row])][: args.states]
    duration = DIRECT - 200.0
    print(
        "| Tp [s] | probability | contacts / 3 h, statistics | contacts, direct | largest "
        "heave [m], statistics | largest heave, direct | peak force, direct [MN] |"
    )
    print("|---|---|---|---|---|---|---|")
    for i in chosen:
        sea = diagram.states()[i]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            estimates = [
                state_extremes(
                    state_model(sea, seed, _config(data, 1500.0)).extras, duration=duration
                )
                for seed in range(args.records)
            ]
            direct = [
                state_model(sea, 99 + r, _config(data, DIRECT)).extras for r in range(args.direct)
            ]
        contacts = [e["contacts"] for e in estimates]
        largest = [max(e["largest_upper"], -e["largest_lower"]) for e in estimates]
        counted = [d["end_stop_contacts"] for d in direct]
        heave = [d["position_max_abs"] for d in direct]
        force = max(d.get("end_stop_peak_force", 0.0) for d in direct) / 1e6
        print(
            f"| {sea.period:g} | {diagram.probability[i]:.4f} | {np.mean(contacts):.2f} "
            f"({min(contacts):.2f}–{max(contacts):.2f}) | {np.mean(counted):.2f} "
            f"({min(counted):.0f}–{max(counted):.0f}) | "
            f"{np.mean(largest):.2f} ({min(largest):.2f}–{max(largest):.2f}) | "
            f"{np.mean(heave):.2f} ({min(heave):.2f}–{max(heave):.2f}) | {force:.2f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
