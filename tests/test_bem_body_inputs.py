"""A body from a BEM file declares its own geometry: no hemisphere radius, its own drag area.

* ``[buoy] radius`` with ``hydrodynamics`` is one error naming ``buoy``;
* ``drag_coefficient > 0`` with a file needs ``drag_area``; then the drag law's factor is
  1/2 rho C_d S with that S, and the hemisphere's stays 1/2 rho C_d pi r^2;
* ``drag_area`` without a file is an error (the hemisphere's area is pi r^2).
"""

import copy
import math
import tomllib
from pathlib import Path

import pytest

from wearlife.config import parse_case
from wearlife.constants import RHO_SEAWATER
from wearlife.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
SPHERE = ROOT / "tests" / "data" / "sphere_wamit.out"
WEC = tomllib.loads((ROOT / "src" / "wearlife" / "data" / "wec_sphere.toml").read_text())


def _wec(buoy, tmp_path):
    data = copy.deepcopy(WEC)
    data["buoy"] = buoy
    return parse_case(data, tmp_path / "case.toml").config


def test_file_body_drag_uses_its_declared_area(tmp_path):
    cfg = _wec({"hydrodynamics": str(SPHERE), "drag_coefficient": 0.2, "drag_area": 50.0}, tmp_path)
    assert cfg.buoy.drag_factor(RHO_SEAWATER) == pytest.approx(0.5 * RHO_SEAWATER * 0.2 * 50.0)
    hemi = _wec({"radius": 5.0, "drag_coefficient": 0.2}, tmp_path)
    assert hemi.buoy.drag_factor(RHO_SEAWATER) == pytest.approx(
        0.5 * RHO_SEAWATER * 0.2 * math.pi * 25.0
    )


@pytest.mark.parametrize(
    ("buoy", "words"),
    [
        ({"hydrodynamics": str(SPHERE), "radius": 5.0}, "radius"),
        ({"hydrodynamics": str(SPHERE), "drag_coefficient": 0.2}, "drag_area"),
        ({"radius": 5.0, "drag_area": 50.0}, "drag_area"),
    ],
)
def test_borrowed_geometry_is_one_error(tmp_path, buoy, words):
    with pytest.raises(InputError) as err:
        _wec(buoy, tmp_path)
    assert str(err.value.field).startswith("buoy")
    assert words in str(err.value)
    assert "\n" not in str(err.value)
