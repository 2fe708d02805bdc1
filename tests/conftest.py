import os

# One BLAS thread per test process: the suite's matrices are small (at most tens of rows),
# and OpenBLAS's worker threads spin while waiting, so with one xdist worker per core they
# only steal the other worker's core (a capytaine file's load: 10 s of CPU instead of 33 s
# on the 2-core machine). Set before numpy loads (no plugin loads it earlier); an explicit
# setting in the environment wins.
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import json  # noqa: E402
import resource  # noqa: E402
import shutil  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

DATA = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data"


@pytest.fixture
def record_csv(tmp_path: Path) -> Path:
    """A short sine record: amplitude 0.5 m, 0.1 Hz, 100 s at 20 Hz."""
    t = np.arange(0.0, 100.0 + 1e-9, 0.05)
    x = 0.5 * np.sin(2 * np.pi * 0.1 * t)
    path = tmp_path / "record.csv"
    np.savetxt(path, np.column_stack([t, x]), delimiter=",", header="time,position", comments="")
    return path


@pytest.fixture
def example_case(tmp_path: Path) -> Path:
    """A copy of the bundled example case and its record in a tmp folder."""
    case_dir = tmp_path / "case"
    case_dir.mkdir()
    shutil.copy(DATA / "example_record.csv", case_dir / "example_record.csv")
    shutil.copy(DATA / "example_record.toml", case_dir / "case.toml")
    return case_dir / "case.toml"


# ---- optional CPU-time record ----------------------------------------------------------
# With WEARLIFE_TEST_CPU=PATH set, each pytest process (each xdist worker) writes to
# PATH.<worker>.json the process CPU time (user + sys) of every test, setup and teardown
# included (a module fixture is charged to the first test that uses it), the part of it
# numba spent compiling (disk-cache misses only) with the functions it compiled, and the
# process's total CPU time, collection and imports included. Off by default.
_CPU_RECORD = os.environ.get("WEARLIFE_TEST_CPU")
_cpu_times: dict[str, dict] = {}


class _CompileTimer:
    """numba compile events (fired on a cache miss only): CPU time and compiled names."""

    def __init__(self) -> None:
        self.depth, self.start, self.cpu, self.names = 0, 0.0, 0.0, []

    def notify(self, event) -> None:
        if event.is_start:
            if self.depth == 0:
                self.start = time.process_time()
            self.depth += 1
            self.names.append(event.data["dispatcher"].py_func.__qualname__)
        else:
            self.depth -= 1
            if self.depth == 0:
                self.cpu += time.process_time() - self.start

    def take(self) -> tuple[float, list[str]]:
        cpu, names = self.cpu, self.names
        self.cpu, self.names = 0.0, []
        return cpu, names


_compile_timer = _CompileTimer()


def pytest_configure(config):
    if _CPU_RECORD:
        from numba.core import event

        event.Listener.register(_CompileTimer)  # numba calls only its notify
        event.register("numba:compile", _compile_timer)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    if not _CPU_RECORD:
        yield
        return
    _compile_timer.take()
    start = time.process_time()
    yield
    cpu = time.process_time() - start
    compile_cpu, compiled = _compile_timer.take()
    _cpu_times[item.nodeid] = {"cpu": cpu, "compile": compile_cpu, "compiled": compiled}


def pytest_sessionfinish(session):
    if not _CPU_RECORD:
        return
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    usage = resource.getrusage(resource.RUSAGE_SELF)
    record = {"total": usage.ru_utime + usage.ru_stime, "tests": _cpu_times}
    Path(f"{_CPU_RECORD}.{worker}.json").write_text(json.dumps(record, indent=0))
