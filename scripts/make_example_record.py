"""Regenerate the bundled example motion record ``src/wearlife/data/example_record.csv``.

Until the WEC simulation lands, the demo runs the wear chain on this record: the heave of a
buoy that follows the sea surface (heave RAO = 1, the long-wave limit), for the paper's sea state
(modified Pierson-Moskowitz, Hs = 1.5 m, T2 = 9.0 s; 200 harmonics, d_omega = 0.01 rad/s,
0.25-2.25 rad/s, uniform random phases, seed 2026), sampled at 10 Hz for 1500 s, plus white
measurement noise of 10 micrometres standard deviation (which the turning-point threshold of
0.1 mm must reject). Run: ``python scripts/make_example_record.py``.
"""

from pathlib import Path

import numpy as np

HS, T2 = 1.5, 9.0
OMEGA = 0.25 + 0.01 * np.arange(200) + 0.005
D_OMEGA = 0.01


def modified_pm(omega: np.ndarray) -> np.ndarray:
    """ITTC modified Pierson-Moskowitz spectrum in (Hs, T2 = mean zero-crossing period)."""
    a = 4.0 * np.pi**3 * HS**2 / T2**4
    b = 16.0 * np.pi**3 / T2**4
    return a / omega**5 * np.exp(-b / omega**4)


def main() -> None:
    rng = np.random.default_rng(2026)
    t = np.arange(0.0, 1500.0 + 1e-9, 0.1)
    amp = np.sqrt(2.0 * modified_pm(OMEGA) * D_OMEGA)
    phase = rng.uniform(0.0, 2.0 * np.pi, OMEGA.size)
    x = (amp[:, None] * np.cos(OMEGA[:, None] * t[None, :] + phase[:, None])).sum(axis=0)
    x += rng.normal(0.0, 1e-5, t.size)
    out = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data" / "example_record.csv"
    np.savetxt(
        out,
        np.column_stack([t, x]),
        delimiter=",",
        header="time,position",
        comments="",
        fmt=["%.1f", "%.6f"],
    )
    print(f"wrote {out} ({t.size} samples, position std {x.std():.4f} m)")


if __name__ == "__main__":
    main()
