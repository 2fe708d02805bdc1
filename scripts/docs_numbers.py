"""Every number the README and docs/ quote, computed from fresh runs; rewrites the quotes.

    python scripts/docs_numbers.py                 # all groups (about 4 min on 2 cores + the study)
    python scripts/docs_numbers.py --groups runs   # only the single runs (about 30 s)
    python scripts/docs_numbers.py --check         # compare, change nothing; exit 1 on a drift

Numbers appear in the markdown as ``<!--n:KEY-->TEXT<!--/n-->``; this script computes each KEY,
stores value and text in ``docs/numbers.json``, and replaces TEXT in README.md and docs/*.md.
``tests/test_docs.py`` fails when a quoted TEXT differs from numbers.json, when a quoted KEY is
unknown, and when a fresh run of the ``runs`` group (and, under the ``slow`` marker, of every
group) differs from numbers.json by more than 1 %. After a change of a model or a default, run
this script and commit the rewritten docs with ``docs/numbers.json``.

Groups: ``runs`` (the bundled cases run once each), ``seeds`` (the published WEC case over ten
random-phase seeds: Yang, Hals & Moan Table 1 statistics), ``long_term`` (the bundled
long-term examples: sweeps and the probabilistic life), ``control`` (docs/control.md:
``scripts/control_per_state.py``, about 40 s), ``diesel`` (docs/diesel.md section 3.3:
``scripts/diesel_friction_suspects.py``, the Diesel cycles of eight variants, about
1 min), ``flap`` (docs/flap.md: the flap's sweep over the nearshore climate and its
reliability, about 2 min), ``study`` (docs/study.md: ``wearlife study`` of the bundled study,
its resume and a sweep check of its best design; about 5 CPU-minutes, 10-16 min of wall time
on a loaded two-core machine; it quotes CPU times, not wall times).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import re
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
NUMBERS = ROOT / "docs" / "numbers.json"
MARKER = re.compile(r"<!--n:([A-Za-z0-9_.\-]+)-->(.*?)<!--/n-->", re.S)

#: Table 1 quantities of the ten-seed statistics: summary path -> key stem.
TABLE1 = {
    "statistics.normal_force.mean": "fn_mean",
    "statistics.normal_force.cov": "fn_cov",
    "statistics.velocity.mean_abs": "v_mean_abs",
    "statistics.velocity.std": "v_std",
    "statistics.speed.std": "speed_std",
    "statistics.velocity.max_abs": "v_max_abs",
    "statistics.position.std": "x_std",
    "statistics.position.kurtosis": "x_kurtosis",
    "spectral_peaks.motion": "motion_peak",
    "latching.latched_fraction": "latched",
    "life.hours": "life_h",
}

#: Single-run quantities: summary path -> (key stem, format).
RUN_KEYS = {
    **{path: (stem, ".4g") for path, stem in TABLE1.items()},
    "life.hours": ("life_h", ".0f"),
    "statistics.position.skewness": ("x_skewness", ".3g"),
    "spectral_peaks.wave": ("wave_peak", ".3g"),
    "energy.absorbed_mean_power": ("absorbed_w", ".4g"),
    "energy.generator_mean_power": ("generator_w", ".4g"),
    "energy.balance_residual": ("energy_residual", ".2g"),
    "oil_conservation.relative_change": ("oil_change", ".1g"),
}


def _get(tree: dict, dotted: str) -> float:
    for part in dotted.split("."):
        tree = tree[part]
    return float(tree)


def _entry(value: float, fmt: str) -> dict[str, Any]:
    text = f"{value:{fmt}}"
    return {"value": float(value), "text": text}


def _verdicts(prefix: str, values: dict[str, float]) -> dict[str, dict[str, Any]]:
    """``PREFIX.STEM.band``: 1 (text ``ok``) inside the acceptance band of Yang, Hals & Moan's
    Table 1 (:data:`wearlife.published.BANDS`), 0 (text ``**outside**``) outside it."""
    from wearlife.cases.wec import PAPER_TABLE1
    from wearlife.published import BANDS

    out = {}
    for path, band in BANDS.items():
        stem = TABLE1[path]
        ok = band.holds(values[path], PAPER_TABLE1[path])
        out[f"{prefix}.{stem}.band"] = {"value": float(ok), "text": "ok" if ok else "**outside**"}
    return out


def group_runs() -> dict[str, dict[str, Any]]:
    """The bundled cases, one run each (what ``wearlife run`` prints and writes)."""
    import wearlife

    out: dict[str, dict[str, Any]] = {}
    for prefix, name in (
        ("demo", "wec_sphere_published.toml"),
        ("x2", "wec_sphere_energy_x2.toml"),
    ):
        summary = wearlife.run(EXAMPLES / name).summary
        for path, (stem, fmt) in RUN_KEYS.items():
            out[f"{prefix}.{stem}"] = _entry(_get(summary, path), fmt)
        out.update(_verdicts(prefix, {path: _get(summary, path) for path in TABLE1}))
    record = wearlife.run(EXAMPLES / "wear_record.toml").summary
    out["record.life_h"] = _entry(record["life"]["hours"], ".0f")
    out["record.mean_speed"] = _entry(record["sliding"]["mean_speed"], ".3g")
    linear = wearlife.run(EXAMPLES / "wec_linear.toml").summary
    out["wec_linear.x_std"] = _entry(linear["motion"]["position"]["std"], ".3g")
    buoy = wearlife.run(EXAMPLES / "long_term_linear_buoy.toml").summary
    out["linear_buoy.life_h"] = _entry(buoy["life"]["hours"], ".0f")
    return out


def group_seeds(seeds: int = 10) -> dict[str, dict[str, Any]]:
    """The published WEC case (the demo's) over ``seeds`` phase seeds 1000.. : mean, min and max."""
    import tomllib

    import wearlife
    from wearlife.config import parse_case

    path = EXAMPLES / "wec_sphere_published.toml"
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    rows = []
    for k in range(seeds):
        data["sea_state"]["seed"] = 1000 + k
        rows.append(wearlife.run(parse_case(data, path)).summary)
    out = {"seeds.count": _entry(seeds, "d")}
    means = {dotted: float(np.mean([_get(r, dotted) for r in rows])) for dotted in TABLE1}
    out.update(_verdicts("seeds", means))
    for dotted, stem in TABLE1.items():
        values = np.array([_get(r, dotted) for r in rows])
        fmt = ".0f" if stem in ("life_h", "fn_mean") else ".3g"
        out[f"seeds.{stem}.mean"] = _entry(values.mean(), fmt)
        out[f"seeds.{stem}.min"] = _entry(values.min(), fmt)
        out[f"seeds.{stem}.max"] = _entry(values.max(), fmt)
    return out


def _jump_ratio(states, at: float) -> float:
    """Increment of the Hs row's wear rate across ``at`` [m] over the mean of its neighbours'.

    The row's rate is the probability-weighted mean over its period bins, on the operating
    rows; 1 for a rate that grows evenly with Hs (the check of
    scripts/operating_window_numbers.py).
    """
    hs = states["significant_wave_height"].values
    q = states["state_probability"].values
    rate = states["state_wear_rate"].values
    on = states["state_operating"].values.astype(bool)
    rows = np.unique(hs[on])
    mean = np.array([np.sum((q * rate)[hs == h]) / np.sum(q[hs == h]) for h in rows])
    k = int(np.searchsorted(rows, at))
    steps = np.diff(mean)
    return float(steps[k - 1] / np.mean([steps[k - 2], steps[k]]))


def group_long_term(workers: int = 2) -> dict[str, dict[str, Any]]:
    """The bundled long-term examples: WEC sweep + reliability, linear-buoy sweep."""
    import wearlife

    out: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        case = EXAMPLES / "wec_sphere.toml"
        swept = wearlife.sweep(case, Path(tmp) / "sweep", workers=workers)
        s = swept.summary
        states = swept.states
        lt = s["long_term"]
        out["lt.states"] = _entry(s["scatter"]["states"], "d")
        out["lt.operating_states"] = _entry(int(states["state_operating"].sum()), "d")
        out["lt.operating_probability"] = _entry(lt["operating_probability"], ".3f")
        out["lt.life_h"] = _entry(lt["life"]["hours"], ".0f")
        out["lt.wear_rate_m_per_h"] = _entry(lt["life"]["wear_rate_m_per_h"], ".3g")
        out["lt.mean_sliding_speed"] = _entry(lt["mean_sliding_speed"], ".3f")
        out["lt.survival_hs"] = _entry(lt["operating_window"]["survival_hs"], "g")
        out["lt.survival_probability"] = _entry(lt["survival_probability"], ".3f")
        out["lt.life_operating_h"] = _entry(lt["life_operating_hours"], ".0f")
        for mode in ("operating", "survival"):
            out[f"lt.energy_share.{mode}"] = _entry(100 * lt["energy_share"][mode], ".1f")
        out["lt.end_stop_states"] = _entry(lt["end_stop_states"]["engaged"], "d")
        infeasible = lt["infeasible_states"]
        out["lt.infeasible.count"] = _entry(infeasible["count"], "d")
        out["lt.infeasible.probability"] = _entry(infeasible["probability"], ".3f")
        share = infeasible["wear_share_operated"]
        out["lt.infeasible.wear_share"] = _entry(100 * share, ".1f")
        # moved to a locked survival their wear leaves the sum: T / (1 - share) exactly
        out["lt.infeasible.life_survival_h"] = _entry(lt["life"]["hours"] / (1.0 - share), ".0f")
        control = [s for s in infeasible["states"] if "control" in s["reasons"]]
        rated = [s for s in infeasible["states"] if "seal_rating" in s["reasons"]]
        out["lt.infeasible.control"] = _entry(len(control), "d")
        out["lt.infeasible.rating"] = _entry(len(rated), "d")
        sealed = [s["mean_sealed_pressure"] / 1e6 for s in infeasible["states"]] or [0.0]
        out["lt.infeasible.sealed_max_mpa"] = _entry(max(sealed), ".3g")
        out["lt.wear_rate_jump_2m"] = _entry(_jump_ratio(states, 2.0), ".2f")
        for i, row in enumerate(lt["top_contributors"][:3], start=1):
            out[f"lt.top{i}.hs"] = _entry(row["hs"], ".3g")
            out[f"lt.top{i}.period"] = _entry(row["period"], ".3g")
            out[f"lt.top{i}.share"] = _entry(100 * row["contribution"], ".1f")
        rel = wearlife.reliability(case, swept, Path(tmp) / "rel").summary
        r = rel["reliability"]
        out["rel.life_at_target_h"] = _entry(r["life_at_target_hours"], ".0f")
        out["rel.life_at_target_lo"] = _entry(r["life_at_target_hours_ci"][0], ".0f")
        out["rel.life_at_target_hi"] = _entry(r["life_at_target_hours_ci"][1], ".0f")
        out["rel.target"] = _entry(r["target_reliability"], "g")
        out["rel.nominal_life_h"] = _entry(rel["nominal_life_hours"], ".0f")
        for p in r["failure_probability"]:
            t = f"{p['t_hours']:.0f}"
            out[f"rel.p{t}.mc"] = _entry(p["monte_carlo"]["probability"], ".3g")
            out[f"rel.p{t}.form"] = _entry(p["form"]["probability"], ".3g")
            out[f"rel.p{t}.beta"] = _entry(p["form"]["beta"], ".3g")
        linear = wearlife.sweep(
            EXAMPLES / "long_term_linear_buoy.toml", Path(tmp) / "lb", workers=workers
        ).summary["long_term"]
        out["lb.life_h"] = _entry(linear["life"]["hours"], ".0f")
        out["lb.mean_sliding_speed"] = _entry(linear["mean_sliding_speed"], ".3f")
        out["lb.operating_probability"] = _entry(linear["operating_probability"], ".3f")
    return out


def _script(name: str) -> Any:
    """The module ``scripts/<name>.py`` (its ``numbers()`` gives a docs group)."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # a dataclass of the script resolves annotations through it
    spec.loader.exec_module(module)
    return module


def group_diesel() -> dict[str, dict[str, Any]]:
    """docs/diesel.md, section 3.3: the numbers of ``scripts/diesel_friction_suspects.py``."""
    out = _script("diesel_friction_suspects").numbers()
    out.update(_diesel_new_face_sensitivity())
    return out


#: Sensitivity variants whose 500 h worn width moves by more than 3x with feedback, and their keys.
DIESEL_STEEP = {
    "film temperature w 0.5 to the 210 degC groove": "hot_film",
    "mass-conserving film, 1 um oil supply": "supply_1um",
    "mass-conserving film, 0.5 um oil supply": "supply_05um",
}


def _diesel_new_face_sensitivity() -> dict[str, dict[str, Any]]:
    """``diesel.new_face.<variant>.r<rpm>``: worn-width factor to the case on the new face."""
    import tomllib

    from wearlife.config import parse_case
    from wearlife.sweep.diesel_sensitivity import VARIANTS, sensitivity

    path = EXAMPLES / "diesel_12l.toml"
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    data["wear"]["feedback"] = False
    variants = tuple(v for v in VARIANTS if v.name in DIESEL_STEEP)
    table = sensitivity(parse_case(data, path), variants, data=data)["variants"]
    return {
        f"diesel.new_face.{DIESEL_STEEP[name]}.r{rpm}": _entry(row["width_ratio"], ".3g")
        for name, rows in table.items()
        for rpm, row in rows.items()
    }


def group_flap(workers: int = 2) -> dict[str, dict[str, Any]]:
    """docs/flap.md: the flap's long-term sweep (examples/oswec_hydraulic.toml) and reliability."""
    import wearlife

    out: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        case = EXAMPLES / "oswec_hydraulic.toml"
        swept = wearlife.sweep(case, Path(tmp) / "sweep", workers=workers)
        s = swept.summary
        lt = s["long_term"]
        out["flap.lt.states"] = _entry(s["scatter"]["states"], "d")
        out["flap.lt.operating_states"] = _entry(int(swept.states["state_operating"].sum()), "d")
        out["flap.lt.truncated"] = _entry(100 * s["scatter"]["truncated_probability"], ".1f")
        out["flap.lt.operating_probability"] = _entry(lt["operating_probability"], ".3f")
        out["flap.lt.survival_probability"] = _entry(lt["survival_probability"], ".3f")
        out["flap.lt.end_stop_states"] = _entry(lt["end_stop_states"]["engaged"], "d")
        out["flap.lt.life_h"] = _entry(lt["life"]["hours"], ".0f")
        out["flap.lt.life_operating_h"] = _entry(lt["life_operating_hours"], ".0f")
        for name, seal in lt["seals"]["by_component"].items():
            out[f"flap.lt.{name}.life_h"] = _entry(seal["life"]["hours"], ".0f")
        out["flap.lt.machine_life_h"] = _entry(lt["seals"]["machine_life_hours"], ".0f")
        rel = wearlife.reliability(case, swept, Path(tmp) / "rel").summary
        r = rel["reliability"]
        out["flap.rel.life_at_target_h"] = _entry(r["life_at_target_hours"], ".0f")
        out["flap.rel.target"] = _entry(r["target_reliability"], "g")
        for p in r["failure_probability"]:
            t = f"{p['t_hours']:.0f}"
            out[f"flap.rel.p{t}.mc"] = _entry(p["monte_carlo"]["probability"], ".3g")
        series = r["seals"]
        for name, seal in series["by_component"].items():
            out[f"flap.rel.{name}.life_at_target_h"] = _entry(seal["life_at_target_hours"], ".0f")
        machine = series["machine"]
        out["flap.rel.machine.life_at_target_h"] = _entry(machine["life_at_target_hours"], ".0f")
        for bound in ("independent", "correlated"):
            key = f"life_at_target_hours_{bound}"
            out[f"flap.rel.machine.{bound}.life_at_target_h"] = _entry(machine[key], ".0f")
        for p in machine["failure_probability"]:
            t = f"{p['t_hours']:.0f}"
            for how in ("joint", "independent", "correlated"):
                out[f"flap.rel.machine.p{t}.{how}"] = _entry(p[how], ".3g")
    return out


def group_control() -> dict[str, dict[str, Any]]:
    """docs/control.md: the numbers of ``scripts/control_per_state.py``."""
    return _script("control_per_state").numbers()


#: What a design that fails a constraint of the bundled study's is called in docs/study.md.
FAILS = {"max_pressure": "over the pressure class", "life_r90_hours": "shorter life"}


def _cli_cpu(args: list[str]) -> float:
    """Run ``wearlife ARGS`` as a user would; its CPU time and its workers' [s] (user + system)."""
    import resource
    import subprocess

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([str(Path(sys.executable).with_name("wearlife")), *args], check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _operating_records(folder: Path) -> int:
    """Operating state records among a study's per-state files."""
    files = sorted((folder / "states").glob("*.json"))
    return sum(bool(json.loads(f.read_text())["result"]["operating"]) for f in files)


def _design_status(d: dict, best: int, front: list[int], constraints) -> str:
    """The last column of docs/study.md's table: front, feasible, or the constraints failed."""
    if d["design"] == best:
        return "**best, non-dominated**"
    if d["design"] in front:
        return "non-dominated"
    failed = [
        FAILS.get(c.metric, str(c)) for c in constraints if not c.holds(d["metrics"][c.metric])
    ]
    return ", ".join(failed) or "feasible"


def _sweep_check(design, tmp: Path, workers: int) -> dict[str, float]:
    """The best design's own case through ``wearlife sweep`` and ``wearlife reliability``."""
    import wearlife
    from wearlife.constants import SECONDS_PER_YEAR

    swept = wearlife.sweep(design.case, tmp / "check", workers=workers)
    states = swept.states
    power = [
        json.loads((swept.folder / "states" / f"state_{i:05d}.json").read_text())["result"][
            "extras"
        ]["generator_mean_power"]
        if on
        else 0.0
        for i, on in enumerate(states["state_operating"].values)
    ]
    rel = wearlife.reliability(design.case, swept, tmp / "check_rel").summary["reliability"]
    return {
        "life_hours": swept.summary["long_term"]["life"]["hours"],
        "life_r90_hours": rel["life_at_target_hours"],
        "failure_probability_service": rel["maintenance"]["service"]["monte_carlo"]["probability"],
        "annual_energy": float(np.sum(states["state_probability"].values * power))
        * SECONDS_PER_YEAR,
    }


def group_study(workers: int = 2) -> dict[str, dict[str, Any]]:
    """docs/study.md: the bundled study (``wearlife study``), a resume of it, a check of its best
    design by ``wearlife sweep`` + ``wearlife reliability``; CPU times, not wall times."""
    from wearlife.study.run import load_study, screen_designs
    from wearlife.sweep.states import diagram_for_case

    case = EXAMPLES / "wec_sphere_study.toml"
    study = load_study(case)
    out: dict[str, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "study"
        args = ["study", str(case), "-o", str(folder), "--workers", str(workers), "--no-progress"]
        cpu = _cli_cpu(args)
        s = json.loads((folder / "summary.json").read_text())
        resume_cpu = _cli_cpu([*args, "--resume"])
        resumed = json.loads((folder / "summary.json").read_text())["study"]
        operating = _operating_records(folder)
        best_design = study.designs[s["best"]["design"]]
        check = _sweep_check(best_design, Path(tmp), workers)
    diagrams = [diagram_for_case(d.case.config.long_term, d.case.resolve) for d in study.designs]
    start = time.process_time()
    screen_designs(study, diagrams)
    screen_cpu = time.process_time() - start

    st = s["study"]
    designs = s["designs"]
    best, current = s["best"], s["current"]
    metric = {d["design"]: d["metrics"] for d in designs}
    mwh = 1.0 / 3.6e9  # J -> MWh
    out["study.designs"] = _entry(st["designs"], "d")
    out["study.states"] = _entry(st["states_per_design"], "d")
    out["study.operating_states"] = _entry(operating / st["designs"], "g")
    out["study.records"] = _entry(st["records"], "d")
    out["study.operating_records"] = _entry(operating, "d")
    out["study.feasible"] = _entry(st["feasible_designs"], "d")
    front = sorted(st["non_dominated"], key=lambda i: metric[i]["annual_energy"])
    names = [str(i) for i in front]
    out["study.front"] = {
        "value": float(len(front)),
        "text": ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0],
    }
    out["study.best.design"] = _entry(best["design"], "d")
    out["study.current.design"] = _entry(current["design"], "d")
    for d in designs:
        m, key = d["metrics"], f"study.d{d['design']}"
        out[f"{key}.energy_mwh"] = _entry(m["annual_energy"] * mwh, ".1f")
        out[f"{key}.life_r90_h"] = _entry(m["life_r90_hours"], ".0f")
        out[f"{key}.max_pressure_mpa"] = _entry(m["max_pressure"] / 1e6, ".3g")
        status = _design_status(d, best["design"], front, study.spec.parsed_constraints())
        out[f"{key}.status"] = {"value": float(d["design"] in front), "text": status}
    b, c = best["metrics"], current["metrics"]
    out["study.best.gain_pct"] = _entry(100 * best["gain_over_current"], "+.1f")
    out["study.best.life_ratio"] = _entry(b["life_r90_hours"] / c["life_r90_hours"], ".2g")
    out["study.best.life_h"] = _entry(b["life_hours"], ".0f")
    out["study.best.pf_service"] = _entry(b["failure_probability_service"], ".4g")

    # the levers: one step of a variable with the others held (steps over the whole grid)
    values = {d["design"]: d["values"] for d in designs}

    def steps(key: str) -> list[tuple[int, int]]:
        grid = sorted({v[key] for v in values.values()})
        same = {
            i: tuple(sorted((k, x) for k, x in v.items() if k != key)) for i, v in values.items()
        }
        return [
            (i, j)
            for i in values
            for j in values
            if same[i] == same[j] and grid.index(values[j][key]) == grid.index(values[i][key]) + 1
        ]

    hold = steps("latching.duration")
    energy_gain = [
        100 * (metric[j]["annual_energy"] / metric[i]["annual_energy"] - 1) for i, j in hold
    ]
    life_change = [
        100 * (metric[j]["life_r90_hours"] / metric[i]["life_r90_hours"] - 1) for i, j in hold
    ]
    out["study.hold.energy_pct.min"] = _entry(min(energy_gain), ".0f")
    out["study.hold.energy_pct.max"] = _entry(max(energy_gain), ".0f")
    out["study.hold.life_pct.min"] = _entry(min(life_change), "+.1f")
    out["study.hold.life_pct.max"] = _entry(max(life_change), "+.1f")
    damping = "pto.generator.damping"
    top = max(v[damping] for v in values.values())
    stiff = next(
        i
        for i, v in values.items()
        if v[damping] == top and all(v[k] == best["values"][k] for k in v if k != damping)
    )
    out["study.damping.design"] = _entry(stiff, "d")
    out["study.damping.energy_pct"] = _entry(
        100 * (metric[stiff]["annual_energy"] / b["annual_energy"] - 1), ".0f"
    )
    rel = study.base.config.reliability
    out["study.p_pre_mpa"] = _entry(rel.preload_pressure.mean / 1e6, ".2g")
    c_mean = 0.5 * (rel.pressure_coefficient.low + rel.pressure_coefficient.high)
    out["study.cp_max_mpa"] = _entry(c_mean * c["max_pressure"] / 1e6, ".2g")
    longest = max(m["life_r90_hours"] for m in metric.values())
    out["study.life_r90_max"] = _entry(longest, ".0f")
    out["study.five_year_short"] = _entry(5 * 8760 / longest, ".2g")

    err = s["screening"]["error"]
    for name, stem in (("screening_life_hours", "life"), ("screening_absorbed_power", "power")):
        e = err[name]
        out[f"study.screen.{stem}.mean_pct"] = _entry(100 * e["relative_error_mean"], "+.0f")
        out[f"study.screen.{stem}.max_pct"] = _entry(100 * e["relative_error_max_abs"], ".0f")
        out[f"study.screen.{stem}.rank"] = _entry(e["rank_correlation"], ".2f")
    out["study.screen.cpu_s"] = _entry(screen_cpu, ".2g")
    out["study.screen.cpu_per_design"] = _entry(screen_cpu / len(study.designs), ".2g")

    for name, key, fmt, scale in (
        ("life_hours", "life_h", ".0f", 1.0),
        ("life_r90_hours", "life_r90_h", ".0f", 1.0),
        ("failure_probability_service", "pf_service", ".4g", 1.0),
        ("annual_energy", "energy_mwh", ".1f", mwh),
    ):
        out[f"study.check.{key}"] = _entry(check[name] * scale, fmt)
    same = all(
        out[f"study.check.{key}"]["text"] == text
        for key, text in (
            ("life_h", out["study.best.life_h"]["text"]),
            ("life_r90_h", out[f"study.d{best['design']}.life_r90_h"]["text"]),
            ("pf_service", out["study.best.pf_service"]["text"]),
            ("energy_mwh", out[f"study.d{best['design']}.energy_mwh"]["text"]),
        )
    )
    out["study.check.same"] = {
        "value": float(same),
        "text": "to every printed digit" if same else "**not** to every printed digit",
    }
    out["study.cpu_s"] = _entry(cpu, ".0f")
    out["study.cpu_per_record"] = _entry(cpu / operating, ".2f")
    out["study.cpu_min_per_core"] = _entry(cpu / workers / 60, ".2g")
    out["study.estimate_min"] = _entry(st["estimated_time_s"] / workers / 60, ".2g")
    out["study.resume.computed"] = _entry(resumed["records_computed"], "d")
    out["study.resume.cpu_s"] = _entry(resume_cpu, ".2g")
    return out


GROUPS: dict[str, Callable[[], dict[str, dict[str, Any]]]] = {
    "runs": group_runs,
    "seeds": group_seeds,
    "long_term": group_long_term,
    "control": group_control,
    "diesel": group_diesel,
    "flap": group_flap,
    "study": group_study,
}


def documents() -> list[Path]:
    """The markdown files that may quote numbers."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]


def quoted() -> list[tuple[Path, str, str]]:
    """Every ``(file, KEY, TEXT)`` quoted in the markdown."""
    return [
        (path, m.group(1), m.group(2))
        for path in documents()
        for m in MARKER.finditer(path.read_text(encoding="utf-8"))
    ]


def rewrite(numbers: dict[str, dict[str, Any]]) -> list[Path]:
    """Replace every quoted TEXT by its number's text; return the files changed."""
    changed = []
    for path in documents():
        text = path.read_text(encoding="utf-8")

        unknown = sorted({m.group(1) for m in MARKER.finditer(text)} - set(numbers))
        if unknown:
            raise SystemExit(f"{path.relative_to(ROOT)}: unknown numbers {unknown}")
        new = MARKER.sub(
            lambda m: f"<!--n:{m.group(1)}-->{numbers[m.group(1)]['text']}<!--/n-->", text
        )
        if new != text:
            path.write_text(new, encoding="utf-8")
            changed.append(path)
    return changed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--groups",
        nargs="*",
        choices=list(GROUPS),
        default=list(GROUPS),
        help="groups to recompute (none: only rewrite the docs from docs/numbers.json)",
    )
    parser.add_argument("--check", action="store_true", help="compare only; exit 1 on a drift")
    args = parser.parse_args()
    stored = json.loads(NUMBERS.read_text()) if NUMBERS.is_file() else {}
    fresh = dict(stored)
    for name in args.groups:
        print(f"computing {name} ...", flush=True)
        fresh.update(GROUPS[name]())
        if not args.check:  # keep what is done should a later group fail
            NUMBERS.write_text(json.dumps(dict(sorted(fresh.items())), indent=1) + "\n")
    if args.check:
        drift = [
            f"{k}: stored {stored[k]['value']:.6g}, fresh {v['value']:.6g}"
            for k, v in fresh.items()
            if k in stored and not np.isclose(v["value"], stored[k]["value"], rtol=0.01)
        ]
        print("\n".join(drift) or "every stored number within 1 % of a fresh run")
        sys.exit(1 if drift else 0)
    NUMBERS.write_text(json.dumps(dict(sorted(fresh.items())), indent=1) + "\n")
    for path in rewrite(fresh):
        print(f"rewrote {path.relative_to(ROOT)}")
    print(f"{len(fresh)} numbers in {NUMBERS.relative_to(ROOT)}")


if __name__ == "__main__":  # dask's worker processes re-import this script
    main()
