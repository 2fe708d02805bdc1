"""Map independent cases onto workers, one result file per finished case, resumable.

:func:`run_sweep` is the one function every sweep goes through (sea states of a scatter
diagram, engine speeds, Monte Carlo batches):

* ``workers == 1`` and no ``scheduler``: a serial loop in this process (no dask needed);
* otherwise ``dask.distributed``: a ``LocalCluster`` with ``workers`` single-threaded
  workers, or the scheduler at ``scheduler`` (``tcp://host:8786``). dask is the optional
  extra ``sweep`` (``pip install 'wearlife[sweep]'``), imported only here and only then.

Each finished case is written at once, atomically, to ``<outdir>/<key>.json`` (by the client,
so workers need no shared disk). With ``resume=True`` a case whose file exists with the same
``fingerprint`` is not computed again; a killed sweep therefore loses only the cases that were
running. Results depend only on each task's payload (seeds included, see :func:`state_seed`),
so 1 and N workers give identical numbers.

A scheduler address is checked before use (``tcp://host:port``) and must answer within dask's
``distributed.comm.timeouts.connect``; a sweep fails with a message when the scheduler has had
no worker for ``wearlife.worker-timeout`` (dask config, default 60 s), keeping finished cases.
"""

from __future__ import annotations

import json
import logging
import socket
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from wearlife.errors import InputError, WearlifeError
from wearlife.results import write_json
from wearlife.waves.synthesis import state_seed

log = logging.getLogger(__name__)

__all__ = ["SharedCluster", "SweepTask", "run_sweep", "shared_cluster", "state_seed"]


@dataclass(frozen=True)
class SweepTask:
    """One case of a sweep.

    Attributes
    ----------
    key : str
        Unique name; the result file is ``<key>.json``.
    payload : object
        The single, picklable argument of the sweep function.
    fingerprint : str
        Identity of the inputs: a stored result with another fingerprint is never reused.
    """

    key: str
    payload: Any
    fingerprint: str


def _stored(path: Path, fingerprint: str) -> dict | None:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None  # not computed yet
    except OSError as exc:
        raise InputError("--resume", str(path), f"cannot be read ({exc.strerror})") from None
    try:
        record = json.loads(text)
    except ValueError:
        record = None
    if not (isinstance(record, dict) and {"fingerprint", "result"} <= record.keys()):
        raise InputError(
            "--resume",
            str(path),
            "is corrupt (not a wearlife result with fingerprint and result); delete it to "
            "compute that case again",
        )
    if record.get("fingerprint") != fingerprint:
        raise InputError(
            "--resume",
            str(path),
            "the stored result was computed for other inputs; use a fresh output folder",
        )
    return record


def _evaluate(func: Callable[[Any], dict], payload: Any) -> tuple[dict, float]:
    start = time.perf_counter()
    result = func(payload)
    return result, time.perf_counter() - start


@contextmanager
def _progress(enabled: bool, total: int, done: int, description: str) -> Iterator[Callable]:
    if not enabled:
        yield lambda: None
        return
    columns = (
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    with Progress(*columns, transient=False) as bar:
        task = bar.add_task(description, total=total, completed=done)
        yield lambda: bar.advance(task)


def run_sweep(
    func: Callable[[Any], dict],
    tasks: Sequence[SweepTask],
    outdir: str | Path,
    *,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: bool = True,
    processes: bool = True,
    description: str = "sweep",
    on_workers: Callable[[int], None] | None = None,
    cluster: SharedCluster | None = None,
) -> dict[str, dict]:
    """Run ``func(task.payload)`` for every task; write each result as it finishes.

    Parameters
    ----------
    func : callable
        Module-level (picklable) function of one payload returning a JSON-able dict.
    tasks : sequence of SweepTask
        The cases; keys must be unique.
    outdir : str or pathlib.Path
        Folder of the per-case files ``<key>.json`` (created).
    workers : int, default 1
        Worker count of the LocalCluster; 1 without ``scheduler`` runs serially in-process.
    scheduler : str, optional
        Address of a running dask scheduler; ``workers`` is then ignored.
    resume : bool, default False
        Reuse stored results with matching fingerprints instead of recomputing them.
    progress : bool, default True
        Show a rich progress bar with the estimated time remaining.
    processes : bool, default True
        LocalCluster workers as processes (True) or threads in this process (False).
    on_workers : callable, optional
        Called once with the number of workers that run the cases (1 when serial; the
        scheduler's worker count with ``scheduler``), before the first case runs.
    description : str
        Label of the progress bar.
    cluster : SharedCluster, optional
        The LocalCluster to run on (started at its first use) instead of one of this call's
        own, so that several calls pay the workers' start (imports, compiled kernels, per
        process caches) once; ignored with ``scheduler`` or when serial.

    Returns
    -------
    dict
        key -> stored record ``{"key", "fingerprint", "result", "elapsed_s", "computed"}``,
        in the order of ``tasks``; ``computed`` is False for a resumed case.
    """
    if workers < 1:
        raise InputError("--workers", workers, "must be >= 1")
    keys = [t.key for t in tasks]
    if len(set(keys)) != len(keys):
        raise InputError("tasks", "duplicate keys", "every sweep case needs a unique key")
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    for t in tasks:  # temporary files of writes that a kill interrupted
        for stale in out.glob(f".{t.key}.json.*.tmp"):
            stale.unlink()
    records: dict[str, dict] = {}
    if resume:
        for t in tasks:
            stored = _stored(out / f"{t.key}.json", t.fingerprint)
            if stored is not None:
                records[t.key] = {**stored, "computed": False}
    todo = [t for t in tasks if t.key not in records]
    log.info("sweep: %d cases, %d stored, %d to compute", len(tasks), len(records), len(todo))

    def finish(task: SweepTask, result: dict, elapsed: float) -> None:
        record = {
            "key": task.key,
            "fingerprint": task.fingerprint,
            "result": result,
            "elapsed_s": elapsed,
        }
        write_json(out / f"{task.key}.json", record)
        records[task.key] = {**record, "computed": True}
        log.debug("%s computed in %.2f s", task.key, elapsed)

    with _progress(progress, len(tasks), len(records), description) as advance:
        if todo and workers == 1 and scheduler is None:
            if on_workers is not None:
                on_workers(1)
            for t in todo:
                finish(t, *_evaluate(func, t.payload))
                advance()
        elif todo:
            if scheduler is None and cluster is not None:
                scheduler = cluster.address()
            _run_dask(func, todo, finish, advance, workers, scheduler, processes, on_workers)
    return {k: records[k] for k in keys}


class SharedCluster:
    """A dask ``LocalCluster`` shared by several :func:`run_sweep` calls, started when first used.

    Made by :func:`shared_cluster`, which closes it.
    """

    def __init__(self, workers: int, processes: bool) -> None:
        self._workers = workers
        self._processes = processes
        self._cluster: Any = None

    def address(self) -> str:
        """The scheduler's address, starting the cluster on the first call."""
        if self._cluster is None:
            distributed = _import_distributed()
            with _quiet_dask():
                self._cluster = distributed.LocalCluster(**_local(self._workers, self._processes))
        return self._cluster.scheduler_address

    def close(self) -> None:
        """Stop the cluster if it was started."""
        if self._cluster is not None:
            with _quiet_dask():
                self._cluster.close()
            self._cluster = None


@contextmanager
def shared_cluster(workers: int, processes: bool = True) -> Iterator[SharedCluster]:
    """A :class:`SharedCluster` of ``workers`` single-threaded workers, closed on exit."""
    cluster = SharedCluster(workers, processes)
    try:
        yield cluster
    finally:
        cluster.close()


def _local(workers: int, processes: bool) -> dict[str, Any]:
    """LocalCluster arguments: single-threaded workers, no dashboard, quiet logs."""
    return dict(
        n_workers=workers,
        threads_per_worker=1,
        processes=processes,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )


def _import_distributed() -> Any:
    try:
        from dask import distributed
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ImportError(
            "parallel sweeps need dask.distributed: pip install 'wearlife[sweep]' "
            "(or run with --workers 1)"
        ) from exc
    return distributed


def _run_dask(
    func: Callable[[Any], dict],
    todo: Sequence[SweepTask],
    finish: Callable[[SweepTask, dict, float], None],
    advance: Callable[[], None],
    workers: int,
    scheduler: str | None,
    processes: bool,
    on_workers: Callable[[int], None] | None = None,
) -> None:
    distributed = _import_distributed()
    with _quiet_dask(), _client(distributed, workers, scheduler, processes) as client:
        n_workers = len(client.scheduler_info().get("workers", {}))
        log.info("dask: %d workers at %s", n_workers, client.scheduler.address)
        if on_workers is not None:
            on_workers(n_workers)
        futures = {
            client.submit(
                _evaluate, func, t.payload, key=f"wearlife-{t.key}-{t.fingerprint[:12]}", pure=False
            ): t
            for t in todo
        }
        try:
            _wait_all(distributed, client, futures, finish, advance)
        finally:
            client.cancel(list(futures))


def _wait_all(distributed: Any, client: Any, futures: dict, finish: Callable, advance: Callable):
    """Collect the futures as they finish; fail when no worker is left for the worker timeout."""
    limit = worker_timeout()
    pending = set(futures)
    alone_since: float | None = None
    while pending:
        try:
            done, pending = distributed.wait(
                pending, timeout=min(1.0, limit / 4), return_when="FIRST_COMPLETED"
            )
        except TimeoutError:
            done = set()
        for future in done:
            try:
                result, elapsed = future.result()  # re-raises a failed case here
            except distributed.KilledWorker:
                raise WearlifeError(
                    f"case {futures[future].key} killed every dask worker that ran it (out of "
                    "memory, or killed from outside); the finished cases are kept: rerun with "
                    "--resume"
                ) from None
            finish(futures[future], result, elapsed)
            advance()
        if done or client.scheduler_info().get("workers"):
            alone_since = None
            continue
        now = time.monotonic()
        alone_since = now if alone_since is None else alone_since
        if now - alone_since > limit:
            raise WearlifeError(
                f"the dask scheduler has had no worker for {limit:g} s; "
                f"{len(futures) - len(pending)} of {len(futures)} cases finished and are "
                "kept: rerun with --resume once workers are back (--worker-timeout sets the wait)"
            )


def connect_timeout() -> float:
    """Seconds to wait for a scheduler to answer: dask's ``distributed.comm.timeouts.connect``."""
    import dask
    from dask.utils import parse_timedelta

    return float(parse_timedelta(dask.config.get("distributed.comm.timeouts.connect"), "s"))


def worker_timeout() -> float:
    """Seconds a sweep waits with no worker before failing (dask ``wearlife.worker-timeout``)."""
    import dask
    from dask.utils import parse_timedelta

    return float(parse_timedelta(dask.config.get("wearlife.worker-timeout", "60s"), "s"))


def check_scheduler_address(address: str) -> tuple[str, str, int]:
    """Split ``tcp://host:port`` (``tls://``, ``host:port``) into scheme, host and port.

    ``inproc://`` addresses (a scheduler in this process) pass unchecked.

    Raises
    ------
    InputError
        When the address is malformed (no host, no or non-numeric port, other scheme).
    """
    scheme, sep, rest = address.partition("://")
    if scheme == "inproc" and sep:
        return scheme, rest, 0  # a scheduler in this process (tests): nothing to probe
    if not sep:
        scheme, rest = "tcp", address
    host, colon, port = rest.rpartition(":")
    host = host.strip("[]")
    if scheme not in {"tcp", "tls"} or not colon or not host or "/" in rest:
        raise InputError("--scheduler", address, "must be tcp://host:port or tls://host:port")
    if not port.isdigit() or not 0 < int(port) < 65536:
        raise InputError("--scheduler", address, "needs a port number in [1, 65535]")
    return scheme, host, int(port)


def _probe(address: str, timeout: float) -> None:
    """Fail within ``timeout`` unless a dask scheduler answers at ``address``.

    A dask TCP scheduler sends its handshake as soon as a connection is accepted; a peer that
    accepts and stays silent (or an HTTP server, which waits for a request) is not one.
    """
    scheme, host, port = check_scheduler_address(address)
    if scheme == "inproc":
        return
    try:
        with socket.create_connection((host, port), timeout=timeout) as sock:
            if scheme == "tcp":
                sock.settimeout(timeout)
                if not sock.recv(1):
                    raise ConnectionResetError("closed the connection")
    except TimeoutError:
        raise InputError(
            "--scheduler",
            address,
            f"no dask scheduler answered within {timeout:g} s (--connect-timeout sets the wait)",
        ) from None
    except OSError as exc:
        raise InputError(
            "--scheduler", address, f"cannot connect ({exc.strerror or exc})"
        ) from None


@contextmanager
def _quiet_dask() -> Iterator[None]:
    """Keep the in-process scheduler's INFO lines out of the log unless it shows INFO."""
    logger = logging.getLogger("distributed")
    saved = logger.level
    if logging.getLogger().getEffectiveLevel() > logging.INFO:
        logger.setLevel(logging.WARNING)
    try:
        yield
    finally:
        logger.setLevel(saved)


@contextmanager
def _client(distributed: Any, workers: int, scheduler: str | None, processes: bool) -> Iterator:
    if scheduler is not None:
        timeout = connect_timeout()
        _probe(scheduler, timeout)
        with distributed.Client(scheduler, timeout=timeout) as client:
            yield client
        return
    with (
        distributed.LocalCluster(**_local(workers, processes)) as cluster,
        distributed.Client(cluster) as client,
    ):
        yield client
