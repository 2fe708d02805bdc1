"""The hydraulic RM3 (examples/rm3_hydraulic.toml) for 1500 s: core vs a solve_ivp reference.

Run: ``.venv/bin/python benchmarks/rm3_hydraulic_speed.py [--reference-duration S]``.

In one process:

(a) the core, :func:`wearlife.wec.model.simulate` on the example's machine (float and spar,
    heave, coupled order-4 MIMO radiation, the hydraulic PTO of Yang, Hals & Moan between
    them; numba, fixed-step BDF2 at the example's dt) for its 1500 s irregular sea, best of
    five after JIT, CPU time (``time.process_time``) and wall;
(b) the plain reference of ``wec_speed.py`` (:mod:`plain_reference`): ``solve_ivp`` (BDF,
    adaptive) on the *same equations*, the core's assembled right-hand side made pure
    Python recursively, on the same 1500 s (``--reference-duration S``: the first S seconds
    of the same sea); CPU time per simulated second is compared.

Compared figures over the example's statistics window 200-1500 s (150 s to S for a shorter
reference), each from its own run of the same duration: stroke std, mean relative speed
and mean seal normal force. The machine is built once (radiation fit and
excitation synthesis are not in either time).
"""

from __future__ import annotations

import argparse
import time
import warnings
from pathlib import Path

import numpy as np
from plain_reference import solve_plain, tagged_output
from timing import best_of

from wearlife.cases.wec_bodies import model_from_config
from wearlife.config import load_case
from wearlife.wec.model import assemble, simulate

CASE = Path(__file__).resolve().parents[1] / "examples" / "rm3_hydraulic.toml"
MOTION = (
    "float__Heave.position",
    "spar__Heave.position",
    "float__Heave.velocity",
    "spar__Heave.velocity",
)
#: the seal's normal force, found by its tag whatever the PTO is named
SEAL = "seal_normal_force"


def figures(t, out, window, seal):
    """Stroke std, mean |v_r| and mean seal normal force (output ``seal``) over ``window`` [s]."""
    sel = (t >= window[0]) & (t <= window[1])
    xr = out["float__Heave.position"] - out["spar__Heave.position"]
    vr = out["float__Heave.velocity"] - out["spar__Heave.velocity"]
    return {
        "stroke_std": float(np.std(xr[sel])),
        "mean_abs_relative_velocity": float(np.mean(np.abs(vr[sel]))),
        "normal_force_mean": float(np.mean(out[seal][sel])),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--reference-duration", type=float, default=None, help="[s], default the case's 1500 s"
    )
    ap.add_argument("--repeat", type=int, default=5, help="core runs (best of)")
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    cfg = load_case(CASE).config
    sea, solver = cfg.sea_state, cfg.solver
    full = sea.duration
    dur = full if args.reference_duration is None else min(args.reference_duration, full)
    model = model_from_config(cfg)
    t0 = time.perf_counter()
    simulate(model.machine, duration=1.0, dt=solver.dt, output_dt=solver.output_dt)
    first = time.perf_counter() - t0
    print(
        f"# {CASE.name}: {full:g} s, dt {solver.dt:g} s, output_dt {solver.output_dt:g} s, "
        f"{sea.n_harmonics} wave components, {model.machine.body.n_dof} DOFs, "
        f"{assemble(model.machine, duration=1.0).y0.size} states"
    )

    def core(duration):
        return simulate(model.machine, duration=duration, dt=solver.dt, output_dt=solver.output_dt)

    print(f"first_call_in_process_seconds {first:.2f}  (cache load or JIT)")
    wall, cpu, sim = best_of(lambda: core(full), repeat=args.repeat)
    print(f"core_cpu_seconds {cpu:.3f}  (best of {args.repeat}, {full:g} s; target <= 2 s)")
    print(f"core_wall_seconds {wall:.3f}")
    cpu_d = cpu
    if dur < full:
        _, cpu_d, sim = best_of(lambda: core(dur), repeat=args.repeat)
    assembled = assemble(model.machine, duration=dur)
    seal = tagged_output(assembled.layout, SEAL)
    outputs = (*MOTION, seal)
    t0, c0 = time.perf_counter(), time.process_time()
    tr, ref_out, calls = solve_plain(assembled, dur, solver.output_dt, outputs)
    ref_wall, ref_cpu = time.perf_counter() - t0, time.process_time() - c0
    print(
        f"reference_cpu_seconds {ref_cpu:.1f}  (solve_ivp BDF, rtol 1e-6, atol 1e-6 x state "
        f"scale, pure-Python rhs, {calls} rhs calls, {dur:g} s; wall {ref_wall:.1f} s)"
    )
    print(f"core_cpu_seconds_same_duration {cpu_d:.3f}  ({dur:g} s)")
    ratio = (ref_cpu / dur) / (cpu / full)
    print(
        f"speedup_per_simulated_second {ratio:.0f}  (reference {ref_cpu / dur * 1e3:.1f} ms "
        f"vs core {cpu / full * 1e3:.3f} ms of CPU per simulated second)"
    )
    window = sea.stats_window if dur == full else (150.0, dur)
    core_fig = figures(
        sim.time, {**{k: sim.output(k) for k in MOTION}, seal: sim.by_tag(SEAL)}, window, seal
    )
    ref_fig = figures(tr, ref_out, window, seal)
    diffs = {k: abs(core_fig[k] - ref_fig[k]) / abs(ref_fig[k]) for k in ref_fig}
    print(f"max_rel_diff {max(diffs.values()):.2e}  (over {window[0]:g}-{window[1]:g} s)")
    for k in ref_fig:
        print(f"#   {k}: core {core_fig[k]:.6g}  reference {ref_fig[k]:.6g}  rel {diffs[k]:.2e}")


if __name__ == "__main__":
    main()
