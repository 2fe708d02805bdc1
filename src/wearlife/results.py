"""Results on disk: ``summary.json``, ``timeseries.nc`` (xarray/NetCDF) and PNG plots.

Every file is written atomically (to a temporary file in the same folder, then renamed), and
``summary.json`` is written last, so its presence marks a complete result set and an
interrupted run never leaves a half-written summary.

Variable attributes come from one registry, :data:`VARIABLE_ATTRIBUTES`, applied by
:func:`annotate`; a variable missing from it is an error, so no unlabelled data is written.
"""

from __future__ import annotations

import errno
import json
import logging
import math
import os
import resource
import shutil
import tempfile
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import xarray as xr

from wearlife import __version__

if TYPE_CHECKING:  # figures are drawn by plots/; writing one needs no matplotlib import
    from matplotlib.figure import Figure

log = logging.getLogger(__name__)

#: name -> (units, long_name) for every variable and coordinate wearlife writes.
VARIABLE_ATTRIBUTES: dict[str, tuple[str, str]] = {
    "time": ("s", "time"),
    "position": ("m", "seal (ring) position relative to its counterface"),
    "velocity": ("m s-1", "seal (ring) sliding velocity relative to its counterface"),
    "sliding_distance": ("m", "accumulated sliding distance"),
    "wear_depth": ("m", "Archard wear depth of the ring"),
    "normal_force": ("N", "seal normal force"),
    "contact_pressure": ("Pa", "seal contact pressure"),
    "turning_point": ("1", "1 where the sample is a turning point of the position, else 0"),
    # Diesel engine cycle (cases/diesel.py)
    "speed": ("min-1", "crank speed"),
    "crank_angle": ("rad", "crank angle, 0 at TDC before intake, firing TDC at 2 pi"),
    "cylinder_pressure": ("Pa", "cylinder gas pressure P1"),
    "inter_ring_pressure": ("Pa", "gas pressure between the fire ring and the second ring P2"),
    "third_land_pressure": ("Pa", "gas pressure between the second and the oil ring P3"),
    "behind_ring_pressure": ("Pa", "gas pressure behind the fire ring"),
    "ring_groove_position": ("m", "fire-ring position above the bottom flank of its groove"),
    "piston_position": ("m", "piston distance from TDC, positive down"),
    "piston_velocity": ("m s-1", "piston velocity, positive down"),
    "piston_acceleration": ("m s-2", "piston acceleration, positive down"),
    "liner_temperature": ("K", "liner temperature at the fire ring"),
    "oil_viscosity": ("Pa s", "oil dynamic viscosity at the fire ring"),
    "film_thickness": ("m", "minimum oil film thickness under the fire ring"),
    "film_parameter": ("1", "film parameter lambda = h_min / composite roughness"),
    "boundary_fraction": ("1", "boundary (metal-to-metal) share alpha of the mixed friction"),
    "ring_normal_load": ("N", "radial load of the fire ring on the liner"),
    "asperity_load": ("N", "Greenwood-Tripp asperity share of the fire ring's radial load"),
    "boundary_friction": ("N", "metal-contact part of the fire-ring friction, positive down"),
    "friction_force": ("N", "friction force on the fire ring, positive down (diesel case)"),
    "friction_power": ("W", "friction power of the fire ring"),
    "blowby_flow": ("kg s-1", "gas mass flow through the oil-ring gap into the crankcase"),
    # WEC buoy (wec_linear case, wearlife hydro)
    "wave_elevation": ("m", "incident wave elevation at the buoy axis"),
    "excitation_force": ("N", "wave excitation force on the buoy, heave"),
    "radiation_force": ("N", "radiation memory force C_r z + D_r V (opposes the motion)"),
    "pto_force": ("N", "external (PTO) force on the buoy, positive up"),
    # several bodies (wec_bodies case)
    "body": ("1", "floating body (name in the case)"),
    "relative_position": ("m", "PTO stroke x_a - x_b of the bodies in pto.between"),
    "relative_velocity": ("m s-1", "PTO stroke rate v_a - v_b (the piston seal's sliding)"),
    "omega": ("rad s-1", "angular frequency"),
    "wave_spectrum": ("m2 s rad-1", "Welch spectral density of the wave elevation"),
    "heave_spectrum": ("m2 s rad-1", "Welch spectral density of the buoy heave"),
    "input_spectrum": ("m2 s rad-1", "input wave spectrum S(omega)"),
    "added_mass": ("kg", "heave added mass A(omega)"),
    "radiation_damping": ("kg s-1", "heave radiation damping B(omega)"),
    "excitation_magnitude": ("N m-1", "heave excitation force per unit wave amplitude |F|"),
    "excitation_phase": ("rad", "phase of F, exp(+i omega t) convention"),
    "added_mass_inf": ("kg", "heave added mass at infinite frequency"),
    "hydrostatic_stiffness": ("N m-1", "hydrostatic heave stiffness rho g pi r^2"),
    "memory_real": ("kg s-1", "Re K-hat(i omega) = B(omega)"),
    "memory_imag": ("kg s-1", "Im K-hat(i omega) = omega (A(omega) - A_inf)"),
    "memory_fit_real": ("kg s-1", "Re of the state-space radiation transfer function"),
    "memory_fit_imag": ("kg s-1", "Im of the state-space radiation transfer function"),
    "lag": ("s", "time lag of the retardation function"),
    "retardation": ("kg s-2", "retardation function K(t), Yang, Hals & Moan eq. 2"),
    "retardation_fit": ("kg s-2", "impulse response of the state-space radiation model"),
    # long-term sweep
    "sea_state": ("1", "index of the sea state in the scatter diagram"),
    "significant_wave_height": ("m", "significant wave height Hs"),
    "wave_period": ("s", "characteristic wave period (kind in the attribute period_kind)"),
    "state_probability": ("1", "probability of occurrence of the sea state"),
    "state_sliding_speed": ("m s-1", "mean sliding speed E[s] nu in the sea state"),
    "state_contact_pressure": ("Pa", "mean seal contact pressure in the sea state"),
    "state_sealed_pressure": ("Pa", "mean sealed pressure behind the seal in the sea state"),
    "state_wear_rate": ("m s-1", "wear rate K p v in the sea state"),
    "damage_contribution": ("1", "share of the long-term wear from the sea state"),
    "state_operating": ("1", "1 where the machine operates in the sea state, else 0"),
    "state_records": ("1", "random-phase records averaged in the sea state"),
    "time_hours": ("h", "operating time"),
    "reliability": ("1", "reliability R(t) = P(T_life > t)"),
    "reliability_lower": ("1", "lower confidence bound of R(t)"),
    "reliability_upper": ("1", "upper confidence bound of R(t)"),
    # WEC hydraulic PTO (wec case)
    "seal_friction_force": ("N", "piston-seal friction force"),
    "pressure_a": ("Pa", "cylinder chamber A (cap side) pressure"),
    "pressure_b": ("Pa", "cylinder chamber B (rod side) pressure"),
    "pressure_hp": ("Pa", "high-pressure accumulator pressure"),
    "pressure_lp": ("Pa", "low-pressure accumulator pressure"),
    "latched": ("1", "1 while the latching control holds the piston, else 0"),
    # Fire-ring running-in wear (wear/fire_ring.py)
    "engine_hours": ("h", "engine operating time"),
    "worn_width_rate_new": ("m s-1", "fire-ring worn-width rate over the cycle, new ring"),
    "worn_width_rate_steady": ("m s-1", "fire-ring worn-width rate over the cycle, run in"),
    "worn_width": ("m", "accumulated fire-ring worn width W_w"),
    "worn_width_feedback": ("m", "fire-ring worn width with the worn profile fed back"),
    "crown_height": ("m", "remaining fire-ring crown drop, worn land to face edge"),
    "blowby": ("kg s-1", "mean blow-by to the crankcase, one cylinder, worn ring"),
    "wear_power": ("W", "wear-active friction power of the fire ring, worn ring"),
    "film_thickness_new": ("m", "minimum oil film of the new fire ring (0 h)"),
    "film_thickness_worn": ("m", "minimum oil film of the worn fire ring (after the hours)"),
    "friction_force_new": ("N", "friction force on the new fire ring (0 h), positive down"),
    "friction_force_worn": ("N", "friction force on the worn fire ring, positive down"),
    "mean_worn_width_rate": ("m s-1", "cycle-mean fire-ring worn-width rate"),
}

#: summary key -> unit of the numbers ``wearlife run`` prints ("1": dimensionless), the units of
#: docs/outputs.md; ``statistics.<quantity>.<moment>`` keys follow :data:`_MOMENT_UNITS`.
SUMMARY_UNITS: dict[str, str] = {
    "hydro.added_mass_inf": "kg",
    "hydro.fit_frequency_error": "1",
    "hydro.fit_time_error": "1",
    "hydro.mass": "kg",
    "hydro.radiation_order": "1",
    "hydro.radius": "m",
    "hydro.stiffness": "N/m",
    "life.allowed_wear": "m",
    "life.hours": "h",
    "seals.machine_life_hours": "h",
    "life.running_in_hours": "h",
    "life.seconds": "s",
    "life.sliding_speed_used": "m/s",
    "life.wear_rate_m_per_h": "m/h",
    "motion.pto_power_mean": "W",
    "motion.spectral_peak": "rad/s",
    "sliding.amplitude_threshold": "m",
    "sliding.distance_rate": "m/s",
    "sliding.fit_confidence": "1",
    "sliding.fit_speed": "m/s",
    "sliding.mean_abs_velocity": "m/s",
    "sliding.mean_amplitude": "m",
    "sliding.mean_frequency": "1/s",
    "sliding.mean_speed": "m/s",
    "sliding.sliding_distance": "m",
    "sliding.turning_points": "1",
    "spectral_peaks.motion": "rad/s",
    "spectral_peaks.wave": "rad/s",
    "wear.contact_pressure": "Pa",
    "wear.depth_over_window": "m",
    "wear.wear_coefficient": "m^2/N",
    "wear.wear_rate_m_per_s": "m/s",
}

#: Unit of each quantity whose sample moments a summary holds (``statistics.<quantity>``).
_QUANTITY_UNITS = {
    "position": "m",
    "velocity": "m/s",
    "speed": "m/s",
    "normal_force": "N",
    "wave_elevation": "m",
}
_DIMENSIONLESS_MOMENTS = frozenset({"skewness", "kurtosis", "cov"})


def summary_unit(key: str) -> str | None:
    """Unit of the summary number ``key`` (dotted path), None if the registry has none."""
    if key in SUMMARY_UNITS:
        return SUMMARY_UNITS[key]
    parts = key.split(".")
    if len(parts) == 3 and parts[0] in {"statistics", "motion"} and parts[1] in _QUANTITY_UNITS:
        return "1" if parts[2] in _DIMENSIONLESS_MOMENTS else _QUANTITY_UNITS[parts[1]]
    return None


#: ``long_name`` of the motion variables of a buoy case (``wec``, ``wec_linear``), whose
#: position is the heave of the buoy, which the PTO piston (and its seal) follows.
HEAVE_LONG_NAMES: dict[str, str] = {
    "position": "heave of the buoy, up + (the PTO piston's position, 0 at mid-stroke)",
    "velocity": "heave velocity of the buoy, up + (the piston seal's sliding velocity)",
}


#: Units of the motion variables when their DOF is a rotation (Roll, Pitch, Yaw: a hinged
#: flap's angle θ), where :data:`VARIABLE_ATTRIBUTES` gives a translation's.
ROTATION_UNITS: dict[str, str] = {
    "position": "rad",
    "velocity": "rad s-1",
    "excitation_force": "N m",
    "relative_position": "rad",
    "relative_velocity": "rad s-1",
    "pto_force": "N m",
}


def annotate(
    ds: xr.Dataset,
    long_names: Mapping[str, str] | None = None,
    rotational: Collection[str] = (),
    **run_attrs: Any,
) -> xr.Dataset:
    """Copy of ``ds`` with ``units``/``long_name`` on every variable and run metadata in attrs.

    ``long_names`` replaces the registry's ``long_name`` of some variables where a case gives
    them a more specific meaning (a ``wec`` run's ``position`` is the buoy heave); the units
    come from the registry, or from :data:`ROTATION_UNITS` for the variables named in
    ``rotational`` (those of a rotation DOF: rad, rad s-1, N m).

    Raises
    ------
    KeyError
        If a variable or coordinate has no entry in :data:`VARIABLE_ATTRIBUTES`.
    """
    out = ds.copy()
    for name in list(out.variables):
        if name not in VARIABLE_ATTRIBUTES:
            raise KeyError(f"variable {name!r} has no entry in VARIABLE_ATTRIBUTES")
        units, long_name = VARIABLE_ATTRIBUTES[name]
        units = ROTATION_UNITS[name] if name in rotational else units
        long_name = (long_names or {}).get(name, long_name)
        out[name].attrs.update(units=units, long_name=long_name)
    out.attrs.update(
        {
            "wearlife_version": __version__,
            "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
            **{k: _attr_value(v) for k, v in run_attrs.items()},
        }
    )
    return out


def _attr_value(value: Any) -> Any:
    return value if isinstance(value, int | float | str) else json.dumps(value, default=str)


@dataclass(frozen=True)
class CaseResult:
    """What a case run produces, before it is written.

    Attributes
    ----------
    summary : dict
        JSON-serialisable numbers (plain floats, ints, strings, lists, dicts).
    datasets : mapping of str to xarray.Dataset
        File stem -> dataset, written as ``<stem>.nc`` (``timeseries`` by convention).
    figures : mapping of str to callable
        File stem -> zero-argument function returning a matplotlib ``Figure``.
    table : sequence of (str, float, float or None)
        Rows ``(quantity, value, published reference)`` the CLI prints after a run; when
        empty, the CLI prints the numbers of the summary's ``sliding``, ``wear`` and ``life``
        sections.
    """

    summary: dict[str, Any]
    datasets: Mapping[str, xr.Dataset] = field(default_factory=dict)
    figures: Mapping[str, Callable[[], Figure]] = field(default_factory=dict)
    table: Sequence[tuple[str, float, float | None]] = ()


_UMASK = os.umask(0)
os.umask(_UMASK)


def _atomic_write(target: Path, write: Callable[[Path], None]) -> None:
    fd, tmp_name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; give the file the usual mode
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()


def to_jsonable(value: Any) -> Any:
    """Plain-Python copy of ``value`` for JSON: numpy scalars/arrays become floats/lists.

    Non-finite floats become ``None`` (JSON has no NaN), so a reader never meets ``NaN``.
    """
    if isinstance(value, Mapping):
        return {str(k): to_jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [to_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return [to_jsonable(v) for v in value.tolist()]
    if isinstance(value, np.integer | bool):
        return value if isinstance(value, bool) else int(value)
    if isinstance(value, float | np.floating):
        number = float(value)
        return number if math.isfinite(number) else None
    return value


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path``, atomically."""
    _atomic_write(Path(path), lambda tmp: tmp.write_text(text, encoding="utf-8"))


def dumps_strict(data: Any, **kwargs: Any) -> str:
    """Strict JSON text of ``data``: non-finite numbers become ``null`` (never ``NaN``)."""
    return json.dumps(to_jsonable(data), allow_nan=False, **kwargs)


def write_json(path: Path, data: Mapping[str, Any]) -> None:
    """Write ``data`` as indented JSON, atomically."""
    text = dumps_strict(data, indent=2, sort_keys=False) + "\n"
    _atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def write_netcdf(path: Path, ds: xr.Dataset) -> None:
    """Write ``ds`` to NetCDF-4 (h5netcdf engine), atomically.

    A file that would not fit (its uncompressed size against the free space of the folder and
    the process's file-size limit, ``ulimit -f``) is an ``OSError`` before HDF5 starts writing:
    HDF5 does not recover from a write that fails half-way (it can crash the process).
    """
    _check_room(path, ds.nbytes + NETCDF_OVERHEAD)
    _atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine="h5netcdf"))


#: Bytes of a NetCDF-4 file beyond its variables' data (HDF5 headers and metadata), about.
NETCDF_OVERHEAD = 64 << 10


def _check_room(path: Path, size: float) -> None:
    """Raise ``OSError`` (ENOSPC, EFBIG) when ``size`` bytes cannot be written at ``path``."""
    free = shutil.disk_usage(path.parent).free
    if size > free:
        reason = f"no space left: needs {size / 1e6:.3g} MB, {free / 1e6:.3g} MB free"
        raise OSError(errno.ENOSPC, reason, str(path))
    limit = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    if limit != resource.RLIM_INFINITY and size > limit:
        raise OSError(
            errno.EFBIG,
            f"file too large: needs {size / 1e6:.3g} MB, the file-size limit (ulimit -f) is "
            f"{limit / 1e6:.3g} MB",
            str(path),
        )


def write_figure(path: Path, make: Callable[[], Figure]) -> None:
    """Render a figure to PNG, atomically (no pyplot, no global back-end)."""
    fig = make()
    log.debug("figure %s", path.name)
    _atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=120))


def write_results(result: CaseResult, outdir: Path) -> list[Path]:
    """Write datasets, figures and finally the summary into ``outdir``; return the paths."""
    written: list[Path] = []
    for stem, ds in result.datasets.items():
        target = outdir / f"{stem}.nc"
        log.debug("dataset %s", target.name)
        write_netcdf(target, ds)
        written.append(target)
    for stem, make in result.figures.items():
        target = outdir / f"{stem}.png"
        write_figure(target, make)
        written.append(target)
    summary = {
        "wearlife_version": __version__,
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
        **result.summary,
    }
    target = outdir / "summary.json"
    write_json(target, summary)
    written.append(target)
    return written
