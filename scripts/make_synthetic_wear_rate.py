"""Regenerate src/wearlife/data/synthetic_wear_rate_1200rpm.csv (a SYNTHETIC wear history).

Not a measurement: the cycle-mean worn-width rate of the running-in law with the thesis' Table 4
1200 rpm coefficients on the stand-in fire-ring cycle (tests/synthetic_cycle.py), every
10 h from 0 to 500 h, with Gaussian noise of 5 % of the steady rate (numpy seed 20261213). It
has the form of Schneider's fit a exp(-b t) + c (seed eq. 5.18) and serves the examples and
tests of the calibration.
"""

import sys
from pathlib import Path

import numpy as np

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.wear.fire_ring import FIRE_RING, TABLE4
from wearlife.wear.running_in import integrals_of_cycle, mean_worn_width_rate

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from synthetic_cycle import synthetic_fire_ring_cycle  # the stand-in cycle, a test fixture

OUT = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data"


def main() -> None:
    cycle = synthetic_fire_ring_cycle(1200, peak_pressure=8.5e6)
    integrals = integrals_of_cycle(cycle)
    hours = np.arange(0.0, 500.0 + 1e-9, 10.0)
    rate = (
        mean_worn_width_rate(
            hours, integrals=integrals, coefficients=TABLE4[1200], geometry=FIRE_RING
        )
        * SECONDS_PER_HOUR
    )
    rng = np.random.default_rng(20261213)
    noisy = rate + rng.normal(0.0, 0.05 * rate[-1], rate.size)
    lines = [
        "# SYNTHETIC wear-rate history (not measured): running-in law, the MSU thesis Table 4 at",
        "# 1200 rpm, stand-in cycle (mean wear-active friction power "
        f"{integrals.mean_wear_power:.4g} W,",
        f"# mean piston speed {integrals.mean_sliding_speed:.4g} m/s),",
        "# 5 % noise; regenerate with scripts/make_synthetic_wear_rate.py",
        "hours,wear_rate_m_per_h",
        *(f"{h:g},{r:.6e}" for h, r in zip(hours, noisy, strict=True)),
    ]
    (OUT / "synthetic_wear_rate_1200rpm.csv").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
