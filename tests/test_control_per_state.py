"""``[control]`` of the ``wec`` case: per-sea-state latching hold, (Hs, Tp) table, stroke rule.

Independent checks: the period rule against its closed form with T_n found by a separate
fixed-point iteration; the bilinear table against a setting linear in Hs and Tp (exact); the
equivalent damping against its closed form (2/pi) k_Q A^2 when the constant forces vanish;
the stroke estimate against the heave std of time-domain runs without latching.
"""

import copy
import json
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from short_cases import EXAMPLES, short_case
from wearlife.cases.wec import (
    model_from_config,
    pto_from_config,
    sea_state_for,
    simulate_model,
    simulate_sea_state,
    state_model,
)
from wearlife.cli import main
from wearlife.config import parse_case
from wearlife.control.hydraulic_linearisation import (
    generator_damping_for,
    generator_damping_for_gain,
    linearise,
    pressure_gain,
)
from wearlife.errors import InputError
from wearlife.hydro.buoy import case_hydrodynamics
from wearlife.sweep.states import _fingerprint
from wearlife.waves.periods import convert_period
from wearlife.waves.scatter import SeaState
from wearlife.waves.sea import input_density
from wearlife.wear.cycles import select_window

#: The Yang, Hals & Moan case these rules were built on (6 m stroke, no end stops, C_d = 0,
#: linear hydrostatics), without its [control]: the machine with the fixed tuned hold.
EXAMPLE = EXAMPLES / "wec_sphere_control.toml"
BASE = tomllib.loads(EXAMPLE.read_text())
del BASE["control"]
TUNED_HOLD = BASE["latching"]["duration"]
#: The tables of [control] in a case file (for short_case's drop).
CONTROL_TABLES = ("control", "control.stroke_limit")
BUNDLED = EXAMPLES / "wec_sphere.toml"


def _case(control=None, edit=None, duration=600.0, window=(100.0, 600.0)):
    """The bundled case with a shorter record, ``[control]`` and optional edits of its dict."""
    data = copy.deepcopy(BASE)
    data["sea_state"].update(duration=duration, stats_window=list(window))
    if control is not None:
        data["control"] = control
    if edit is not None:
        edit(data)
    return parse_case(data, EXAMPLE).config


def _state(cfg, hs, tp, seed=7):
    return sea_state_for(cfg, SeaState(hs=hs, period=tp, period_kind="Tp"), seed)


def _hydro(cfg):
    coeffs, _, mass = case_hydrodynamics(cfg.buoy, cfg.solver.radiation_order, None, 2.25)
    return coeffs, mass


def _natural_period_fixed_point(coeffs, mass):
    """T_n from omega = sqrt(C / (M + A(omega))) iterated (independent of the bracketing)."""
    w = 1.0
    for _ in range(200):
        w = math.sqrt(coeffs.stiffness / (mass + np.interp(w, coeffs.omega, coeffs.added_mass)))
    return 2.0 * math.pi / w


# ---- no [control]: today's machine ---------------------------------------------------------


def test_without_control_the_case_runs_unchanged_and_a_default_control_is_bit_identical():
    plain = _case(duration=300.0, window=(50.0, 300.0))
    model = model_from_config(plain)
    assert model.config is plain and model.control is None
    fixed = _case({"latching_hold": "fixed"}, duration=300.0, window=(50.0, 300.0))
    a = simulate_model(plain, model, 300.0).sim
    b_model = model_from_config(fixed)
    b = simulate_model(fixed, b_model, 300.0).sim
    assert np.array_equal(a.position, b.position)
    assert np.array_equal(a.output("pto.normal_force"), b.output("pto.normal_force"))
    assert b_model.control.latching_duration == TUNED_HOLD
    assert b_model.control.settings["generator_damping"] == BASE["pto"]["generator"]["damping"]


def test_sweep_fingerprint_follows_the_control_settings(tmp_path):
    state = SeaState(hs=2.0, period=8.0)
    prints = {
        _fingerprint(state_model, cfg, state, 1, True)
        for cfg in (
            _case(),
            _case({"latching_hold": "period_rule"}),
            _case({"latching_hold": "period_rule", "max_hold": 1.5}),
            _case({"stroke_limit": {"margin": 0.8}}),
            _case({"stroke_limit": {"margin": 0.7}}),
        )
    }
    assert len(prints) == 5
    # a table read from a file: its values, not only its name, enter the fingerprint
    table = tmp_path / "table.csv"
    fingerprints = []
    for damping in (0.73, 0.9):
        table.write_text(
            "hs,tp,generator_damping\n"
            + "".join(f"{h},{t},{damping}\n" for h in (0.5, 6.0) for t in (3.0, 20.0))
        )
        fingerprints.append(
            _fingerprint(state_model, _case({"table": {"file": str(table)}}), state, 1, True)
        )
    assert fingerprints[0] != fingerprints[1]


# ---- latching hold: period rule and table ---------------------------------------------------


def test_period_rule_gives_the_tuned_hold_at_the_case_state_and_the_closed_form_elsewhere():
    cfg = _case({"latching_hold": "period_rule", "max_hold": 1.6})
    own = model_from_config(cfg)
    assert own.latching.duration == pytest.approx(TUNED_HOLD, rel=1e-12)
    coeffs, mass = _hydro(cfg)
    tn = _natural_period_fixed_point(coeffs, mass)
    assert own.control.natural_period == pytest.approx(tn, rel=1e-6)
    tp_ref = float(convert_period(BASE["sea_state"]["T2"], "T1", "Tp"))
    kappa = 2.0 * TUNED_HOLD / (tp_ref - tn)
    for tp in (6.0, 8.0, 10.0, 14.0):
        model = model_from_config(cfg, _state(cfg, 2.0, tp))
        expected = min(kappa * (tp - tn) / 2.0, 1.6)
        assert model.latching.duration == pytest.approx(expected, rel=1e-6)
        assert model.machine.controller.latching.duration == model.latching.duration
        assert model.control.latching_duration == model.latching.duration
    # a state shorter than the natural period: no hold, latching off
    short = model_from_config(cfg, _state(cfg, 1.0, 4.0))
    assert not short.latching.enabled and short.control.latching_duration == 0.0


def _linear_table(hs, tp, a, b, c):
    return [[a + b * h + c * t for t in tp] for h in hs]


def test_table_is_bilinear_and_reaches_the_simulated_machine():
    hs, tp = [0.5, 2.0, 4.0], [4.0, 9.0, 16.0]
    damping = _linear_table(hs, tp, 0.4, 0.1, 0.02)
    hold = _linear_table(hs, tp, 0.2, 0.05, 0.08)
    cfg = _case(
        {
            "latching_hold": "table",
            "table": {"hs": hs, "tp": tp, "generator_damping": damping, "latching_duration": hold},
        }
    )
    model = model_from_config(cfg, _state(cfg, 1.3, 7.7))
    assert model.pto.generator.damping == pytest.approx(0.4 + 0.1 * 1.3 + 0.02 * 7.7, rel=1e-12)
    assert model.latching.duration == pytest.approx(0.2 + 0.05 * 1.3 + 0.08 * 7.7, rel=1e-12)
    assert model.machine.controller.latching is model.latching


def test_a_longer_table_hold_latches_a_larger_fraction_of_the_time():
    fractions = []
    for value in (0.3, 1.5):
        cfg = _case(
            {
                "latching_hold": "table",
                "table": {
                    "hs": [1.0, 3.0],
                    "tp": [5.0, 15.0],
                    "latching_duration": [[value, value], [value, value]],
                },
            }
        )
        result = state_model(SeaState(hs=1.5, period=9.0), 3, cfg)
        assert result.extras["control.latching_duration"] == pytest.approx(value)
        fractions.append(result.extras["latched_fraction"])
    assert 0.0 < fractions[0] < fractions[1]


def test_table_from_csv_and_toml_files_equals_the_inline_table(tmp_path):
    hs, tp = [0.5, 3.0], [5.0, 15.0]
    grid = [[0.6, 0.7], [0.9, 1.2]]
    (tmp_path / "t.csv").write_text(
        "hs,tp,generator_damping\n3.0,15.0,1.2\n0.5,5.0,0.6\n3.0,5.0,0.9\n0.5,15.0,0.7\n"
    )
    (tmp_path / "t.toml").write_text(f"hs = {hs}\ntp = {tp}\ngenerator_damping = {grid}\n")
    values = []
    for table in (
        {"hs": hs, "tp": tp, "generator_damping": grid},
        {"file": str(tmp_path / "t.csv")},
        {"file": str(tmp_path / "t.toml")},
    ):
        cfg = _case({"table": table})
        values.append(model_from_config(cfg, _state(cfg, 1.7, 8.2)).pto.generator.damping)
    assert values[1] == values[0] and values[2] == values[0]


# ---- stroke rule ----------------------------------------------------------------------------


def test_equivalent_damping_is_the_closed_form_without_constant_forces():
    """Zero cracking pressure and seal friction, stiff oil: B_eq = (2/pi) k_Q A^2 exactly."""
    cfg = _case(
        edit=lambda d: (
            d["pto"]["valve"].update(cracking_pressure=0.0),
            d["pto"]["seal"].update(coulomb=0.0, viscous=0.0),
            d["pto"]["oil"].update(bulk_modulus=1e30),
        )
    )
    pto = pto_from_config(cfg.pto)
    coeffs, mass = _hydro(cfg)
    w = np.linspace(0.25, 2.25, 801)
    sea = _state(cfg, 2.0, 9.0)
    lin = linearise(pto, coeffs, mass, w, input_density(sea, w))
    area = 0.5 * (pto.cylinder.piston_area + pto.cylinder.annulus_area)
    assert lin.damping == pytest.approx(2.0 / math.pi * pressure_gain(pto) * area**2, rel=1e-9)
    # the pressure: k_Q times the mean rectified flow A E|v|, E|v| = sqrt(2/pi) sigma_v
    flow = area * math.sqrt(2.0 / math.pi) * lin.response.velocity_std
    assert lin.pressure == pytest.approx(pressure_gain(pto) * flow, rel=1e-9)


def test_generator_damping_inverse_recovers_the_pto_settings():
    cfg = _case()
    pto = pto_from_config(cfg.pto)
    assert generator_damping_for_gain(pto, pressure_gain(pto)) == pytest.approx(0.73, rel=1e-12)
    coeffs, mass = _hydro(cfg)
    w = np.linspace(0.25, 2.25, 801)
    for hs, tp in ((1.0, 6.0), (3.0, 10.0)):
        lin = linearise(pto, coeffs, mass, w, input_density(_state(cfg, hs, tp), w))
        damping, pressure = generator_damping_for(pto, lin.response)
        assert damping == pytest.approx(0.73, rel=1e-8)
        assert pressure == pytest.approx(lin.pressure, rel=1e-8)


#: |estimate / simulation - 1| of the heave std without latching (measured: 0.8-2.7 %,
#: scripts/control_per_state.py; the Coulomb force flattens the velocity distribution)
STD_TOLERANCE = 0.05
RULE = {"margin": 0.8, "peak_factor": 3.7, "max_pressure": 60e6}


def _with_stops(data):
    data["end_stops"] = {}  # the latched machine leaves the stroke at Hs 3 m without them


def _unlatched(data):
    _with_stops(data)
    data["latching"]["enabled"] = False


# the two states check the same rule; the shorter period's runs are the slow duplicate
@pytest.mark.parametrize(
    ("hs", "tp"), [pytest.param(3.0, 7.0, marks=pytest.mark.slow), (3.0, 10.0)]
)
def test_stroke_rule_lowers_the_heave_and_its_estimate_matches_the_simulation(hs, tp):
    window = (200.0, 1400.0)
    sims = {}
    for name, control, edit in (
        ("latched", None, _with_stops),
        ("unlatched", None, _unlatched),
        ("rule", {"stroke_limit": RULE}, _with_stops),
        ("rule_unlatched", {"stroke_limit": RULE}, _unlatched),
    ):
        cfg = _case(control, edit, duration=1500.0, window=window)
        run = simulate_sea_state(cfg, _state(cfg, hs, tp))
        sel = select_window(run.sim.time, window)
        sims[name] = (float(np.std(run.sim.position[sel])), run.model.control)
    control = sims["rule"][1]
    stroke = control.stroke_summary()
    assert stroke["stroke_exceeded"] and stroke["stroke_limited"] and stroke["feasible"]
    assert stroke["stroke_estimate"] == pytest.approx(RULE["margin"] * 3.0, rel=1e-6)
    assert not control.latching_enabled  # latching = "disable" in a state over the target
    assert control.settings["generator_damping"] > BASE["pto"]["generator"]["damping"]
    assert sims["rule"][0] < sims["unlatched"][0] < sims["latched"][0]
    # the frequency-domain estimate vs the time domain, both without latching
    assert stroke["position_std_estimate"] == pytest.approx(sims["rule"][0], rel=STD_TOLERANCE)
    base = sims["rule_unlatched"][1].stroke.base.response.position_std
    assert base == pytest.approx(sims["unlatched"][0], rel=STD_TOLERANCE)


def test_stroke_rule_in_a_small_state_changes_nothing_and_keep_keeps_latching():
    cfg = _case({"stroke_limit": {**RULE, "latching": "keep"}})
    small = model_from_config(cfg, _state(cfg, 1.0, 8.0))
    assert not small.control.stroke.exceeded and not small.control.stroke.raised
    assert small.pto.generator.damping == BASE["pto"]["generator"]["damping"]
    big = model_from_config(cfg, _state(cfg, 3.0, 10.0))
    assert big.control.stroke.raised and big.latching.enabled


def test_stroke_rule_at_the_pressure_cap_is_reported_infeasible():
    cfg = _case({"stroke_limit": {"max_pressure": 35e6}})
    # raised up to the cap, still over the target
    capped = model_from_config(cfg, _state(cfg, 3.0, 10.0)).control.stroke_summary()
    assert capped["stroke_limited"] and not capped["feasible"]
    assert capped["pressure_estimate"] == pytest.approx(35e6, rel=1e-9)
    assert capped["stroke_target"] < capped["stroke_estimate"]
    assert capped["stroke_estimate"] < capped["stroke_estimate_at_own_settings"]
    # the state's own pressure level already above the cap: not raised
    big = model_from_config(cfg, _state(cfg, 5.0, 12.0)).control.stroke_summary()
    assert big["stroke_exceeded"] and not big["stroke_limited"] and not big["feasible"]
    assert big["pressure_estimate"] > 35e6


# ---- reporting ------------------------------------------------------------------------------


def test_run_summary_and_sweep_extras_report_the_settings_used(tmp_path):
    case = short_case(EXAMPLE, tmp_path, drop=CONTROL_TABLES)
    case.write_text(
        case.read_text() + '\n[control]\nlatching_hold = "period_rule"\n'
        "[control.stroke_limit]\nmargin = 0.8\n"
    )
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["control"]["latching_duration"] == pytest.approx(TUNED_HOLD, rel=1e-9)
    assert s["latching"]["duration"] == pytest.approx(TUNED_HOLD, rel=1e-9)
    assert s["control"]["stroke_limit"]["feasible"] is True
    assert s["pto"]["generator"]["damping"] == s["control"]["settings"]["generator_damping"]
    cfg = _case(
        {"latching_hold": "period_rule", "stroke_limit": RULE}, duration=300.0, window=(50.0, 300.0)
    )
    extras = state_model(SeaState(hs=3.0, period=10.0), 1, cfg).extras
    assert extras["control.stroke_limited"] == 1.0 and extras["control.latching_enabled"] == 0.0
    assert extras["control.generator_damping"] > BASE["pto"]["generator"]["damping"]
    assert extras["control.stroke_estimate"] == pytest.approx(2.4, rel=1e-6)


def test_no_control_adds_no_summary_key(tmp_path):
    out = tmp_path / "out"
    case = short_case(EXAMPLE, tmp_path, drop=CONTROL_TABLES)
    assert main(["run", str(case), "-o", str(out)]) == 0
    assert "control" not in json.loads((out / "summary.json").read_text())


def test_bundled_case_keeps_its_tuned_state_and_unlatches_where_the_stroke_estimate_is_over():
    """The bundled case's [control]: at its own sea state the period rule gives the tuned hold
    and the stroke rule does not bite (wearlife run as tuned against Table 1); in a state whose
    unlatched stroke estimate exceeds the target, latching is off."""
    data = tomllib.loads(BUNDLED.read_text())
    cfg = parse_case(data, BUNDLED).config
    own = model_from_config(cfg)
    assert own.latching.enabled
    assert own.latching.duration == pytest.approx(data["latching"]["duration"], rel=1e-12)
    assert not own.control.stroke.exceeded and not own.control.stroke.raised
    assert own.pto.generator.damping == data["pto"]["generator"]["damping"]
    rule = data["control"]["stroke_limit"]
    target = rule["margin"] * data["pto"]["cylinder"]["stroke"] / 2.0
    assert own.control.stroke_summary()["stroke_target"] == pytest.approx(target, rel=1e-12)
    big = model_from_config(cfg, _state(cfg, 4.25, 10.0)).control.stroke_summary()
    assert big["stroke_estimate_at_own_settings"] > target
    assert not model_from_config(cfg, _state(cfg, 4.25, 10.0)).latching.enabled


# ---- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("control", "edit", "field"),
    [
        ({"latching_hold": "magic"}, None, "control.latching_hold"),
        ({"stroke_limit": {"margin": -0.2}}, None, "control.stroke_limit.margin"),
        ({"stroke_limit": {"margin": 1.5}}, None, "control.stroke_limit.margin"),
        ({"stroke_limit": {"max_pressure": 0.0}}, None, "control.stroke_limit.max_pressure"),
        ({"stroke_limit": {"colour": 1}}, None, "control.stroke_limit.colour"),
        (
            {"table": {"hs": [1, 2], "tp": [5, 10], "generator_damping": [[1, 1, 1], [1, 1, 1]]}},
            None,
            "control.table",
        ),
        (
            {"table": {"hs": [1, 2], "tp": [5, 10], "generator_damping": [[1, 1], [1, -1]]}},
            None,
            "control.table",
        ),
        (
            {"table": {"hs": [2, 1], "tp": [5, 10], "generator_damping": [[1, 1], [1, 1]]}},
            None,
            "control.table",
        ),
        ({"table": {"hs": [1, 2], "tp": [5, 10]}}, None, "control.table"),
        ({"latching_hold": "table"}, None, "control"),
        (
            {"table": {"hs": [1, 2], "tp": [5, 10], "latching_duration": [[1, 1], [1, 1]]}},
            None,
            "control",
        ),
        ({"max_hold": 2.0}, None, "control"),
        (
            {"latching_hold": "period_rule"},
            lambda d: d["latching"].update(rule="force"),
            "control",
        ),
        ({"table": {"file": "no_such_table.csv"}}, None, "control.table.file"),
    ],
)
def test_bad_control_input_is_one_line_naming_the_field(control, edit, field):
    with pytest.raises(InputError) as info:
        _case(control, edit)
    message = str(info.value)
    assert message.startswith(field) and "\n" not in message


def test_a_state_outside_the_table_is_an_error_naming_it():
    cfg = _case(
        {
            "table": {
                "hs": [0.5, 2.0],
                "tp": [4.0, 16.0],
                "generator_damping": [[0.7, 0.7], [0.7, 0.7]],
            }
        }
    )
    with pytest.raises(InputError, match=r"^control\.table = 'Hs = 3 m, Tp = 9 s'.*outside"):
        model_from_config(cfg, _state(cfg, 3.0, 9.0))


def test_bad_table_file_content_names_the_file(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("hs,tp,generator_damping\n1,5,0.7\n2,5,0.7\n1,10,0.7\n")  # a node missing
    with pytest.raises(InputError, match=r"^control\.table\.file.*every \(hs, tp\) node"):
        _case({"table": {"file": str(bad)}})
    unknown = tmp_path / "unknown.toml"
    unknown.write_text("hs = [1, 2]\ntp = [5, 10]\nvalve_colour = [[1, 1], [1, 1]]\n")
    with pytest.raises(InputError, match=r"^control\.table\.file.*unknown settings"):
        _case({"table": {"file": str(unknown)}})


def test_cli_reports_bad_control_in_one_line(tmp_path, capsys):
    case = short_case(EXAMPLE, tmp_path, drop=CONTROL_TABLES)
    case.write_text(case.read_text() + '\n[control]\nlatching_hold = "sometimes"\n')
    assert main(["run", str(case), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert "control.latching_hold" in err and len(err.splitlines()) == 1


def test_example_file_runs_its_control(tmp_path):
    example = Path(EXAMPLES / "wec_sphere_control.toml")
    out = tmp_path / "out"
    assert main(["run", str(short_case(example, tmp_path)), "-o", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["control"]["latching_hold"] == "period_rule"
    assert s["control"]["stroke_limit"] is not None


def test_sweep_applies_the_control_in_every_state(tmp_path):
    """A three-state sweep: each state's record holds its own period-rule hold and settings."""
    from wearlife.sweep.states import sweep_sea_states
    from wearlife.waves.scatter import ScatterDiagram

    cfg = _case(
        {"latching_hold": "period_rule", "stroke_limit": RULE},
        duration=300.0,
        window=(50.0, 300.0),
        edit=_with_stops,
    )
    diagram = ScatterDiagram(
        hs=[1.0, 2.0, 3.0],
        period=[7.0, 12.0, 10.0],
        period_kind="Tp",
        probability=np.array([0.5, 0.3, 0.2]),
    )
    swept = sweep_sea_states(state_model, cfg, diagram, tmp_path / "s", seed=5, progress=False)
    coeffs, mass = _hydro(cfg)
    tn = _natural_period_fixed_point(coeffs, mass)
    kappa = 2.0 * TUNED_HOLD / (float(convert_period(9.0, "T1", "Tp")) - tn)
    holds = [r.extras["control.latching_duration"] for r in swept.results]
    assert holds[0] == pytest.approx(kappa * (7.0 - tn) / 2.0, rel=1e-6)
    assert holds[1] == pytest.approx(kappa * (12.0 - tn) / 2.0, rel=1e-6)
    assert holds[2] == 0.0  # Hs 3 m, Tp 10 s: over the stroke target, latching off
    assert [r.extras["control.stroke_limited"] for r in swept.results] == [0.0, 0.0, 1.0]
    assert swept.results[2].extras["latched_fraction"] == 0.0


def test_latching_off_keeps_the_period_rule_idle_and_a_regular_wave_runs_as_given():
    """With latching off the hold rule sets nothing; a regular wave or still water (no Hs, Tp)
    runs the case's [latching] and [pto] as given, with a warning, instead of an error."""
    rules = {"latching_hold": "period_rule", "stroke_limit": RULE}
    off = _case(rules, lambda d: d["latching"].update(enabled=False))
    state = model_from_config(off, _state(off, 3.0, 10.0))
    assert not state.latching.enabled and state.control.latching_duration == 0.0
    cfg = _case(rules)
    regular = cfg.sea_state.model_copy(
        update={"kind": "regular", "height": 1.0, "period": 8.0, "ramp": 20.0}
    )
    with pytest.warns(UserWarning, match=r"^\[control\].*regular run uses \[latching\]"):
        model = model_from_config(cfg, regular)
    assert model.control is None
    assert model.latching.duration == BASE["latching"]["duration"] and model.latching.enabled
    assert model.pto.generator.damping == BASE["pto"]["generator"]["damping"]
