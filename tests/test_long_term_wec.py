"""Long-term sweeps with the full WEC model (``wec`` state model), on short records."""

import copy
import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import wec
from wearlife.config import parse_case
from wearlife.errors import InputError
from wearlife.reliability.long_term import long_term_life
from wearlife.reliability.probabilistic import INPUTS, LifeFunction
from wearlife.sweep.engine import state_seed
from wearlife.sweep.registry import state_model_for
from wearlife.sweep.states import read_sweep, sweep_sea_states
from wearlife.waves.periods import convert_period
from wearlife.waves.scatter import ScatterDiagram, SeaState

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SEED1_CASE = EXAMPLES / "wec_sphere.toml"
LONG_TERM_CASE = SEED1_CASE  # the bundled case carries [long_term] and [reliability]

# short records keep the suite fast: 200 s simulated, statistics over 50-200 s
SHORT = {"duration": 200.0, "stats_window": [50.0, 200.0]}


def _data(path: Path = LONG_TERM_CASE) -> dict:
    return tomllib.loads(path.read_text())


def _short_case(tmp_path, *, sea=None, long_term=None, wear=None, end_stops=True, control=True):
    data = copy.deepcopy(_data())
    if not end_stops:
        data.pop("end_stops")
    if not control:
        data.pop("control")
    data["sea_state"].update(SHORT | (sea or {}))
    data["analysis"]["fit_interval"] = 50.0
    data["long_term"].update(SHORT | (long_term or {}))
    data["wear"].update(wear or {})
    return parse_case(data, tmp_path / "case.toml")


def _diagram(n: int = 3) -> ScatterDiagram:
    hs = [1.0, 1.5, 1.9, 3.0][:n]
    tp = [8.0, 10.5, 12.0, 9.0][:n]
    q = np.array([0.3, 0.45, 0.2, 0.05][:n])
    return ScatterDiagram(hs=hs, period=tp, period_kind="Tp", probability=q / q.sum())


def test_wec_kind_has_a_registered_state_model():
    assert state_model_for("wec") is wec.state_model


@pytest.mark.parametrize(("definition", "kind"), [("T01", "T1"), ("T02", "Tz")])
def test_one_state_diagram_gives_exactly_the_single_state_life(tmp_path, definition, kind):
    # `wearlife run` of the case in its [sea_state] with the seed state 0 of the sweep gets
    base = 20261213
    loaded = _short_case(
        tmp_path,
        sea={"seed": state_seed(base, 0), "T2": 9.0, "period_definition": definition},
        long_term={"seed": base},
    )
    single = wec.run(loaded).summary
    diagram = ScatterDiagram(hs=[1.5], period=[9.0], period_kind=kind, probability=[1.0])
    swept = sweep_sea_states(
        wec.state_model, loaded.config, diagram, tmp_path / "sweep", seed=base, progress=False
    )
    (r,) = swept.results
    lt = long_term_life(diagram, swept.results, allowed_wear=loaded.config.wear.allowed_wear)
    assert lt.life.hours == single["life"]["hours"]
    assert r.mean_sliding_speed == single["sliding"]["mean_speed"]
    assert r.mean_contact_pressure == single["wear"]["contact_pressure"]
    assert r.wear_rate == single["wear"]["wear_rate_m_per_s"]
    for name in ("absorbed_mean_power", "generator_mean_power"):  # the study's energy
        assert r.extras[name] == single["energy"][name]


def test_diagram_period_is_converted_to_the_spectrum_period(tmp_path):
    loaded = _short_case(tmp_path)
    cfg = loaded.config
    tp = 11.0
    sea = wec.sea_state_for(cfg, SeaState(hs=2.0, period=tp, period_kind="Tp"), 7)
    assert sea.T2 == pytest.approx(float(convert_period(tp, "Tp", "T1")), rel=1e-14)
    assert sea.T2 == pytest.approx(0.7718 * tp, rel=1e-4)  # PM: T01 = 0.7718 Tp
    assert (sea.Hs, sea.seed, sea.duration, sea.stats_window) == (2.0, 7, 200.0, (50.0, 200.0))


def test_long_term_rate_is_the_weighted_sum_and_pressure_splits(tmp_path):
    loaded = _short_case(tmp_path, long_term={"survival_hs": 2.0, "cut_in_hs": 0.5})
    cfg = loaded.config
    d = _diagram(4)
    swept = sweep_sea_states(
        wec.state_model, cfg, d, tmp_path / "s", seed=3, survival_hs=2.0, progress=False
    )
    rates = np.array([r.wear_rate for r in swept.results])
    assert rates[-1] == 0.0 and not swept.results[-1].operating  # Hs 3 m > survival
    assert np.all(rates[:-1] > 0.0)
    lt = long_term_life(d, swept.results, allowed_wear=cfg.wear.allowed_wear)
    assert lt.wear_rate == pytest.approx(float(np.sum(d.probability * rates)), rel=1e-14)
    assert float(np.sum(lt.contribution)) == pytest.approx(1.0, rel=1e-14)
    # p = F_pre/A + (k_p/A) P exactly, with the per-state mean sealed pressure P
    seal, area = cfg.pto.seal, cfg.wear.contact_area
    for r in swept.results[:-1]:
        p = seal.preload / area + seal.pressure_coefficient / area * r.mean_sealed_pressure
        assert r.mean_contact_pressure == pytest.approx(p, rel=1e-9)
        assert r.wear_rate == pytest.approx(
            cfg.wear.wear_coefficient * r.mean_contact_pressure * r.mean_sliding_speed, rel=1e-12
        )
    # ... so the probabilistic life at the nominal inputs is the sweep's long-term life
    q = d.probability
    v = np.array([r.mean_sliding_speed for r in swept.results])
    sealed = np.array([r.mean_sealed_pressure for r in swept.results])
    life = LifeFunction(sliding=float(q @ v), sealed_sliding=float(q @ (sealed * v)))
    nominal = {
        "wear_coefficient": cfg.wear.wear_coefficient,
        "allowed_wear": cfg.wear.allowed_wear,
        "preload_pressure": seal.preload / area,
        "pressure_coefficient": seal.pressure_coefficient / area,
        "model_factor": 1.0,
    }
    x = np.array([[nominal[name] for name in INPUTS]])
    assert float(life.hours(x)[0]) == pytest.approx(lt.life.hours, rel=1e-9)


@pytest.mark.slow
def test_one_and_two_workers_give_identical_wec_results(tmp_path):
    cfg = _short_case(tmp_path).config
    d = _diagram(3)
    one = sweep_sea_states(wec.state_model, cfg, d, tmp_path / "w1", seed=5, progress=False)
    two = sweep_sea_states(
        wec.state_model, cfg, d, tmp_path / "w2", seed=5, workers=2, progress=False
    )
    assert [r.as_dict() for r in one.results] == [r.as_dict() for r in two.results]
    assert len({r.mean_sliding_speed for r in one.results}) == 3


def test_wec_sweep_resumes_only_the_missing_state(tmp_path):
    cfg = _short_case(tmp_path).config
    d = _diagram(3)
    out = tmp_path / "s"
    full = sweep_sea_states(wec.state_model, cfg, d, out, seed=9, progress=False)
    (out / "states" / "state_00001.json").unlink()  # as if killed while state 1 ran
    stamps = {p.name: p.stat().st_mtime_ns for p in (out / "states").glob("*.json")}
    again = sweep_sea_states(wec.state_model, cfg, d, out, seed=9, resume=True, progress=False)
    assert again.computed == 1
    assert [r.as_dict() for r in again.results] == [r.as_dict() for r in full.results]
    for name, stamp in stamps.items():  # finished states were not rewritten
        assert (out / "states" / name).stat().st_mtime_ns == stamp
    # a longer per-state record is another input: the stored states are not reused
    longer = _short_case(tmp_path, long_term={"duration": 250.0}).config
    with pytest.raises(InputError, match="--resume"):
        sweep_sea_states(wec.state_model, longer, d, out, seed=9, resume=True, progress=False)


def test_per_state_window_must_fit_the_per_state_duration(tmp_path):
    with pytest.raises(InputError, match="stats_window"):
        _short_case(tmp_path, long_term={"duration": 100.0})


@pytest.mark.slow  # the whole command chain; the wec sweep's states are checked fast above
def test_cli_sweep_and_reliability_on_the_wec(tmp_path):
    from wearlife.cli import main

    # a small diagram: 4 Hs x 3 Tp bins, three of the Hs rows inside the operating window
    # (0.5-5 m; the 0-0.5 m row is below the cut-in)
    text = LONG_TERM_CASE.read_text()
    for old, new in [
        ("duration = 1500.0", "duration = 200.0"),
        ("stats_window = [200.0, 1400.0]", "stats_window = [50.0, 200.0]"),
        ("fit_interval = 200.0", "fit_interval = 50.0"),
        ("hs_edges = [", "hs_edges = [0.0, 0.5, 1.25, 2.0, 6.0]\nold_hs = ["),
        ("tp_edges = [", "tp_edges = [4.0, 8.0, 11.0, 16.0]\nold_tp = ["),
        ("min_probability = 1e-4", "min_probability = 0.0"),
        ("seeds_per_state = 5", "seeds_per_state = 3"),
        ("replicated_states = 10", "replicated_states = 2"),
        ("\nsamples = 20000", "\nsamples = 2000"),
        ("mc_max_samples = 200000", "mc_max_samples = 20000"),
    ]:
        assert old in text
        text = text.replace(old, new)
    text = "\n".join(line for line in text.splitlines() if not line.startswith("old_"))
    case = tmp_path / "case.toml"
    case.write_text(text + "\n")
    sweep_dir, rel_dir = tmp_path / "sweep", tmp_path / "rel"
    assert main(["sweep", str(case), "-o", str(sweep_dir), "--no-progress"]) == 0
    summary, diagram, results = read_sweep(sweep_dir)
    on = [r.operating for r in results]
    assert sum(on) == 9 and summary["scatter"]["states"] == diagram.size
    # three random-phase records for the two largest contributors, one for the rest
    assert sorted(len(r.replicates) for r in results)[-3:] == [0, 3, 3]
    assert summary["sweep"]["replicated_states"] == 2 and summary["sweep"]["random_spacing"]
    assert main(["reliability", str(case), "--from", str(sweep_dir), "-o", str(rel_dir)]) == 0
    rel = json.loads((rel_dir / "summary.json").read_text())
    assert rel["aggregates"]["source"] == "sweep states"
    scatter = rel["reliability"]["phase_seed"]
    assert scatter["replicated_states"] == 2 and scatter["records"] == 6
    assert 0.0 < scatter["wear_rate_cov"] < 0.1
    sources = {row["source"] for row in rel["reliability"]["uncertainty_budget"]}
    assert {"Monte Carlo sampling", "phase seed", "wear-coefficient model"} <= sources
    assert rel["nominal_life_hours"] == pytest.approx(
        summary["long_term"]["life"]["hours"], rel=1e-3
    )  # nominal inputs = the case's: p_pre = 5.844e6 Pa, c = 0.00885 (vs 5.8443e6, 0.008861)


def test_state_beyond_the_stroke_names_the_sea_state(tmp_path):
    # without its end stops and its [control] (which switches latching off there), Hs 7 m
    # drives this PTO's piston out of its 10 m stroke
    from wearlife.errors import SimulationError

    cfg = _short_case(tmp_path, end_stops=False, control=False).config
    with pytest.raises(SimulationError, match=r"Hs = 7 m, Tp = 11.5 s .*survival_hs"):
        wec.state_model(SeaState(hs=7.0, period=11.5, period_kind="Tp"), 1, cfg)
