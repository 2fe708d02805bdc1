"""Nonlinear sphere hydrostatics as a WEC component (wearlife.wec.hydrostatics).

* its stored potential U(s) = -int_0^s dF equals adaptive quadrature of the correction
  force (also beyond |s| = r, where the sphere leaves or is under the water);
* free decay of the r = 5 m sphere (IEA OES Task 10 cases, Wendt et al. 2019): from 1 m the
  nonlinear period is within 1 % of the linear one; from 1, 3 and 5 m the core (BDF2,
  dt 0.005 s) agrees with the independent scipy DOP853 harness (dynamics/free_decay.py, same
  physics) within 0.1 % in the first two periods; the energy budget closes < 1e-3;
* in a small regular wave (H = 0.2 m) the nonlinear case's heave equals the linear one
  within 0.5 % (the correction is O(s^3)), and in a large one (H = 5 m) its budget, with the
  wave's work on the correction as an input, closes < 1 %;
* the case refuses the option for a BEM-file body.
"""

import copy
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate

from wearlife.cases import run_case
from wearlife.config import parse_case
from wearlife.constants import RHO_SEAWATER, G
from wearlife.dynamics.free_decay import _crossings, sphere_free_decay
from wearlife.errors import InputError
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.nonlinear_hydrostatics import sphere_hydrostatic_correction
from wearlife.hydro.state_space import fit_radiation_state_space
from wearlife.wec.body import Body
from wearlife.wec.hydrostatics import SphereHydrostatics, correction_potential
from wearlife.wec.model import WecMachine, simulate

ROOT = Path(__file__).resolve().parents[1]
LINEAR = tomllib.loads((ROOT / "examples" / "wec_linear.toml").read_text())
R = 5.0
DURATION = 30.0


def test_potential_is_the_integral_of_the_force():
    for s in (-9.0, -5.0, -3.2, -0.7, 0.4, 2.5, 5.0, 7.5):
        ref = -integrate.quad(
            lambda x: float(sphere_hydrostatic_correction(R, x, RHO_SEAWATER, G)),
            0.0,
            s,
            points=[p for p in (-R, R) if min(0, s) < p < max(0, s)] or None,
            epsabs=0.0,
            epsrel=1e-12,
        )[0]
        assert correction_potential(R, s, RHO_SEAWATER, G) == pytest.approx(ref, rel=1e-10)


def _decay(x0, nonlinear, dt=0.005):
    coeffs = hemisphere(R)
    rad = fit_radiation_state_space(coeffs, 6)
    body = Body.heave_from_fit(mass=displaced_mass(R), coeffs=coeffs, rad=rad)
    parts = (SphereHydrostatics.still_water(R, DURATION),) if nonlinear else ()
    machine = WecMachine(body=body, components=parts)
    return simulate(machine, duration=DURATION, dt=dt, output_dt=0.01, initial_position=x0)


def _periods(res):
    return np.diff(_crossings(res.time, res.position))[:2]


def test_small_release_nonlinear_equals_linear_period():
    lin, nl = _periods(_decay(1.0, False)), _periods(_decay(1.0, True))
    assert nl[0] == pytest.approx(lin[0], rel=0.01)
    assert nl[0] > lin[0]  # softening spring: F = -C z (1 - z^2 / 3 r^2)


@pytest.mark.parametrize("x0", [1.0, 3.0, 5.0])
def test_core_matches_harness(x0):
    res = _decay(x0, True)
    ref = sphere_free_decay(R, x0, hydrostatics="nonlinear", duration=DURATION)
    np.testing.assert_allclose(_periods(res), ref.periods[:2], rtol=1e-3)
    assert res.position.min() == pytest.approx(ref.position.min(), rel=1e-3)
    assert abs(res.energy_balance()["relative_residual"]) < 1e-3


def _regular(tmp_path, height, hydrostatics):
    data = copy.deepcopy(LINEAR)
    data.pop("wear")
    data["sea_state"] = {
        "kind": "regular",
        "height": height,
        "period": 7.0,
        "ramp": 20.0,
        "duration": 80.0,
    }
    data["buoy"]["hydrostatics"] = hydrostatics
    data["pto"]["damping"] = 2.0e5
    path = tmp_path / "case.toml"
    path.write_text("")
    return run_case(parse_case(data, path))


def test_small_wave_is_linear_and_large_wave_budget_closes(tmp_path):
    x = {
        h: _regular(tmp_path, 0.2, h).datasets["timeseries"]["position"].values[-300:]
        for h in ("linear", "nonlinear")
    }
    assert np.abs(x["nonlinear"]).max() == pytest.approx(np.abs(x["linear"]).max(), rel=5e-3)
    big = _regular(tmp_path, 5.0, "nonlinear")
    assert np.abs(big.datasets["timeseries"]["position"].values).max() > 2.0
    assert abs(big.summary["energy_balance_residual"]) < 0.01


def test_nonlinear_needs_the_hemisphere_table(tmp_path):
    data = copy.deepcopy(LINEAR)
    data["buoy"].update(hydrostatics="nonlinear", hydrodynamics="sphere.out")
    data["buoy"].pop("radius")  # (a file's body has no radius: that check comes first)
    path = tmp_path / "case.toml"
    path.write_text("")
    with pytest.raises(InputError, match=r"^buoy\.hydrostatics = 'nonlinear': .*hemisphere"):
        parse_case(data, path)
