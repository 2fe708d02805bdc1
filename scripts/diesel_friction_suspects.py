"""Where the friction work's speed dependence departs: one suspect changed at a time.

Table 4's per-speed rows were fitted to the measured steady rates, c_i = gamma_i P_i/(pi D T)
(the thesis's eq. 5.23), and those rates fall with speed. On a model's wear power P_i the
per-speed rate falls from one speed to the next only if P_i / P_{i+1} > gamma_{i+1} / gamma_i
(1.31, 1.53, 2.00 for 1200 -> 1500 -> 1800 -> 2100 rpm). For the bundled case (new ring, no
feedback) and each suspect of the review changed to its physically defensible alternative,
this prints the four wear powers P (the metal-contact friction work of the continuous law),
the three step ratios, whether every step falls, and the per-speed steady rates; first the
cylinder-pressure traces against Table 3 (peak, IMEP) and their shape (compression and
expansion pressures, the gas load behind the ring), and last the change of the liner
temperature at each later speed that would level the per-speed rate (:func:`liner_offsets`).
Usage::

    python scripts/diesel_friction_suspects.py [case.toml]

:func:`numbers` gives the same figures to ``scripts/docs_numbers.py`` (group ``diesel``).
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import itertools
import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from unittest import mock

import numpy as np
from scipy.optimize import brentq

import wearlife.engine.cycle as cycle_module
from wearlife.cases.diesel import simulate
from wearlife.config import LoadedCase, parse_case
from wearlife.engine.cycle import CycleResult, DieselEngine, with_friction_model
from wearlife.engine.ring_dynamics import RingMotion, fire_ring_motion
from wearlife.engine.ring_pack_gas import R_GAS, orifice_flow
from wearlife.sweep.diesel_sensitivity import DIAMETRAL_READING_FACTOR, TOP_GROOVE_TEMPERATURE
from wearlife.wear.fire_ring import TABLE4
from wearlife.wear.mixed_regime_wear import wear_integrals

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
#: Turbocharged alternative: boost pressure ratio 1.4 and compression ratio 12, the low end of
#: Heywood's CI range (Heywood, "Internal Combustion Engine Fundamentals", 1988, Sec. 1.8 and
#: ch. 6: turbocharged Diesels run boosted intakes at lower compression ratios). 1.4 x 1.01325
#: bar x 12^1.35 = 4.0 MPa motored peak, the most boost Table 3's 4.2 MPa at 2100 rpm allows.
BOOST_PRESSURE = 1.4 * 101325.0
BOOST_COMPRESSION_RATIO = 12.0
#: Upper-compression-ring groove volume behind the fire ring, Table 1 of the thesis [m^3].
GROOVE_VOLUME = 991e-9
#: Substeps of the groove-filling march per crank-angle sample.
FILL_SUBSTEPS = 40


@dataclass(frozen=True)
class Suspect:
    """One suspect changed to its alternative.

    ``case`` changes the raw case table before the cycles are solved; ``cycle`` changes each
    solved cycle (same film) before its wear power is taken; ``patch`` wraps the solve.
    """

    key: str
    name: str
    case: Callable[[dict], None] | None = None
    cycle: Callable[[CycleResult, DieselEngine], CycleResult] | None = None
    patch: Callable[[dict], object] | None = None


def _turbocharged(data: dict) -> None:
    data["pressure"]["intake_pressure"] = BOOST_PRESSURE
    data["pressure"]["exhaust_pressure"] = BOOST_PRESSURE
    data["engine"]["compression_ratio"] = BOOST_COMPRESSION_RATIO


def _diametral(data: dict) -> None:
    data["fire_ring"]["diametral_tension"] *= DIAMETRAL_READING_FACTOR


def _hot_film(data: dict) -> None:
    data.setdefault("film", {}).update(
        ring_temperature=TOP_GROOVE_TEMPERATURE, ring_temperature_weight=0.5
    )


def _net_load(r: CycleResult, engine: DieselEngine) -> CycleResult:
    """f_b on the radial load less the gas pressure (P1 + P2)/2 the face film balances."""
    gas = math.pi * r.bore * r.ring_height * 0.5 * (r.cylinder_pressure + r.inter_ring_pressure)
    net = np.maximum(r.normal_load - gas, 0.0)
    return with_friction_model(dataclasses.replace(r, normal_load=net), engine, "thesis")


def _physical(data: dict) -> None:
    _turbocharged(data)
    _diametral(data)


def _load_sharing(r: CycleResult, engine: DieselEngine) -> CycleResult:
    return with_friction_model(r, engine, "load_sharing")


def groove_filled(
    motion: RingMotion,
    clearance: float,
    p1: np.ndarray,
    p2: np.ndarray,
    dt: float,
    *,
    area: float,
    volume: float,
    temperature: float,
    cd: float,
    gamma: float,
    r_gas: float,
) -> np.ndarray:
    """Pressure behind the ring when the groove back fills through a finite passage [Pa].

    dP_g/dt = R T / V_g * m_dot(P_s -> P_g), m_dot by the thesis's orifice law (eqs. 3.15-3.29)
    through ``area``, from the source P_s the ring's groove position selects (P1 seated on the
    bottom flank, P2 on the top flank, linear in between, as :mod:`wearlife.engine.ring_dynamics`
    takes the behind pressure itself). Marched three cycles from P_s in explicit substeps that
    stop at P_s where a step would cross it (the orifice law's flow, ~ sqrt(P_s - P_g), would
    otherwise chatter about it).
    """
    share = motion.position / clearance
    source = (1.0 - share) * p1 + share * p2
    n = source.size
    h = dt / FILL_SUBSTEPS
    k = r_gas * temperature / volume
    pg = float(source[0])
    out = np.empty(n)
    for _ in range(3):
        for i in range(n):
            out[i] = pg
            s0, s1 = source[i], source[(i + 1) % n]
            for j in range(FILL_SUBSTEPS):
                s = s0 + (s1 - s0) * (j + 0.5) / FILL_SUBSTEPS
                dp = h * k * orifice_flow(s, pg, temperature, temperature, area, cd, gamma, r_gas)
                # no overshoot: a wide passage equalises within the substep
                pg = s if (s - pg) * (s - pg - dp) < 0.0 else pg + dp
    return out


def _groove_patch(data: dict) -> object:
    """Replace the instant behind pressure by :func:`groove_filled` during the solve."""
    bore = data["engine"]["bore"]
    clearance = data["wear"].get("gap_flow_depth", 50e-6)
    pack = data["ring_pack"]

    def motion(p1, p2, acc, dt, ring, **kw):
        m = fire_ring_motion(p1, p2, acc, dt, ring, **kw)
        behind = groove_filled(
            m,
            ring.side_clearance,
            p1,
            p2,
            dt,
            area=math.pi * bore * clearance,
            volume=GROOVE_VOLUME,
            temperature=data["temperatures"]["cylinder_gas"],
            cd=pack.get("discharge_coefficient", 0.65),
            gamma=pack.get("gamma", 1.3),
            r_gas=R_GAS,
        )
        return dataclasses.replace(m, behind_pressure=behind)

    return mock.patch.object(cycle_module, "fire_ring_motion", motion)


#: The suspects of the review, each changed to its alternative (module docstring).
SUSPECTS: tuple[Suspect, ...] = (
    Suspect("case", "case as given"),
    Suspect("turbo", "turbocharged trace: intake 1.4 bar, r_c 12", case=_turbocharged),
    Suspect("diametral", "ring tension read as diametral (99 kPa)", case=_diametral),
    Suspect("hot_film", "film temperature w 0.5 to the 210 degC groove", case=_hot_film),
    Suspect("net_load", "f_b on the load the face gas pressure leaves", cycle=_net_load),
    Suspect("load_sharing", "f_b on the Greenwood-Tripp asperity load", cycle=_load_sharing),
    Suspect("groove_fill", "groove back filled through the land clearance", patch=_groove_patch),
    Suspect(
        "together",
        "turbocharged, diametral, net load and groove filling together",
        case=_physical,
        cycle=_net_load,
        patch=_groove_patch,
    ),
)


def _steps(values: list[float]) -> list[float]:
    return [a / b for a, b in itertools.pairwise(values)]


def _shape(r: CycleResult) -> dict[str, float]:
    """Peak, IMEP and shape of one trace [Pa, N]: compression at -30 deg, expansion at +60 and
    +90 deg from firing TDC, the sliding-weighted mean radial ring load and the peak
    inter-ring pressure P2."""
    tdc = 2.0 * math.pi
    p = r.cylinder_pressure
    at = {d: float(np.interp(tdc + math.radians(d), r.crank_angle, p)) for d in (-30.0, 60.0, 90.0)}
    w = np.abs(r.piston_velocity)
    return {
        "peak": r.peak_pressure,
        "imep": r.imep,
        "p_m30": at[-30.0],
        "p_60": at[60.0],
        "p_90": at[90.0],
        "load": float(np.sum(r.normal_load * w) / np.sum(w)),
        "p2_peak": float(np.max(r.inter_ring_pressure)),
    }


def evaluate(data: dict, path: Path) -> dict[str, dict]:
    """Per suspect: wear powers P [W], step ratios, steady rates [m/h], trace shapes."""
    out = {}
    for s in SUSPECTS:
        changed = copy.deepcopy(data)
        if s.case is not None:
            s.case(changed)
        loaded: LoadedCase = parse_case(changed, path)
        if s.patch is not None:
            with s.patch(changed):
                engine, _, results = simulate(loaded)
        else:
            engine, _, results = simulate(loaded)
        lam_h = loaded.config.lubrication.lambda_hydrodynamic
        cycles = [
            s.cycle(r, engine) if s.cycle else with_friction_model(r, engine, "thesis")
            for r in results
        ]
        power = [
            wear_integrals(c, wear_law="continuous", lambda_hydrodynamic=lam_h).mean_wear_power
            for c in cycles
        ]
        area = math.pi * results[0].bore * results[0].ring_height
        rate = [
            TABLE4[round(r.speed_rpm)].gamma * p / area * 3600.0
            for r, p in zip(results, power, strict=True)
        ]
        out[s.key] = {
            "name": s.name,
            "speeds": [round(r.speed_rpm) for r in results],
            "power": power,
            "steps": _steps(power),
            "rate": rate,
            "shape": [_shape(r) for r in results],
        }
    return out


def _power_at(data: dict, path: Path, index: int, offset: float) -> float:
    """Metal-contact wear power [W] at the ``index``-th speed alone, liner ``offset`` [K]."""
    one = copy.deepcopy(data)
    one["engine"]["speeds_rpm"] = [data["engine"]["speeds_rpm"][index]]
    for key in ("peak_pressure", "imep"):
        one["pressure"][key] = [data["pressure"][key][index]]
    if "power" in one.get("reference", {}):
        one["reference"]["power"] = [data["reference"]["power"][index]]
    one["temperatures"]["liner"] = [t + offset for t in data["temperatures"]["liner"]]
    loaded = parse_case(one, path)
    engine, _, (r,) = simulate(loaded)
    lam_h = loaded.config.lubrication.lambda_hydrodynamic
    cycle = with_friction_model(r, engine, "thesis")
    return wear_integrals(cycle, wear_law="continuous", lambda_hydrodynamic=lam_h).mean_wear_power


def liner_offsets(data: dict, path: Path, power: list[float]) -> list[float]:
    """Liner-temperature change at each later speed that levels the per-speed rate [K].

    The thesis gives one set of liner temperatures for every speed (Table 1). For each speed
    after the first this finds the uniform change of the liner temperatures there at which
    the per-speed steady rate equals the first speed's, gamma_i P_i = gamma_1 P_1 (root of
    the wear power in the change, bracket -40..+40 K): what a speed dependence of the liner
    temperature would have to be for the rate merely not to rise.
    """
    speeds = [round(n) for n in data["engine"]["speeds_rpm"]]
    target = [TABLE4[speeds[0]].gamma * power[0] / TABLE4[n].gamma for n in speeds]
    return [
        brentq(lambda dt, i=i: _power_at(data, path, i, dt) - target[i], -40.0, 40.0, xtol=0.05)
        for i in range(1, len(speeds))
    ]


def needed(speeds: list[int]) -> list[float]:
    """gamma_{i+1}/gamma_i: the ratio each step's work must exceed."""
    return _steps([1.0 / TABLE4[n].gamma for n in speeds])


def _load(path: Path) -> dict:
    return tomllib.loads(path.read_text(encoding="utf-8"))


def numbers(path: Path = CASE) -> dict[str, dict]:
    """``diesel.suspect.<key>.*`` entries for ``docs/numbers.json`` (docs/diesel.md, 3.3)."""
    table = evaluate(_load(path), path)
    out: dict[str, dict] = {}

    def put(key: str, value: float, fmt: str) -> None:
        out[key] = {"value": float(value), "text": f"{value:{fmt}}"}

    for key, row in table.items():
        base = f"diesel.suspect.{key}"
        for n, p, c, sh in zip(row["speeds"], row["power"], row["rate"], row["shape"], strict=True):
            put(f"{base}.p{n}", p, ".3g")
            put(f"{base}.rate{n}", c * 1e9, ".3g")
            if key in ("case", "turbo"):
                put(f"{base}.peak{n}", sh["peak"] / 1e6, ".2f")
                put(f"{base}.imep{n}", sh["imep"] / 1e6, ".3f")
                put(f"{base}.pm30_{n}", sh["p_m30"] / 1e6, ".2f")
                put(f"{base}.p60_{n}", sh["p_60"] / 1e6, ".2f")
                put(f"{base}.p90_{n}", sh["p_90"] / 1e6, ".2f")
                put(f"{base}.load{n}", sh["load"] / 1e3, ".2f")
                put(f"{base}.p2_{n}", sh["p2_peak"] / 1e6, ".2f")
        for i, r in enumerate(row["steps"]):
            put(f"{base}.step{i + 1}", r, ".2f")
        put(f"{base}.overall", row["power"][0] / row["power"][-1], ".2f")
        falls = all(a > b for a, b in zip(row["steps"], needed(row["speeds"]), strict=True))
        out[f"{base}.falls"] = {"value": float(falls), "text": "yes" if falls else "no"}
    case = table["case"]
    offsets = liner_offsets(_load(path), path, case["power"])
    for n, dt in zip(case["speeds"][1:], offsets, strict=True):
        put(f"diesel.liner_offset.r{n}", dt, ".1f")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=str(CASE))
    path = Path(parser.parse_args().case)
    table = evaluate(_load(path), path)
    speeds = table["case"]["speeds"]
    need = needed(speeds)
    print("gamma ratio each speed step needs: " + " / ".join(f"{n:.2f}" for n in need) + "\n")
    print("Traces (MPa; load: sliding-weighted mean radial ring load, kN; P2: its peak, MPa)")
    print("| trace | rpm | peak | IMEP | -30 deg | +60 deg | +90 deg | ring load | P2 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for key in ("case", "turbo"):
        for n, sh in zip(speeds, table[key]["shape"], strict=True):
            print(
                f"| {key} | {n} | {sh['peak'] / 1e6:.2f} | {sh['imep'] / 1e6:.3f} | "
                f"{sh['p_m30'] / 1e6:.2f} | {sh['p_60'] / 1e6:.2f} | {sh['p_90'] / 1e6:.2f} | "
                f"{sh['load'] / 1e3:.2f} | {sh['p2_peak'] / 1e6:.2f} |"
            )
    head = " | ".join(f"P {n} [W]" for n in speeds)
    rates = " | ".join(f"c {n} [nm/h]" for n in speeds)
    print(f"\n| suspect | {head} | per step | first/last | falls | {rates} |")
    print("|---" * (2 * len(speeds) + 4) + "|")
    for row in table.values():
        falls = all(a > b for a, b in zip(row["steps"], need, strict=True))
        print(
            f"| {row['name']} | "
            + " | ".join(f"{p:.3g}" for p in row["power"])
            + " | "
            + " / ".join(f"{s:.2f}" for s in row["steps"])
            + f" | {row['power'][0] / row['power'][-1]:.2f} | {'yes' if falls else 'no'} | "
            + " | ".join(f"{c * 1e9:.1f}" for c in row["rate"])
            + " |",
            flush=True,
        )
    data = _load(path)
    offsets = liner_offsets(data, path, table["case"]["power"])
    print(
        f"\nliner temperature change that levels the per-speed rate with {speeds[0]} rpm [K]: "
        + " / ".join(f"{n} rpm {dt:+.1f}" for n, dt in zip(speeds[1:], offsets, strict=True))
    )


if __name__ == "__main__":
    main()
