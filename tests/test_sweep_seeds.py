"""Several random-phase records per sea state; the sweep's fingerprint guards --from."""

import json

import numpy as np
import pytest

from linear_buoy_cases import REALISATION, buoy_case
from test_cli_sweep import small_case
from wearlife.cases import linear_buoy
from wearlife.cli import main
from wearlife.reliability.long_term import StateResult
from wearlife.sweep.engine import state_seed
from wearlife.sweep.states import (
    case_fingerprints,
    read_sweep,
    replicate_seed,
    sweep_sea_states,
    swept_config,
)
from wearlife.waves.scatter import ScatterDiagram

DIAGRAM = ScatterDiagram(
    hs=np.array([0.5, 1.5, 2.5]),
    period=np.array([7.0, 9.0, 11.0]),
    period_kind="Tp",
    probability=np.array([0.2, 0.5, 0.3]),
)


def test_records_are_independent_seeds_and_their_mean_is_the_state_result(tmp_path):
    cfg = buoy_case(tmp_path, spectrum=REALISATION).config
    swept = sweep_sea_states(
        linear_buoy.state_model,
        cfg,
        DIAGRAM,
        tmp_path / "s",
        seed=7,
        seeds_per_state=4,
        replicated_states=2,
        progress=False,
    )
    # record 0 keeps the one-seed sweep's seed; the records 1.. are distinct streams
    assert replicate_seed(7, 1, 0) == state_seed(7, 1)
    seeds = {replicate_seed(7, i, j) for i in range(3) for j in range(4)}
    assert len(seeds) == 12
    counts = [len(r.replicates) for r in swept.results]
    assert sorted(counts) == [0, 4, 4]  # the two largest contributors
    for i, r in enumerate(swept.results):
        if not r.replicates:
            continue
        direct = [
            linear_buoy.state_model(DIAGRAM.states()[i], replicate_seed(7, i, j), cfg)
            for j in range(4)
        ]
        speeds = [d.mean_sliding_speed for d in direct]
        assert r.mean_sliding_speed == pytest.approx(np.mean(speeds), rel=1e-12)
        assert np.std(speeds) > 0.0  # independent phases scatter
    again = sweep_sea_states(
        linear_buoy.state_model,
        cfg,
        DIAGRAM,
        tmp_path / "s",
        seed=7,
        seeds_per_state=4,
        replicated_states=2,
        resume=True,
        progress=False,
    )
    assert again.computed == 0
    assert [r.mean_sliding_speed for r in again.results] == [
        r.mean_sliding_speed for r in swept.results
    ]


def test_random_spacing_enters_the_swept_case_and_its_fingerprint(tmp_path):
    from wearlife.config import load_case
    from wearlife.sweep.registry import state_model_for

    loaded = load_case("examples/wec_sphere.toml")
    cfg = loaded.config
    assert not cfg.sea_state.random_spacing
    assert swept_config(cfg, True).sea_state.random_spacing
    model = state_model_for(loaded.kind)
    spaced = case_fingerprints(model, cfg)
    equal = case_fingerprints(
        model,
        cfg.model_copy(
            update={"long_term": cfg.long_term.model_copy(update={"random_spacing": False})}
        ),
    )
    ss = DIAGRAM.states()[1]
    assert spaced(ss, 1, 0) != equal(ss, 1, 0)
    buoy = buoy_case(tmp_path).config  # no random_spacing in its [sea_state]: unchanged
    assert swept_config(buoy, True) is buoy


def test_reliability_refuses_a_sweep_of_another_case(tmp_path, capsys):
    pytest.importorskip("openturns")
    case = small_case(tmp_path)
    out = tmp_path / "sweep"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    capsys.readouterr()
    # the same kind with another seal: every state's fingerprint differs
    text = case.read_text()
    changed = tmp_path / "changed.toml"
    changed.write_text(text.replace("\npreload_pressure = 5.854e6 ", "\npreload_pressure = 5.9e6 "))
    assert changed.read_text() != text
    assert main(["reliability", str(changed), "--from", str(out), "-o", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert "another case" in err and len(err.splitlines()) == 1
    assert not (tmp_path / "r").exists()
    # a WEC case on the linear-buoy sweep: refused by kind
    wec = "examples/wec_sphere.toml"
    assert main(["reliability", wec, "--from", str(out), "-o", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.strip()
    assert "'linear_buoy' case" in err and len(err.splitlines()) == 1
    # the reliability inputs may change: the sweep stays valid
    edited = tmp_path / "edited.toml"
    edited.write_text(text.replace("target_reliability = 0.9", "target_reliability = 0.8"))
    assert main(["reliability", str(edited), "--from", str(out), "-o", str(tmp_path / "r")]) == 0
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["reliability"]["target_reliability"] == 0.8
    # a continuous climate whose surface misses the states by more than the limit: refused
    surface = tmp_path / "surface.toml"
    loose = "response_surface = false\nresponse_surface_max_loo_error = 0.1"
    assert loose in text
    surface.write_text(
        text.replace(loose, "response_surface = true\nresponse_surface_max_loo_error = 0.01")
    )
    capsys.readouterr()
    assert main(["reliability", str(surface), "--from", str(out), "-o", str(tmp_path / "s")]) == 2
    err = capsys.readouterr().err.strip()
    assert "leave-one-out" in err and len(err.splitlines()) == 1
    assert read_sweep(out)[2][0] == StateResult.from_dict(
        json.loads((out / "states" / "state_00000.json").read_text())["result"]
    )


def test_wear_coefficient_by_regime_applied_lengthens_the_life(tmp_path):
    pytest.importorskip("openturns")
    regime = (
        "\n[reliability.wear_regime]\nroughness = 0.4e-6\ncontact_width = 3.5e-3\n"
        "viscosity = 0.04\nfull_film_ratio = 0.1\napply = {}\n"
    )
    case = small_case(tmp_path)
    out = tmp_path / "sweep"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    lives = {}
    for apply in ("false", "true"):
        edited = tmp_path / f"regime_{apply}.toml"
        edited.write_text(case.read_text() + regime.format(apply))
        rel = tmp_path / f"rel_{apply}"
        assert main(["reliability", str(edited), "--from", str(out), "-o", str(rel)]) == 0
        summary = json.loads((rel / "summary.json").read_text())
        budget = {r["source"]: r for r in summary["reliability"]["uncertainty_budget"]}
        lives[apply] = (summary["nominal_life_hours"], budget["wear-coefficient model"])
    sweep_life = json.loads((out / "summary.json").read_text())["long_term"]["life"]["hours"]
    assert lives["false"][0] == pytest.approx(sweep_life, rel=1e-9)  # one boundary K
    assert lives["true"][0] > 1.5 * sweep_life  # the film carries most of the sliding
    # each run's budget names the other model's effect, with opposite signs
    assert lives["false"][1]["effect_hours"] > 0 > lives["true"][1]["effect_hours"]


def test_further_records_run_on_the_same_cluster_with_the_serial_numbers(tmp_path, monkeypatch):
    distributed = pytest.importorskip("dask.distributed")
    started = []
    local_cluster = distributed.LocalCluster

    def counted(**kw):
        started.append(kw["n_workers"])
        return local_cluster(**kw)

    monkeypatch.setattr(distributed, "LocalCluster", counted)
    cfg = buoy_case(tmp_path, spectrum=REALISATION).config
    kw = dict(seed=7, seeds_per_state=3, replicated_states=2, progress=False)
    serial = sweep_sea_states(linear_buoy.state_model, cfg, DIAGRAM, tmp_path / "w1", **kw)
    dask2 = sweep_sea_states(
        linear_buoy.state_model,
        cfg,
        DIAGRAM,
        tmp_path / "w2",
        workers=2,
        processes=False,
        **kw,
    )
    assert started == [2]  # both passes on one cluster of two workers
    assert dask2.records_computed == serial.records_computed == 4
    assert [r.as_dict() for r in dask2.results] == [r.as_dict() for r in serial.results]
    resumed = sweep_sea_states(
        linear_buoy.state_model,
        cfg,
        DIAGRAM,
        tmp_path / "w2",
        workers=2,
        processes=False,
        resume=True,
        **kw,
    )
    assert resumed.computed == resumed.records_computed == 0
    assert started == [2]  # nothing left to compute: no cluster started
