"""CPU time of a long-term sweep's sea state: the core (time integration) against the overhead.

Run: ``.venv/bin/python benchmarks/sweep_speed.py [--states N] [--sweep]``

The bundled climate case (``wearlife/data/wec_sphere.toml``: full hydraulic PTO, end stops,
drag, nonlinear hydrostatics, per-state ``[control]``) in ``--states`` operating sea states of
its scatter diagram, each evaluated as ``wearlife sweep`` evaluates it
(:func:`wearlife.sweep.states.evaluate_state`), once with the direct random-phase synthesis of
the excitation and elevation (a cosine per sample and harmonic, the reference below, as the
package did before) and once with the package's blockwise one. All times are CPU seconds of
this process (``time.process_time``), not wall time: the machine may be shared.

* ``core``: the time integration of the machine (:func:`wearlife.wec.model.simulate`);
* ``overhead``: the rest of a warm state: model building (synthesis, hydrodynamics, control
  linearisation), the wear analysis and extras, and writing its result file;
* ``worker start``: a fresh worker process's imports plus its first state's warm-up (compiled
  kernels loaded from numba's cache, the radiation fit), measured in a subprocess; a sweep pays
  it once per worker process: before, twice (the first records and the further records each
  started their own cluster), now once. Spread over the records of the bundled sweep (its
  ``seeds_per_state`` records for ``replicated_states`` states), and over the sweep with 5
  records on every operating state.

The same states give the same numbers on both paths to rounding: the largest relative
difference of their results is printed next to the state's own sensitivity to rounding, the
difference the old path makes when its forcing is multiplied by 1 + 1e-15 (latching and
stick-slip events amplify the last bits of the forcing in the calmest seas).
``--sweep`` also runs ``wearlife sweep`` on 2 workers, the bundled case and the one with 5
records on every operating state, and prints their wall and CPU (this process and its
children) times: minutes of both cores.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import resource
import subprocess
import sys
import tempfile
import time
from contextlib import contextmanager
from importlib.resources import as_file, files
from pathlib import Path

import numpy as np
from numba import njit

import wearlife.cases.wec as wec_case
import wearlife.hydro.excitation as excitation
import wearlife.waves.synthesis as synthesis
from wearlife.config import load_case
from wearlife.reliability.long_term import operates
from wearlife.results import write_json
from wearlife.sweep.engine import state_seed
from wearlife.sweep.registry import state_model_for
from wearlife.sweep.states import StatePayload, diagram_for_case, evaluate_state, swept_config

CASE = "wec_sphere.toml"


@njit(cache=True)
def direct_harmonic_sum(time, omega, amplitude, phase):
    """Reference: sum_i a_i cos(omega_i t + phi_i), one cosine per sample and harmonic."""
    out = np.zeros(time.size)
    for k in range(time.size):
        s = 0.0
        for i in range(omega.size):
            s += amplitude[i] * math.cos(omega[i] * time[k] + phase[i])
        out[k] = s
    return out


def nudged_harmonic_sum(time, omega, amplitude, phase):
    """The reference times (1 + 1e-15): a few units in the last place of the forcing."""
    return direct_harmonic_sum(time, omega, amplitude, phase) * (1.0 + 1e-15)


@contextmanager
def synthesis_path(path: str):
    """The package's synthesis ("new"), the direct reference ("old") or the nudged one."""
    saved = synthesis.harmonic_sum, excitation.harmonic_sum
    if path != "new":
        fast = direct_harmonic_sum if path == "old" else nudged_harmonic_sum
        synthesis.harmonic_sum = excitation.harmonic_sum = fast
    try:
        yield
    finally:
        synthesis.harmonic_sum, excitation.harmonic_sum = saved


class CoreClock:
    """CPU seconds spent in the machine's time integration (wraps the case's ``simulate``)."""

    def __init__(self) -> None:
        self.seconds = 0.0
        self._simulate = wec_case.simulate

    def __enter__(self) -> CoreClock:
        def timed(*args, **kw):
            start = time.process_time()
            try:
                return self._simulate(*args, **kw)
            finally:
                self.seconds += time.process_time() - start

        wec_case.simulate = timed
        return self

    def __exit__(self, *exc) -> None:
        wec_case.simulate = self._simulate


def bundled_case():
    """Validated config of the bundled climate case (as swept) and its diagram."""
    with as_file(files("wearlife.data") / CASE) as path:
        cfg = load_case(path).config
        diagram = diagram_for_case(cfg.long_term, lambda p: path.parent / p)
    return swept_config(cfg, cfg.long_term.random_spacing), diagram


def payloads(cfg, diagram, n: int) -> tuple[list[StatePayload], int]:
    """``n`` operating states spread over the diagram's, and the count of operating states."""
    lt = cfg.long_term
    states = list(diagram.states())
    on = [i for i, s in enumerate(states) if operates(s.hs, lt.cut_in_hs, lt.survival_hs)]
    pick = [on[int(k)] for k in np.linspace(0, len(on) - 1, n)]
    model = state_model_for(cfg.case.kind)
    out = [
        StatePayload(
            model=model,
            sea_state=states[i],
            seed=state_seed(lt.seed, i),
            config=cfg,
            operating=True,
        )
        for i in pick
    ]
    return out, len(on)


def timed_state(payload: StatePayload, folder: Path) -> tuple[dict, float, float]:
    """(result, core CPU s, overhead CPU s) of one warm state, its result file included."""
    with CoreClock() as core:
        start = time.process_time()
        result = evaluate_state(payload)
        write_json(folder / "state.json", {"result": result, "elapsed_s": 0.0})
        total = time.process_time() - start
    return result, core.seconds, total - core.seconds


def worker_start() -> None:
    """(In a subprocess) CPU of the imports, of the first and of a second state, as JSON."""
    cfg, diagram = bundled_case()
    (p, q), _ = payloads(cfg, diagram, 2)
    with tempfile.TemporaryDirectory() as tmp:
        start = time.process_time()
        timed_state(p, Path(tmp))
        first = time.process_time() - start
        start = time.process_time()
        timed_state(q, Path(tmp))
        second = time.process_time() - start
    print(json.dumps({"first": first, "second": second}))


def start_cost() -> tuple[float, float]:
    """(imports, first-state warm-up) CPU seconds of a fresh worker process."""
    code = (
        "import time; t = time.process_time(); "
        "import wearlife.sweep.registry, wearlife.sweep.states, dask.distributed; "
        "print(time.process_time() - t)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    imports = float(out.stdout)
    out = subprocess.run(
        [sys.executable, __file__, "--worker-start"], capture_output=True, text=True, check=True
    )
    t = json.loads(out.stdout.strip().splitlines()[-1])
    return imports, t["first"] - t["second"]


def relative_difference(a: dict, b: dict) -> float:
    """Largest relative difference of the numeric fields of two state results."""
    worst = 0.0
    for key, x in a.items():
        y = b[key]
        if isinstance(x, dict):
            worst = max(worst, relative_difference(x, y))
        elif isinstance(x, float) and math.isfinite(x) and x != y:
            worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return worst


def child_cpu() -> float:
    """CPU seconds of this process and its finished children."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def run_sweeps() -> None:
    """Wall and CPU time of ``wearlife sweep`` on 2 workers: the bundled case, then 5 records
    on every operating state (``replicated_states`` removed)."""
    with as_file(files("wearlife.data") / CASE) as path:
        text = path.read_text()
    every = re.sub(r"(?m)^replicated_states\s*=.*$", "", text)
    every = re.sub(r"(?m)^seeds_per_state\s*=.*$", "seeds_per_state = 5", every)
    with tempfile.TemporaryDirectory() as tmp:
        for name, body in (("bundled", text), ("5 records on every state", every)):
            case = Path(tmp) / f"{len(name)}.toml"
            case.write_text(body)
            cmd = [str(Path(sys.executable).parent / "wearlife"), "sweep", str(case)]
            cmd += ["-o", str(Path(tmp) / f"out{len(name)}"), "--workers", "2", "--no-progress"]
            wall, cpu = time.perf_counter(), child_cpu()
            subprocess.run(cmd, check=True, capture_output=True)
            wall, cpu = time.perf_counter() - wall, child_cpu() - cpu
            print(f"sweep, {name}: {wall:.0f} s wall, {cpu:.0f} s CPU")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--states", type=int, default=4)
    parser.add_argument("--sweep", action="store_true")
    parser.add_argument("--worker-start", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker_start:
        worker_start()
        return

    cfg, diagram = bundled_case()
    chosen, operating = payloads(cfg, diagram, args.states)
    lt = cfg.long_term
    bundled_records = diagram.size + (lt.seeds_per_state - 1) * lt.replicated_states
    every_records = diagram.size + 4 * operating
    imports, warmup = start_cost()

    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for path in ("old", "new", "nudged"):
            with synthesis_path(path):
                timed_state(chosen[0], Path(tmp))  # compiled kernels, radiation fit: warm
                rows[path] = [timed_state(p, Path(tmp)) for p in chosen]
    print(f"case {CASE}: {args.states} of its {operating} operating states; CPU seconds")
    # "new-old": largest relative difference of the state's results; "nudge": the same for
    # the old path with its forcing times (1 + 1e-15), the state's own sensitivity to rounding
    print(
        f"{'Hs [m]':>7} {'Tp [s]':>7} {'core':>7} {'old ovh':>8} {'new ovh':>8} "
        f"{'new-old':>9} {'nudge':>9}"
    )
    for p, o, n, u in zip(chosen, rows["old"], rows["new"], rows["nudged"], strict=True):
        diff, floor = relative_difference(o[0], n[0]), relative_difference(o[0], u[0])
        s = p.sea_state
        print(
            f"{s.hs:7.2f} {s.period:7.2f} {n[1]:7.2f} {o[2]:8.3f} {n[2]:8.3f} "
            f"{diff:9.1e} {floor:9.1e}"
        )
    core = np.mean([r[1] for r in rows["new"]])
    old_core = np.mean([r[1] for r in rows["old"]])
    old_ovh = np.mean([r[2] for r in rows["old"]])
    new_ovh = np.mean([r[2] for r in rows["new"]])
    print(f"mean core {core:.3f} s (old path {old_core:.3f} s)")
    print(f"worker start: imports {imports:.2f} s + first-state warm-up {warmup:.2f} s")
    for label, records in (("bundled", bundled_records), ("5 records/state", every_records)):
        # two clusters of 2 workers before, one now; the non-operating records cost nothing
        simulated = records - (diagram.size - operating)
        before = old_ovh + 4 * (imports + warmup) / simulated
        after = new_ovh + 2 * (imports + warmup) / simulated
        print(
            f"{label} ({simulated} simulated records): overhead/core "
            f"{before / old_core:.1%} -> {after / core:.1%}; CPU per record "
            f"{old_core + before:.2f} -> {core + after:.2f} s; sweep CPU "
            f"{simulated * (old_core + before):.0f} -> {simulated * (core + after):.0f} s "
            f"(new/old {(core + after) / (old_core + before):.2f})"
        )
    if args.sweep:
        run_sweeps()


if __name__ == "__main__":
    main()
