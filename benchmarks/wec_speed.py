"""wearlife's compiled WEC core vs a plain scipy reference, on the bundled sea state.

Run: ``.venv/bin/python benchmarks/wec_speed.py [--reference-duration S] [--quick]``.

In one process:

(a) the core, :func:`wearlife.wec.model.simulate` on the case's machine (body, hydraulic PTO,
    drag and latching components; numba, fixed-step BDF2 at the case file's dt), best of five
    runs after JIT;
(b) a plain reference: ``scipy.integrate.solve_ivp`` (stiff method, adaptive step) with a
    pure-Python right-hand side. The right-hand side is *literally the same equations*: it is
    the ``.py_func`` of the core's assembled right-hand side with every numba function it
    calls (body, components, chamber, valves, accumulators, motor, seal; globals and closure
    cells alike) replaced, recursively, by that function's own ``.py_func`` — nothing compiled
    is called. Latching (hold the piston at a velocity
    reversal for the case's hold time) is done the plain way, with solve_ivp's terminal
    events: integrate to the reversal, integrate the latched system for the hold time,
    restart. The core locates the reversal inside its fixed step and releases at the step
    start nearest to the due time, so the latch instants differ by up to half a step; that
    is part of the ``max_rel_diff`` below.

Both produce samples at the case's output_dt; the figures compared (``max_rel_diff``) are
mean |v|, position std and mean seal normal force over the case's stats window
(200-1400 s), on the same duration for both.

Then: JIT compile time (cold, in a subprocess with an empty ``NUMBA_CACHE_DIR``) and cache
load time (second subprocess on the same cache dir); peak memory of one 1500 s run in a fresh
subprocess (``ru_maxrss``, with the baseline before the run, and ``tracemalloc``'s peak for
the Python-side allocations); cost vs simulated duration, vs number of wave components and
vs output interval.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import warnings
from importlib.resources import as_file, files

import numpy as np
from plain_reference import pure_python, tagged_output
from scipy.integrate import solve_ivp
from timing import best_of

from wearlife.cases.wec import model_from_config
from wearlife.config import load_case
from wearlife.wec.model import assemble, simulate

CASE = "wec_sphere.toml"


# ---- set-up from the bundled case --------------------------------------------------------


def load_bundled():
    """Validated config of the bundled WEC case (package data)."""
    with as_file(files("wearlife.data") / CASE) as path:
        return load_case(path).config


def build(cfg, *, duration=None, n_harmonics=None):
    """(the case's machine, excitation synthesis seconds), optionally with another sea."""
    sea_cfg = cfg.sea_state
    if n_harmonics is not None:  # same band, finer or coarser frequency step
        band = sea_cfg.omega_max - sea_cfg.omega_min
        sea_cfg = sea_cfg.model_copy(
            update={"n_harmonics": n_harmonics, "d_omega": band / n_harmonics}
        )
    if duration is not None:
        sea_cfg = sea_cfg.model_copy(update={"duration": duration, "stats_window": None})
    t0 = time.perf_counter()
    machine = model_from_config(cfg, sea_cfg).machine
    return machine, time.perf_counter() - t0


def core_run(cfg, parts, duration, output_dt=None):
    machine, _ = parts
    return simulate(
        machine,
        duration=duration,
        dt=cfg.solver.dt,
        output_dt=cfg.solver.output_dt if output_dt is None else output_dt,
    )


# ---- the plain reference -----------------------------------------------------------------


def reference_run(cfg, parts, duration, *, method="BDF", rtol=1e-6, atol_scale=1e-6):
    """solve_ivp on the same equations; returns (time, x, v, normal force, rhs calls)."""
    machine, _ = parts
    lat = machine.controller.latching
    a = assemble(machine, duration=duration)
    rhs = pure_python(a.rhs)
    p, fexc, y = a.p, a.fexc, a.y0.copy()
    atol = atol_scale * a.typ
    n = y.size
    n_aux = a.layout.n_outputs
    calls = [0]

    def fun_for(latched):
        def fun(t, yy):
            calls[0] += 1
            dy = np.empty(n)
            rhs(t, yy, p, fexc, latched, dy, np.empty(n_aux))
            return dy

        return fun

    free, held = fun_for(False), fun_for(True)
    if lat.enabled and lat.rule != "duration":
        raise NotImplementedError("reference latching: only the 'duration' rule")

    def reversal(t, yy):
        return yy[1]

    reversal.terminal = True
    out_dt = cfg.solver.output_dt
    grid = np.arange(round(duration / out_dt) + 1) * out_dt
    samples = np.empty((grid.size, n))
    is_latched = np.zeros(grid.size, dtype=bool)
    t, k = 0.0, 0

    def sample(sol, t_end, latched):
        nonlocal k
        j = k
        while j < grid.size and grid[j] <= t_end + 1e-12:
            j += 1
        if j > k:
            samples[k:j] = sol.sol(grid[k:j]).T
            is_latched[k:j] = latched
            k = j

    while t < duration - 1e-12:
        events = None
        if lat.enabled:
            # the next reversal is a crossing of V = 0 from the side V moves to now (from
            # rest, at the start or after a release: the side of the acceleration)
            moving = y[1] if y[1] != 0.0 else free(t, y)[1]
            reversal.direction = -math.copysign(1.0, moving)
            events = [reversal]
        sol = solve_ivp(
            free,
            (t, duration),
            y,
            method=method,
            rtol=rtol,
            atol=atol,
            dense_output=True,
            events=events,
        )
        if sol.status < 0:
            raise RuntimeError(sol.message)
        if sol.status != 1:
            sample(sol, duration, False)
            break
        # reversal: latch (inside the position band) for the latch duration
        t_ev, y_ev = float(sol.t_events[0][0]), sol.y_events[0][0].copy()
        sample(sol, t_ev, False)
        y_ev[1] = 0.0
        t, y = t_ev, y_ev
        if abs(y_ev[0]) < lat.position_limit:
            t_rel = min(t_ev + lat.duration, duration)
            sol = solve_ivp(
                held, (t, t_rel), y, method=method, rtol=rtol, atol=atol, dense_output=True
            )
            if sol.status < 0:
                raise RuntimeError(sol.message)
            sample(sol, t_rel, True)
            t, y = t_rel, sol.y[:, -1].copy()
            y[1] = 0.0
    if k < grid.size:
        raise RuntimeError(f"reference filled {k} of {grid.size} samples")
    aux = np.empty(n_aux)
    dy = np.empty(n)
    x = np.empty(grid.size)
    v = np.empty(grid.size)
    fn = np.empty(grid.size)
    names = a.layout.output_names
    ix, iv, ifn = (
        names.index(k)
        for k in (
            f"{a.dof}.position",
            f"{a.dof}.velocity",
            tagged_output(a.layout, "seal_normal_force"),
        )
    )
    for i in range(grid.size):
        rhs(grid[i], samples[i], p, fexc, bool(is_latched[i]), dy, aux)
        x[i], v[i], fn[i] = aux[ix], aux[iv], aux[ifn]
    return grid, x, v, fn, calls[0]


def figures(t, x, v, fn, window):
    sel = (t >= window[0]) & (t <= window[1])
    return {
        "mean_abs_velocity": float(np.mean(np.abs(v[sel]))),
        "position_std": float(np.std(x[sel])),
        "normal_force_mean": float(np.mean(fn[sel])),
    }


def window_for(cfg, duration):
    """The case's stats window, scaled to a shorter duration."""
    w0, w1 = cfg.sea_state.stats_window or (0.0, cfg.sea_state.duration)
    s = duration / cfg.sea_state.duration
    return (w0 * s, w1 * s)


# ---- subprocess measurements -------------------------------------------------------------

_JIT_SNIPPET = """
import time, warnings
warnings.filterwarnings("ignore")
t0 = time.perf_counter()
from importlib.resources import as_file, files
from wearlife.cases.wec import model_from_config
from wearlife.config import load_case
from wearlife.wec.model import simulate
with as_file(files("wearlife.data") / "wec_sphere.toml") as path:
    cfg = load_case(path).config
machine = model_from_config(cfg, cfg.sea_state.model_copy(
    update={"duration": 1.0, "stats_window": None})).machine
t1 = time.perf_counter()
simulate(machine, duration=0.1, dt=0.01, output_dt=0.01)
print(t1 - t0, time.perf_counter() - t1)
"""

_MEMORY_SNIPPET = """
import json, resource, sys, tracemalloc, warnings
warnings.filterwarnings("ignore")
sys.path.insert(0, {here!r})
import wec_speed as b
cfg = b.load_bundled()
parts = b.build(cfg, duration=1.0)
b.core_run(cfg, parts, 1.0)  # JIT / cache load
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
tracemalloc.start()
parts = b.build(cfg)
sim = b.core_run(cfg, parts, cfg.sea_state.duration)
_, peak = tracemalloc.get_traced_memory()
tracemalloc.stop()
top = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
out = sim.dataset.nbytes
print(json.dumps({{"base_kb": base, "peak_kb": top, "trace_peak": peak, "output_bytes": out,
                  "samples": int(sim.time.size)}}))
"""


def _python(code, env=None):
    res = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
    )
    return res.stdout.strip().splitlines()[-1]


def jit_times():
    """(cold import, cold compile+first call, cached import, cache load+first call) [s]."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        cold = [float(s) for s in _python(_JIT_SNIPPET, env).split()]
        warm = [float(s) for s in _python(_JIT_SNIPPET, env).split()]
    return cold, warm


def memory():
    here = os.path.dirname(os.path.abspath(__file__))
    return json.loads(_python(_MEMORY_SNIPPET.format(here=here)))


# ---- main --------------------------------------------------------------------------------


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--reference-duration",
        type=float,
        default=None,
        help="simulated time of the comparison [s] (default: the case's 1500 s)",
    )
    ap.add_argument("--method", default="BDF", help="solve_ivp method (Radau, BDF, LSODA)")
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--quick", action="store_true", help="skip the scaling tables")
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    cfg = load_bundled()
    full = cfg.sea_state.duration
    dur = full if args.reference_duration is None else args.reference_duration
    parts = build(cfg)
    print(
        f"# case {CASE}: {full:g} s, dt {cfg.solver.dt:g} s, output_dt "
        f"{cfg.solver.output_dt:g} s, {cfg.sea_state.n_harmonics} wave components, "
        f"latching {cfg.latching.rule} {cfg.latching.duration:g} s"
    )
    t0 = time.perf_counter()
    core_run(cfg, parts, 1.0)
    first_call = time.perf_counter() - t0
    core_s, core_cpu, sim = best_of(lambda: core_run(cfg, parts, full), repeat=5)
    print(f"core_seconds {core_s:.3f}  (wall, best of 5; CPU time {core_cpu:.3f} s)")
    print(f"realtime_factor {full / core_s:.0f}")
    print(f"first_call_in_process_seconds {first_call:.2f}  (this process: cache load or JIT)")

    t0 = time.perf_counter()
    tr, xr, vr, fnr, calls = reference_run(cfg, parts, dur, method=args.method, rtol=args.rtol)
    ref_s = time.perf_counter() - t0
    window = window_for(cfg, dur)
    ref = figures(tr, xr, vr, fnr, window)
    if dur == full:
        core_fig = figures(
            sim.time, sim.position, sim.velocity, sim.by_tag("seal_normal_force"), window
        )
        ref_full = ref_s
    else:
        core_dur_s, _, sim_d = best_of(lambda: core_run(cfg, parts, dur), repeat=3)
        core_fig = figures(
            sim_d.time, sim_d.position, sim_d.velocity, sim_d.by_tag("seal_normal_force"), window
        )
        ref_full = ref_s * full / dur
        print(
            f"# reference run on {dur:g} s only ({ref_s:.1f} s wall); reference_seconds "
            f"below is extrapolated linearly to {full:g} s; core on {dur:g} s: "
            f"{core_dur_s:.3f} s"
        )
    print(
        f"reference_seconds {ref_full:.1f}  ({args.method}, rtol {args.rtol:g}, atol 1e-6 x "
        f"state scale, pure-Python rhs, {calls} rhs calls)"
    )
    print(f"speedup {ref_full / core_s:.0f}")
    diffs = {k: abs(core_fig[k] - ref[k]) / abs(ref[k]) for k in ref}
    print(
        f"max_rel_diff {max(diffs.values()):.2e}  (over {window[0]:g}-{window[1]:g} s of {dur:g} s)"
    )
    for k in ref:
        print(f"#   {k}: core {core_fig[k]:.6g}  reference {ref[k]:.6g}  rel {diffs[k]:.2e}")

    (cold_imp, cold), (warm_imp, warm) = jit_times()
    print(
        f"jit_compile_seconds {cold:.2f}  (empty NUMBA_CACHE_DIR, first simulate call; "
        f"import {cold_imp:.2f} s)"
    )
    print(
        f"jit_cache_load_seconds {warm:.2f}  (same cache dir, new process; import {warm_imp:.2f} s)"
    )
    mem = memory()
    print(
        f"peak_memory_mb {mem['peak_kb'] / 1024:.0f}  (ru_maxrss of a process running one "
        f"{full:g} s case; {mem['base_kb'] / 1024:.0f} MB before the run: interpreter, "
        "numpy/scipy/numba)"
    )
    print(
        f"run_memory_mb {(mem['peak_kb'] - mem['base_kb']) / 1024:.0f}  (maxrss growth of "
        f"the run); tracemalloc_peak_mb {mem['trace_peak'] / 2**20:.1f}; output arrays "
        f"{mem['output_bytes'] / 2**20:.1f} MB for {mem['samples']} samples"
    )
    if not args.quick:
        scaling(cfg, parts)


def scaling(cfg, parts) -> None:
    """Cost vs simulated duration, wave components and output interval."""
    print("\n# cost vs simulated duration (core, best of 5; ratio of CPU times)")
    print("duration_s  wall_s  cpu_s  cpu_ratio  duration_ratio  samples")
    long = build(cfg, duration=3000.0)
    base = None
    for d in (375.0, 750.0, 1500.0, 3000.0):
        s, c, sim = best_of(lambda d=d: core_run(cfg, long, d), repeat=5)
        base = base or c
        print(
            f"{d:8.0f}  {s:7.3f}  {c:7.3f}  {c / base:6.2f}  {d / 375.0:6.0f}  {sim.time.size:8d}"
        )
    print("\n# cost vs wave components (1500 s; excitation synthesis + core, best of 3, wall)")
    print("components  synthesis_s  core_s  total_s  synthesis_ratio  total_ratio")
    base = None
    for nh in (50, 100, 200, 400):
        syn = min(build(cfg, n_harmonics=nh)[1] for _ in range(3))
        p = build(cfg, n_harmonics=nh)
        s, _, _ = best_of(lambda p=p: core_run(cfg, p, cfg.sea_state.duration), repeat=3)
        base = base or (syn, syn + s)
        print(
            f"{nh:6d}  {syn:9.3f}  {s:7.3f}  {syn + s:7.3f}  {syn / base[0]:6.2f}  "
            f"{(syn + s) / base[1]:6.2f}"
        )
    print(f"\n# output interval (1500 s; integrator step stays dt = {cfg.solver.dt:g} s)")
    print("output_dt_s  wall_s  cpu_s  samples  output_MB")
    for odt in (0.01, 0.05, 0.1, 0.5):
        s, c, sim = best_of(
            lambda odt=odt: core_run(cfg, parts, cfg.sea_state.duration, odt), repeat=3
        )
        mb = sim.dataset.nbytes / 2**20
        print(f"{odt:6.2f}  {s:7.3f}  {c:7.3f}  {sim.time.size:8d}  {mb:6.1f}")


if __name__ == "__main__":
    main()
