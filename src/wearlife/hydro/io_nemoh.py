r"""Reader of NEMOH run folders (v2 and v3): radiation coefficients, excitation, hydrostatics.

A NEMOH run folder (Babarit & Delhommeau 2015, "Theoretical and numerical aspects of the open
source BEM solver NEMOH") holds

* ``Nemoh.cal``: rho, g, depth (0 = deep water), and per body its mesh file (the body is
  named after it: ``mesh\float.dat`` -> ``float``) and its DOFs (6 rigid-body modes each);
* ``Results/RadiationCoefficients.tec``: one zone per radiating DOF ("Motion of body b in
  DoF d"), rows omega [rad/s] then (A, B) of every influenced DOF, already dimensional
  (kg, kg/s; kg m, kg m^2 for rotations): entry [radiating, influenced] of the dataset;
* ``Results/ExcitationForce.tec``: one zone per wave direction ("beta = ... deg"), rows
  omega then (abs F, angle F) per DOF, Froude-Krylov + diffraction [N/m];
* ``Mesh/Kh_<k>.dat`` (v3, k = 0, 1, ... per body; ``KH.dat`` for one body, v2) the 6 x 6
  hydrostatic stiffness, and ``Mesh/hydrostatics_<k>.dat`` (``Hydrostatics.dat``) the
  displacement V (mass rho V).

NEMOH's time convention is exp(-i omega t); the phases are conjugated to wearlife's
exp(+i omega t). NEMOH solves no omega = inf problem: A(inf) is Ogilvie's estimate
(:func:`wearlife.hydro.ogilvie.added_mass_inf_estimate`).
"""

from __future__ import annotations

import re
from pathlib import Path, PureWindowsPath

import numpy as np
import xarray as xr

from wearlife.errors import InputError
from wearlife.hydro.dataset import MODES, build_dataset, dof_name

CODE = "NEMOH"
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?")


def _numbers(text: str) -> list[float]:
    return [float(x.replace("D", "E").replace("d", "e")) for x in _NUMBER.findall(text)]


def _values(line: str) -> list[float]:
    """The numbers of a ``Nemoh.cal`` line before its ``!`` comment."""
    return _numbers(line.split("!", 1)[0])


def _folder(path: Path) -> Path:
    folder = path.parent if path.is_file() else path
    if not (folder / "Nemoh.cal").is_file():
        raise InputError("hydrodynamics", str(path), "is not a NEMOH run folder (no Nemoh.cal)")
    return folder


def _calibration(folder: Path) -> tuple[float, float, float, list[str]]:
    """rho, g, water depth (inf for deep) and the body names of ``Nemoh.cal``."""
    field = f"{folder.name}/Nemoh.cal"
    lines = (folder / "Nemoh.cal").read_text(errors="replace").splitlines()
    try:
        rho, g, depth = (_values(lines[k])[0] for k in (1, 2, 3))
        n_body = int(_values(lines[6])[0])
        names, k = [], 7
        for _ in range(n_body):
            mesh = lines[k + 1].split("!", 1)[0].strip()
            n_dof = int(_values(lines[k + 3])[0])
            if n_dof != 6:
                raise InputError(field, n_dof, "each body must have the 6 rigid-body DOFs")
            n_force = int(_values(lines[k + 4 + n_dof])[0])
            n_extra = int(_values(lines[k + 5 + n_dof + n_force])[0])
            names.append(PureWindowsPath(mesh).stem)
            k += 6 + n_dof + n_force + n_extra
    except (IndexError, ValueError):
        raise InputError(field, "", "is not a NEMOH calibration file (rho, g, bodies)") from None
    if len(set(names)) != len(names):
        names = [f"body{b + 1}" for b in range(n_body)]
    return rho, g, (np.inf if depth == 0.0 else depth), names


def _zones(path: Path, n_columns: int) -> list[tuple[str, np.ndarray]]:
    """(title, rows) of each zone of a Tecplot ``.tec`` file, rows of ``n_columns`` values."""
    if not path.is_file():
        raise InputError("hydrodynamics", str(path), "file not found (NEMOH Results)")
    text = path.read_text(errors="replace")
    parts = re.split(r"(?im)^\s*zone\s+t\s*=\s*\"([^\"]*)\"[^\n]*\n", text)
    zones = []
    for title, body in zip(parts[1::2], parts[2::2], strict=True):
        values = np.array(_numbers(body))
        if values.size == 0 or values.size % n_columns:
            raise InputError(
                "hydrodynamics", path.name, f"zone '{title}' is not rows of {n_columns} values"
            )
        zones.append((title, values.reshape(-1, n_columns)))
    if not zones:
        raise InputError("hydrodynamics", path.name, "has no Tecplot zones")
    return zones


def _mesh_file(folder: Path, stem: str, body: int, n_body: int) -> Path:
    """``Mesh/<stem>_<body>.dat`` (any case), or ``Mesh/<stem>.dat`` for one body."""
    mesh = folder / "Mesh"
    files = {p.name.lower(): p for p in mesh.glob("*.dat")} if mesh.is_dir() else {}
    for name in (f"{stem}_{body}.dat",) + ((f"{stem}.dat",) if n_body == 1 else ()):
        if name in files:
            return files[name]
    raise InputError("hydrodynamics", str(mesh), f"has no {stem}_{body}.dat for body {body + 1}")


def read_nemoh(path: str | Path) -> xr.Dataset:
    """The dataset (:mod:`wearlife.hydro.dataset`) of the NEMOH run folder ``path``.

    ``path`` is the folder or its ``Nemoh.cal``. rho and g are the run's; mass is rho V of
    each body's ``hydrostatics`` file, the inertia matrix rho V on the translations (0 on the
    rotations: NEMOH's ``Inertia_hull.dat`` is of the whole mesh).
    """
    folder = _folder(Path(path))
    rho, g, depth, names = _calibration(folder)
    n = 6 * len(names)
    rad = _zones(folder / "Results" / "RadiationCoefficients.tec", 1 + 2 * n)
    if len(rad) != n:
        raise InputError("hydrodynamics", "RadiationCoefficients.tec", f"needs {n} zones")
    omega = rad[0][1][:, 0]
    amass = np.zeros((omega.size, n, n))
    damp = np.zeros((omega.size, n, n))
    for title, rows in rad:
        b, d = (int(x) for x in _numbers(title)[:2])
        j = 6 * (b - 1) + d - 1
        if rows.shape[0] != omega.size or not np.allclose(rows[:, 0], omega):
            raise InputError("hydrodynamics", title, "has other frequencies than the first zone")
        amass[:, j, :] = rows[:, 1::2]
        damp[:, j, :] = rows[:, 2::2]
    exc_zones = _zones(folder / "Results" / "ExcitationForce.tec", 1 + 2 * n)
    headings = [_numbers(title.split("=", 1)[-1])[0] for title, _ in exc_zones]
    exc = np.zeros((omega.size, len(headings), n), dtype=complex)
    for k, (_, rows) in enumerate(exc_zones):
        # exp(-i omega t) -> exp(+i omega t): conjugate
        exc[:, k, :] = rows[:, 1::2] * np.exp(-1j * rows[:, 2::2])
    stiffness = np.zeros((n, n))
    inertia = np.zeros((n, n))
    mass = {}
    for b, name in enumerate(names):
        kh = np.array(_numbers(_mesh_file(folder, "kh", b, len(names)).read_text()))
        if kh.size != 36:
            raise InputError("hydrodynamics", f"Kh_{b}.dat", "must hold a 6 x 6 matrix")
        stiffness[6 * b : 6 * b + 6, 6 * b : 6 * b + 6] = kh.reshape(6, 6)
        text = _mesh_file(folder, "hydrostatics", b, len(names)).read_text()
        match = re.search(r"Displacement\s*=\s*(\S+)", text)
        if match is None:
            raise InputError("hydrodynamics", f"hydrostatics_{b}.dat", "has no Displacement")
        mass[name] = rho * _numbers(match.group(1))[0]
        for k in range(3):
            inertia[6 * b + k, 6 * b + k] = mass[name]
    return build_dataset(
        omega=omega,
        dofs=[dof_name(name, mode) for name in names for mode in MODES],
        wave_direction=np.radians(headings),
        added_mass=amass,
        radiation_damping=damp,
        excitation_force=exc,
        hydrostatic_stiffness=stiffness,
        inertia_matrix=inertia,
        mass=mass,
        added_mass_inf=None,
        rho=rho,
        g=g,
        water_depth=depth,
        source=folder.name,
        code=CODE,
    )
