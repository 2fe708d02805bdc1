"""Live BEM with capytaine (the ``hydro`` extra; skipped without it).

* the hemisphere r = 5 m solved by capytaine (rotation-symmetric mesh, 16 panels on the
  meridian, lid against irregular frequencies) agrees with the shipped table within 2 % in
  A, B and abs(X) at 0.3-2 rad/s;
* ``wearlife hydro import --mesh`` on a sphere mesh written as a WAMIT ``.gdf`` file solves
  heave (cut at the still-water plane, no lid), fits the radiation kernel on its band and
  writes the coefficients, which agree with the table within 5 % over 0.3-1.5 rad/s
  (the coarse 24 x 12 panel sphere; irregular frequencies above).
"""

import json
import math

import numpy as np
import pytest
import xarray as xr

from wearlife.cli import main
from wearlife.hydro.coefficients import hemisphere

cpt = pytest.importorskip("capytaine")


def test_live_hemisphere_matches_table_within_2_percent():
    from wearlife.hydro import bem

    table = hemisphere(5.0)
    w = np.array([0.3, 0.6, 0.9, 1.2, 1.5, 2.0])
    live = bem.heave_coefficients(
        bem.truncated_sphere(5.0, 5.0, 16), w, waterplane_area=math.pi * 25.0
    )
    a, b, f = table.at(w)
    np.testing.assert_allclose(live.added_mass, a, rtol=0.02)
    np.testing.assert_allclose(live.damping, b, rtol=0.02)
    np.testing.assert_allclose(np.abs(live.excitation), np.abs(f), rtol=0.02)


def _write_gdf(path, mesh):
    vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    lines = ["sphere r = 5 m", "1.0 9.81", "0 0", str(len(faces))]
    lines += [" ".join(f"{x:.9g}" for x in vertices[k]) for face in faces for k in face]
    path.write_text("\n".join(lines) + "\n")


def test_hydro_import_mesh_runs_live_bem(tmp_path):
    gdf = tmp_path / "sphere.gdf"
    _write_gdf(gdf, cpt.mesh_sphere(radius=5.0, center=(0, 0, 0), resolution=(12, 24)))
    out = tmp_path / "out"
    # no lid: the irregular frequencies start near 2 rad/s, so the fit stops at 1.8 rad/s
    args = ["hydro", "import", "--mesh", str(gdf), "--omega-max", "1.8", "-o", str(out)]
    assert main(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["mesh"] == str(gdf)
    assert summary["radiation"]["order"] >= 2
    with xr.open_dataset(out / "coefficients.nc") as ds:
        w = ds["omega"].values
        band = (w >= 0.3) & (w <= 1.5)
        a, b, f = hemisphere(5.0).at(w[band])
        np.testing.assert_allclose(ds["added_mass"].values[band], a, rtol=0.05)
        np.testing.assert_allclose(ds["radiation_damping"].values[band], b, rtol=0.05)
        np.testing.assert_allclose(ds["excitation_magnitude"].values[band], np.abs(f), rtol=0.05)
