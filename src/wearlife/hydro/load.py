"""Load a body's hydrodynamics from a BEM file: one entry point for every format.

``load_hydrodynamics(path)`` dispatches on the suffix (``.nc`` capytaine NetCDF, ``.out``
WAMIT) and returns the dataset of :mod:`wearlife.hydro.dataset`, optionally restricted to one
body and rescaled to a water density. A single-file read is kept in memory, keyed by the
file's path and content, so loading the same file again (each state of a sweep, each test of
a case) does not repeat its parse and its Ogilvie estimate of A(inf).
"""

from __future__ import annotations

import hashlib
import warnings
from collections import OrderedDict
from pathlib import Path

import numpy as np
import xarray as xr

from wearlife.errors import InputError, check_positive
from wearlife.hydro.dataset import scale_density, select_body
from wearlife.hydro.io_capytaine import read_capytaine
from wearlife.hydro.io_nemoh import read_nemoh
from wearlife.hydro.io_wamit import read_wamit

READERS = {".nc": "capytaine NetCDF", ".out": "WAMIT .out", ".cal": "NEMOH Nemoh.cal or its folder"}

#: The last single-file reads: (resolved path, SHA-1 of the content, WAMIT rho) -> dataset.
_READS: OrderedDict[tuple, xr.Dataset] = OrderedDict()
_KEPT_READS = 8


def _read_file(path: Path, suffix: str, rho: float | None) -> xr.Dataset:
    """The dataset of a capytaine or WAMIT file, read once per content (a deep copy).

    A read that warns (unsolved frequencies left out) is not kept, so it warns every time.
    """
    try:
        key = (str(path.resolve()), hashlib.sha1(path.read_bytes()).hexdigest(), rho)
    except OSError:
        key = None  # missing or unreadable: the reader says so in its own words
    if key in _READS:
        _READS.move_to_end(key)
        return _READS[key].copy(deep=True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if suffix == ".out":
            ds = read_wamit(path) if rho is None else read_wamit(path, rho=rho)
        else:
            ds = read_capytaine(path)
    for warning in caught:
        warnings.warn_explicit(warning.message, warning.category, warning.filename, warning.lineno)
    if key is not None and not caught:
        _READS[key] = ds.copy(deep=True)
        if len(_READS) > _KEPT_READS:
            _READS.popitem(last=False)
    return ds


def load_hydrodynamics(
    path: str | Path, *, body: str | None = None, rho: float | None = None, g: float | None = None
) -> xr.Dataset:
    """The hydrodynamics dataset of the BEM file at ``path``.

    Parameters
    ----------
    path : str or pathlib.Path
        capytaine ``.nc`` or WAMIT ``.out`` file, or a NEMOH run folder (or its
        ``Nemoh.cal``, :func:`wearlife.hydro.io_nemoh.read_nemoh`).
    body : str, optional
        Keep only this body's DOFs (an unknown name lists the file's bodies).
    rho : float, optional
        Water density [kg/m^3]. WAMIT: used to dimensionalise (default 1025); capytaine:
        the file's coefficients are rescaled from its rho (they are linear in rho).
    g : float, optional
        Gravity [m/s^2]; must equal the file's (it fixes the omega-wavenumber relation of
        the solved problem) within 1e-6 relative.
    """
    path = Path(path)
    if path.is_dir() and not (path / "Nemoh.cal").is_file():
        raise InputError(
            "hydrodynamics", str(path), "is a folder but not a NEMOH run folder (no Nemoh.cal)"
        )
    suffix = ".cal" if path.is_dir() else path.suffix.lower()
    if suffix not in READERS:
        allowed = ", ".join(f"{k} ({v})" for k, v in READERS.items())
        raise InputError("hydrodynamics", str(path), f"must end in one of {allowed}")
    if rho is not None:
        rho = check_positive("rho", rho, "kg/m^3")
    if suffix == ".cal":
        ds = read_nemoh(path)
    else:
        ds = _read_file(path, suffix, rho if suffix == ".out" else None)
    if rho is not None and suffix != ".out":
        ds = scale_density(ds, rho)
    if g is not None:
        g = check_positive("g", g, "m/s^2")
        if not np.isclose(g, ds.attrs["g"], rtol=1e-6):
            raise InputError("g", g, f"must equal the g = {ds.attrs['g']:g} m/s^2 of {path.name}")
    if body is not None:
        ds = select_body(ds, body)
    return ds
