"""Write the bundled nearshore scatter diagram of the hinged flap's site (10.9 m water depth).

The offshore climate is the bundled northern North Sea joint model (Haver et al.); its heights
are limited by depth-induced breaking at the flap's depth (:mod:`wearlife.waves.depth_limited`).
Run from the repository root: ``python scripts/nearshore_climate.py`` (rewrites
``src/wearlife/data/nearshore_10m9_scatter.csv``; ``tests/test_nearshore_climate.py`` checks the
file against this construction).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from wearlife.waves.depth_limited import BREAKER_INDEX, HMAX_OVER_HS, depth_limited_diagram
from wearlife.waves.scatter import load_joint_model

#: Water depth of WEC-Sim's OSWEC [m].
DEPTH = 10.9
#: Offshore Hs bin edges [m]: 0.5 m bins up to the last edge below the breaking Hs (4.57 m).
HS_EDGES = np.arange(0.5, 4.5 + 1e-9, 0.5)
#: Tp bin edges [s]: 2 s bins over the model's periods.
TP_EDGES = np.arange(3.0, 21.0 + 1e-9, 2.0)
FILE = Path(__file__).resolve().parents[1] / "src/wearlife/data/nearshore_10m9_scatter.csv"

HEADER = f"""\
# Nearshore scatter diagram for a site in {DEPTH:g} m of water (WEC-Sim's OSWEC), SYNTHESISED:
# the northern North Sea joint Hs-Tp model of Haver et al. (bundled north_sea_joint_model.toml),
# binned in 0.5 m Hs x 2 s Tp cells, with its heights limited by depth-induced breaking: no wave
# is higher than H_b = {BREAKER_INDEX:g} h (McCowan, "On the highest wave of permanent type"), and
# the highest of ~1000 Rayleigh waves is {HMAX_OVER_HS:g} Hs (Longuet-Higgins, "On the statistical
# distribution of the heights of sea waves"), so Hs <= {BREAKER_INDEX:g} h / {HMAX_OVER_HS:g} = \
{BREAKER_INDEX * DEPTH / HMAX_OVER_HS:.2f} m.
# Offshore states below 4.5 m keep their Hs; all above form the saturated row at that breaking
# Hs with their offshore Tp (the period is conserved as a wave shoals): the depth-limited
# filtering of the energetic states of nearshore sites (Folley and Whittaker, "Analysis of the
# nearshore wave energy resource"). Shoaling, refraction and bottom friction below the breaking
# Hs are left out (no bathymetry). Written by scripts/nearshore_climate.py.
"""


def diagram():
    """The nearshore diagram of this file's site and bins."""
    return depth_limited_diagram(load_joint_model(), DEPTH, HS_EDGES, TP_EDGES)


def main() -> None:
    d = diagram()
    rows = ["Hs,period,period_kind,probability"]
    rows += [
        f"{h:.4f},{t:.1f},{d.period_kind},{q:.6e}"
        for h, t, q in zip(d.hs, d.period, d.probability, strict=True)
    ]
    FILE.write_text(HEADER + "\n".join(rows) + "\n", encoding="utf-8")
    print(f"{FILE}: {d.size} states, truncated probability {d.truncated_probability:.2e}")
    print(f"states with Hs at the breaking limit: {np.sum(d.probability[d.hs == d.hs.max()]):.4f}")


if __name__ == "__main__":
    main()
