"""Record the figures the WEC redesign must keep: bundled WEC and ``wec_linear``.

Run: ``PYTHONPATH=src .venv/bin/python scripts/wec_baseline.py [-o tests/data/wec_baseline.json]``.

Runs the bundled ``wec_sphere.toml`` (what ``wearlife demo`` runs) and
``examples/wec_linear.toml`` through :func:`wearlife.cases.run_case` and writes their Table 1
statistics, spectral peaks, sliding speed and life (the summary keys of
``PAPER_TABLE1``) and the ``wec_linear`` motion statistics to a JSON file. The file written
before the composable-WEC redesign (issue 12) is ``tests/data/wec_baseline.json``;
``tests/test_wec_baseline.py`` checks that the redesigned model gives the same figures
within 0.5 %.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import warnings
from importlib.resources import as_file, files
from pathlib import Path

from wearlife.cases import run_case
from wearlife.config import load_case

ROOT = Path(__file__).resolve().parents[1]

#: summary paths recorded for the bundled WEC (Table 1 of Yang, Hals & Moan + life)
WEC_KEYS = (
    "statistics.normal_force.mean",
    "statistics.normal_force.std",
    "statistics.normal_force.cov",
    "statistics.velocity.mean_abs",
    "statistics.velocity.std",
    "statistics.speed.std",
    "statistics.velocity.max_abs",
    "statistics.position.mean",
    "statistics.position.std",
    "statistics.position.skewness",
    "statistics.position.kurtosis",
    "spectral_peaks.wave",
    "spectral_peaks.motion",
    "sliding.mean_speed",
    "life.hours",
    "energy.absorbed_mean_power",
    "energy.generator_mean_power",
)
#: summary paths recorded for examples/wec_linear.toml
LINEAR_KEYS = (
    "motion.position.std",
    "motion.position.mean",
    "motion.position.skewness",
    "motion.position.kurtosis",
    "motion.velocity.std",
    "motion.velocity.max",
    "motion.spectral_peak",
    "motion.pto_power_mean",
    "sliding.mean_speed",
    "life.hours",
)


def lookup(tree: dict, dotted: str) -> float:
    """Value at a dotted summary path."""
    for part in dotted.split("."):
        tree = tree[part]
    return float(tree)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", type=Path, default=ROOT / "tests/data/wec_baseline.json")
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    out: dict = {}
    with as_file(files("wearlife") / "data" / "wec_sphere.toml") as path:
        summary = run_case(load_case(path)).summary
    out["wec_sphere"] = {k: lookup(summary, k) for k in WEC_KEYS}
    summary = run_case(load_case(ROOT / "examples/wec_linear.toml")).summary
    out["wec_linear"] = {k: lookup(summary, k) for k in LINEAR_KEYS}
    commit = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True
    ).stdout.strip()
    out["recorded_at_commit"] = commit
    out["command"] = "PYTHONPATH=src python scripts/wec_baseline.py"
    args.output.write_text(json.dumps(out, indent=2) + "\n")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
