r"""Hydrodynamics of one or several rigid bodies as ONE labelled xarray Dataset.

This is the contract between the readers (capytaine NetCDF, WAMIT ``.out``, the shipped
hemisphere table) and the time-domain core. Layout (capytaine's, with one time convention):

Coordinates
    ``omega`` [rad/s]
        Wave frequencies, strictly increasing, > 0 (no 0 or infinity: those are separate
        variables).
    ``radiating_dof``, ``influenced_dof``
        DOF names ``"<body>__<Mode>"`` with Mode in Surge Sway Heave Roll Pitch Yaw
        (capytaine's naming), the same list on both dimensions.
    ``wave_direction`` [rad]
        Direction the incident waves travel to, 0 = along +x.
    ``body``
        Body names, in file order; ``radiating_body`` (on ``radiating_dof``) and
        ``influenced_body`` (on ``influenced_dof``) name the body of each DOF.

Variables (SI; translation-translation entries in kg, kg/s, N/m, rotation entries with m, m^2)
    ``added_mass(omega, radiating_dof, influenced_dof)`` A [kg]
    ``radiation_damping(omega, radiating_dof, influenced_dof)`` B [kg/s]
        Entry [j, i] is the force on DOF i (``influenced_dof``) per unit acceleration
        (velocity) of DOF j (``radiating_dof``).
    ``excitation_force(omega, wave_direction, influenced_dof)`` X [N/m], complex
        Froude-Krylov + diffraction force per unit incident-wave amplitude.
    ``hydrostatic_stiffness(radiating_dof, influenced_dof)`` C [N/m]
    ``inertia_matrix(radiating_dof, influenced_dof)`` M [kg]
        capytaine: the file's matrix; WAMIT: the displaced mass rho V on the translations and
        rho V r_g^2 from the file's radii of gyration on the rotations; hemisphere: rho V.
    ``mass(body)`` [kg]
        The body's mass: the file's (capytaine), else the displaced mass rho V.
    ``added_mass_inf(radiating_dof, influenced_dof)`` A(infinity) [kg]
        From the file where it has it (WAMIT's zero-period block, capytaine's omega = inf,
        the table's infinite-frequency solve); otherwise Ogilvie's estimate
        (:func:`wearlife.hydro.ogilvie.added_mass_inf_estimate`); its ``source`` attribute
        says which.
    ``added_mass_zero(radiating_dof, influenced_dof)`` A(0) [kg], only where the file has it.

Global attributes
    ``rho`` [kg/m^3], ``g`` [m/s^2], ``water_depth`` [m] (inf = deep), ``source`` (file),
    ``code`` (the BEM code), ``time_convention = "exp(+i omega t)"``.

Time convention: a harmonic quantity X means Re(X e^{+i omega t}) (wearlife's, as
:mod:`wearlife.hydro.coefficients`; WAMIT's too). For the incident wave
eta(0, t) = a cos(omega t) at the origin the excitation force is |X| a cos(omega t + arg X).
capytaine works in exp(-i omega t): its complex values are conjugated by the reader.

Public API: :func:`hemisphere_dataset`, :func:`select_dofs`, :func:`select_body`,
:func:`heave_coefficients`, :func:`resolve_dof`, :func:`build_dataset` (for readers),
:func:`wearlife.hydro.load.load_hydrodynamics`, :func:`wearlife.hydro.io_capytaine.read_capytaine`,
:func:`wearlife.hydro.io_wamit.read_wamit`.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
import xarray as xr

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import InputError
from wearlife.hydro.coefficients import HeaveCoefficients, hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.ogilvie import added_mass_inf_estimate

MODES = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
SEPARATOR = "__"
TIME_CONVENTION = "exp(+i omega t)"


class UnsolvedFrequencyWarning(UserWarning):
    """A file's frequencies without any radiation coefficient (a failed solve) are left out."""


MATRIX_DIMS = ("radiating_dof", "influenced_dof")
UNITS = {
    "added_mass": "kg (kg m, kg m^2 for rotations)",
    "radiation_damping": "kg/s (kg m/s, kg m^2/s for rotations)",
    "excitation_force": "N/m (N m/m for rotations), complex, exp(+i omega t)",
    "hydrostatic_stiffness": "N/m (N, N m/rad for rotations)",
    "inertia_matrix": "kg (kg m, kg m^2 for rotations)",
    "mass": "kg",
    "added_mass_inf": "kg (kg m, kg m^2 for rotations)",
    "added_mass_zero": "kg (kg m, kg m^2 for rotations)",
}


def dof_name(body: str, mode: str) -> str:
    """``"<body>__<Mode>"`` (capytaine's DOF naming)."""
    return f"{body}{SEPARATOR}{mode}"


def split_dof(name: str) -> tuple[str, str]:
    """(body, mode) of a DOF name ``"<body>__<Mode>"``."""
    body, sep, mode = str(name).rpartition(SEPARATOR)
    if not sep or mode not in MODES:
        raise InputError("dof", name, f"must be '<body>__<Mode>' with Mode in {', '.join(MODES)}")
    return body, mode


def build_dataset(
    *,
    omega: np.ndarray,
    dofs: Sequence[str],
    wave_direction: np.ndarray,
    added_mass: np.ndarray,
    radiation_damping: np.ndarray,
    excitation_force: np.ndarray,
    hydrostatic_stiffness: np.ndarray,
    inertia_matrix: np.ndarray,
    mass: dict[str, float],
    added_mass_inf: np.ndarray | None,
    added_mass_zero: np.ndarray | None = None,
    rho: float,
    g: float,
    water_depth: float,
    source: str,
    code: str,
    field: str = "hydrodynamics",
) -> xr.Dataset:
    """Assemble and validate the dataset of the module layout (used by every reader).

    Matrices are indexed [radiating j, influenced i]; ``excitation_force`` is
    [omega, wave_direction, influenced_dof], already in exp(+i omega t). Frequencies are
    sorted ascending here. With ``added_mass_inf=None`` Ogilvie's estimate is used.
    ``field`` names the input (file) in error messages.
    """
    w = np.asarray(omega, dtype=float)
    order = np.argsort(w)
    w = w[order]
    if w.size < 4 or not np.all(np.isfinite(w)) or w[0] <= 0 or np.any(np.diff(w) <= 0):
        raise InputError(
            f"{field}: omega", f"{w.size} values", "needs >= 4 distinct finite frequencies > 0"
        )
    names = [str(d) for d in dofs]
    bodies = list(dict.fromkeys(split_dof(d)[0] for d in names))
    amass = np.asarray(added_mass, dtype=float)[order]
    damp = np.asarray(radiation_damping, dtype=float)[order]
    exc = np.asarray(excitation_force, dtype=complex)[order]
    unsolved = np.isnan(amass).all(axis=(1, 2)) & np.isnan(damp).all(axis=(1, 2))
    if unsolved.any() and np.count_nonzero(~unsolved) >= 4:
        warnings.warn(
            f"{field}: {np.count_nonzero(unsolved)} frequencies without any radiation "
            f"coefficient (unsolved, e.g. omega = {w[unsolved][0]:.4g} rad/s) are left out",
            UnsolvedFrequencyWarning,
            stacklevel=2,
        )
        w, amass, damp, exc = w[~unsolved], amass[~unsolved], damp[~unsolved], exc[~unsolved]
    arrays = {
        "added_mass": amass,
        "radiation_damping": damp,
        "excitation_force": exc,
        "hydrostatic_stiffness": np.asarray(hydrostatic_stiffness, dtype=float),
        "inertia_matrix": np.asarray(inertia_matrix, dtype=float),
    }
    for name, value in arrays.items():
        if not np.all(np.isfinite(value)):
            raise InputError(f"{field}: {name}", "NaN/inf", "must be finite everywhere")
    inf_source = "file"
    if added_mass_inf is None:
        added_mass_inf = added_mass_inf_estimate(w, amass, damp)
        inf_source = "Ogilvie estimate (wearlife.hydro.ogilvie), the file has no A(inf)"
    dims3 = ("omega", *MATRIX_DIMS)
    data = {
        "added_mass": (dims3, amass),
        "radiation_damping": (dims3, damp),
        "excitation_force": (("omega", "wave_direction", "influenced_dof"), exc),
        "hydrostatic_stiffness": (MATRIX_DIMS, arrays["hydrostatic_stiffness"]),
        "inertia_matrix": (MATRIX_DIMS, arrays["inertia_matrix"]),
        "mass": ("body", np.array([float(mass[b]) for b in bodies])),
        "added_mass_inf": (MATRIX_DIMS, np.asarray(added_mass_inf, dtype=float)),
    }
    if added_mass_zero is not None:
        data["added_mass_zero"] = (MATRIX_DIMS, np.asarray(added_mass_zero, dtype=float))
    body_of = [split_dof(d)[0] for d in names]
    ds = xr.Dataset(
        data,
        coords={
            "omega": w,
            "radiating_dof": names,
            "influenced_dof": names,
            "wave_direction": np.asarray(wave_direction, dtype=float),
            "body": bodies,
            "radiating_body": ("radiating_dof", body_of),
            "influenced_body": ("influenced_dof", body_of),
        },
        attrs={
            "rho": float(rho),
            "g": float(g),
            "water_depth": float(water_depth),
            "source": source,
            "code": code,
            "time_convention": TIME_CONVENTION,
        },
    )
    for name, unit in UNITS.items():
        if name in ds:
            ds[name].attrs["units"] = unit
    ds["omega"].attrs["units"] = "rad/s"
    ds["wave_direction"].attrs["units"] = "rad"
    ds["added_mass_inf"].attrs["source"] = inf_source
    validate(ds, field=field)
    return ds


def validate(ds: xr.Dataset, *, field: str = "hydrodynamics") -> xr.Dataset:
    """Check the layout of the module docstring; raise :class:`InputError` naming the field."""
    for name in ("added_mass", "radiation_damping", "excitation_force", "hydrostatic_stiffness"):
        if name not in ds:
            raise InputError(f"{field}: {name}", "missing", "the dataset needs this variable")
        if not np.all(np.isfinite(ds[name].values)):
            raise InputError(f"{field}: {name}", "NaN/inf", "must be finite everywhere")
    w = ds["omega"].values
    if w.size < 4 or w[0] <= 0 or np.any(np.diff(w) <= 0):
        raise InputError(f"{field}: omega", w.size, "must be >= 4 increasing frequencies > 0")
    if list(ds["radiating_dof"].values) != list(ds["influenced_dof"].values):
        raise InputError(f"{field}: radiating_dof", "", "must equal influenced_dof")
    for d in ds["radiating_dof"].values:
        split_dof(d)
    return ds


def bodies(ds: xr.Dataset) -> list[str]:
    """Names of the bodies in ``ds``, in file order."""
    return [str(b) for b in ds["body"].values]


def resolve_dof(ds: xr.Dataset, dof: str) -> str:
    """Full DOF name for ``dof``: a name of ``ds`` or a bare mode when ``ds`` has one body."""
    names = [str(d) for d in ds["radiating_dof"].values]
    if dof in names:
        return dof
    if dof in MODES:
        matches = [n for n in names if split_dof(n)[1] == dof]
        if len(matches) == 1:
            return matches[0]
        if len(matches) > 1:
            raise InputError(
                "dof", dof, f"is ambiguous, give the body: one of {', '.join(matches)}"
            )
    raise InputError("dof", dof, f"must be one of {', '.join(names)}")


def with_ogilvie_added_mass_inf(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with A(inf) replaced by Ogilvie's estimate from its own A(omega) and B(omega).

    Where a file's A(inf) is not consistent with its A(omega) and B(omega) (a causal kernel
    K(t) of B gives A(omega) - A(inf) = -(1/omega) int K(t) sin(omega t) dt, Ogilvie 1964,
    "Recent progress toward the understanding and prediction of ship motions"), the memory
    kernel B + i omega (A - A(inf)) cannot be fitted by a stable causal model; the estimate
    (:func:`wearlife.hydro.ogilvie.added_mass_inf_estimate`) is consistent by construction.
    The attribute ``source`` of ``added_mass_inf`` says so.
    """
    out = ds.copy()
    estimate = added_mass_inf_estimate(
        ds["omega"].values, ds["added_mass"].values, ds["radiation_damping"].values
    )
    out["added_mass_inf"] = (MATRIX_DIMS, np.asarray(estimate, dtype=float))
    out["added_mass_inf"].attrs = {
        **ds["added_mass_inf"].attrs,
        "source": "Ogilvie estimate (wearlife.hydro.ogilvie), chosen over the file's",
    }
    return out


def select_dofs(ds: xr.Dataset, dofs: Sequence[str]) -> xr.Dataset:
    """``ds`` restricted to ``dofs`` (full names, or bare modes for one body) on both DOF axes."""
    names = [resolve_dof(ds, d) for d in dofs]
    if not names:
        raise InputError("dofs", list(dofs), "must name at least one DOF")
    out = ds.sel(radiating_dof=names, influenced_dof=names)
    kept = list(dict.fromkeys(str(b) for b in out["radiating_body"].values))
    return out.sel(body=kept)


def select_body(ds: xr.Dataset, body: str) -> xr.Dataset:
    """The DOFs of one ``body`` of ``ds``; an unknown name lists the bodies the file holds."""
    names = bodies(ds)
    if body not in names:
        raise InputError(
            "body",
            body,
            f"is not in {ds.attrs.get('source', 'the file')}: one of {', '.join(names)}",
        )
    owners = zip(ds["radiating_dof"].values, ds["radiating_body"].values, strict=True)
    dofs = [str(d) for d, b in owners if b == body]
    return select_dofs(ds, dofs)


def scale_density(ds: xr.Dataset, rho: float) -> xr.Dataset:
    """``ds`` at water density ``rho`` [kg/m^3]: every coefficient is linear in rho."""
    ratio = float(rho) / float(ds.attrs["rho"])
    out = ds.copy()
    for name in UNITS:
        if name in out:
            out[name] = out[name] * ratio
            out[name].attrs = ds[name].attrs
    out.attrs["rho"] = float(rho)
    return out


def heave_coefficients(
    ds: xr.Dataset, dof: str = "Heave", *, wave_direction: float = 0.0
) -> HeaveCoefficients:
    """The diagonal coefficients of one DOF as today's :class:`HeaveCoefficients`.

    Parameters
    ----------
    ds : xarray.Dataset
        Dataset of the module layout.
    dof : str
        Full DOF name, or a bare mode (``"Heave"``) when ``ds`` holds one body.
    wave_direction : float
        Incident-wave direction [rad] of the excitation force (nearest in the file, within
        1e-6 rad).
    """
    name = resolve_dof(ds, dof)
    dirs = ds["wave_direction"].values
    k = int(np.argmin(np.abs(dirs - wave_direction)))
    if abs(dirs[k] - wave_direction) > 1e-6:
        raise InputError(
            "wave_direction",
            wave_direction,
            f"must be one of {', '.join(f'{d:g}' for d in dirs)} rad",
        )
    pair = {"radiating_dof": name, "influenced_dof": name}
    return HeaveCoefficients(
        omega=ds["omega"].values.copy(),
        added_mass=ds["added_mass"].sel(pair).values.copy(),
        damping=ds["radiation_damping"].sel(pair).values.copy(),
        excitation=ds["excitation_force"]
        .isel(wave_direction=k)
        .sel(influenced_dof=name)
        .values.copy(),
        added_mass_inf=float(ds["added_mass_inf"].sel(pair)),
        stiffness=float(ds["hydrostatic_stiffness"].sel(pair)),
        source=f"{ds.attrs.get('source', '')} ({ds.attrs.get('code', '')}), {name}",
    )


def hemisphere_dataset(
    radius: float, *, rho: float = RHO_SEAWATER, g: float = G, body: str = "hemisphere"
) -> xr.Dataset:
    """The shipped hemisphere table (heave only, DOF ``"hemisphere__Heave"``) as a dataset.

    Froude-scaled to ``radius`` [m] by :func:`wearlife.hydro.coefficients.hemisphere`;
    deep water, one wave direction 0; mass and inertia are the displaced mass
    rho 2/3 pi r^3.
    """
    c = hemisphere(radius, rho=rho, g=g)
    m = displaced_mass(radius, rho)
    one = np.ones((1, 1))
    return build_dataset(
        omega=c.omega,
        dofs=[dof_name(body, "Heave")],
        wave_direction=np.array([0.0]),
        added_mass=c.added_mass[:, None, None],
        radiation_damping=c.damping[:, None, None],
        excitation_force=c.excitation[:, None, None],
        hydrostatic_stiffness=c.stiffness * one,
        inertia_matrix=m * one,
        mass={body: m},
        added_mass_inf=c.added_mass_inf * one,
        rho=rho,
        g=g,
        water_depth=math.inf,
        source=c.source,
        code="capytaine (shipped table)",
    )
