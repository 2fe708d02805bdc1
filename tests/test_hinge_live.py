"""The hinge transformation against capytaine solving with the rotation centre at the hinge.

A coarse box flap (1.8 m x 18 m x 9 m draft, 10.9 m water depth; the ``hydro`` extra, skipped
without it) is solved twice on the same mesh: six rigid modes about the centre of mass, and
the one pitch mode about the hinge. The potential problem is linear in the normal velocity,
so T^T A T, T^T B T and T^T X of the first are the second (within 1e-4: the two solves differ
by ~5e-5 relative, capytaine's own precision on this mesh), and the restoring about the hinge
from the buoyancy and the weight equals capytaine's rigid-body hydrostatic stiffness about the
hinge (its formula holds the weight's lever arm -m g (z_G - z_c)).
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from wearlife.hydro.dataset import bodies
from wearlife.hydro.hinge import HingedBody
from wearlife.hydro.io_capytaine import read_capytaine

cpt = pytest.importorskip("capytaine")

HINGE, COM = (0.0, 0.0, -8.9), (0.0, 0.0, -3.9)
MASS, DRAFT = 127_000.0, 9.0
OMEGA = np.array([0.4, 0.8, 1.2, 1.6])


def _solve(mesh, center, only, path):
    body = cpt.FloatingBody(
        mesh=mesh,
        dofs=cpt.rigid_body_dofs(only=only, rotation_center=center),
        center_of_mass=COM,
        mass=MASS,
        name="flap",
    )
    matrix = xr.Dataset(
        coords={
            "omega": OMEGA,
            "radiating_dof": list(body.dofs),
            "wave_direction": [0.0],
            "water_depth": [10.9],
            "rho": [1000.0],
        }
    )
    ds = cpt.BEMSolver().fill_dataset(matrix, body, n_jobs=1, progress_bar=False)
    cpt.export_dataset(path, ds)
    return read_capytaine(path), body


@pytest.fixture(scope="module")
def solves(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hinge")
    mesh = cpt.mesh_parallelepiped(
        size=(1.8, 18.0, DRAFT), center=(0.0, 0.0, -DRAFT / 2), resolution=(2, 8, 4)
    )
    about_g, body = _solve(mesh, COM, None, folder / "com.nc")
    about_h, _ = _solve(mesh, HINGE, ["Pitch"], folder / "hinge.nc")
    return about_g, about_h, float(body.volume)


def test_transformed_coefficients_equal_the_solve_about_the_hinge(solves):
    about_g, about_h, volume = solves
    flap = HingedBody(
        body=bodies(about_g)[0],
        hinge=HINGE,
        reference_point=COM,
        mass=MASS,
        center_of_mass=COM,
        inertia=1.0e6,
        displaced_volume=volume,
    )
    mine = flap.dataset(about_g)
    for name in ("added_mass", "radiation_damping", "excitation_force"):
        np.testing.assert_allclose(
            mine[name].values.ravel(), about_h[name].values.ravel(), rtol=1e-4, err_msg=name
        )
    assert flap.stiffness(about_g) == pytest.approx(
        float(about_h["hydrostatic_stiffness"].values.ravel()[0]), rel=1e-9
    )
