"""End stops on the PTO stroke of a two-body WEC (EndStopsComponent mounted between two DOFs).

* its kernel puts +f on the first DOF and -f on the second, f the contact law's force at the
  relative position and velocity (Newton's third law);
* the hydraulic RM3 (examples/rm3_hydraulic.toml) shortened to 300 s with its cylinder cut to
  2.4 m: without ``[end_stops]`` the stroke passes the half stroke, with them it stays inside;
  contacts are counted on the relative motion, the budget (with the stop loss) closes < 1 %,
  the stop forces on float and spar are equal and opposite, and a sweep state reports the
  run's contacts as extras;
* the linear RM3 (examples/rm3_linear.toml) with explicit stops inside its stroke amplitude
  is held, with contacts and a closed budget;
* bad ``[end_stops]`` input is one InputError naming the field.
"""

from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case, wec_bodies
from wearlife.config import parse_case
from wearlife.dynamics.end_stops import EndStops, end_stop_force
from wearlife.errors import InputError
from wearlife.waves.scatter import SeaState
from wearlife.wec.end_stops import CUSHION_LENGTH, EndStopsComponent, end_stops_kernel
from wearlife.wec.model import simulate

ROOT = Path(__file__).resolve().parents[1]
HYDRAULIC = ROOT / "examples" / "rm3_hydraulic.toml"
LINEAR = ROOT / "examples" / "rm3_linear.toml"
STOPS = EndStops(lower=-1.5, upper=3.0, law="hunt_crossley", damping=0.5)
STROKE = 2.4  # m: the design sea's largest stroke (~1.3 m here) passes the half stroke 1.2 m
SEED = 2026  # the example's phases: the swept state below is its [sea_state]
LONG_TERM = {"duration": 300.0, "stats_window": [100.0, 300.0], "seed": SEED}
STATE = SeaState(hs=2.5, period=8.0, period_kind="Tp")


@pytest.mark.parametrize(("xa", "xb", "va", "vb"), [(2.0, -1.5, 0.3, -0.4), (-1.0, 1.0, -1, 2)])
def test_kernel_forces_are_equal_and_opposite(xa, xb, va, vb):
    """n = 3 DOFs, stops between DOF 2 and DOF 0; DOF 1 untouched."""
    n = 3
    comp = EndStopsComponent(stops=STOPS, dof="c", other="a")
    body = type("B", (), {"dof_index": lambda self, d: "abc".index(d)})()
    p = comp.parameters(body)
    aux = np.zeros(3 * n + 3)
    aux[[2, 0, n + 2, n]] = xa, xb, va, vb
    aux[2 * n : 3 * n] = 5.0  # forces of other components, kept
    end_stops_kernel(0.0, np.zeros(0), p, np.zeros(0), aux, n, 0, 0, 3 * n)
    lower, upper, k, c, expo, law = STOPS.kernel_args()
    f, _ = end_stop_force(xa - xb, va - vb, lower, upper, k, c, expo, int(law))
    assert f != 0.0
    assert aux[2 * n + 2] - 5.0 == pytest.approx(f, rel=1e-14)
    assert aux[2 * n + 0] - 5.0 == pytest.approx(-f, rel=1e-14)
    assert aux[2 * n + 1] == 5.0
    assert aux[3 * n] == pytest.approx(f, rel=1e-14)
    assert aux[[2, 0, n + 2, n]].tolist() == [xa, xb, va, vb]  # motion restored


def _data(path=HYDRAULIC, end_stops=None, stroke=STROKE, **tables) -> dict:
    """The example shortened to the sweep's 300 s (the swept state is the example's sea)."""
    data = tomllib.loads(path.read_text())
    data["sea_state"].update(duration=LONG_TERM["duration"], stats_window=LONG_TERM["stats_window"])
    if "cylinder" in data["pto"]:
        data["pto"]["cylinder"]["stroke"] = stroke
    data["long_term"] = data.get("long_term", {}) | LONG_TERM
    if end_stops is not None:
        data["end_stops"] = end_stops
    data.update(tables)
    return data


def _run(**kw):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = run_case(parse_case(_data(**kw), HYDRAULIC))
    return result, [str(w.message) for w in caught]


@pytest.fixture(scope="module")
def free():
    return _run()


@pytest.fixture(scope="module")
def held():
    return _run(end_stops={})


def test_stops_hold_the_stroke(free, held):
    half = 0.5 * STROKE
    stroke = free[0].summary["motion"]["stroke"]
    assert stroke["max_abs"] > half and stroke["beyond_half_stroke_fraction"] > 0
    assert any("no end stops" in m for m in free[1])
    assert "end_stops" not in free[0].summary
    stroke = held[0].summary["motion"]["stroke"]
    assert stroke["max_abs"] < half and stroke["beyond_half_stroke_fraction"] == 0
    assert not any("half stroke" in m for m in held[1])
    stops = held[0].summary["end_stops"]
    assert stops["upper"] == pytest.approx(half - CUSHION_LENGTH)
    assert stops["lower"] == pytest.approx(-(half - CUSHION_LENGTH))
    assert stops["end_stop_contacts"] >= 2
    assert stops["end_stop_max_impact_speed"] > 0.1


def test_budget_closes_with_the_stop_loss(held):
    budget = held[0].summary["energy_balance"]
    loss = budget["losses_J"]["end_stop_loss"]
    assert loss > 1e-3 * budget["input_J"]  # the stops do work
    assert abs(budget["relative_residual"]) < 0.01
    # the contacts counted on the sampled stroke dissipate the budget's stop loss
    assert held[0].summary["end_stops"]["end_stop_dissipated_energy"] == pytest.approx(
        loss, rel=0.05
    )


def test_stop_forces_on_float_and_spar_are_equal_and_opposite():
    loaded = parse_case(_data(end_stops={}), HYDRAULIC)
    model = wec_bodies.model_from_config(loaded.config)
    r = simulate(model.machine, duration=200.0, dt=0.01, output_dt=0.05)
    piston = r.output("pto.oil_force") - r.output("pto.friction_force")
    on_float = r.output("float__Heave.component_force") - piston
    on_spar = r.output("spar__Heave.component_force") + piston
    stop = r.output("end_stops.force")
    scale = np.max(np.abs(stop))
    assert scale > 1e5
    np.testing.assert_allclose(on_float, stop, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(on_spar, -stop, rtol=0, atol=1e-9 * scale)
    xr = r.output("float__Heave.position") - r.output("spar__Heave.position")
    inside = (xr > model.stops.lower) & (xr < model.stops.upper)
    assert np.all(stop[inside] == 0.0)
    assert np.all(stop[xr > model.stops.upper] <= 0.0)  # resists the relative motion
    assert np.all(stop[xr < model.stops.lower] >= 0.0)


def test_sweep_state_reports_the_contacts(held):
    cfg = parse_case(_data(end_stops={}), HYDRAULIC).config
    result = wec_bodies.state_model(STATE, SEED, cfg)
    stops = held[0].summary["end_stops"]
    for key in ("end_stop_contacts", "end_stop_peak_force", "end_stop_max_impact_speed"):
        assert result.extras[key] == stops[key], key


def test_linear_pto_stops_at_the_given_stroke():
    """rm3_linear's regular wave (stroke amplitude ~0.88 m) with stops at +/- 0.5 m."""
    data = tomllib.loads(LINEAR.read_text())
    free = run_case(parse_case(data, LINEAR)).summary
    held = run_case(parse_case(data | {"end_stops": {"lower": -0.5, "upper": 0.5}}, LINEAR))
    held = held.summary
    assert free["motion"]["stroke"]["max_abs"] > 0.5
    assert held["motion"]["stroke"]["max_abs"] < free["motion"]["stroke"]["max_abs"]
    assert held["end_stops"]["end_stop_contacts"] >= 2
    assert held["energy_balance"]["losses_J"]["end_stop_loss"] > 0
    assert abs(held["energy_balance"]["relative_residual"]) < 0.01


@pytest.mark.parametrize(
    ("path", "end_stops", "field"),
    [
        (LINEAR, {"upper": 1.0}, "end_stops.lower"),
        (LINEAR, {"lower": -1.0}, "end_stops.upper"),
        (HYDRAULIC, {"upper": 1.5}, "end_stops.upper"),
        (HYDRAULIC, {"lower": -2.0, "upper": 0.5}, "end_stops.lower"),
        (HYDRAULIC, {"stiffness": -1.0}, "end_stops.stiffness"),
    ],
)
def test_bad_input_is_one_input_error(path, end_stops, field):
    data = tomllib.loads(path.read_text()) | {"end_stops": end_stops}
    if "cylinder" in data["pto"]:
        data["pto"]["cylinder"]["stroke"] = STROKE
    with pytest.raises(InputError, match=field.replace(".", r"\.")) as err:
        parse_case(data, path)
    assert "\n" not in str(err.value)
