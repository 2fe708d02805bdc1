"""Reader of capytaine NetCDF results (``capytaine.io.xarray``, complex split on ``complex``).

The file's layout is already the dataset's (:mod:`wearlife.hydro.dataset`); the reader

* merges the ``complex`` (``re``, ``im``) dimension into complex values and conjugates them:
  capytaine's exp(-i omega t) becomes wearlife's exp(+i omega t);
* takes ``excitation_force`` (else Froude-Krylov + diffraction) as the excitation;
* transposes capytaine's (influenced_dof, radiating_dof) matrices to (radiating, influenced);
* moves omega = 0 and omega = inf, if solved, to ``added_mass_zero`` / ``added_mass_inf``;
  without omega = inf, A(inf) is Ogilvie's estimate (:mod:`wearlife.hydro.ogilvie`);
* takes each body's ``mass`` from the inertia matrix (its Heave, else Surge, diagonal entry;
  capytaine computes it as the displaced mass unless the user gave one).

Only the radiating DOFs that are also influenced DOFs are kept (rigid-body DOFs).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.errors import InputError
from wearlife.hydro.dataset import build_dataset, split_dof

CODE = "capytaine"


def _complex(ds: xr.Dataset, name: str) -> xr.DataArray:
    """The conjugated (exp(+i omega t)) complex value of a capytaine variable."""
    var = ds[name]
    if "complex" in var.dims:
        var = var.sel(complex="re") + 1j * var.sel(complex="im")
    return np.conj(var)


def _check_dims(field: str, name: str, var: xr.DataArray, dims: tuple[str, ...]) -> None:
    """Refuse a variable that is not laid out on exactly ``dims`` (``complex`` aside)."""
    given = tuple(d for d in var.dims if d != "complex")
    if set(given) != set(dims) or len(given) != len(dims):
        raise InputError(
            field,
            "",
            f"{name} is on the dimensions ({', '.join(given)}); a capytaine dataset has it on "
            f"({', '.join(dims)})",
        )


def _scalar(field: str, raw: xr.Dataset, name: str, default: float | None = None) -> float:
    """A scalar of the file (variable, coordinate or attribute), a finite number."""
    if name in raw.variables:
        value = raw[name].values
    elif name in raw.attrs:
        value = raw.attrs[name]
    elif default is not None:
        return default
    else:
        raise InputError(field, "", f"has no {name} (neither a variable nor an attribute)")
    try:
        number = float(np.asarray(value, dtype=float).reshape(()))
    except (TypeError, ValueError):
        raise InputError(field, "", f"{name} is not one number") from None
    if not (np.isfinite(number) or (default is not None and number == default)):
        raise InputError(field, "", f"{name} = {number} is not a finite number")
    return number


def _open(path: Path) -> xr.Dataset:
    if not path.is_file():
        raise InputError("hydrodynamics", str(path), "file not found")
    try:
        return xr.load_dataset(path)
    except (OSError, ValueError) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise InputError(
            "hydrodynamics", str(path), f"is not a readable NetCDF file ({reason})"
        ) from None


def read_capytaine(path: str | Path) -> xr.Dataset:
    """Dataset of :mod:`wearlife.hydro.dataset` from a capytaine NetCDF file at ``path``.

    rho, g and the water depth are the file's (scalar coordinates or attributes).
    """
    path = Path(path)
    raw = _open(path)
    field = f"{path.name}"
    needed = ("added_mass", "radiation_damping", "hydrostatic_stiffness")
    missing = [n for n in needed if n not in raw]
    if missing or "omega" not in raw.coords:
        raise InputError(
            field, "", f"is not a capytaine dataset: missing {', '.join(missing or ['omega'])}"
        )
    if "excitation_force" in raw:
        exc = _complex(raw, "excitation_force")
    elif "Froude_Krylov_force" in raw and "diffraction_force" in raw:
        exc = _complex(raw, "Froude_Krylov_force") + _complex(raw, "diffraction_force")
    else:
        raise InputError(field, "", "has no excitation_force (nor Froude_Krylov + diffraction)")
    matrix = ("radiating_dof", "influenced_dof")
    order = ("omega", *matrix)
    _check_dims(field, "added_mass", raw["added_mass"], order)
    _check_dims(field, "radiation_damping", raw["radiation_damping"], order)
    _check_dims(field, "hydrostatic_stiffness", raw["hydrostatic_stiffness"], matrix)
    if "inertia_matrix" in raw:
        _check_dims(field, "inertia_matrix", raw["inertia_matrix"], matrix)
    _check_dims(field, "the excitation force", exc, ("omega", "wave_direction", "influenced_dof"))
    rho = _scalar(field, raw, "rho")
    g = _scalar(field, raw, "g")
    depth = _scalar(field, raw, "water_depth", np.inf)
    dofs = [str(d) for d in raw["radiating_dof"].values]
    if not all("__" in d for d in dofs):  # single-body files name DOFs by mode only
        body = str(raw.coords.get("body_name", xr.DataArray("body")).values)
        renamed = {d: f"{body}__{d}" for d in dofs}
        raw = raw.assign_coords(
            radiating_dof=[renamed[d] for d in dofs],
            influenced_dof=[renamed.get(str(d), str(d)) for d in raw["influenced_dof"].values],
        )
        exc = exc.assign_coords(influenced_dof=raw["influenced_dof"].values)
        dofs = [renamed[d] for d in dofs]
    raw = raw.sel(influenced_dof=dofs)
    exc = exc.sel(influenced_dof=dofs)
    amass = raw["added_mass"].transpose(*order)
    damp = raw["radiation_damping"].transpose(*order)
    w = raw["omega"].values
    finite = np.isfinite(w) & (w > 0)
    inf_block = amass.values[np.isinf(w)][0] if np.any(np.isinf(w)) else None
    zero_block = amass.values[w == 0][0] if np.any(w == 0) else None
    stiffness = raw["hydrostatic_stiffness"].transpose(*matrix).values
    if "inertia_matrix" in raw:
        inertia = raw["inertia_matrix"].transpose(*matrix).values
    else:
        inertia = np.zeros_like(stiffness)
    mass = {}
    for body in dict.fromkeys(split_dof(d)[0] for d in dofs):
        for mode in ("Heave", "Surge"):
            if f"{body}__{mode}" in dofs:
                k = dofs.index(f"{body}__{mode}")
                mass[body] = float(inertia[k, k])
                break
        else:
            mass[body] = 0.0
    version = raw.attrs.get("capytaine_version", "")
    return build_dataset(
        omega=w[finite],
        dofs=dofs,
        wave_direction=raw["wave_direction"].values,
        added_mass=amass.values[finite],
        radiation_damping=damp.values[finite],
        excitation_force=exc.transpose("omega", "wave_direction", "influenced_dof").values[finite],
        hydrostatic_stiffness=stiffness,
        inertia_matrix=inertia,
        mass=mass,
        added_mass_inf=inf_block,
        added_mass_zero=zero_block,
        rho=rho,
        g=g,
        water_depth=depth,
        source=str(path.name),
        code=f"{CODE} {version}".strip(),
        field=field,
    )
