"""Sensitivity study of the fire-ring wear (sweep.diesel_sensitivity), on a fast variant of
the bundled case: 2 degree crank step, no profile feedback."""

import math
import tomllib
from pathlib import Path

import pytest

from wearlife.config import parse_case
from wearlife.sweep.diesel_sensitivity import VARIANTS, sensitivity

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"


@pytest.fixture(scope="module")
def table():
    data = tomllib.loads(CASE.read_text())
    data["simulation"]["crank_angle_step"] = math.radians(2.0)
    data["wear"]["feedback"] = False
    return sensitivity(parse_case(data, CASE), data=data)


def test_every_variant_runs_and_has_a_finite_life(table):
    assert list(table["variants"]) == [v.name for v in VARIANTS]
    for rows in table["variants"].values():
        assert set(rows) == set(table["case"])
        for row in rows.values():
            assert row["worn_width"] > 0.0 and row["life_hours"] is not None
    assert table["max_width_ratio"] >= 1.0


def test_floor_share_does_not_move_the_new_face_law(table):
    # without feedback the continuous law is the thesis's law on the new face, whatever phi
    for name in ("floor share 0.25", "floor share 0.75"):
        for row in table["variants"][name].values():
            assert row["width_ratio"] == pytest.approx(1.0, rel=1e-12)


def test_mixed_regime_bounds_move_the_wear_the_expected_way(table):
    # a wider mixed regime (lambda_h up, lambda_b up, rougher bore) charges more friction work
    v = table["variants"]
    for rpm in table["case"]:
        assert v["lambda_h + 1"][rpm]["width_ratio"] > 1.0 > v["lambda_h - 1"][rpm]["width_ratio"]
        assert v["lambda_b 2"][rpm]["width_ratio"] > 1.0 > v["lambda_b 0.5"][rpm]["width_ratio"]
        assert (
            v["bore roughness x1.25"][rpm]["width_ratio"]
            > 1.0
            > v["bore roughness x0.75"][rpm]["width_ratio"]
        )
