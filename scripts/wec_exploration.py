"""Documented-parameter exploration of the ``wec`` case at Yang, Hals & Moan's stated sea state.

Usage: python scripts/wec_exploration.py [--seeds N] [--jobs J] [--only NAME ...] [--list]
       python scripts/wec_exploration.py --random M [--random-seed S] [--seeds N] [--jobs J]

Every variant starts from the bundled case (``src/wearlife/data/wec_sphere.toml``; Hs = 1.5 m,
T2 = 9 s read as T01, a_i = sqrt(2 S dw)) and overrides only documented PTO / latching / seal
parameters — never the sea state. For each variant the script runs N random-phase seeds
(1000 .. 1000 + N - 1, as ``scripts/wec_table1.py``) and prints the seed means of the Table 1
quantities, the latched time fraction, the motion spectral peak, the life and how many of
the issue's bands are met (F_n mean ±10 %, CoV < 0.02, mean|v| ±15 %, v std ±15 %, max|v|
±25 %, x std ±15 %, kurtosis > 3.5, life ±20 %: 8 bands). The variants, grouped by what they
vary, are listed in ``VARIANTS`` with the reason each value is defensible.

``--random M`` draws M variants at random from the documented ranges of
:func:`random_variant` (latching rule and its parameters, position band, bore with the circuit
scaled, pressure level, Morison drag, the T01/T02 reading of T2) and ends with how many met
each number of bands, and how many met the position-std, max|v| and kurtosis bands together.
"""

from __future__ import annotations

import argparse
import copy
import os
import tomllib
import warnings
from concurrent.futures import ProcessPoolExecutor
from contextlib import redirect_stdout
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "src" / "wearlife" / "data" / "wec_sphere.toml"

OFF = {"latching.enabled": False}


def _dur(d: float, **kw) -> dict:
    return {"latching.enabled": True, "latching.rule": "duration", "latching.duration": d, **kw}


def _exc(fmax: float, frel: float = 0.0, **kw) -> dict:
    return {
        "latching.enabled": True,
        "latching.rule": "excitation",
        "latching.max_duration": fmax,
        "latching.release_force": frel,
        **kw,
    }


def _force(frel: float, fmax: float = 4.0, **kw) -> dict:
    return {
        "latching.enabled": True,
        "latching.rule": "force",
        "latching.max_duration": fmax,
        "latching.release_force": frel,
        **kw,
    }


def _dp(scale: float) -> dict:
    """PTO force level: generator damping (steady HP-LP difference ~ c_g Q / D^2) x scale;
    the HP accumulator precharge/initial pressure follow (0.9 p_min rule, PTO-Sim)."""
    return {
        "pto.generator.damping": 0.73 * scale,
        "pto.high_pressure.precharge_pressure": min(12.0e6 * scale, 28.0e6),
        "pto.high_pressure.initial_pressure": min(18.0e6 * scale, 34.0e6),
    }


def _bore(d: float) -> dict:
    """Piston diameter ``d`` with the rest of the circuit scaled by the area ratio s so the
    working pressures and motor speed stay as designed (motor displacement, generator
    damping, rod, dead volume and accumulator volumes x s). NOT the seed's single 3.5 mm
    ring at 7.9e-4 m^2 contact area (which fixes d = 72 mm): a sensitivity study."""
    s = (d / 0.072) ** 2
    return {
        "pto.cylinder.piston_diameter": d,
        "pto.cylinder.rod_diameter": d / 2.0,
        "pto.cylinder.dead_volume": 1.0e-3 * s,
        "pto.motor.displacement": 6.4e-6 * s,
        "pto.generator.damping": 0.73 * s,
        "pto.high_pressure.gas_volume": 0.1 * s,
        "pto.low_pressure.gas_volume": 0.1 * s,
    }


#: name -> (overrides, group/justification)
VARIANTS: dict[str, tuple[dict, str]] = {
    # --- latching off / fixed duration at every reversal (Budal & Falnes; Falnes 2002 ch. 6)
    "off": (OFF, "latching off (reference)"),
    "dur0.5": (_dur(0.5), "fixed hold 0.5 s at every reversal"),
    "dur1.0": (_dur(1.0), "fixed hold 1.0 s"),
    "dur1.5": (_dur(1.5), "fixed hold 1.5 s (previous bundled default)"),
    "dur2.0": (_dur(2.0), "fixed hold 2.0 s"),
    "dur3.2": (_dur(3.2), "(T_wave - T_n)/2 = (11.0 - 4.6)/2 s: Falnes' resonance condition"),
    # --- release when the excitation force turns (Babarit & Clement 2006 'sub-optimal'
    #     rule; Falcao 2008) with a cap
    "exc2": (_exc(2.0), "release at F_exc sign change, cap 2 s"),
    "exc4": (_exc(4.0), "release at F_exc sign change, cap 4 s"),
    "exc4_f50k": (_exc(4.0, 5.0e4), "release when F_exc opposes by 50 kN, cap 4 s"),
    # --- latch only at reversals inside a position band (small reversals held)
    "band0.1_d4": (_dur(4.0, **{"latching.position_limit": 0.1}), "|X| < 0.1 m, hold 4 s"),
    "band0.2_d2": (_dur(2.0, **{"latching.position_limit": 0.2}), "|X| < 0.2 m, hold 2 s"),
    "band0.2_d4": (_dur(4.0, **{"latching.position_limit": 0.2}), "|X| < 0.2 m, hold 4 s"),
    "band0.3_d3": (_dur(3.0, **{"latching.position_limit": 0.3}), "|X| < 0.3 m, hold 3 s"),
    "band0.2_exc4": (
        _exc(4.0, **{"latching.position_limit": 0.2}),
        "|X| < 0.2 m, release at F_exc sign change",
    ),
    # --- release when the force on the clamped buoy exceeds the latch's holding force
    #     (non-predictive threshold unlatching, Lopes et al. 2009)
    "force1e5": (_force(1.0e5), "holding force 100 kN, cap 4 s"),
    "force2e5": (_force(2.0e5), "holding force 200 kN, cap 4 s"),
    "force3e5": (_force(3.0e5), "holding force 300 kN, cap 4 s"),
    "force4e5": (_force(4.0e5), "holding force 400 kN, cap 4 s"),
    # --- PTO force level (Coulomb-like threshold (P_H - P_L) A of the rectifier)
    "dp0.5_off": ({**OFF, **_dp(0.5)}, "half the working pressure, latching off"),
    "dp2_off": ({**OFF, **_dp(2.0)}, "twice the working pressure (~30 MPa), latching off"),
    "dp0.5_dur1.5": ({**_dur(1.5), **_dp(0.5)}, "half pressure, hold 1.5 s"),
    "dp2_dur1.5": ({**_dur(1.5), **_dp(2.0)}, "twice pressure, hold 1.5 s"),
    "dp2_exc4": ({**_exc(4.0), **_dp(2.0)}, "twice pressure, release on F_exc"),
    "dp2_dur2.0": ({**_dur(2.0), **_dp(2.0)}, "twice pressure, hold 2.0 s"),
    "dp2_dur2.5": ({**_dur(2.5), **_dp(2.0)}, "twice pressure, hold 2.5 s"),
    "dp2_force2e5": ({**_force(2.0e5), **_dp(2.0)}, "twice pressure, holding force 200 kN"),
    # --- bore (sensitivity: conflicts with the seed's contact area for one ring)
    "bore0.10_off": ({**OFF, **_bore(0.10)}, "100 mm bore, latching off"),
    "bore0.15_off": ({**OFF, **_bore(0.15)}, "150 mm bore, latching off"),
    "bore0.20_off": ({**OFF, **_bore(0.20)}, "200 mm bore, latching off"),
    "bore0.10_dur1.5": ({**_dur(1.5), **_bore(0.10)}, "100 mm bore, hold 1.5 s"),
    "bore0.15_dur1.5": ({**_dur(1.5), **_bore(0.15)}, "150 mm bore, hold 1.5 s"),
    "bore0.15_dur3.0": ({**_dur(3.0), **_bore(0.15)}, "150 mm bore, hold 3 s"),
    "bore0.15_exc4": ({**_exc(4.0), **_bore(0.15)}, "150 mm bore, release on F_exc"),
    "dp2_force3e5": ({**_force(3.0e5), **_dp(2.0)}, "twice pressure, holding force 300 kN"),
}

# --- grid: fixed hold x PTO force level x position band
for _d in (1.0, 1.2, 1.4, 1.7):
    for _s in (1.0, 1.5, 2.0):
        for _lim in (1.0e3, 0.5):
            _name = f"g_d{_d}_dp{_s}" + ("" if _lim > 10 else f"_b{_lim}")
            VARIANTS[_name] = (
                {**_dur(_d, **{"latching.position_limit": _lim}), **_dp(_s)},
                f"grid: hold {_d} s, pressure x{_s}, |X| < {_lim:g} m",
            )

# --- fine grid around the best of the coarse grid (hold ~1.1 s, pressure x1-1.5)
for _d in (1.05, 1.1, 1.15):
    for _s in (1.0, 1.25, 1.5):
        VARIANTS[f"f_d{_d}_dp{_s}"] = (
            {**_dur(_d), **_dp(_s)},
            f"fine grid: hold {_d} s, pressure x{_s}",
        )

# --- fixed hold, but no latch at large reversals (|X| >= limit: keeps the biggest
#     releases, which make max|v|, from latching; also keeps latching off the end stops)
for _d in (1.1, 1.2, 1.3):
    for _lim in (0.8, 1.0):
        VARIANTS[f"l_d{_d}_b{_lim}"] = (
            _dur(_d, **{"latching.position_limit": _lim}),
            f"hold {_d} s at reversals with |X| < {_lim} m",
        )

# --- smaller HP accumulator (stiffer gas spring: the PTO force grows with pumped volume)
for _v in (0.01, 0.02, 0.04):
    for _d in (1.1, 1.15, 1.2, 1.3):
        VARIANTS[f"hp{_v * 1e3:.0f}L_d{_d}"] = (
            {**_dur(_d), "pto.high_pressure.gas_volume": _v},
            f"HP accumulator {_v * 1e3:.0f} L (bladder catalogue size), hold {_d} s",
        )


def random_variant(rng: np.random.Generator) -> dict:
    """One variant drawn from the documented ranges (uniform unless said otherwise).

    Latching rule: fixed hold 0.5-3 s (p = 0.5), excitation sign change with cap 1-4 s and
    margin 0-100 kN (0.25), holding force 50-500 kN with cap 1-4 s (0.25); a position band
    0.1-1.5 m with p = 0.4; bore 72-150 mm with the circuit area-scaled (p = 0.6, else 72 mm);
    pressure level x0.5-x2 (log-uniform); heave drag C_d 0-2 on pi r^2 (p = 0.6, else 0);
    T2 read as T01 or T02.
    """
    rule = rng.choice(["duration", "excitation", "force"], p=[0.5, 0.25, 0.25])
    if rule == "duration":
        ov = _dur(float(rng.uniform(0.5, 3.0)))
    elif rule == "excitation":
        ov = _exc(float(rng.uniform(1.0, 4.0)), float(rng.uniform(0.0, 1.0e5)))
    else:
        ov = _force(float(rng.uniform(5.0e4, 5.0e5)), float(rng.uniform(1.0, 4.0)))
    if rng.random() < 0.4:
        ov["latching.position_limit"] = float(rng.uniform(0.1, 1.5))
    bore = float(rng.uniform(0.072, 0.15)) if rng.random() < 0.6 else 0.072
    scale = float(np.exp(rng.uniform(np.log(0.5), np.log(2.0))))
    ov |= _bore(bore) | _dp(scale)
    ov["pto.generator.damping"] = 0.73 * (bore / 0.072) ** 2 * scale  # both scalings at once
    ov["buoy.drag_coefficient"] = float(rng.uniform(0.0, 2.0)) if rng.random() < 0.6 else 0.0
    ov["sea_state.period_definition"] = str(rng.choice(["T01", "T02"]))
    return ov


BANDS = (  # (label, summary path, published, rule)
    ("Fn", ("statistics", "normal_force", "mean"), 4737.0, 0.10),
    ("CoV", ("statistics", "normal_force", "cov"), 0.0044, "<0.02"),
    ("E|v|", ("statistics", "velocity", "mean_abs"), 0.2854, 0.15),
    ("v_std", ("statistics", "velocity", "std"), 0.3526, 0.15),
    ("v_max", ("statistics", "velocity", "max_abs"), 1.3639, 0.25),
    ("x_std", ("statistics", "position", "std"), 0.5688, 0.15),
    ("kurt", ("statistics", "position", "kurtosis"), 4.162, ">3.5"),
    ("life", ("life", "hours"), 3307.0, 0.20),
)
EXTRA = (
    ("spd_std", ("statistics", "speed", "std")),  # Table 1's velocity std read as std |v|
    ("latch", ("latching", "latched_fraction")),
    ("peak", ("spectral_peaks", "motion")),
)


def _get(d, path):
    for k in path:
        d = d[k]
    return float(d)


def _set(data: dict, dotted: str, value) -> None:
    *head, last = dotted.split(".")
    node = data
    for k in head:
        node = node.setdefault(k, {})
    node[last] = value


def case_data(overrides: dict, seed: int) -> dict:
    """The bundled case as a dict with ``overrides`` applied and the phase seed set."""
    data = copy.deepcopy(tomllib.loads(CASE.read_text()))
    for k, v in overrides.items():
        _set(data, k, v)
    data["sea_state"]["seed"] = seed
    return data


def _one(args) -> list[float]:
    from wearlife.cases.wec import run
    from wearlife.config import parse_case
    from wearlife.errors import SimulationError

    overrides, seed = args
    with warnings.catch_warnings(), open(os.devnull, "w") as null, redirect_stdout(null):
        warnings.simplefilter("ignore")
        try:
            s = run(parse_case(case_data(overrides, seed), CASE)).summary
        except SimulationError:  # stroke overrun (end stop) or another blow-up
            return [float("nan")] * (len(BANDS) + len(EXTRA))
    return [_get(s, p) for _, p, _, _ in BANDS] + [_get(s, p) for _, p in EXTRA]


def met(label: str, value: float) -> bool:
    """Whether a seed-mean ``value`` of ``label`` lies in the issue's band."""
    for lab, _, ref, rule in BANDS:
        if lab == label:
            if rule == "<0.02":
                return value < 0.02
            if rule == ">3.5":
                return value > 3.5
            return abs(value / ref - 1.0) <= rule
    raise KeyError(label)


def evaluate(overrides: dict, seeds: int, pool=None) -> np.ndarray:
    """(seeds, quantities) array of the results of one variant."""
    jobs = [(overrides, 1000 + k) for k in range(seeds)]
    rows = list(pool.map(_one, jobs)) if pool is not None else [_one(j) for j in jobs]
    return np.array(rows)


def _describe(overrides: dict) -> str:
    """Short text of a random variant's drawn parameters."""
    keys = (
        "latching.rule",
        "latching.duration",
        "latching.max_duration",
        "latching.release_force",
        "latching.position_limit",
        "pto.cylinder.piston_diameter",
        "pto.generator.damping",
        "buoy.drag_coefficient",
        "sea_state.period_definition",
    )
    return " ".join(
        f"{k.split('.')[-1]}={overrides[k]:.4g}"
        if isinstance(overrides[k], float)
        else f"{k.split('.')[-1]}={overrides[k]}"
        for k in keys
        if k in overrides
    )


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--random", type=int, default=0, help="draw this many random variants")
    ap.add_argument("--random-seed", type=int, default=0)
    args = ap.parse_args()
    if args.random:
        rng = np.random.default_rng(args.random_seed)
        variants = [(f"random{i:03d}", random_variant(rng)) for i in range(args.random)]
    else:
        variants = [(n, VARIANTS[n][0]) for n in args.only or list(VARIANTS)]
    if args.list:
        for n, ov in variants:
            print(f"{n:16s} {VARIANTS[n][1] if n in VARIANTS else _describe(ov)}")
        return
    labels = [b[0] for b in BANDS] + [e[0] for e in EXTRA]
    print(
        f"{args.seeds} seeds; Yang, Hals & Moan: Fn 4737, CoV 0.0044, E|v| 0.2854, v_std 0.3526, "
        "v_max 1.364, x_std 0.5688, kurt 4.162, life 3307 h, motion peak 0.533 rad/s"
    )
    print(f"{'variant':16s}" + "".join(f"{lab:>8s}" for lab in labels) + "  bands")
    pool = ProcessPoolExecutor(args.jobs) if args.jobs > 1 else None
    tally: list[list[bool]] = []
    try:
        for n, ov in variants:
            res = evaluate(ov, args.seeds, pool)
            failed = int(np.isnan(res[:, 0]).sum())
            mean = np.nanmean(res, axis=0) if failed < len(res) else res[0]
            ok = [met(lab, v) for lab, v in zip(labels[: len(BANDS)], mean, strict=False)]
            tally.append(ok)
            cells = "".join(
                f"{v:>7.4g}{'*' if i < len(BANDS) and not ok[i] else ' '}"
                for i, v in enumerate(mean)
            )
            print(
                f"{n:16s}{cells}  {sum(ok)}/{len(BANDS)}"
                + (f"  ({failed} seeds hit the end stop)" if failed else "")
                + (f"  {_describe(ov)}" if args.random else ""),
                flush=True,
            )
    finally:
        if pool is not None:
            pool.shutdown()
    print("* = outside the issue's band")
    if args.random:
        counts = np.bincount([sum(ok) for ok in tally], minlength=len(BANDS) + 1)
        print(
            "variants meeting k bands: " + ", ".join(f"{k}: {c}" for k, c in enumerate(counts) if c)
        )
        idx = [labels.index(k) for k in ("x_std", "v_max", "kurt")]
        both = sum(all(ok[i] for i in idx) for ok in tally)
        print(f"variants meeting x_std, v_max and kurt together: {both} of {len(tally)}")


if __name__ == "__main__":
    main()
