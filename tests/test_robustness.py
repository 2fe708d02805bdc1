"""Guards, units, output folders and dask time-outs of issue 18 (beyond the corpus)."""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from adversarial_corpus import buoy_case, record_case, snapshot, wec_linear_case
from wearlife import interrupts
from wearlife.cli import main
from wearlife.config import load_case
from wearlife.config.guards import STEPS_PER_PERIOD, check_case
from wearlife.errors import InputError, SimulationError
from wearlife.outdir import claim_output
from wearlife.records import read_motion_record
from wearlife.residuals import check_residuals
from wearlife.waves.scatter import check_probabilities


def _life(out):
    return json.loads((out / "summary.json").read_text())["life"]["hours"]


def test_record_in_millimetres_gives_the_life_of_the_record_in_metres(tmp_path):
    t = np.arange(0.0, 300.0, 0.1)
    x = 0.5 * np.sin(2 * np.pi * 0.1 * t)
    lives = []
    for unit, scale in (("m", 1.0), ("mm", 1e3)):
        folder = tmp_path / unit
        folder.mkdir()
        ds = xr.Dataset(
            {"position": ("time", x * scale, {"units": unit})},
            coords={"time": ("time", t * 1e3, {"units": "ms"})},
        )
        ds.to_netcdf(folder / "rec.nc", engine="h5netcdf")
        case = record_case(
            folder, {"path": '"rec.nc"', "window": "[20.0, 280.0]", "fit_interval": "20.0"}
        )
        assert main(["run", str(case), "-o", str(folder / "out")]) == 0
        lives.append(_life(folder / "out"))
    assert lives[1] == pytest.approx(lives[0], rel=1e-9)
    # the closed form: mean speed of a 0.5 m, 0.1 Hz sine is 4 A f = 0.2 m/s
    assert lives[0] == pytest.approx(0.2e-3 / (1e-17 * 6e6 * 0.2) / 3600, rel=0.01)


def test_csv_header_units_are_converted(tmp_path):
    path = tmp_path / "r.csv"
    path.write_text("time [min],position [cm],force [kN]\n0,1,2\n1,3,4\n2,5,6\n")
    rec = read_motion_record(path, normal_force_column="force")
    np.testing.assert_allclose(rec.time, [0.0, 60.0, 120.0])
    np.testing.assert_allclose(rec.position, [0.01, 0.03, 0.05])
    np.testing.assert_allclose(rec.normal_force, [2e3, 4e3, 6e3])


def test_time_step_guard_is_the_stated_criterion(tmp_path):
    cfg = load_case(wec_linear_case(tmp_path)).config
    limit = 2 * math.pi / cfg.sea_state.omega_max / STEPS_PER_PERIOD
    at_limit = cfg.model_copy(update={"solver": cfg.solver.model_copy(update={"dt": limit})})
    check_case("wec_linear", at_limit)
    above = cfg.model_copy(update={"solver": cfg.solver.model_copy(update={"dt": limit * 1.001})})
    with pytest.raises(InputError, match=r"solver\.dt"):
        check_case("wec_linear", above)


def test_residual_limits():
    check_residuals({"energy": {"balance_residual": 0.004}})  # a converged run
    check_residuals({"energy": {"balance_residual": None}})  # no energy absorbed
    check_residuals({"motion": {"position_std": 1.0}})  # a machine without oil reports none
    with pytest.raises(SimulationError, match=r"oil_conservation\.relative_change"):
        check_residuals({"oil_conservation": {"relative_change": 0.02}})
    # whatever the kind: a two-body summary with the residual is checked as the sphere's is
    with pytest.raises(SimulationError, match=r"^energy\.balance_residual = -0\.06: "):
        check_residuals({"case": {"kind": "wec_bodies"}, "energy": {"balance_residual": -0.06}})
    # each kind's own layout of the energy residual is checked: multibody window and whole run,
    # the linear buoy's whole run
    for summary, key in (
        ({"energy_balance": {"window_relative_residual": 0.07}}, "window_relative_residual"),
        ({"energy_balance": {"relative_residual": -0.08}}, r"energy_balance\.relative_residual"),
        ({"energy_balance_residual": 0.09}, "^energy_balance_residual"),
    ):
        with pytest.raises(SimulationError, match=key):
            check_residuals(summary)
    converged = {"window_relative_residual": 2e-4, "relative_residual": 1e-3}
    check_residuals({"energy_balance": converged})


def test_probability_sum_tolerance_is_relative_with_round_off():
    p = check_probabilities([0.599, 0.4])  # 0.999 written as decimals
    assert p.sum() == pytest.approx(1.0, abs=1e-15)
    with pytest.raises(InputError, match="sum"):
        check_probabilities([0.598, 0.4])


def test_overwrite_removes_every_file_of_another_kind_and_keeps_the_users(tmp_path):
    out = tmp_path / "out"
    assert main(["hydro", "sphere", "--radius", "5", "-o", str(out)]) == 0
    hydro_files = {p.name for p in out.iterdir()}
    (out / "notes.txt").write_text("mine")
    case = record_case(tmp_path)
    assert main(["run", str(case), "-o", str(out), "--overwrite"]) == 0
    names = {p.name for p in out.iterdir()}
    listed = set(json.loads((out / "summary.json").read_text())["output"]["files"])
    assert names == listed | {"notes.txt"}
    assert not (hydro_files - {"summary.json"}) & names


def test_stale_temporary_files_are_removed(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / ".summary.json.abc.tmp").write_text("half")
    assert main(["run", str(record_case(tmp_path)), "-o", str(out)]) == 0
    assert not list(out.glob(".*.tmp"))


def test_sweep_without_workers_fails_after_the_worker_timeout(tmp_path, capsys):
    distributed = pytest.importorskip("dask.distributed")
    case = buoy_case(tmp_path)
    with distributed.LocalCluster(
        n_workers=0, processes=False, protocol="tcp", host="127.0.0.1", dashboard_address=":0"
    ) as cluster:
        start = time.perf_counter()
        status = main(
            [
                "sweep",
                str(case),
                "--scatter",
                str(tmp_path / "scatter.csv"),
                "-o",
                str(tmp_path / "out"),
                "--no-progress",
                "--scheduler",
                cluster.scheduler_address,
                "--worker-timeout",
                "1",
            ]
        )
        elapsed = time.perf_counter() - start
    err = capsys.readouterr().err
    assert status == 2
    assert "no worker" in err and "--resume" in err
    assert elapsed < 15
    assert not (tmp_path / "out").exists()  # nothing finished, nothing kept


def test_failed_sweep_keeps_its_finished_states_and_nothing_else(tmp_path):
    out = tmp_path / "out"
    with (
        pytest.raises(RuntimeError),
        claim_output(out, command="sweep", kind="linear_buoy", folders=("states",)) as folder,
    ):
        (out / "scatter.csv").write_text("x")
        folder.record([out / "scatter.csv"])
        (out / "states").mkdir()
        (out / "states" / "state_00000.json").write_text("{}")
        raise RuntimeError("workers gone")
    assert snapshot(out) == {"scatter.csv", "states", "states/state_00000.json"}


def test_failed_command_in_a_new_nested_folder_removes_all_it_created(tmp_path):
    out = tmp_path / "a" / "b" / "out"
    with pytest.raises(RuntimeError), claim_output(out, command="run", kind="wec"):
        raise RuntimeError("fault")
    assert not (tmp_path / "a").exists()


def test_overwrite_into_a_folder_wearlife_did_not_write_removes_nothing(tmp_path):
    out = tmp_path / "photos"
    out.mkdir()
    (out / "holiday.png").write_text("mine")
    (out / "states").mkdir()
    (out / "states" / "notes.json").write_text("{}")
    assert main(["run", str(record_case(tmp_path)), "-o", str(out), "--overwrite"]) == 0
    assert (out / "holiday.png").read_text() == "mine"
    assert (out / "states" / "notes.json").is_file()


def test_cost_estimate_scales_with_steps_and_workers(tmp_path, monkeypatch):
    from wearlife.config import guards

    cfg = load_case(wec_linear_case(tmp_path)).config
    base = guards.estimate_cost("wec_linear", cfg)
    finer = cfg.model_copy(update={"solver": cfg.solver.model_copy(update={"dt": 0.005})})
    assert guards.estimate_cost("wec_linear", finer).seconds > 1.9 * base.seconds
    # refused when 4 workers at once need more than half the memory; accepted with one
    monkeypatch.setattr(guards, "machine_memory", lambda: 7.0 * base.memory_bytes)
    guards.check_cost("wec_linear", cfg, runs=8, concurrent=1)
    with pytest.raises(InputError, match="GiB"):
        guards.check_cost("wec_linear", cfg, runs=8, concurrent=4)
    guards.check_cost("wec_linear", cfg, runs=8, concurrent=4, force=True)


def test_regular_wave_steepness_limit_is_michells_one_seventh():
    """H/L <= 1/7 with the deep-water L = g T^2 / (2 pi): accepted at the limit, not above."""
    from wearlife.config.guards import check_steepness
    from wearlife.constants import G

    period = 8.0
    limit = G * period**2 / (2 * math.pi) / 7.0  # 14.27 m
    assert check_steepness("h", limit * (1 - 1e-12), period) == pytest.approx(limit)
    with pytest.raises(InputError, match=r"H/L = 0\.144"):
        check_steepness("h", limit * 1.01, period)
    # a wave twice as long in period is four times as long: the limit scales with T^2
    check_steepness("h", 3.9 * limit, 2 * period)
    with pytest.raises(InputError):
        check_steepness("h", 4.1 * limit, 2 * period)


def test_scatter_states_obey_the_case_file_ranges():
    from wearlife.config.guards import check_sea_states

    check_sea_states([0.0, 30.0], [0.5, 40.0], "s.csv")  # the ends of the ranges; a calm bin
    for hs, period in ((30.01, 8.0), (1.0, 0.49), (1.0, 40.1), (math.nan, 8.0), (-1.0, 8.0)):
        with pytest.raises(InputError, match=r"scatter s\.csv state 1"):
            check_sea_states([1.0, hs], [8.0, period], "s.csv")


def _buoy(tmp_path, damping: float, n_omega: int):
    from linear_buoy_cases import buoy_case as constant_buoy

    buoy = {
        "mass": 2.7e5,
        "added_mass": 1.35e5,
        "radiation_damping": 0.0,
        "pto_damping": damping,
        "stiffness": 7.897e5,  # omega_n = 1.40 rad/s, inside the grid [0.25, 2.25] rad/s
    }
    return constant_buoy(tmp_path, buoy=buoy, spectrum={"n_omega": n_omega})


def test_lightly_damped_resonance_resolved_by_two_grid_steps_is_grid_independent(tmp_path):
    """At two grid steps per half-power width (B / (M + m_a)) the spectral sum has converged."""
    from wearlife.cases import linear_buoy
    from wearlife.config.guards import GRID_STEPS_PER_RESONANCE
    from wearlife.waves.scatter import SeaState

    inertia, step = 4.05e5, 2.0 / 199  # n_omega = 200 on [0.25, 2.25] rad/s
    at_limit = GRID_STEPS_PER_RESONANCE * step * inertia
    state = SeaState(hs=1.5, period=9.0, period_kind="Tz")

    def speed(n: int) -> float:
        cfg = _buoy(tmp_path, 1.05 * at_limit, n).config
        return linear_buoy.state_model(state, 0, cfg).mean_sliding_speed

    converged = speed(4000)
    for n in (200, 201, 207, 400):
        assert speed(n) == pytest.approx(converged, rel=5e-3)
    with pytest.raises(InputError, match=r"^spectrum\.n_omega = 200: .*n_omega >= 2\d\d"):
        _buoy(tmp_path, 0.95 * at_limit, 200)
    with pytest.raises(InputError, match=r"^buoy\.pto_damping = 0\.0: .*undamped"):
        _buoy(tmp_path, 0.0, 1000)


def test_cost_of_a_sweep_counts_the_long_term_duration_of_wec_bodies():
    """A two-body sweep state simulates [long_term] duration: 3e7 s is refused before work."""
    import tomllib
    from pathlib import Path

    from wearlife.config import parse_case
    from wearlife.config.guards import check_cost, estimate_cost

    example = Path(__file__).resolve().parents[1] / "examples" / "rm3_linear.toml"
    data = tomllib.loads(example.read_text())
    data["sea_state"] = {
        "kind": "irregular",
        "spectrum": "jonswap",
        "Hs": 2.5,
        "Tp": 8.0,
        "n_harmonics": 50,
        "omega_min": 0.22,
        "omega_max": 2.22,
        "duration": 400.0,
    }
    data["long_term"] = {"scatter": "scatter.csv", "duration": 3e7}
    cfg = parse_case(data, example).config
    run_alone = estimate_cost("wec_bodies", cfg)
    per_state = estimate_cost("wec_bodies", cfg, swept=True)
    assert per_state.seconds == pytest.approx(run_alone.seconds * 3e7 / 400.0, rel=0.05)
    check_cost("wec_bodies", cfg)  # wearlife run simulates [sea_state] duration
    with pytest.raises(InputError, match="case size"):
        check_cost("wec_bodies", cfg, swept=True)


class _SignalledFinaliser:
    """An object whose finaliser receives ``signum``: where Python cannot raise the interrupt."""

    def __init__(self, signum: int) -> None:
        self.signum = signum

    def __del__(self) -> None:
        os.kill(os.getpid(), self.signum)
        time.sleep(1.0)  # the handler runs here and raises inside the finaliser


@pytest.mark.parametrize(
    ("signum", "raised"),
    [(signal.SIGTERM, interrupts.Terminated), (signal.SIGINT, KeyboardInterrupt)],
)
def test_an_interrupt_that_lands_in_a_finaliser_is_quiet_and_raised_after(
    monkeypatch, signum, raised
):
    """As numba's object-cache callback: no "Exception ignored" traceback, the signal not lost."""
    reported = []
    monkeypatch.setattr(sys, "unraisablehook", reported.append)
    with pytest.raises(raised), interrupts.handling():
        _SignalledFinaliser(signum)  # dropped at once: its finaliser gets the signal
        interrupts.raise_pending()
    assert reported == []
    assert sys.unraisablehook == reported.append  # the previous hook is back

    class Broken:
        def __del__(self) -> None:
            raise ValueError("a real fault in a finaliser")

    with interrupts.handling():
        Broken()
    assert [type(u.exc_value) for u in reported] == [ValueError]  # other faults still reported


@pytest.mark.parametrize(
    ("signum", "delay", "status", "line"),
    [
        (signal.SIGTERM, 3.0, 143, "terminated"),
        # the same boundary as SIGTERM, a 5 s wait: the whole suite checks it
        pytest.param(signal.SIGINT, 5.0, 130, "interrupted", marks=pytest.mark.slow),
    ],
)
def test_a_real_signal_during_a_run_ends_it_and_removes_its_folder(
    tmp_path, signum, delay, status, line
):
    """SIGTERM / SIGINT sent to a running ``wearlife run`` (the WEC case's compiled kernel)."""
    out = tmp_path / "out"
    case = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data" / "wec_sphere.toml"
    code = "import sys; from wearlife.cli import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.Popen(
        [sys.executable, "-c", code, "run", str(case), "-o", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(delay)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == status, err
    assert "Traceback" not in err and err.strip().splitlines()[-1] == line
    assert not out.exists()


def test_cost_estimate_of_the_diesel_case_scales_with_the_crank_angle_steps(monkeypatch):
    from wearlife.config import guards

    example = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
    cfg = load_case(example).config
    base = guards.estimate_cost("diesel", cfg)
    assert base is not None and base.seconds < 600  # the bundled case runs in about a minute

    def stepped(steps_per_cycle: int):
        sim = cfg.simulation.model_copy(update={"crank_angle_step": 4 * math.pi / steps_per_cycle})
        return cfg.model_copy(update={"simulation": sim})

    finer = guards.estimate_cost("diesel", stepped(4 * 1440))
    assert finer.seconds == pytest.approx(4 * base.seconds, rel=1e-6)
    assert finer.memory_bytes == pytest.approx(4 * base.memory_bytes, rel=1e-6)
    # the 4 pi / 2e6: refused on a 16 GiB machine (it ran out of memory), not with --force
    monkeypatch.setattr(guards, "machine_memory", lambda: 16 * 2.0**30)
    with pytest.raises(InputError, match="GiB"):
        guards.check_cost("diesel", stepped(2_000_000))
    guards.check_cost("diesel", stepped(2_000_000), force=True)


def test_a_closed_stdout_fails_the_run_with_one_line_and_keeps_nothing(tmp_path):
    """``wearlife run ... | head -c 0``: the summary cannot be printed, so nothing is kept."""
    case = record_case(tmp_path)
    before = snapshot(tmp_path)
    code = "import sys; from wearlife.cli import main; sys.exit(main(sys.argv[1:]))"
    proc = subprocess.Popen(
        [sys.executable, "-c", code, "run", str(case), "-o", str(tmp_path / "out")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    proc.stdout.close()  # the reader is gone before the command prints
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == 2
    assert err.strip().splitlines() == [
        "error: stdout = 'closed': its reader closed it (broken pipe); nothing was kept"
    ]
    assert snapshot(tmp_path) == before


def test_a_file_size_limit_is_one_line_and_exit_2_never_a_crash(tmp_path):
    """``ulimit -f 100`` while the run writes its NetCDF: refused before HDF5 writes."""
    import resource

    case = record_case(tmp_path)
    before = snapshot(tmp_path)
    code = "import sys; from wearlife.cli import main; sys.exit(main(sys.argv[1:]))"

    def limit_file_size() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (100 * 1024, resource.RLIM_INFINITY))

    proc = subprocess.run(
        [sys.executable, "-c", code, "run", str(case), "-o", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        preexec_fn=limit_file_size,
        timeout=120,
    )
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "file too large" in lines[0] and "ulimit -f" in lines[0]
    assert snapshot(tmp_path) == before
