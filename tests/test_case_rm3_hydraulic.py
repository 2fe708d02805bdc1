"""The hydraulic RM3 (examples/rm3_hydraulic.toml): budget, oil, step, forces, sweep, errors.

Shortened runs of the example (400 s of its irregular sea, statistics over 150-400 s): the
energy budget closes, the oil volume is conserved, halving the step changes the statistics
less than 1 %, the PTO puts equal and opposite forces on float and spar, a sweep state is
the ``wearlife run`` of that state, and bad input is one line naming the field.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case, wec_bodies
from wearlife.cli import main
from wearlife.config import parse_case
from wearlife.config.wec import swept_sea_state
from wearlife.errors import InputError
from wearlife.reliability.long_term import long_term_life
from wearlife.sweep.engine import state_seed
from wearlife.sweep.states import sweep_sea_states
from wearlife.waves.scatter import ScatterDiagram
from wearlife.wec.model import simulate

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "rm3_hydraulic.toml"
SHORT = {"duration": 400.0, "stats_window": [150.0, 400.0]}


def _data(sea=None, solver=None, pto=None, **tables) -> dict:
    data = tomllib.loads(EXAMPLE.read_text())
    data["sea_state"].update(SHORT if sea is None else sea)
    data["solver"].update(solver or {})
    for key, value in (pto or {}).items():
        if value is None:
            data["pto"].pop(key, None)
        else:
            data["pto"][key] = value
    data.update(tables)
    return data


def _run(**kw):
    return run_case(parse_case(_data(**kw), EXAMPLE))


@pytest.fixture(scope="module")
def short():
    return _run()


@pytest.fixture(scope="module")
def half_step():
    return _run(solver={"dt": 0.005})


def test_outputs_energy_budget_and_oil(short):
    """timeseries by body and stroke; budget < 1 % of the absorbed energy; oil < 0.1 %."""
    ts = short.datasets["timeseries"]
    assert list(ts["body"].values) == ["float", "spar"]
    assert ts["position"].dims == ts["velocity"].dims == ("body", "time")
    stroke = ts["position"].sel(body="float") - ts["position"].sel(body="spar")
    np.testing.assert_allclose(ts["relative_position"], stroke, rtol=0, atol=1e-12)
    rate = ts["velocity"].sel(body="float") - ts["velocity"].sel(body="spar")
    np.testing.assert_allclose(ts["relative_velocity"], rate, rtol=0, atol=1e-12)
    for name in ("pressure_a", "pressure_b", "pressure_hp", "pressure_lp", "normal_force"):
        assert np.all(np.isfinite(ts[name].values))
    s = short.summary
    e = s["energy_balance"]
    assert e["input_J"] > 0.0 and e["pto_J"] > 0.0
    assert abs(e["relative_residual"]) < 0.01
    assert abs(e["window_relative_residual"]) < 0.01
    assert set(e["losses_mean_power_by_element"]) >= {"valves", "seal_friction", "motor_friction"}
    assert s["oil_conservation"]["relative_change"] < 1e-3
    p = s["pressures"]
    assert p["high_pressure"]["min"] > p["low_pressure"]["max"] > 0.0
    # accumulators never run empty (gas stays inside its precharge volume)
    assert min(s["accumulators"].values()) > 0.0
    assert s["motion"]["stroke"]["beyond_half_stroke_fraction"] == 0.0


def test_seal_wear_uses_the_normal_force(short):
    """p = mean N / A_con over the window; rate K p v (Yang, Hals & Moan eq. 21); life."""
    s = short.summary
    cfg = tomllib.loads(EXAMPLE.read_text())["wear"]
    ts = short.datasets["timeseries"]
    sel = (ts["time"] >= SHORT["stats_window"][0]) & (ts["time"] <= SHORT["stats_window"][1])
    n_mean = float(ts["normal_force"].values[sel.values].mean())
    assert s["wear"]["contact_pressure"] == pytest.approx(n_mean / cfg["contact_area"], rel=1e-9)
    assert s["wear"]["wear_rate_m_per_s"] == pytest.approx(
        cfg["wear_coefficient"] * s["wear"]["contact_pressure"] * s["sliding"]["mean_speed"],
        rel=1e-9,
    )
    assert s["life"]["hours"] == pytest.approx(
        cfg["allowed_wear"] / s["wear"]["wear_rate_m_per_s"] / 3600.0, rel=1e-9
    )


def test_step_convergence(short, half_step):
    """dt = 0.01 s vs 0.005 s: stroke std, mean PTO and generator power, mean normal force."""
    pairs = {
        "stroke std": lambda s: s["motion"]["relative"]["position"]["std"],
        "PTO power": lambda s: s["motion"]["pto_power_mean"],
        "generator power": lambda s: s["energy_balance"]["generator_mean_power"],
        "normal force": lambda s: s["seal"]["normal_force"]["mean"],
    }
    for name, get in pairs.items():
        a, b = get(short.summary), get(half_step.summary)
        assert a == pytest.approx(b, rel=0.01), name


def test_equal_and_opposite_forces():
    """The cylinder's force on the spar is minus its force on the float (Newton's third law)."""
    loaded = parse_case(_data(sea={"duration": 150.0, "stats_window": None}), EXAMPLE)
    model = wec_bodies.model_from_config(loaded.config)
    r = simulate(model.machine, duration=150.0, dt=0.01, output_dt=0.05)
    f_float = r.output("float__Heave.component_force")
    f_spar = r.output("spar__Heave.component_force")
    assert np.max(np.abs(f_float)) > 1e5
    np.testing.assert_allclose(f_spar, -f_float, rtol=0, atol=1e-9 * np.max(np.abs(f_float)))
    piston = r.output("pto.oil_force") - r.output("pto.friction_force")
    np.testing.assert_allclose(f_float, piston, rtol=0, atol=1e-9 * np.max(np.abs(f_float)))


def test_sweep_states_match_wearlife_run(tmp_path):
    """Two states through the sweep engine: finite results equal to ``run`` of each state."""
    loaded = parse_case(
        _data(long_term={"duration": 300.0, "stats_window": [150.0, 300.0], "seed": 11}),
        EXAMPLE,
    )
    cfg = loaded.config
    diagram = ScatterDiagram(
        hs=[1.5, 2.5], period=[7.0, 9.0], period_kind="Tp", probability=[0.4, 0.6]
    )
    swept = sweep_sea_states(
        wec_bodies.state_model, cfg, diagram, tmp_path / "sweep", seed=11, progress=False
    )
    for i, (result, state) in enumerate(zip(swept.results, diagram.states(), strict=True)):
        assert result.operating
        assert all(
            np.isfinite(v)
            for v in (result.mean_sliding_speed, result.mean_contact_pressure, result.wear_rate)
        )
        assert result.extras["stroke_max_abs"] < 0.5 * cfg.pto.cylinder.stroke
        sea = swept_sea_state(cfg.sea_state, cfg.long_term, state, state_seed(11, i))
        single = wec_bodies.run(
            parse_case(_data(sea=sea.model_dump(mode="json"), long_term={"seed": 11}), EXAMPLE)
        ).summary
        assert result.mean_sliding_speed == single["sliding"]["mean_speed"]
        assert result.mean_contact_pressure == single["wear"]["contact_pressure"]
        assert result.wear_rate == single["wear"]["wear_rate_m_per_s"]
        assert result.extras["stroke_std"] == pytest.approx(
            single["motion"]["relative"]["position"]["std"], rel=1e-12
        )
    # the swept sea is the bigger state's: more sliding there
    assert swept.results[1].mean_sliding_speed > swept.results[0].mean_sliding_speed
    lt = long_term_life(diagram, swept.results, allowed_wear=cfg.wear.allowed_wear)
    rate = sum(p * r.wear_rate for p, r in zip(diagram.probability, swept.results, strict=True))
    assert lt.wear_rate == pytest.approx(rate, rel=1e-12)


@pytest.mark.parametrize(
    ("pto", "match"),
    [
        (
            {"cylinder": None},
            r"^pto\.cylinder = '<missing>': pto\.kind = 'hydraulic' needs the tables "
            r"\[pto\.cylinder\]",
        ),
        ({"damping": 1.2e6}, r"^pto\.damping = 1200000\.0: is for pto\.kind = 'linear'"),
        ({"kind": "pneumatic"}, r"^pto\.kind = .pneumatic."),
        (
            {"cylinder": {"piston_diameter": -0.2, "stroke": 8.0, "dead_volume": 0.01}},
            r"^pto\.cylinder\.piston_diameter = -0\.2",
        ),
        ({"between": ["float", "plate"]}, r"^pto\.between = .plate.: is not a body"),
    ],
)
def test_bad_input_is_one_input_error(pto, match):
    with pytest.raises(InputError, match=match):
        parse_case(_data(pto=pto), EXAMPLE)


def test_linear_pto_with_a_hydraulic_table_is_an_error():
    data = tomllib.loads((EXAMPLE.parent / "rm3_linear.toml").read_text())
    data["pto"]["valve"] = {"diameter": 0.05}
    with pytest.raises(
        InputError, match=r"^pto\.valve = \{.*: is a table of kind = 'hydraulic'; set pto\.kind"
    ):
        parse_case(data, EXAMPLE.parent / "rm3_linear.toml")


def test_accumulator_below_precharge_is_an_error():
    data = _data()
    data["pto"]["high_pressure"]["initial_pressure"] = 1.0e7
    with pytest.raises(
        InputError,
        match=r"^pto\.high_pressure\.initial_pressure = 10000000\.0: below its precharge "
        r"pto\.high_pressure\.precharge_pressure = ",
    ):
        parse_case(data, EXAMPLE)


def test_cli_sweep_without_wear_exits_2(tmp_path, capsys):
    """``wearlife sweep`` of the case without its [wear] table: one line, exit status 2."""
    text = EXAMPLE.read_text()
    text = text[: text.index("\n[wear]")] + text[text.index("\n# ---- long-term") :]
    bem = EXAMPLE.parents[1] / "src" / "wearlife" / "data" / "rm3_wamit.out"
    case = tmp_path / "case.toml"
    case.write_text(text.replace('"../src/wearlife/data/rm3_wamit.out"', f'"{bem}"'))
    assert main(["sweep", str(case), "-o", str(tmp_path / "out"), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].count("wear") >= 1 and "Traceback" not in err[0]
