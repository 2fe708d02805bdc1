"""Sweep of a per-sea-state model over a scatter diagram, and reading a finished sweep back.

Layout of a sweep folder::

    <dir>/states/state_00000.json          one per sea state, written as each finishes
    <dir>/states/state_00000_seed_01.json  further random-phase records (seeds_per_state > 1)
    <dir>/scatter.csv                      the diagram swept (long format)
    <dir>/summary.json                     written last: its presence marks a complete sweep

Record 0 of state ``i`` is seeded with :func:`wearlife.sweep.engine.state_seed` ``(seed, i)``,
record ``j >= 1`` with :func:`replicate_seed` ``(seed, i, j)``. With ``seeds_per_state = S``
the sweep first computes record 0 of every state, then records 1..S-1 of the
``replicated_states`` largest contributors to the wear (all operating states by default); a
state's result is the mean over its records (:func:`wearlife.reliability.long_term.
combine_replicates`), the records kept for the phase-seed scatter of the life.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel

from wearlife.config.guards import check_sea_states
from wearlife.config.inputs import input_digests
from wearlife.config.long_term import LongTermSection
from wearlife.errors import InputError
from wearlife.reliability.long_term import (
    NOT_OPERATING,
    StateResult,
    combine_replicates,
    operates,
)
from wearlife.sweep.engine import SweepTask, run_sweep, shared_cluster, state_seed
from wearlife.waves.scatter import (
    ScatterDiagram,
    SeaState,
    discretise_joint_model,
    load_joint_model,
    read_scatter,
)

STATES_DIR = "states"
SCATTER_FILE = "scatter.csv"


@dataclass(frozen=True)
class StatePayload:
    """Everything one sea state needs on a worker."""

    model: Callable[[SeaState, int, Any], StateResult]
    sea_state: SeaState
    seed: int
    config: BaseModel
    operating: bool


@dataclass(frozen=True)
class StateSweep:
    """Outcome of :func:`sweep_sea_states`.

    Attributes
    ----------
    results : list of StateResult
        One per state, in the diagram's order.
    computed : int
        States whose first record was computed in this call (the rest were resumed).
    records_computed : int
        Further random-phase records computed in this call.
    records : int
        Further random-phase records in all.
    state_seconds : list of float
        Wall time of each state's model evaluation [s] (when it was computed).
    workers : int or None
        Workers that ran the computed states (1 serial; the scheduler's count with a
        scheduler); None when nothing was computed.
    """

    results: list[StateResult]
    computed: int
    state_seconds: list[float]
    records_computed: int = 0
    records: int = 0
    workers: int | None = None


def evaluate_state(payload: StatePayload) -> dict:
    """Run the state model (or return no sliding outside the operating window) as a dict."""
    if not payload.operating:
        return NOT_OPERATING.as_dict()
    result = payload.model(payload.sea_state, payload.seed, payload.config)
    if not isinstance(result, StateResult):
        raise TypeError(f"state model returned {type(result).__name__}, not StateResult")
    return result.as_dict()


def _fingerprint(
    model: Callable, config: BaseModel, sea_state: SeaState, seed: int, operating: bool
) -> str:
    # the tables that do not change a state's result are left out, so that editing the
    # reliability inputs or the case name keeps a finished sweep resumable; of [long_term]
    # only what a case kind adds to the shared table (e.g. the per-state duration) counts,
    # the shared fields acting through the sea state, seed and operating flag; the content
    # (SHA-256) of every file the case reads (BEM files, records) counts, not only its name
    dumped = config.model_dump(
        mode="json",
        exclude={
            "case": True,
            "reliability": True,
            "long_term": set(LongTermSection.model_fields),
        },
    )
    data = {
        "model": f"{model.__module__}.{model.__qualname__}",
        "config": dumped,
        "sea_state": [sea_state.hs, sea_state.period, sea_state.period_kind],
        "seed": seed,
        "operating": operating,
    }
    files = input_digests(dumped)
    if files:  # (a case that reads no file keeps the fingerprint it had before)
        data["files"] = files
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def replicate_seed(base_seed: int, index: int, replicate: int) -> int:
    """Seed of random-phase record ``replicate`` of state ``index``.

    Record 0 is :func:`wearlife.sweep.engine.state_seed` ``(base_seed, index)`` (so a sweep
    with one seed per state is unchanged); record ``j >= 1`` is
    ``SeedSequence(base_seed, spawn_key=(index, j))`` reduced to one 32-bit word, a stream
    independent of every other state's and record's.
    """
    if replicate == 0:
        return state_seed(base_seed, index)
    ss = np.random.SeedSequence(int(base_seed), spawn_key=(int(index), int(replicate)))
    return int(ss.generate_state(1, dtype=np.uint32)[0])


def state_key(index: int, replicate: int = 0) -> str:
    """File name (without ``.json``) of record ``replicate`` of state ``index``."""
    return f"state_{index:05d}" if replicate == 0 else f"state_{index:05d}_seed_{replicate:02d}"


def swept_config(config: BaseModel, random_spacing: bool) -> BaseModel:
    """The case as the sweep simulates it: ``[sea_state] random_spacing`` set when it has one."""
    sea = getattr(config, "sea_state", None)
    if sea is None or "random_spacing" not in type(sea).model_fields:
        return config
    return config.model_copy(
        update={"sea_state": sea.model_copy(update={"random_spacing": random_spacing})}
    )


def state_task(
    model: Callable[[SeaState, int, Any], StateResult],
    config: BaseModel,
    sea_state: SeaState,
    *,
    index: int,
    replicate: int,
    seed: int,
    operating: bool,
) -> SweepTask:
    """The sweep task of record ``replicate`` of state ``index`` (config as swept)."""
    s = replicate_seed(seed, index, replicate)
    return SweepTask(
        key=state_key(index, replicate),
        payload=StatePayload(
            model=model, sea_state=sea_state, seed=s, config=config, operating=operating
        ),
        fingerprint=_fingerprint(model, config, sea_state, s, operating),
    )


def replicated_indices(
    diagram: ScatterDiagram, results: list[StateResult], count: int | None
) -> list[int]:
    """Operating states ordered by their share of the wear, the ``count`` largest."""
    share = diagram.probability * np.array([r.wear_rate for r in results])
    order = [int(i) for i in np.argsort(-share, kind="stable") if share[i] > 0.0]
    return sorted(order if count is None else order[:count])


def sweep_sea_states(
    model: Callable[[SeaState, int, Any], StateResult],
    config: BaseModel,
    diagram: ScatterDiagram,
    outdir: str | Path,
    *,
    seed: int,
    cut_in_hs: float = 0.0,
    survival_hs: float | None = None,
    seeds_per_state: int = 1,
    replicated_states: int | None = None,
    random_spacing: bool | None = None,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
    processes: bool = True,
) -> StateSweep:
    """Evaluate ``model`` in every state of ``diagram``; per-state files in ``outdir/states``.

    ``seeds_per_state`` records (independent random phases) for the ``replicated_states``
    largest contributors (None: every operating state), one for the rest; ``random_spacing``
    (None: as the case) is set in the case's ``[sea_state]`` when it has that field.
    """
    if random_spacing is not None:
        config = swept_config(config, random_spacing)
    states = list(diagram.states())
    on = [operates(ss.hs, cut_in_hs, survival_hs) for ss in states]
    kw = dict(workers=workers, scheduler=scheduler, resume=resume, progress=progress)
    tasks = [
        state_task(model, config, ss, index=i, replicate=0, seed=seed, operating=on[i])
        for i, ss in enumerate(states)
    ]
    folder = Path(outdir) / STATES_DIR
    used: list[int] = []
    # one cluster for both passes: its workers start (imports, compiled kernels, the
    # radiation fit) once, not again for the further records
    with shared_cluster(workers, processes) as cluster:
        records = run_sweep(
            evaluate_state,
            tasks,
            folder,
            processes=processes,
            description="sea states",
            on_workers=used.append,
            cluster=cluster,
            **kw,
        )
        first = [StateResult.from_dict(records[t.key]["result"]) for t in tasks]
        replicated = (
            replicated_indices(diagram, first, replicated_states) if seeds_per_state > 1 else []
        )
        extra = [
            (
                i,
                state_task(
                    model, config, states[i], index=i, replicate=j, seed=seed, operating=True
                ),
            )
            for i in replicated
            for j in range(1, seeds_per_state)
        ]
        more = (
            run_sweep(
                evaluate_state,
                [t for _, t in extra],
                folder,
                processes=processes,
                description="more seeds",
                on_workers=used.append,
                cluster=cluster,
                **kw,
            )
            if extra
            else {}
        )
    by_state: dict[int, list[StateResult]] = {i: [r] for i, r in enumerate(first)}
    seconds = [float(records[t.key]["elapsed_s"]) for t in tasks]
    for i, t in extra:
        by_state[i].append(StateResult.from_dict(more[t.key]["result"]))
        seconds[i] += float(more[t.key]["elapsed_s"])
    return StateSweep(
        results=[combine_replicates(by_state[i]) for i in range(len(states))],
        computed=sum(bool(r["computed"]) for r in records.values()),
        state_seconds=seconds,
        records_computed=sum(bool(r["computed"]) for r in more.values()),
        records=len(more),
        workers=max(used) if used else None,
    )


def diagram_for_case(
    long_term: LongTermSection, resolve: Callable[[str], Path], scatter: Path | None = None
) -> ScatterDiagram:
    """The scatter diagram of a case: ``scatter`` (CLI) or the case's ``[long_term]`` source.

    States below ``long_term.min_probability`` are dropped and the rest renormalised.
    """
    diagram = _diagram_source(long_term, resolve, scatter).without_rare_states(
        long_term.min_probability
    )
    check_sea_states(diagram.hs, diagram.period, diagram.source)
    return diagram


def _diagram_source(
    long_term: LongTermSection, resolve: Callable[[str], Path], scatter: Path | None
) -> ScatterDiagram:
    if scatter is not None:
        return read_scatter(scatter, period_kind=long_term.period_kind)
    if long_term.scatter is not None:
        return read_scatter(resolve(long_term.scatter), period_kind=long_term.period_kind)
    if long_term.joint_model is not None:
        model = load_joint_model(
            None if long_term.joint_model == "example" else resolve(long_term.joint_model)
        )
        return discretise_joint_model(
            model, np.array(long_term.hs_edges), np.array(long_term.tp_edges)
        )
    raise InputError(
        "--scatter",
        None,
        "give a scatter diagram file, or long_term.scatter / joint_model in the case",
    )


def _read_record(path: Path) -> dict:
    try:
        record = json.loads(path.read_text("utf-8"))
        StateResult.from_dict(record["result"])
    except (OSError, ValueError, KeyError, TypeError):
        raise InputError("--from", str(path), "missing or unreadable state result") from None
    return record


def read_sweep(
    folder: str | Path, expected: Callable[[SeaState, int, int], str] | None = None
) -> tuple[dict, ScatterDiagram, list[StateResult]]:
    """Summary, diagram and per-state results (mean over records) of a finished sweep folder.

    ``expected(sea_state, index, replicate)`` gives the fingerprint the case would store for
    that record (see :func:`case_fingerprints`); a record with another one is refused, so a
    sweep of another case (or other inputs) is never read as this case's.
    """
    folder = Path(folder)
    try:
        summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise InputError(
            "--from", str(folder), "is not a finished sweep (no readable summary.json)"
        ) from None
    if "sweep" not in summary or not (folder / SCATTER_FILE).is_file():
        case = summary.get("case")
        kind = case.get("kind") if isinstance(case, dict) else None
        what = f"the output of a {kind!r} run, not a sweep" if kind else "not a sweep folder"
        raise InputError("--from", str(folder), f"is {what} (made by wearlife sweep)")
    diagram = read_scatter(folder / SCATTER_FILE)
    seeds = int(summary.get("sweep", {}).get("seeds_per_state", 1))  # records the sweep used
    results = []
    for i, ss in enumerate(diagram.states()):
        paths = [folder / STATES_DIR / f"{state_key(i)}.json"]
        paths += [
            path
            for j in range(1, seeds)
            if (path := folder / STATES_DIR / f"{state_key(i, j)}.json").is_file()
        ]
        records = []
        for path in paths:
            record = _read_record(path)
            replicate = 0 if path == paths[0] else int(path.stem.rsplit("_", 1)[1])
            if expected is not None and record.get("fingerprint") != expected(ss, i, replicate):
                raise InputError(
                    "--from",
                    str(folder),
                    f"the sweep was computed for another case or other inputs ({path.name} "
                    "differs); rerun wearlife sweep with this case",
                )
            records.append(StateResult.from_dict(record["result"]))
        results.append(combine_replicates(records))
    return summary, diagram, results


def case_fingerprints(
    model: Callable[[SeaState, int, Any], StateResult], config: BaseModel
) -> Callable[[SeaState, int, int], str]:
    """``expected(sea_state, index, replicate)`` of :func:`read_sweep` for a case."""
    lt: LongTermSection = config.long_term  # type: ignore[attr-defined]
    swept = swept_config(config, lt.random_spacing)

    def expected(sea_state: SeaState, index: int, replicate: int) -> str:
        on = replicate > 0 or operates(sea_state.hs, lt.cut_in_hs, lt.survival_hs)
        task = state_task(
            model, swept, sea_state, index=index, replicate=replicate, seed=lt.seed, operating=on
        )
        return task.fingerprint

    return expected
