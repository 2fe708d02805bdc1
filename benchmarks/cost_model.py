"""Measured cost of the shipped WEC examples against the estimate that guards them.

``wearlife run`` refuses a case whose estimated time or memory is beyond the machine
(:mod:`wearlife.config.guards`; the time per integrator step follows the machine: body DOFs
plus each component's declared share of a step). This script runs each example (best of 3,
numba compiled beforehand) and prints its DOFs and components, its integrator steps, the CPU
time of the core (``wec.solver.integrate``) per step, the estimated time per step and their
ratio (meant to be a small factor, on the long side), then the CPU time of the whole run and
its estimate. ``--duration S`` shortens the regular-wave examples' records (default 1500 s,
so that each core runs long enough to time).

Run: ``.venv/bin/python benchmarks/cost_model.py [--duration S] [case ...]``
"""

from __future__ import annotations

import argparse
import dataclasses
import time
import warnings
from pathlib import Path

from wearlife.cases import run_case
from wearlife.config import guards, load_case
from wearlife.wec import solver

ROOT = Path(__file__).resolve().parents[1]
CASES = (
    "examples/wec_linear.toml",
    "examples/oswec_linear.toml",
    "examples/rm3_linear.toml",
    "examples/rm3_direct_drive.toml",
    "src/wearlife/data/wec_sphere.toml",
    "examples/rm3_hydraulic.toml",
    "examples/oswec_hydraulic.toml",
)


class CoreTimer:
    """CPU time spent in ``solver.integrate`` (every chunk of every run) while installed."""

    def __init__(self) -> None:
        self.cpu = 0.0
        self._integrate = solver.integrate

    def __enter__(self) -> CoreTimer:
        def timed(*args):
            t0 = time.process_time()
            try:
                return self._integrate(*args)
            finally:
                self.cpu += time.process_time() - t0

        solver.integrate = timed
        return self

    def __exit__(self, *exc) -> None:
        solver.integrate = self._integrate


def measure(name: str, duration: float, repeat: int = 3) -> None:
    loaded = load_case(ROOT / name)
    cfg = loaded.config
    if cfg.sea_state.kind == "regular" and duration:
        sea = cfg.sea_state.model_copy(update={"duration": duration})
        loaded = dataclasses.replace(loaded, config=cfg.model_copy(update={"sea_state": sea}))
        cfg = loaded.config
    run_case(loaded)  # compile, fit and cache
    core, whole = [], []
    for _ in range(repeat):
        with CoreTimer() as timer:
            t0 = time.process_time()
            run_case(loaded)
            whole.append(time.process_time() - t0)
        core.append(timer.cpu)
    steps = cfg.sea_state.duration / cfg.solver.dt
    dofs, parts = guards.machine_dofs(cfg), guards.machine_parts(cfg)
    per_step = guards.SECONDS_PER_DOF_STEP * (dofs + sum(c.cost.step for c in parts))
    cost = guards.estimate_cost(loaded.kind, cfg)
    label = f"{dofs} DOF + " + "+".join(c.__name__ for c in parts)
    print(
        f"{Path(name).stem:18s} {label:72s} {steps:8.0f} {min(core) / steps:9.3g} "
        f"{per_step:9.3g} {per_step * steps / min(core):6.2f} {min(whole):8.2f} "
        f"{cost.seconds:9.2f}",
        flush=True,
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", nargs="*", default=CASES, help="case files (default: the examples)")
    ap.add_argument("--duration", type=float, default=1500.0, help="regular-wave record [s]")
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    print(
        f"{'case':18s} {'machine':72s} {'steps':>8s} {'s/step':>9s} {'est/step':>9s} "
        f"{'ratio':>6s} {'cpu [s]':>8s} {'estimate':>9s}"
    )
    for name in args.cases:
        measure(name, args.duration)


if __name__ == "__main__":
    main()
