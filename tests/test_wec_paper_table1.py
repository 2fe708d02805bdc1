"""The published (demo) WEC case against the issue's acceptance numbers.

* convergence of a shortened (300 s) bundled run in the step, the Newton tolerance and the
  valve/friction regularisation (each < 1 % on the Table 1 statistics and generator power);
* Table 1 bands as the mean over 10 random-phase seeds of the full 1500 s bundled run, with
  the energy balance and oil conservation of every run (slow);
* position kurtosis near 3 with latching off and > 3.5 with a latch that holds small
  reversals (slow).
"""

import copy
import dataclasses
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases.wec import model_from_config, run
from wearlife.config import parse_case
from wearlife.stats import moments
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.model import simulate

CASE = (
    Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data" / "wec_sphere_published.toml"
)
BASE = tomllib.loads(CASE.read_text())
SEEDS = range(1000, 1010)


def _case(seed=1000, *, duration=None, **sections):
    data = copy.deepcopy(BASE)
    data["sea_state"]["seed"] = seed
    if duration is not None:
        data["sea_state"].update(duration=duration, stats_window=[100.0, duration])
        data["analysis"]["fit_interval"] = 50.0
    for name, values in sections.items():
        data[name].update(values)
    return parse_case(data, CASE).config


SHORT = 300.0


def _short_statistics(seed, *, dt_factor=1.0, tol_factor=1.0, tighten=1.0):
    cfg = _case(seed, duration=SHORT)
    m = model_from_config(cfg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pto = HydraulicPTO(pto=m.pto.tightened(tighten))
        machine = dataclasses.replace(m.machine, components=(pto, *m.machine.components[1:]))
        r = simulate(
            machine,
            duration=SHORT,
            dt=cfg.solver.dt * dt_factor,
            output_dt=cfg.solver.output_dt,
            tolerance=cfg.solver.newton_tolerance * tol_factor,
        )
    sel = r.time >= 100.0
    fn, v, x = (
        moments(r.output("pto.normal_force")[sel]),
        moments(r.velocity[sel]),
        moments(r.position[sel]),
    )
    gen = r.energy_balance(int(np.argmax(sel)), -1)["generator"]
    return np.array(
        [
            fn["mean"],
            fn["std"],
            v["mean_abs"],
            v["std"],
            np.max(np.abs(r.velocity[sel])),
            x["std"],
            x["kurtosis"],
            gen,
        ]
    )


@pytest.fixture(scope="module")
def short_base():
    return _short_statistics(1000)


@pytest.mark.parametrize(
    "change",
    [{"dt_factor": 0.5}, {"tol_factor": 0.5}, {"tighten": 10.0}],
    ids=["step/2", "tolerance/2", "regularisation/10"],
)
def test_bundled_case_converged(short_base, change):
    other = _short_statistics(1000, **change)
    assert np.max(np.abs(other / short_base - 1.0)) < 0.01


def _summaries(seeds, **sections):
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for seed in seeds:
            cfg = _case(seed, **sections)
            out.append(run(parse_case(cfg.model_dump(mode="json"), CASE)).summary)
    return out


def _mean(summaries, *path):
    values = []
    for s in summaries:
        for key in path:
            s = s[key]
        values.append(float(s))
    return float(np.mean(values))


@pytest.fixture(scope="module")
def ten_seeds():
    return _summaries(SEEDS)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("path", "published", "band"),
    [
        (("statistics", "normal_force", "mean"), 4737.0, 0.10),
        (("statistics", "velocity", "mean_abs"), 0.2854, 0.15),
        (("statistics", "velocity", "std"), 0.3526, 0.15),
        (("statistics", "position", "std"), 0.5688, 0.15),
        (("life", "hours"), 3307.0, 0.20),
    ],
)
def test_ten_seed_table1_bands(ten_seeds, path, published, band):
    assert _mean(ten_seeds, *path) == pytest.approx(published, rel=band)


@pytest.mark.slow
def test_ten_seed_normal_force_cov_energy_and_oil(ten_seeds):
    assert _mean(ten_seeds, "statistics", "normal_force", "cov") < 0.02
    for s in ten_seeds:
        assert abs(s["energy"]["balance_residual"]) < 0.01
        assert s["oil_conservation"]["relative_change"] < 1e-3
        assert s["energy"]["generator_mean_power"] > 0.0


@pytest.mark.slow
def test_position_kurtosis_latching_off_and_on():
    """Off: near Gaussian (3; the rectifier's Coulomb-like force adds a little). On, with the
    latch holding reversals inside |X| < 0.2 m for 4 s: > 3.5 (the bundled 1.1 s hold at
    every reversal gives ~3.2, see the README)."""
    seeds = range(1000, 1005)
    solver = {"dt": 0.01}
    off = _summaries(seeds, latching={"enabled": False}, solver=solver)
    band = _summaries(
        seeds,
        latching={"enabled": True, "rule": "duration", "duration": 4.0, "position_limit": 0.2},
        solver=solver,
    )
    k_off = _mean(off, "statistics", "position", "kurtosis")
    k_on = _mean(band, "statistics", "position", "kurtosis")
    # off: 3.34 for these seeds (the 5-seed mean of a 1200 s record scatters by ~0.15 and
    # the rectifier's Coulomb-like force adds ~0.25); on: 3.77
    assert abs(k_off - 3.0) < 0.5
    assert k_on > 3.5
    assert k_on > k_off + 0.3
