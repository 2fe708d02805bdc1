"""Yang, Hals & Moan Table 1 and life from the bundled ``wec`` case over several random-phase seeds.

Usage: python scripts/wec_table1.py [CASE.toml] [--seeds N] [--latching on|off]
Prints, per statistic, the mean and spread (min..max) over the seeds beside the seed's value
and the issue's acceptance band.
"""

from __future__ import annotations

import argparse
import tomllib
from pathlib import Path

import numpy as np

from wearlife.cases.wec import run
from wearlife.config import parse_case

ROOT = Path(__file__).resolve().parents[1]
# (summary path, published value, relative band or None, label)
TARGETS = [
    (("statistics", "normal_force", "mean"), 4737.0, 0.10, "normal force mean [N]"),
    (("statistics", "normal_force", "cov"), 0.0044, None, "normal force CoV (< 0.02)"),
    (("statistics", "velocity", "mean_abs"), 0.2854, 0.15, "mean |v| [m/s]"),
    (("statistics", "velocity", "std"), 0.3526, 0.15, "velocity std [m/s]"),
    (("statistics", "speed", "std"), 0.3526, 0.15, "  same, read as std |v| [m/s]"),
    (("statistics", "velocity", "max_abs"), 1.3639, 0.25, "max |v| [m/s]"),
    (("statistics", "position", "mean"), 0.0485, None, "position mean [m]"),
    (("statistics", "position", "std"), 0.5688, 0.15, "position std [m]"),
    (("statistics", "position", "skewness"), 0.1010, None, "position skewness"),
    (("statistics", "position", "kurtosis"), 4.162, None, "position kurtosis (> 3.5)"),
    (("spectral_peaks", "wave"), 0.5522, None, "wave spectral peak [rad/s]"),
    (("spectral_peaks", "motion"), 0.5329, None, "motion spectral peak [rad/s]"),
    (("sliding", "mean_speed"), 0.28, None, "sliding speed E[s] nu [m/s]"),
    (("life", "hours"), 3307.0, 0.20, "life [h]"),
    (("energy", "balance_residual"), 0.0, None, "energy residual (rel.)"),
    (("energy", "generator_mean_power"), float("nan"), None, "generator power [W]"),
]


def _get(d, path):
    for k in path:
        d = d[k]
    return float(d)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("case", nargs="?", default=str(ROOT / "examples" / "wec_sphere.toml"))
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--latching", choices=["on", "off", "case"], default="case")
    args = ap.parse_args()
    path = Path(args.case)
    data = tomllib.loads(path.read_text())
    if args.latching != "case":
        data.setdefault("latching", {})["enabled"] = args.latching == "on"
    rows = []
    for k in range(args.seeds):
        data["sea_state"]["seed"] = 1000 + k
        rows.append(run(parse_case(data, path)).summary)
    print(f"{'quantity':32s} {'Yang, Hals & Moan':>9s} {'mean':>9s} {'min':>9s} {'max':>9s}  band")
    for key, ref, band, label in TARGETS:
        v = np.array([_get(s, key) for s in rows])
        ok = ""
        if band is not None:
            ok = "ok" if abs(v.mean() / ref - 1.0) <= band else "OUT"
            ok = f"±{band:.0%} {ok}"
        print(f"{label:32s} {ref:9.4g} {v.mean():9.4g} {v.min():9.4g} {v.max():9.4g}  {ok}")


if __name__ == "__main__":
    main()
