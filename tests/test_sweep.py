import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from linear_buoy_cases import REALISATION, buoy_case
from wearlife.cases import linear_buoy
from wearlife.cli import main
from wearlife.errors import InputError
from wearlife.sweep.engine import SweepTask, run_sweep, state_seed
from wearlife.sweep.states import STATES_DIR, sweep_sea_states
from wearlife.waves.scatter import ScatterDiagram

EXAMPLE = Path(__file__).parents[1] / "examples" / "long_term_linear_buoy.toml"


def small_diagram(n: int = 6) -> ScatterDiagram:
    rng = np.random.default_rng(4)
    q = rng.random(n)
    return ScatterDiagram(
        hs=np.linspace(1.0, 4.0, n),
        period=rng.uniform(6, 12, n),
        period_kind="Tp",
        probability=q / q.sum(),
    )


def counting_model(sea_state, seed, cfg):
    """The stand-in model, logging each call; raises after WEARLIFE_TEST_FAIL_AFTER calls."""
    log = Path(os.environ["WEARLIFE_TEST_CALLS"])
    with log.open("a") as fh:
        fh.write(f"{sea_state.hs!r}\n")
    limit = int(os.environ.get("WEARLIFE_TEST_FAIL_AFTER", "0"))
    if limit and len(log.read_text().splitlines()) > limit:
        raise RuntimeError("simulated crash of the state model")
    return linear_buoy.state_model(sea_state, seed, cfg)


def test_state_seeds_are_spawned_children():
    children = np.random.SeedSequence(42).spawn(5)
    expected = [int(c.generate_state(1, dtype=np.uint32)[0]) for c in children]
    assert [state_seed(42, i) for i in range(5)] == expected
    assert len(set(expected)) == 5


def test_one_and_two_workers_give_identical_results(tmp_path):
    pytest.importorskip("dask.distributed")
    cfg = buoy_case(tmp_path, spectrum=REALISATION).config
    d = small_diagram()
    serial = sweep_sea_states(
        linear_buoy.state_model, cfg, d, tmp_path / "w1", seed=3, workers=1, progress=False
    )
    dask2 = sweep_sea_states(
        linear_buoy.state_model,
        cfg,
        d,
        tmp_path / "w2",
        seed=3,
        workers=2,
        processes=False,
        progress=False,
    )
    assert serial.computed == dask2.computed == d.size
    assert (serial.workers, dask2.workers) == (1, 2)  # the workers that ran, recorded
    assert [r.as_dict() for r in serial.results] == [r.as_dict() for r in dask2.results]
    other = sweep_sea_states(
        linear_buoy.state_model, cfg, d, tmp_path / "w3", seed=4, progress=False
    )
    assert other.results[0].mean_sliding_speed != serial.results[0].mean_sliding_speed


def test_given_scheduler_address_is_used(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    cfg = buoy_case(tmp_path).config
    d = small_diagram(3)
    ref = sweep_sea_states(linear_buoy.state_model, cfg, d, tmp_path / "a", seed=1, progress=False)
    with distributed.LocalCluster(n_workers=2, processes=False, dashboard_address=None) as c:
        got = sweep_sea_states(
            linear_buoy.state_model,
            cfg,
            d,
            tmp_path / "b",
            seed=1,
            scheduler=c.scheduler_address,
            progress=False,
        )
    assert [r.as_dict() for r in got.results] == [r.as_dict() for r in ref.results]
    # the scheduler's two workers, not the --workers default of 1
    assert (ref.workers, got.workers) == (1, 2)


@pytest.mark.parametrize("workers", [1, 2])
def test_crashed_sweep_resumes_without_recomputing(tmp_path, monkeypatch, workers):
    if workers > 1:
        pytest.importorskip("dask.distributed")
    cfg = buoy_case(tmp_path, spectrum=REALISATION).config
    d = small_diagram(8)
    calls = tmp_path / "calls.txt"
    monkeypatch.setenv("WEARLIFE_TEST_CALLS", str(calls))
    kw = dict(seed=9, workers=workers, processes=False, progress=False)
    reference = sweep_sea_states(counting_model, cfg, d, tmp_path / "ref", **kw).results
    calls.unlink()

    monkeypatch.setenv("WEARLIFE_TEST_FAIL_AFTER", "3")
    with pytest.raises(RuntimeError, match="simulated crash"):
        sweep_sea_states(counting_model, cfg, d, tmp_path / "run", **kw)
    finished = sorted((tmp_path / "run" / STATES_DIR).glob("*.json"))
    assert 1 <= len(finished) <= 3
    stamps = {p.name: p.stat().st_mtime_ns for p in finished}
    calls.unlink()

    monkeypatch.delenv("WEARLIFE_TEST_FAIL_AFTER")
    resumed = sweep_sea_states(counting_model, cfg, d, tmp_path / "run", resume=True, **kw)
    assert resumed.computed == d.size - len(finished)
    assert len(calls.read_text().splitlines()) == d.size - len(finished)
    assert {p: (tmp_path / "run" / STATES_DIR / p).stat().st_mtime_ns for p in stamps} == stamps
    assert [r.as_dict() for r in resumed.results] == [r.as_dict() for r in reference]


def test_resume_refuses_results_of_other_inputs(tmp_path):
    d = small_diagram(2)
    cfg = buoy_case(tmp_path).config
    sweep_sea_states(linear_buoy.state_model, cfg, d, tmp_path / "s", seed=1, progress=False)
    with pytest.raises(InputError) as exc:
        sweep_sea_states(
            linear_buoy.state_model, cfg, d, tmp_path / "s", seed=2, resume=True, progress=False
        )
    assert exc.value.field == "--resume"


def test_duplicate_keys_and_bad_worker_count_rejected(tmp_path):
    tasks = [SweepTask("a", 1, "x"), SweepTask("a", 2, "y")]
    with pytest.raises(InputError):
        run_sweep(dict, tasks, tmp_path, progress=False)
    with pytest.raises(InputError) as exc:
        run_sweep(dict, tasks[:1], tmp_path, workers=0, progress=False)
    assert exc.value.field == "--workers"


def _long_term(path: Path) -> dict:
    return json.loads((path / "summary.json").read_text())["long_term"]


@pytest.mark.slow
def test_killed_cli_sweep_resumes_to_the_same_summary(tmp_path):
    # a real kill (SIGKILL) of `wearlife sweep` midway, then --resume
    case = tmp_path / "case.toml"
    text = (
        EXAMPLE.read_text()
        .replace(
            "hs_edges = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 12.0, 14.0]",
            "hs_edges = [0.0, 2.0, 4.0, 6.0, 8.0]",
        )
        .replace(
            "tp_edges = [2.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, "
            "15.0, 16.0, 18.0, 20.0, 24.0]",
            "tp_edges = [3.0, 6.0, 9.0, 12.0, 15.0, 20.0]",
        )
    )
    text = text.replace("duration = 1500.0", "duration = 700.0").replace(
        "window = [200.0, 1400.0]", "window = [100.0, 700.0]"
    )
    assert text.count("hs_edges = [0.0, 2.0") == 1 and text.count("duration = 700.0") == 1
    case.write_text(text)
    ref, run = tmp_path / "ref", tmp_path / "run"
    assert main(["sweep", str(case), "-o", str(ref), "--no-progress"]) == 0
    n = json.loads((ref / "summary.json").read_text())["scatter"]["states"]

    proc = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys; from wearlife.cli import main; sys.exit(main())",
            "sweep",
            str(case),
            "-o",
            str(run),
            "--no-progress",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    states = run / STATES_DIR
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list(states.glob("state_*.json"))) < 3:
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    finished = {p.name: p.stat().st_mtime_ns for p in states.glob("state_*.json")}
    assert 3 <= len(finished) < n, "the sweep must be killed midway"
    assert not (run / "summary.json").exists()

    assert main(["sweep", str(case), "-o", str(run), "--resume", "--no-progress"]) == 0
    summary = json.loads((run / "summary.json").read_text())
    assert summary["sweep"]["computed_states"] == n - len(finished)
    assert {k: (states / k).stat().st_mtime_ns for k in finished} == finished
    assert _long_term(run) == _long_term(ref)


def test_missing_dask_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "dask", None)
    tasks = [SweepTask("a", 1, "x")]
    with pytest.raises(ImportError, match=r"wearlife\[sweep\]"):
        run_sweep(str, tasks, tmp_path, workers=2, progress=False)
    assert run_sweep(str, tasks, tmp_path, workers=1, progress=False)["a"]["result"] == "1"


def test_missing_openturns_names_the_extra(monkeypatch):
    from wearlife.reliability.probabilistic import import_openturns

    monkeypatch.setitem(sys.modules, "openturns", None)
    with pytest.raises(ImportError, match=r"wearlife\[reliability\]"):
        import_openturns()


def test_resume_fingerprint_covers_the_content_of_the_files_a_case_reads(tmp_path):
    """A changed BEM file changes every state's fingerprint (its name alone did not)."""
    import shutil
    import tomllib

    from wearlife.config import parse_case
    from wearlife.sweep.registry import state_model_for
    from wearlife.sweep.states import case_fingerprints
    from wearlife.waves.scatter import SeaState

    data_dir = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data"
    shutil.copy(data_dir / "hemisphere_heave.nc", tmp_path / "bem.nc")
    data = tomllib.loads((data_dir / "wec_sphere.toml").read_text())
    data["buoy"].update(hydrodynamics="bem.nc", hydrostatics="linear", drag_area=78.5)
    del data["buoy"]["radius"]  # a file body takes its geometry from the file
    data["long_term"] = {"scatter": "scatter.csv"}

    def fingerprint() -> str:
        loaded = parse_case(data, tmp_path / "case.toml")
        expected = case_fingerprints(state_model_for(loaded.kind), loaded.config)
        return expected(SeaState(hs=1.5, period=8.0, period_kind="Tz"), 0, 0)

    before = fingerprint()
    assert fingerprint() == before  # the same content: the same fingerprint
    original = (tmp_path / "bem.nc").read_bytes()
    (tmp_path / "bem.nc").write_bytes(original + b"\0")
    assert fingerprint() != before
    (tmp_path / "bem.nc").write_bytes(original)
    assert fingerprint() == before
