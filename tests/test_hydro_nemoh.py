"""NEMOH run folders, and the capytaine files of a cylinder and of the OSWEC, load.

The NEMOH RM3 run (``../shared/reference/bem/nemoh_rm3``, NEMOH v3.0.2, rho = 1000) against
the WAMIT RM3 file at the same rho, over 0.3-1.5 rad/s (below the NEMOH mesh's irregular
frequencies, which start near 1.7 rad/s: no lid):

* float heave: A within 2.5 %, B within 3 %, abs(X) within 2 %, phase within 2 deg; float
  pitch A and B within 2 %, float surge A within 2 %, B within 4 % (of each curve's maximum);
* excitation phases of every heave DOF within 2 deg (the exp(-i omega t) -> exp(+i omega t)
  conjugation);
* the spar's heave differs as capytaine's does (its plate: A and abs(X) 20-40 % higher);
* the run's per-body hydrostatics are those of the whole mesh: C33 and the displacement of
  each body equal the sum of the WAMIT float and spar values (0.1 %).
"""

from pathlib import Path

import numpy as np
import pytest

from wearlife.errors import InputError
from wearlife.hydro.dataset import UnsolvedFrequencyWarning
from wearlife.hydro.load import load_hydrodynamics

WAMIT = Path(__file__).resolve().parent / "data" / "rm3_wamit.out"
_BEM = (
    Path(__file__).resolve().parents[2] / "shared" / "reference" / "bem",
    Path("/work/shared/reference/bem"),
)
BAND = np.linspace(0.3, 1.5, 60)


def _bem(name: str) -> Path:
    for folder in _BEM:
        if (folder / name).exists():
            return folder / name
    pytest.skip(f"shared BEM file {name} not on this machine")


def _curve(ds, var, rad, inf):
    return np.interp(BAND, ds["omega"].values, ds[var].sel(radiating_dof=rad, influenced_dof=inf))


def _excitation(ds, dof):
    x = ds["excitation_force"].isel(wave_direction=0).sel(influenced_dof=dof).values
    w = ds["omega"].values
    return np.interp(BAND, w, x.real) + 1j * np.interp(BAND, w, x.imag)


def _error(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="module")
def pair():
    return load_hydrodynamics(_bem("nemoh_rm3")), load_hydrodynamics(WAMIT, rho=1000.0)


@pytest.mark.parametrize(
    ("dof", "var", "bound"),
    [
        ("float__Heave", "added_mass", 0.025),
        ("float__Heave", "radiation_damping", 0.03),
        ("float__Pitch", "added_mass", 0.02),
        ("float__Pitch", "radiation_damping", 0.02),
        ("float__Surge", "added_mass", 0.02),
        ("float__Surge", "radiation_damping", 0.04),
    ],
)
def test_nemoh_float_radiation_matches_wamit(pair, dof, var, bound):
    nemoh, wamit = pair
    assert _error(_curve(nemoh, var, dof, dof), _curve(wamit, var, dof, dof)) < bound


def test_nemoh_excitation_matches_wamit(pair):
    nemoh, wamit = pair
    xn, xw = _excitation(nemoh, "float__Heave"), _excitation(wamit, "float__Heave")
    assert _error(np.abs(xn), np.abs(xw)) < 0.02
    for dof in ("float__Heave", "spar__Heave", "float__Pitch"):
        xn, xw = _excitation(nemoh, dof), _excitation(wamit, dof)
        assert np.max(np.abs(np.degrees(np.angle(xn / xw)))) < 2.0


def test_nemoh_spar_and_hydrostatics_as_documented(pair):
    nemoh, wamit = pair
    d = "spar__Heave"
    ratio = _curve(nemoh, "added_mass", d, d) / _curve(wamit, "added_mass", d, d)
    assert 1.2 < ratio.min() and ratio.max() < 1.4
    pick = {"radiating_dof": "float__Heave", "influenced_dof": "float__Heave"}
    c33 = float(nemoh["hydrostatic_stiffness"].sel(pick))
    both = sum(
        float(wamit["hydrostatic_stiffness"].sel(radiating_dof=k, influenced_dof=k))
        for k in ("float__Heave", "spar__Heave")
    )
    assert c33 == pytest.approx(both, rel=1e-3)
    assert float(nemoh["mass"].sel(body="float")) == pytest.approx(
        float(wamit["mass"].sum()), rel=1e-3
    )
    assert nemoh.attrs["code"] == "NEMOH" and nemoh.attrs["rho"] == 1000.0


def test_nemoh_cal_path_and_bad_folder(tmp_path):
    folder = _bem("nemoh_rm3")
    ds = load_hydrodynamics(folder / "Nemoh.cal", body="spar")
    assert list(ds["body"].values) == ["spar"]
    with pytest.raises(InputError, match=r"no Nemoh\.cal"):
        load_hydrodynamics(tmp_path)


@pytest.mark.parametrize(
    ("name", "bodies", "dropped"),
    [
        ("cylinder_capytaine.nc", ["floating_cylinder"], 1),
        ("oswec_capytaine.nc", ["oswec_flap", "oswec_base_shift"], 3),
    ],
)
def test_capytaine_cylinder_and_oswec_load(name, bodies, dropped):
    with pytest.warns(UnsolvedFrequencyWarning, match=f"{dropped} frequencies"):
        ds = load_hydrodynamics(_bem(name))
    assert list(ds["body"].values) == bodies
    assert ds.sizes["radiating_dof"] == 6 * len(bodies)
    assert np.all(np.isfinite(ds["added_mass"].values))
