"""The flap's long-term life: each cylinder's seal over a scatter diagram; the machine's, the least.

``seal_lives`` (fast, synthetic states): each seal's rate is the probability-weighted sum of its
own per-state rates, a state without them (survival) counts the state's rate for every seal.
``series_system`` (fast): the machine's failure probability against closed forms of independent
exponential lives and of identical seals; ``reliability_study`` of one seal is unchanged and of
two identical seals is the one seal's. The tiny sweep (slow: three states of
examples/oswec_hydraulic.toml, 200 s each, one of them in survival) runs end to end, then
``wearlife reliability --from`` it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from wearlife.cli import main
from wearlife.config import load_case
from wearlife.errors import InputError
from wearlife.reliability.long_term import (
    SEAL_SEALED_SLIDING,
    SEAL_SLIDING_SPEED,
    SEAL_WEAR_RATE,
    StateResult,
    long_term_life,
    seal_lives,
)
from wearlife.reliability.series import series_system
from wearlife.reliability.study import reliability_study
from wearlife.waves.scatter import ScatterDiagram

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "oswec_hydraulic.toml"


def _state(rate: float, seals: dict[str, float] | None = None) -> StateResult:
    extras = {SEAL_WEAR_RATE + k: v for k, v in (seals or {}).items()}
    return StateResult(
        mean_sliding_speed=1.0, mean_contact_pressure=1.0, wear_rate=rate, extras=extras
    )


def test_seal_lives_sum_each_seals_rates_and_take_the_shortest():
    q = np.array([0.5, 0.3, 0.2])
    diagram = ScatterDiagram(
        hs=[1.0, 2.0, 4.0], period=[8.0, 9.0, 10.0], period_kind="Tp", probability=q
    )
    # two operating states with each seal's own rate; the third in a sliding survival (no
    # per-seal rates: every seal wears at the survival rate 1e-12 m/s)
    results = [
        _state(2e-12, {"a": 2e-12, "b": 3e-12}),
        _state(4e-12, {"a": 4e-12, "b": 3e-12}),
        _state(1e-12),
    ]
    lt = long_term_life(diagram, results, allowed_wear=2e-4, running_in_time=3600.0)
    out = seal_lives(lt, allowed_wear=2e-4, running_in_time=3600.0)
    rate_a = 0.5 * 2e-12 + 0.3 * 4e-12 + 0.2 * 1e-12
    rate_b = 0.5 * 3e-12 + 0.3 * 3e-12 + 0.2 * 1e-12
    assert out["by_component"]["a"]["wear_rate_m_per_s"] == pytest.approx(rate_a, rel=1e-12)
    assert out["by_component"]["b"]["wear_rate_m_per_s"] == pytest.approx(rate_b, rel=1e-12)
    # seal a's rates are the states' own: its life is the long-term life
    assert out["by_component"]["a"]["life"]["seconds"] == pytest.approx(lt.life.seconds)
    assert out["by_component"]["b"]["life"]["seconds"] == pytest.approx(2e-4 / rate_b + 3600)
    assert out["limiting_component"] == "b"
    assert out["machine_life_hours"] == out["by_component"]["b"]["life"]["hours"]
    # a machine of one seal has no per-seal extras: nothing to add
    assert (
        seal_lives(
            long_term_life(diagram, [_state(1e-12)] * 3, allowed_wear=2e-4), allowed_wear=2e-4
        )
        is None
    )


def test_series_system_of_independent_exponential_lives():
    # T_k ~ Exp(rate l_k), independent: min T ~ Exp(l_1 + l_2), P_m(t) = 1 - exp(-(l_1 + l_2) t)
    rng = np.random.default_rng(1)
    n, rates = 200_000, {"a": 1e-4, "b": 3e-4}
    lives = {k: rng.exponential(1.0 / lam, n) for k, lam in rates.items()}
    times = [500.0, 2000.0, 5000.0]
    out = series_system(lives, times, target_reliability=0.9)
    total = sum(rates.values())
    tol = 4.0 * np.sqrt(0.25 / n)  # four binomial standard errors at worst
    for row, t in zip(out["machine"]["failure_probability"], times, strict=True):
        exact = 1.0 - np.exp(-total * t)
        assert row["independent"] == pytest.approx(exact, abs=tol)
        assert row["joint"] == pytest.approx(exact, abs=tol)  # the samples are independent
        assert row["correlated"] <= row["joint"] <= row["independent"] + tol
    for k, lam in rates.items():
        p = out["by_component"][k]["failure_probability"][1]["probability"]
        assert p == pytest.approx(1.0 - np.exp(-lam * 2000.0), abs=tol)
    # life at R = 0.9: exp(-(l_1 + l_2) t) = 0.9
    exact = -np.log(0.9) / total
    assert out["machine"]["life_at_target_hours"] == pytest.approx(exact, rel=0.02)
    assert out["machine"]["life_at_target_hours_independent"] == pytest.approx(exact, rel=0.02)
    assert out["limiting_component"] == "b"


def test_series_system_of_identical_seals():
    # the same lives twice: independent 1 - (1 - p)^2, correlated and joint p
    lives = np.random.default_rng(2).lognormal(np.log(1e4), 0.5, 20_000)
    times = [3000.0, 1e4]
    out = series_system({"a": lives, "b": lives.copy()}, times, target_reliability=0.9)
    for row, t in zip(out["machine"]["failure_probability"], times, strict=True):
        p = float(np.mean(lives < t))
        assert row["joint"] == row["correlated"] == p
        assert row["independent"] == pytest.approx(1.0 - (1.0 - p) ** 2, rel=1e-12)
    machine = out["machine"]
    assert machine["life_at_target_hours"] == out["by_component"]["a"]["life_at_target_hours"]
    assert machine["life_at_target_hours_correlated"] == machine["life_at_target_hours"]
    # the independent machine reaches P_f = 0.1 where each seal is at 1 - sqrt(0.9)
    assert machine["life_at_target_hours_independent"] == pytest.approx(
        np.quantile(lives, 1.0 - np.sqrt(0.9)), rel=2e-3
    )
    with pytest.raises(InputError):
        series_system({"a": lives}, times, target_reliability=0.9)


def _study_states(seals: int) -> tuple[ScatterDiagram, list[StateResult]]:
    """Three operating states; with ``seals`` >= 2 each seal's extras are the state's own."""
    diagram = ScatterDiagram(
        hs=[1.0, 2.0, 3.0], period=[8.0, 9.0, 10.0], period_kind="Tp", probability=[0.5, 0.3, 0.2]
    )
    results = []
    for v, big_p in ((0.05, 2e6), (0.1, 4e6), (0.15, 6e6)):
        p = 5.848e6 + 0.00884 * big_p
        extras = {}
        for k in range(seals if seals > 1 else 0):
            name = f"cylinder_{k}"
            extras |= {
                SEAL_WEAR_RATE + name: 1e-17 * p * v,
                SEAL_SLIDING_SPEED + name: v,
                SEAL_SEALED_SLIDING + name: big_p * v,
            }
        results.append(
            StateResult(
                mean_sliding_speed=v,
                mean_contact_pressure=p,
                wear_rate=1e-17 * p * v,
                mean_sealed_pressure=big_p,
                extras=extras,
            )
        )
    return diagram, results


def _example_config(tmp_path: Path):
    text = EXAMPLE.read_text().replace("mc_until_target = true", "mc_until_target = false")
    path = tmp_path / "case.toml"
    path.write_text(text)
    return load_case(path)


def test_reliability_of_one_seal_has_no_series_system_and_two_identical_seals_are_one(tmp_path):
    pytest.importorskip("openturns")
    loaded = _example_config(tmp_path)
    one = reliability_study(loaded.config, *_study_states(1), loaded.resolve)
    assert one.seals is None and "seals" not in one.summary(loaded.config.reliability)
    two = reliability_study(loaded.config, *_study_states(2), loaded.resolve)
    spec = loaded.config.reliability
    # the single-seal numbers do not move with a second seal
    base, with_two = one.summary(spec), two.summary(spec)
    assert with_two["life_at_target_hours"] == base["life_at_target_hours"]
    for a, b in zip(with_two["failure_probability"], base["failure_probability"], strict=True):
        assert a["monte_carlo"] == b["monte_carlo"]
    seals = with_two["seals"]
    for seal in seals["by_component"].values():
        assert seal["life_at_target_hours"] == pytest.approx(two.result.target_life, rel=1e-12)
    lives = np.sort(two.result.lives)
    for row in seals["machine"]["failure_probability"]:
        p = float(np.mean(lives < row["t_hours"]))
        assert row["joint"] == pytest.approx(p, abs=1e-12)
        assert row["correlated"] == pytest.approx(p, abs=1e-12)
        assert row["independent"] == pytest.approx(1.0 - (1.0 - p) ** 2, rel=1e-9, abs=1e-15)


def _tiny_case(tmp_path: Path) -> Path:
    scatter = tmp_path / "scatter.csv"
    scatter.write_text(
        "# three states of the nearshore climate, one above survival_hs = 3 m\n"
        "Hs,period,period_kind,probability\n1.25,8,Tp,0.5\n2.25,10,Tp,0.3\n3.75,10,Tp,0.2\n"
    )
    text = EXAMPLE.read_text()
    for old, new in (
        ('scatter = "wearlife:nearshore_10m9_scatter.csv"', f'scatter = "{scatter}"'),
        ("min_probability = 0.01", "min_probability = 0.0"),
        ("duration = 600.0", "duration = 200.0"),
        ("stats_window = [100.0, 600.0]", "stats_window = [100.0, 200.0]"),
        ("fit_interval = 200.0", "fit_interval = 50.0"),
        ("mc_until_target = true", "mc_until_target = false"),
    ):
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


@pytest.mark.slow
def test_tiny_flap_sweep_and_reliability(tmp_path):
    case = _tiny_case(tmp_path)
    out = tmp_path / "sweep"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    s = json.loads((out / "summary.json").read_text())
    lt = s["long_term"]
    assert s["scatter"]["survival_hs"] == 3.0
    assert lt["survival_probability"] == pytest.approx(0.2)
    states = [json.loads(p.read_text()) for p in sorted((out / "states").glob("state_*.json"))]
    q = np.array([0.5, 0.3, 0.2])
    seals = lt["seals"]["by_component"]
    assert set(seals) == {"cylinder_fore", "cylinder_aft"}
    for name, seal in seals.items():
        rates = [st["result"]["extras"].get(SEAL_WEAR_RATE + name, 0.0) for st in states]
        assert rates[0] > 0.0 and rates[1] > rates[0]  # the larger sea wears faster
        # the survival state is locked: not simulated, no wear
        assert seal["wear_rate_m_per_s"] == pytest.approx(float(q[:2] @ rates[:2]), rel=1e-12)
    # the first cylinder's seal is the one the sweep's StateResult wears: the same life
    assert seals["cylinder_fore"]["life"]["hours"] == pytest.approx(lt["life"]["hours"], rel=1e-12)
    assert lt["seals"]["machine_life_hours"] == min(v["life"]["hours"] for v in seals.values())
    rel = tmp_path / "rel"
    assert main(["reliability", str(case), "--from", str(out), "-o", str(rel)]) == 0
    r = json.loads((rel / "summary.json").read_text())["reliability"]
    p = [row["monte_carlo"]["probability"] for row in r["failure_probability"]]
    assert p == sorted(p) and 0.0 <= p[0] and p[-1] <= 1.0  # P(T < t) grows with t
    assert r["life_at_target_hours"] > 0.0
    # the machine as a series system of its two seals, at the same input samples
    series = r["seals"]
    assert set(series["by_component"]) == {"cylinder_fore", "cylinder_aft"}
    fore = series["by_component"]["cylinder_fore"]
    assert fore["life_at_target_hours"] == pytest.approx(r["life_at_target_hours"], rel=1e-9)
    assert fore["life_hours_median"] == pytest.approx(r["life_hours_median"], rel=1e-9)
    machine = series["machine"]
    least = min(s["life_at_target_hours"] for s in series["by_component"].values())
    assert machine["life_at_target_hours_correlated"] == least
    assert machine["life_at_target_hours_independent"] <= machine["life_at_target_hours"] <= least
    for row in machine["failure_probability"]:
        assert row["correlated"] <= row["joint"] <= row["independent"]
