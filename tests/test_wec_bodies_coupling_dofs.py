"""RM3 in the time domain: the coupling switch and surge-heave-pitch, against the frequency domain.

* ``[hydrodynamics] coupling = false`` drops the float-spar terms in both domains: the
  time-domain steady amplitudes and power then agree with the uncoupled frequency-domain
  solve, and the spar moves about 24 % less than with the coupling (WEC-Sim's ``b2b = 0``);
* the static equilibrium is taken on the DOFs that have stiffness only (surge has none), so
  the 3-DOF RM3 (surge, heave, pitch of both bodies, WEC-Sim's moments of inertia) runs in
  the time domain and agrees with the frequency domain within 0.5 % on float and spar heave,
  stroke and PTO power.
"""

from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case
from wearlife.config import parse_case
from wearlife.errors import InputError
from wearlife.wec.model import static_equilibrium

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "rm3_linear.toml"
MOMENTS = {
    "float": [20907301.0, 21306091.0, 37085481.0],
    "spar": [94419615.0, 94407091.0, 28542225.0],
}


def _run(hydrodynamics=None, dofs=None):
    data = tomllib.loads(EXAMPLE.read_text())
    data["sea_state"].update(ramp=60.0, duration=120.0, stats_window=[80.0, 120.0])
    if hydrodynamics:
        data["hydrodynamics"] = hydrodynamics
    if dofs:
        for body in data["bodies"]:
            body["dofs"] = dofs
            body["moments_of_inertia"] = MOMENTS[body["name"]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the surge and pitch pairs' fit warnings
        return run_case(parse_case(data, EXAMPLE)).summary


def _check_against_frequency_domain(s, rel):
    fd = s["frequency_domain"]
    steady = s["motion"]["steady"]
    for name in ("float", "spar"):
        assert steady["amplitude"][name] == pytest.approx(fd["amplitude"][name], rel=rel)
    assert steady["relative_amplitude"] == pytest.approx(fd["relative_amplitude"], rel=rel)
    assert s["motion"]["pto_power_mean"] == pytest.approx(fd["pto_power_mean"], rel=rel)


def test_coupling_switch_in_both_domains():
    on, off = _run(), _run({"coupling": False})
    assert on["hydro"]["coupling"] is True and off["hydro"]["coupling"] is False
    assert off["frequency_domain"]["coupling"] is False
    assert "float__Heave/spar__Heave" not in off["hydro"]["fit_order"]
    _check_against_frequency_domain(off, 0.005)
    spar_on = on["motion"]["steady"]["amplitude"]["spar"]
    spar_off = off["motion"]["steady"]["amplitude"]["spar"]
    assert 0.70 < spar_off / spar_on < 0.80


@pytest.mark.slow
def test_three_dof_rm3_time_domain_matches_frequency_domain():
    s = _run({"accept_poor_fit": True}, dofs=["Surge", "Heave", "Pitch"])
    assert len(s["hydro"]["dofs"]) == 6
    _check_against_frequency_domain(s, 0.005)


def test_static_equilibrium_leaves_dofs_without_stiffness_at_zero():
    c = np.array([[0.0, 0.0, 0.0], [0.0, 2.0, 1.0], [0.0, 1.0, 3.0]])
    f = np.array([0.0, 1.0, 2.0])
    x = static_equilibrium(c, f, ["Surge", "Heave", "Pitch"])
    np.testing.assert_allclose(c @ x, f, atol=1e-15)
    assert x[0] == 0.0
    with pytest.raises(InputError, match="Surge has no stiffness"):
        static_equilibrium(c, np.array([1.0, 1.0, 2.0]), ["Surge", "Heave", "Pitch"])
