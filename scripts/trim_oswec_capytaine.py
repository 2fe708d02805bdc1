"""Make ``src/wearlife/data/oswec_flap_capytaine.nc`` from WEC-Sim's OSWEC capytaine run.

The source is the capytaine 2.3.1 NetCDF of WEC-Sim's oscillating surge flap and its base
(12 DOF, 500 frequencies 0.04-20 rad/s, 10 wave directions 0-pi/2, water depth 10.9 m, modes
about the flap's centre of mass at z = -3.9 m; WEC-Sim project, Apache License 2.0). The
shipped copy keeps what a head-sea flap needs: the flap's six DOFs (the base is held fixed,
its presence stays in the flap's coefficients of the joint solve), the wave direction 0, the
total excitation force (not its Froude-Krylov and diffraction parts), and the 497 solved
frequencies (the three lowest have no coefficient in the source). Usage::

    python scripts/trim_oswec_capytaine.py SOURCE.nc src/wearlife/data/oswec_flap_capytaine.nc
"""

from __future__ import annotations

import sys

import numpy as np
import xarray as xr

FLAP = "oswec_flap"


def trim(source: str, target: str) -> None:
    """Write the trimmed copy of ``source`` to ``target``."""
    raw = xr.load_dataset(source)
    dofs = [str(d) for d in raw["radiating_dof"].values if str(d).startswith(FLAP + "__")]
    solved = ~np.isnan(raw["added_mass"].values).all(axis=(1, 2))
    out = raw[["added_mass", "radiation_damping", "excitation_force", "hydrostatic_stiffness"]]
    out["inertia_matrix"] = raw["inertia_matrix"]
    out = out.sel(radiating_dof=dofs, influenced_dof=dofs).isel(omega=np.flatnonzero(solved))
    out = out.isel(wave_direction=[0])
    out = out.assign_coords(body_name=FLAP)
    out.attrs = dict(raw.attrs)
    out.attrs["trimmed_from"] = (
        "WEC-Sim OSWEC capytaine run (flap + base, 12 DOF, 10 wave directions): flap DOFs, "
        "wave direction 0, solved frequencies, total excitation force"
    )
    for name in out.variables:
        out[name].encoding.pop("char_dim_name", None)
    out.to_netcdf(target)


if __name__ == "__main__":
    trim(sys.argv[1], sys.argv[2])
