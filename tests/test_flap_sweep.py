"""The flap's long-term life: each cylinder's seal over a scatter diagram; the machine's, the least.

``seal_lives`` (fast, synthetic states): each seal's rate is the probability-weighted sum of its
own per-state rates, a state without them (survival) counts the state's rate for every seal.
The tiny sweep (slow: three states of examples/oswec_hydraulic.toml, 200 s each, one of them
in survival) runs end to end, then ``wearlife reliability --from`` it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from wearlife.cli import main
from wearlife.reliability.long_term import (
    SEAL_WEAR_RATE,
    StateResult,
    long_term_life,
    seal_lives,
)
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
