"""Numbers of docs/control.md: the stroke estimate vs time-domain runs, per-state settings.

    PYTHONPATH=src python scripts/control_per_state.py      # prints the tables (about 1 min)

Three parts, all on the bundled Yang, Hals & Moan case (examples/wec_sphere.toml, 1500 s
records, statistics 200-1400 s, phase seed 7 of ``wearlife.cases.wec.sea_state_for``):

1. **Linearisation**: latching off, no ``[control]``, the case's own PTO; the
   frequency-domain heave std and mean HP - LP pressure of
   :func:`wearlife.control.hydraulic_linearisation.linearise` (target spectrum over the
   simulated band) against the std of the simulated heave and the mean of the simulated
   pressure difference, at :data:`VALIDATION_STATES`.
2. **Settings per state** of the case's ``[control]`` (period rule, stroke limit) at
   :data:`CLIMATE_STATES`, Hs 1 to 5 m.
3. **Stroke reduction**: the simulated heave std and largest |heave| of the case without its
   ``[control]`` (latched, fixed 1.1 s hold everywhere) against the case as shipped and against
   the same rule with a 60 MPa cap, at :data:`LARGE_STATES`; every run with the case's
   ``[end_stops]``, whose contacts in the statistics window are counted.

:func:`numbers` returns the quoted values for ``scripts/docs_numbers.py --groups control``.
"""

from __future__ import annotations

import copy
import tomllib
from pathlib import Path
from typing import Any

import numpy as np

from wearlife.cases.wec import (
    model_from_config,
    pto_from_config,
    sea_state_for,
    simulate_sea_state,
)
from wearlife.config import parse_case
from wearlife.config.wec_settings import N_OMEGA
from wearlife.control.hydraulic_linearisation import linearise, pressure_gain
from wearlife.waves.scatter import SeaState
from wearlife.waves.sea import input_density
from wearlife.wear.cycles import select_window
from wearlife.wec.end_stops import EndStopsComponent, contact_summary

ROOT = Path(__file__).resolve().parents[1]
BUNDLED = ROOT / "examples" / "wec_sphere.toml"
WINDOW = (200.0, 1400.0)
SEED = 7
#: (Hs [m], Tp [s]) of the linearisation check
VALIDATION_STATES = ((1.5, 11.66), (2.0, 8.5), (3.0, 7.0), (3.0, 10.0), (4.0, 10.0))
#: (Hs [m], Tp [s]) of the per-state settings table
CLIMATE_STATES = ((1.0, 8.0), (2.0, 9.0), (3.0, 10.0), (4.0, 11.0), (5.0, 12.0))
#: (Hs [m], Tp [s]) of the stroke comparison
LARGE_STATES = ((3.75, 9.0), (4.5, 10.0), (4.75, 12.0))


def _data(path: Path, **tables: Any) -> dict:
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    for name, table in tables.items():
        if table is None:
            data.pop(name, None)
        else:
            data[name] = copy.deepcopy(table)
    data["sea_state"].update(duration=1500.0, stats_window=list(WINDOW))
    return data


def _run(data: dict, path: Path, hs: float, tp: float):
    cfg = parse_case(data, path).config
    run = simulate_sea_state(cfg, sea_state_for(cfg, SeaState(hs=hs, period=tp), SEED))
    sel = select_window(run.sim.time, WINDOW)
    return cfg, run, sel


def linearisation_rows() -> list[dict[str, float]]:
    """Part 1: estimate vs simulation without latching."""
    rows = []
    for hs, tp in VALIDATION_STATES:
        data = _data(BUNDLED, control=None)
        data["latching"]["enabled"] = False
        cfg, run, sel = _run(data, BUNDLED, hs, tp)
        sea = sea_state_for(cfg, SeaState(hs=hs, period=tp), SEED)
        w = np.linspace(sea.omega_min, sea.omega_max, N_OMEGA)
        base = linearise(
            pto_from_config(cfg.pto), run.model.coeffs, run.model.mass, w, input_density(sea, w)
        )
        sim = run.sim
        high, low = (sim.output(k)[sel] for k in sim.tagged("accumulator_pressure"))
        dp = high - low
        x_sim, v_sim = float(np.std(sim.position[sel])), float(np.std(sim.velocity[sel]))
        rows.append(
            {
                "hs": hs,
                "tp": tp,
                "x_est": base.response.position_std,
                "x_sim": x_sim,
                "x_err": base.response.position_std / x_sim - 1.0,
                "v_err": base.response.velocity_std / v_sim - 1.0,
                "dp_est": base.pressure,
                "dp_sim": float(np.mean(dp)),
                "dp_err": base.pressure / float(np.mean(dp)) - 1.0,
                "damping": base.damping,
            }
        )
    return rows


def climate_rows() -> list[dict[str, float]]:
    """Part 2: what the case's [control] sets, state by state (no simulation needed)."""
    cfg = parse_case(_data(BUNDLED), BUNDLED).config
    rows = []
    for hs, tp in CLIMATE_STATES:
        c = model_from_config(cfg, sea_state_for(cfg, SeaState(hs=hs, period=tp), SEED)).control
        s = c.stroke_summary()
        rows.append(
            {
                "hs": hs,
                "tp": tp,
                "hold": c.latching_duration,
                "generator_damping": c.settings["generator_damping"],
                "pressure": s["pressure_estimate"],
                "stroke_own": s["stroke_estimate_at_own_settings"],
                "stroke": s["stroke_estimate"],
                "raised": s["stroke_limited"],
                "feasible": s["feasible"],
            }
        )
    return rows


def stroke_rows() -> list[dict[str, float]]:
    """Part 3: simulated heave with the fixed hold vs the case's control vs a 60 MPa cap."""
    base = tomllib.loads(BUNDLED.read_text(encoding="utf-8"))["control"]
    high = copy.deepcopy(base)
    high["stroke_limit"]["max_pressure"] = 60e6
    variants = (("fixed", None), ("control", base), ("cap60", high))
    rows = []
    for hs, tp in LARGE_STATES:
        row: dict[str, float] = {"hs": hs, "tp": tp}
        for name, control in variants:
            _, run, sel = _run(_data(BUNDLED, control=control), BUNDLED, hs, tp)
            x = run.sim.position[sel]
            row[f"{name}.x_std"] = float(np.std(x))
            row[f"{name}.x_max"] = float(np.max(np.abs(x)))
            row[f"{name}.contacts"] = float(_contacts(run, sel))
            if name == "control":
                summary = run.model.control.stroke_summary()
                row["estimate"] = summary["stroke_estimate_at_own_settings"]
                row["target"] = summary["stroke_target"]
        row["ratio"] = row["fixed.x_max"] / row["estimate"]
        rows.append(row)
    return rows


def _contacts(run, sel) -> int:
    """End-stop contacts in the statistics window."""
    stops = next(c.stops for c in run.model.machine.components if isinstance(c, EndStopsComponent))
    t, x, v = run.sim.time[sel], run.sim.position[sel], run.sim.velocity[sel]
    return int(contact_summary(t, x, v, stops)["end_stop_contacts"])


def numbers() -> dict[str, dict[str, Any]]:
    """The quoted numbers of docs/control.md: ``control.*`` keys of docs/numbers.json."""
    out: dict[str, dict[str, Any]] = {}

    def put(key: str, value: float, fmt: str) -> None:
        out[f"control.{key}"] = {"value": float(value), "text": f"{value:{fmt}}"}

    lin = linearisation_rows()
    for i, r in enumerate(lin, start=1):
        put(f"lin{i}.x_est", r["x_est"], ".3f")
        put(f"lin{i}.x_sim", r["x_sim"], ".3f")
        put(f"lin{i}.x_err", 100 * r["x_err"], "+.1f")
        put(f"lin{i}.v_err", 100 * r["v_err"], "+.1f")
        put(f"lin{i}.dp_est", r["dp_est"] / 1e6, ".1f")
        put(f"lin{i}.dp_sim", r["dp_sim"] / 1e6, ".1f")
        put(f"lin{i}.dp_err", 100 * r["dp_err"], "+.1f")
        put(f"lin{i}.damping", r["damping"], ".3g")
    put("lin.x_err_max", 100 * max(abs(r["x_err"]) for r in lin), ".1f")
    put("lin.dp_err_max", 100 * max(abs(r["dp_err"]) for r in lin), ".0f")
    cfg = parse_case(_data(BUNDLED), BUNDLED).config
    own = model_from_config(cfg).control
    put("tn", own.natural_period, ".3f")
    put("tp_ref", own.tp, ".2f")
    put("kappa", own.latching_scale, ".3f")
    put("gain", pressure_gain(pto_from_config(cfg.pto)), ".3g")
    put("own.damping", own.stroke.base.damping, ".3g")
    for i, r in enumerate(climate_rows(), start=1):
        put(f"state{i}.hold", r["hold"], ".2f")
        put(f"state{i}.cg", r["generator_damping"], ".3f")
        put(f"state{i}.dp", r["pressure"] / 1e6, ".1f")
        put(f"state{i}.stroke_own", r["stroke_own"], ".2f")
        put(f"state{i}.stroke", r["stroke"], ".2f")
        out[f"control.state{i}.raised"] = _flag(r["raised"])
        out[f"control.state{i}.feasible"] = _flag(r["feasible"])
    for i, r in enumerate(stroke_rows(), start=1):
        for name in ("fixed", "control", "cap60"):
            put(f"stroke{i}.{name}.x_std", r[f"{name}.x_std"], ".3f")
            put(f"stroke{i}.{name}.x_max", r[f"{name}.x_max"], ".2f")
            put(f"stroke{i}.{name}.contacts", r[f"{name}.contacts"], ".0f")
        put(f"stroke{i}.estimate", r["estimate"], ".2f")
        put(f"stroke{i}.target", r["target"], ".2f")
        put(f"stroke{i}.ratio", r["ratio"], ".2f")
    return out


def _flag(value: bool) -> dict[str, Any]:
    return {"value": float(value), "text": "yes" if value else "no"}


def main() -> None:
    for key, entry in numbers().items():
        print(f"{key:40s} {entry['text']}")


if __name__ == "__main__":
    main()
