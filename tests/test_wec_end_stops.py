"""End stops as a WEC component (wearlife.wec.end_stops) in the core and in the case kinds.

* the sphere released from 3 m (nonlinear hydrostatics) onto a lower stop at -1.5 m (the
  harness case of docs/large_motion.md): the core (BDF2) agrees with the independent
  scipy DOP853 harness (dynamics/free_decay.py, the contact mode held between located
  crossings) in the trough, the stop loss and the contact count; its energy budget closes
  to < 1 %; trough and loss converge with the step (second order: the Hunt-Crossley force
  is continuous at engagement);
* a ``wec_linear`` regular wave whose heave exceeds the stroke without end stops is held
  by them, with contacts counted and the budget closed < 1 %; without ``[end_stops]`` the
  case has no end-stop component (bundled results unchanged, test_wec_baseline.py);
* the ``wec`` kind with ``[end_stops]`` engaging runs with a closed budget.
"""

import copy
import tomllib
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case
from wearlife.config import parse_case
from wearlife.dynamics.end_stops import EndStops, count_contacts
from wearlife.dynamics.free_decay import sphere_free_decay
from wearlife.errors import InputError
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.state_space import fit_radiation_state_space
from wearlife.wec.body import Body
from wearlife.wec.end_stops import CUSHION_LENGTH, EndStopsComponent
from wearlife.wec.hydrostatics import SphereHydrostatics
from wearlife.wec.model import WecMachine, simulate

ROOT = Path(__file__).resolve().parents[1]
LINEAR = tomllib.loads((ROOT / "examples" / "wec_linear.toml").read_text())
WEC = tomllib.loads((ROOT / "src" / "wearlife" / "data" / "wec_sphere.toml").read_text())
R = 5.0
DURATION = 40.0
STOPS = EndStops(lower=-1.5, upper=3.0, law="hunt_crossley", damping=0.5)


def _sphere_body(order=6):
    coeffs = hemisphere(R)
    rad = fit_radiation_state_space(coeffs, order)
    return Body.heave_from_fit(mass=displaced_mass(R), coeffs=coeffs, rad=rad)


def _decay(stops, dt, x0=3.0):
    parts = (SphereHydrostatics.still_water(R, DURATION),)
    if stops is not None:
        parts = (EndStopsComponent(stops=stops), *parts)
    machine = WecMachine(body=_sphere_body(), components=parts)
    return simulate(machine, duration=DURATION, dt=dt, output_dt=0.01, initial_position=x0)


@pytest.fixture(scope="module")
def harness():
    return sphere_free_decay(R, 3.0, duration=DURATION, end_stops=STOPS)


@pytest.fixture(scope="module")
def decays():
    return {dt: _decay(STOPS, dt) for dt in (0.01, 0.005, 0.0025)}


def test_core_matches_harness_and_budget_closes(harness, decays):
    res = decays[0.005]
    budget = res.energy_balance()
    loss = budget["losses"]["end_stop_loss"]
    assert loss > 0.3e6  # the stop engages and dissipates (J)
    assert abs(budget["relative_residual"]) < 0.01
    assert abs(res.position.min() - harness.position.min()) < 2e-3
    assert loss == pytest.approx(harness.end_stop_energy, rel=0.01)
    core = count_contacts(res.time, res.position, res.velocity, STOPS)
    ref = count_contacts(harness.time, harness.position, harness.velocity, STOPS)
    assert core.count == ref.count >= 1
    np.testing.assert_allclose(core.impact_speed, ref.impact_speed, rtol=0.01)
    np.testing.assert_allclose(core.peak_force, ref.peak_force, rtol=0.01)


def test_converges_with_step(decays):
    trough = {dt: r.position.min() for dt, r in decays.items()}
    e1 = abs(trough[0.01] - trough[0.005])
    e2 = abs(trough[0.005] - trough[0.0025])
    assert e1 > 0.0
    assert e2 < 0.4 * e1  # better than first order (0.5)


def test_stop_holds_the_trough():
    free = _decay(None, 0.01)
    held = _decay(STOPS, 0.01)
    assert free.position.min() < STOPS.lower - 1.0  # -2.57 m without the stop
    assert held.position.min() > STOPS.lower - 0.5  # penetration below 0.5 m


def _linear_case(tmp_path, end_stops):
    data = copy.deepcopy(LINEAR)
    data.pop("wear")
    data["sea_state"] = {
        "kind": "regular",
        "height": 4.0,
        "period": 4.5,
        "ramp": 20.0,
        "duration": 80.0,
    }
    data["pto"]["damping"] = 0.0
    data["solver"]["output_dt"] = 0.01
    if end_stops is not None:
        data["end_stops"] = end_stops
    path = tmp_path / "case.toml"
    path.write_text("")
    return run_case(parse_case(data, path))


def test_wec_linear_stroke_held_and_contacts_counted(tmp_path):
    free = _linear_case(tmp_path, None)
    x_free = free.datasets["timeseries"]["position"].values
    assert "end_stops" not in free.summary
    assert np.abs(x_free).max() > 3.0  # beyond seed 1's half-stroke without stops
    held = _linear_case(tmp_path, {})
    x = held.datasets["timeseries"]["position"].values
    es = held.summary["end_stops"]
    assert (es["lower"], es["upper"], es["law"]) == (-2.5, 2.5, "hunt_crossley")
    assert np.abs(x).max() < 3.0  # held within the stroke
    assert es["end_stop_contacts"] >= 4
    assert es["end_stop_peak_force"] > 1e5
    assert abs(held.summary["energy_balance_residual"]) < 0.01


def test_wec_case_with_end_stops(tmp_path):
    data = copy.deepcopy(WEC)
    for name in ("long_term", "reliability", "control"):  # control: for irregular seas
        data.pop(name, None)
    data["sea_state"] = {"kind": "still_water", "duration": 20.0}
    data["buoy"]["initial_position"] = 2.8
    data["latching"]["enabled"] = False
    data["end_stops"] = {"upper": 2.0}
    path = tmp_path / "case.toml"
    path.write_text("")
    res = run_case(parse_case(data, path))
    es = res.summary["end_stops"]
    # default lower stop: the cylinder's half-stroke less the cushion length
    assert es["lower"] == -(0.5 * data["pto"]["cylinder"]["stroke"] - CUSHION_LENGTH)
    assert es["end_stop_contacts"] >= 1
    assert es["end_stop_dissipated_energy"] > 0.0
    assert abs(res.summary["energy"]["balance_residual"]) < 0.01


def test_bad_end_stops_named(tmp_path):
    data = copy.deepcopy(LINEAR)
    data["end_stops"] = {"lower": 1.0, "upper": -1.0}
    path = tmp_path / "case.toml"
    path.write_text("")
    with pytest.raises(
        InputError, match=r"^end_stops\.lower = 1\.0: must be < end_stops\.upper = -1 m"
    ):
        parse_case(data, path)
