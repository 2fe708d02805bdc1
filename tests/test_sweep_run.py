"""The sweep as the CLI and the API run it (wearlife.sweep.run): residuals, in-memory cases."""

import json
import math
from dataclasses import replace

import pytest

import wearlife
from test_cli_sweep import small_case
from test_long_term_wec import _short_case
from wearlife.cases import linear_buoy, run_case, wec
from wearlife.cli import main
from wearlife.config import load_case
from wearlife.reliability.long_term import StateResult
from wearlife.residuals import (
    ENERGY_RESIDUAL_LIMIT,
    OIL_RESIDUAL_LIMIT,
    RESIDUAL_LIMITS,
    state_residual_failures,
)
from wearlife.sweep import run as sweep_run
from wearlife.waves.scatter import SeaState


def test_state_residuals_above_their_limits_are_named():
    extras = {
        "energy_residual": -1.5 * ENERGY_RESIDUAL_LIMIT,  # the size counts, not the sign
        "oil_relative_change": OIL_RESIDUAL_LIMIT,  # on the limit: passes
        "velocity_std": 10.0,  # not a residual
    }
    assert state_residual_failures(extras) == [
        ("energy_residual", -1.5 * ENERGY_RESIDUAL_LIMIT, ENERGY_RESIDUAL_LIMIT)
    ]
    assert state_residual_failures({"energy_residual": math.nan}) == []  # nothing to scale by
    assert state_residual_failures({}) == []  # a closed-form model reports none
    # the run's limits and the sweep's are the same numbers
    assert {limit for _, limit, _ in RESIDUAL_LIMITS} == {
        ENERGY_RESIDUAL_LIMIT,
        OIL_RESIDUAL_LIMIT,
    }


def test_a_wec_state_reports_the_residuals_wearlife_run_checks(tmp_path):
    loaded = _short_case(tmp_path, end_stops=False, control=False)
    state, seed = SeaState(hs=1.5, period=10.5, period_kind="Tp"), 4
    extras = wec.state_model(state, seed, loaded.config).extras
    # the same sea state as one run: its summary's residuals are the state's extras
    sea = wec.sea_state_for(loaded.config, state, seed)
    one = replace(loaded, config=loaded.config.model_copy(update={"sea_state": sea}))
    summary = run_case(one).summary
    assert extras["energy_residual"] == pytest.approx(
        summary["energy"]["balance_residual"], rel=1e-9, abs=1e-15
    )
    assert extras["oil_relative_change"] == pytest.approx(
        summary["oil_conservation"]["relative_change"], rel=1e-9, abs=1e-15
    )
    # converged: well inside the limits (residuals.py)
    assert abs(extras["energy_residual"]) < 0.01
    assert extras["oil_relative_change"] < 1e-3
    assert state_residual_failures(extras) == []


def _leaky_model(sea_state: SeaState, seed: int, config) -> StateResult:
    """The linear buoy's state model, with an energy residual of 10 % above Hs 2 m."""
    result = linear_buoy.state_model(sea_state, seed, config)
    residual = 0.1 if sea_state.hs > 2.0 else 0.001
    return replace(result, extras={**result.extras, "energy_residual": residual})


def test_sweep_reports_every_state_above_a_residual_limit(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sweep_run, "state_model_for", lambda kind: _leaky_model)
    case = small_case(tmp_path, reliability=False)
    out = tmp_path / "cli"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    failures = summary["sweep"]["residual_failures"]
    n = summary["scatter"]["states"]
    done = sweep_run.run_sweep(load_case(case), tmp_path / "direct")
    operating_above_2m = [
        i for i, r in enumerate(done.long_term.results) if done.diagram.hs[i] > 2.0 and r.operating
    ]
    assert failures == done.residual_failures
    assert [f["index"] for f in failures] == operating_above_2m
    assert 0 < len(failures) < n
    assert {f["residual"] for f in failures} == {"energy_residual"}
    assert all(f["value"] == 0.1 and f["limit"] == ENERGY_RESIDUAL_LIMIT for f in failures)
    err = capsys.readouterr().err
    assert f"{len(failures)} records exceed a solver residual limit" in err


def test_api_sweep_runs_the_case_in_memory(tmp_path, capsys):
    case = load_case(small_case(tmp_path, reliability=False))
    # an edit in memory: a tenth of the wear coefficient gives ten times the life
    wear = case.config.wear
    edited = replace(
        case,
        config=case.config.model_copy(
            update={
                "wear": wear.model_copy(update={"wear_coefficient": wear.wear_coefficient / 10})
            }
        ),
    )
    plain = wearlife.sweep(case, tmp_path / "plain")
    tenth = wearlife.sweep(edited, tmp_path / "tenth")
    life = plain.summary["long_term"]["life"]
    running_in = case.config.wear.running_in_hours
    assert tenth.summary["long_term"]["life"]["hours"] - running_in == pytest.approx(
        10 * (life["hours"] - running_in), rel=1e-9
    )
    assert plain.summary["sweep"]["residual_failures"] == []  # closed form: no residuals
    assert capsys.readouterr().out == ""  # the API prints nothing
