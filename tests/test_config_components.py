"""``[[components]]`` from a case file: a mooring on the sphere of examples/wec_linear.toml.

* a mooring spring k on the buoy moves it exactly as a PTO spring of the same k does (both
  add k to the hydrostatic stiffness C = rho g pi r^2): to 1e-9 m;
* it changes the motion (the heave natural period moves), so the component is in the run;
* bad ``[[components]]`` input is one InputError naming the field.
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

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "wec_linear.toml"
K = 2.0e5  # N/m, about 0.25 of C = rho g pi r^2 = 7.9e5 N/m


def _data(components=(), stiffness=0.0):
    data = tomllib.loads(EXAMPLE.read_text())
    data["sea_state"] = {
        "kind": "regular",
        "height": 1.0,
        "period": 8.0,
        "ramp": 40.0,
        "duration": 100.0,
        "stats_window": [60.0, 100.0],
    }
    data.pop("wear")
    data["pto"]["stiffness"] = stiffness
    data["components"] = list(components)
    return data


def _position(data):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = run_case(parse_case(data, EXAMPLE))
    return result.datasets["timeseries"]["position"].values


def test_mooring_on_the_sphere_is_a_spring_to_the_sea_bed():
    moored = _position(_data([{"type": "mooring", "on": "buoy", "stiffness": K}]))
    spring = _position(_data(stiffness=K))
    free = _position(_data())
    np.testing.assert_allclose(moored, spring, rtol=0, atol=1e-9)
    assert abs(np.std(moored) / np.std(free) - 1.0) > 0.02


@pytest.mark.parametrize(
    ("table", "match"),
    [
        ({"type": "mooring", "on": "buoy"}, r"^components\.0\.stiffness = '<missing>': required"),
        ({"type": "mooring", "on": "buoy", "stiffness": -1.0}, r"^mooring\.stiffness = -1\.0"),
        ({"type": "mooring", "on": "float", "stiffness": K}, r"^components\.0\.on = 'float'"),
        (
            {"type": "mooring", "on": "buoy", "between": ["buoy", "fixed"], "stiffness": K},
            r"^components\.0 = .*exactly one of on",
        ),
        ({"type": "mooring", "on": "buoy", "mode": "Pitch", "stiffness": K}, r"mode = 'Pitch'"),
    ],
)
def test_bad_component_table_is_one_input_error(table, match):
    with pytest.raises(InputError, match=match):
        parse_case(_data([table]), EXAMPLE)
