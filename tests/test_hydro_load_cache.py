"""A BEM file read again comes from memory: the same dataset, an independent copy, and a
changed file (same path, new content) is read anew."""

import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from wearlife.hydro import load
from wearlife.hydro.load import load_hydrodynamics

DATA = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data"
TESTS_DATA = Path(__file__).resolve().parent / "data"


def test_a_second_read_is_the_same_dataset_and_a_copy(tmp_path):
    path = tmp_path / "flap.nc"
    shutil.copy(DATA / "oswec_flap_capytaine.nc", path)
    first = load_hydrodynamics(path)
    first["added_mass"].values[:] = -1.0  # a caller's edit must not reach the next read
    second = load_hydrodynamics(path)
    again = load_hydrodynamics(path, rho=2 * float(second.attrs["rho"]))
    assert (second["added_mass"].values > -1.0).any()
    xr.testing.assert_identical(second, load.read_capytaine(path))
    assert np.allclose(again["added_mass"].values, 2 * second["added_mass"].values, rtol=1e-12)


def test_a_changed_file_is_read_anew(tmp_path):
    path = tmp_path / "hydro.nc"
    shutil.copy(DATA / "oswec_flap_capytaine.nc", path)
    before = load_hydrodynamics(path)
    shutil.copy(TESTS_DATA / "rm3_capytaine.nc", path)
    after = load_hydrodynamics(path)
    assert list(after["body"].values) != list(before["body"].values)
    xr.testing.assert_identical(after, load.read_capytaine(path))


def test_wamit_reads_are_kept_per_density():
    low = load_hydrodynamics(DATA / "rm3_wamit.out", rho=1000.0)
    high = load_hydrodynamics(DATA / "rm3_wamit.out", rho=1025.0)
    ratio = high["added_mass"].values[-1, 2, 2] / low["added_mass"].values[-1, 2, 2]
    assert ratio == pytest.approx(1.025, rel=1e-12)
