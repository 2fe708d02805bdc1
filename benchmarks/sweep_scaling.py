"""Sea states through the sweep engine: wall time per state and parallel efficiency.

Run: ``.venv/bin/python benchmarks/sweep_scaling.py [--duration S] [--max-states N]``
(needs the ``sweep`` extra, dask.distributed, for the two-worker rows).

1, 2, 4, 8, 16, 32 sea states of the bundled WEC case (full hydraulic PTO, latching)
go through :func:`wearlife.sweep.engine.run_sweep` serially (``workers = 1``, in-process) and
on a dask ``LocalCluster`` of two single-threaded worker processes. Each state is the WEC
state model registered for sweeps (``state_model_for("wec")``, i.e.
:func:`wearlife.cases.wec.state_model`: sea state -> hydrodynamics -> excitation ->
:func:`simulate_wec` -> sliding, wear rate, contact pressure), called through
:func:`wearlife.sweep.states.evaluate_state` exactly as ``wearlife sweep`` calls it, for
``--duration`` (default: the case's ``[long_term] duration``, 1500 s).

``wall`` includes everything run_sweep does: for two workers "cold", starting and stopping
the cluster and the workers' imports and numba cache loads; "warm" runs on an already
started 2-worker cluster (``scheduler=`` its address). ``efficiency`` = T(1 worker) /
(workers x T(2 workers)) for the same states.
"""

from __future__ import annotations

import argparse
import logging
import statistics
import tempfile
import time
import warnings
from contextlib import contextmanager
from importlib.resources import as_file, files

from wearlife.config import load_case
from wearlife.sweep.engine import SweepTask, run_sweep, state_seed
from wearlife.sweep.registry import state_model_for
from wearlife.sweep.states import StatePayload, evaluate_state
from wearlife.waves.scatter import SeaState

CASE = "wec_sphere.toml"
#: (Hs [m], Tp [s]) cycled through by the states: inside the case's operating window
SEA_STATES = [(hs, tp) for hs in (0.75, 1.0, 1.25, 1.5) for tp in (8.0, 10.0, 12.0)]


def load_config(duration: float | None):
    """The bundled case's validated config, with the per-state duration changed if asked."""
    with as_file(files("wearlife.data") / CASE) as path:
        cfg = load_case(path).config
    if duration is None:
        return cfg
    window = [0.2 * duration, duration]
    lt = cfg.long_term.model_copy(update={"duration": duration, "stats_window": window})
    return cfg.model_copy(update={"long_term": lt})


def tasks(n: int, cfg) -> list[SweepTask]:
    model = state_model_for(cfg.case.kind)
    out = []
    for i in range(n):
        hs, tp = SEA_STATES[i % len(SEA_STATES)]
        seed = state_seed(cfg.long_term.seed, i)
        payload = StatePayload(
            model=model, sea_state=SeaState(hs=hs, period=tp), seed=seed, config=cfg, operating=True
        )
        out.append(
            SweepTask(key=f"state_{i:03d}", payload=payload, fingerprint=f"{hs}-{tp}-{seed}")
        )
    return out


def timed_sweep(
    n: int, workers: int, cfg, scheduler: str | None = None
) -> tuple[float, list[float], dict]:
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        records = run_sweep(
            evaluate_state, tasks(n, cfg), out, workers=workers, scheduler=scheduler, progress=False
        )
        wall = time.perf_counter() - t0
    return wall, [r["elapsed_s"] for r in records.values()], records


@contextmanager
def warm_cluster(workers: int, warm_cfg):
    """A running LocalCluster whose workers have imported wearlife and loaded the JIT cache."""
    from dask import distributed

    with distributed.LocalCluster(
        n_workers=workers,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    ) as cl:
        with distributed.Client(cl) as client:
            client.run(evaluate_state, tasks(1, warm_cfg)[0].payload)
        yield cl.scheduler_address


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--duration",
        type=float,
        default=None,
        help="simulated time per sea state [s] (default: the case's)",
    )
    ap.add_argument("--max-states", type=int, default=32)
    args = ap.parse_args()
    warnings.filterwarnings("ignore")
    counts = [n for n in (1, 2, 4, 8, 16, 32) if n <= args.max_states]
    cfg = load_config(args.duration)
    warm_cfg = load_config(20.0)
    evaluate_state(tasks(1, warm_cfg)[0].payload)  # JIT / cache load in this process
    print(
        f"# WEC case {CASE}, state model {cfg.case.kind}, {cfg.long_term.duration:g} s per "
        "sea state, run_sweep; wall includes cluster start-up for 2 workers 'cold'"
    )
    print("states  workers  cluster  wall_s  wall_per_state_s  median_state_s  efficiency")
    serial = {}

    def row(n, workers, label, scheduler=None):
        wall, per, records = timed_sweep(n, workers, cfg, scheduler)
        if workers == 1 and scheduler is None:
            serial[n] = (wall, records)
        elif any(records[k]["result"] != serial[n][1][k]["result"] for k in records):
            raise RuntimeError("1 and 2 workers gave different results")
        eff = serial[n][0] / (workers * wall)
        print(
            f"{n:5d}  {workers:6d}  {label:>7s}  {wall:7.2f}  {wall / n:9.3f}  "
            f"{statistics.median(per):9.3f}  {eff:6.2f}"
        )

    for n in counts:
        row(n, 1, "-")
        row(n, 2, "cold")
    print(
        "# cold: run_sweep(workers=2) starts and stops its own LocalCluster; warm: "
        "run_sweep(scheduler=...) on a running 2-worker cluster, imports and JIT cache "
        "already loaded"
    )
    with warm_cluster(2, warm_cfg) as address:
        for n in counts:
            row(n, 2, "warm", address)


if __name__ == "__main__":
    main()
