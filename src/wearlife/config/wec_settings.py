"""The PTO settings of a ``wec`` case in one sea state: its ``[control]`` table applied.

Order (docs/control.md): the ``[control.table]`` settings at the state's (Hs, Tp)
(:mod:`wearlife.control.settings_table`) replace the case's values; the latching hold follows
``latching_hold`` (:mod:`wearlife.control.latching_hold`; a hold of zero, a state with
Tp <= T_n, switches latching off); then ``[control.stroke_limit]`` raises the generator damping
(:mod:`wearlife.control.hydraulic_linearisation`) and, with ``latching = "disable"``, switches
latching off in a state whose stroke estimate at its own settings exceeds the target. Tp is the
peak period of the simulated spectrum (given for JONSWAP; 2 pi / omega_p of the modified
Pierson-Moskowitz spectrum, 1.296 T01 or 1.408 T02), for the run's own sea state and for every
state of a sweep alike. A case without ``[control]`` is returned unchanged.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from wearlife.config.control import TABLE_SETTINGS, ControlSection
from wearlife.config.wec import PtoSection, WecCase
from wearlife.config.wec_linear import SeaStateSection
from wearlife.constants import RHO_SEAWATER
from wearlife.control.hydraulic_linearisation import StrokeLimitedPTO, stroke_limited_pto
from wearlife.control.latching_hold import calibrate_latching_scale, latching_hold
from wearlife.control.settings_table import SettingsTable
from wearlife.errors import InputError
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.coefficients import HeaveCoefficients
from wearlife.hydro.resonance import heave_natural_period
from wearlife.waves.sea import input_density
from wearlife.waves.spectra import pierson_moskowitz_peak

#: Frequencies of the frequency-domain estimates over the sea's band [-].
N_OMEGA = 801


def hs_tp(sea: SeaStateSection) -> tuple[float, float]:
    """(Hs [m], Tp [s]) of an irregular ``[sea_state]`` (module docstring)."""
    if sea.spectrum == "jonswap":
        return sea.Hs, sea.Tp
    return sea.Hs, 2.0 * math.pi / pierson_moskowitz_peak(
        sea.T2, period_definition=sea.period_definition
    )


@dataclass(frozen=True, kw_only=True)
class StateControl:
    """The control settings used in one sea state and how they were found.

    Attributes
    ----------
    hs, tp : float or None
        The state's Hs [m] and Tp [s] (None for a regular wave or still water).
    latching_hold : str
        The ``[control] latching_hold`` rule.
    latching_enabled : bool
        Whether the state runs latched.
    latching_duration : float
        Hold used [s] (0 when not latched).
    settings : dict[str, float]
        Every other :data:`~wearlife.config.control.TABLE_SETTINGS` value used, in its unit.
    natural_period, latching_scale : float or None
        T_n [s] and kappa [-] of ``period_rule``.
    stroke : StrokeLimitedPTO or None
        The stroke rule's result (``[control.stroke_limit]``).
    """

    hs: float | None
    tp: float | None
    latching_hold: str
    latching_enabled: bool
    latching_duration: float
    settings: dict[str, float] = field(default_factory=dict)
    natural_period: float | None = None
    latching_scale: float | None = None
    stroke: StrokeLimitedPTO | None = None

    def stroke_summary(self) -> dict[str, float | bool] | None:
        """The stroke rule's numbers (None without ``[control.stroke_limit]``)."""
        s = self.stroke
        if s is None:
            return None
        return {
            "stroke_estimate": s.stroke,
            "stroke_estimate_at_own_settings": s.base_stroke,
            "stroke_target": s.target,
            "position_std_estimate": s.used.response.position_std,
            "velocity_std_estimate": s.used.response.velocity_std,
            "pressure_estimate": s.used.pressure,
            "equivalent_damping": s.used.damping,
            "stroke_exceeded": s.exceeded,
            "stroke_limited": s.raised,
            "feasible": s.feasible,
        }

    def summary(self) -> dict:
        """The ``control`` block of a run's summary.json."""
        return {
            "hs": self.hs,
            "tp": self.tp,
            "latching_hold": self.latching_hold,
            "latching_enabled": self.latching_enabled,
            "latching_duration": self.latching_duration,
            "natural_period": self.natural_period,
            "latching_scale": self.latching_scale,
            "settings": dict(self.settings),
            "stroke_limit": self.stroke_summary(),
        }

    def extras(self) -> dict[str, float]:
        """``control.*`` floats of a sweep's StateResult (booleans as 1.0 / 0.0)."""
        out = {
            "control.latching_enabled": float(self.latching_enabled),
            "control.latching_duration": self.latching_duration,
            **{f"control.{k}": v for k, v in self.settings.items()},
        }
        for key, value in (self.stroke_summary() or {}).items():
            out[f"control.{key}"] = float(value)
        return out


def state_controls(
    cfg: WecCase,
    sea: SeaStateSection,
    coeffs: HeaveCoefficients,
    mass: float,
    pto_of: Callable[[PtoSection], PTO],
) -> tuple[WecCase, StateControl | None]:
    """The case as it runs in the sea ``sea`` and its control record.

    Without ``[control]``: ``cfg`` itself and None.

    ``coeffs`` and ``mass`` are the body's (T_n of ``period_rule``, the stroke estimate);
    ``pto_of`` builds the :class:`~wearlife.hydraulics.pto.PTO` of a ``[pto]`` table.
    """
    control: ControlSection | None = cfg.control
    if control is None:
        return cfg, None
    if sea.kind != "irregular":
        warnings.warn(
            f"[control] sets the PTO per irregular sea state (its Hs and Tp); this "
            f"{sea.kind.replace('_', ' ')} run uses [latching] and [pto] as given",
            stacklevel=2,
        )
        return cfg, None
    hs, tp = hs_tp(sea)
    if control.table is not None:
        for name, value in _lookup(control.table.settings_table(), hs, tp).items():
            cfg = _with(cfg, TABLE_SETTINGS[name][0], value)
    latched = cfg.latching.enabled
    natural_period = scale = None
    if control.latching_hold == "period_rule":
        if cfg.sea_state.kind != "irregular":
            raise InputError(
                "control.latching_hold",
                control.latching_hold,
                "calibrates the hold at the case's own [sea_state], which must be irregular",
            )
        natural_period = heave_natural_period(coeffs, mass)
        scale = calibrate_latching_scale(
            cfg.latching.duration, hs_tp(cfg.sea_state)[1], natural_period
        )
        hold = latching_hold(tp, natural_period, scale=scale, maximum=control.max_hold)
        latched = latched and hold > 0.0
        if latched:
            cfg = _with(cfg, ("latching", "duration"), hold)
    stroke = None
    if control.stroke_limit is not None:
        rule = control.stroke_limit
        w = np.linspace(sea.omega_min, sea.omega_max, N_OMEGA)
        drag = cfg.buoy.drag_factor(RHO_SEAWATER)
        stroke = stroke_limited_pto(
            pto_of(cfg.pto),
            coeffs,
            mass,
            w,
            input_density(sea, w),
            margin=rule.margin,
            peak_factor=rule.peak_factor,
            max_pressure=rule.max_pressure,
            drag=drag,
        )
        if stroke.raised:
            cfg = _with(cfg, ("pto", "generator", "damping"), stroke.used.generator_damping)
        latched = latched and not (stroke.exceeded and rule.latching == "disable")
    if latched != cfg.latching.enabled:
        cfg = _with(cfg, ("latching", "enabled"), latched)
    settings = {
        name: _get(cfg, path)
        for name, (path, _) in TABLE_SETTINGS.items()
        if name != "latching_duration"  # reported as the hold used, 0 when not latched
    }
    record = StateControl(
        hs=hs,
        tp=tp,
        latching_hold=control.latching_hold,
        latching_enabled=latched,
        latching_duration=cfg.latching.duration if latched else 0.0,
        settings=settings,
        natural_period=natural_period,
        latching_scale=scale,
        stroke=stroke,
    )
    return cfg, record


def _lookup(table: SettingsTable, hs: float, tp: float) -> dict[str, float]:
    """The table's settings at (hs, tp); InputError naming ``control.table`` outside it."""
    if not (table.hs[0] <= hs <= table.hs[-1] and table.tp[0] <= tp <= table.tp[-1]):
        raise InputError(
            "control.table",
            f"Hs = {hs:g} m, Tp = {tp:g} s",
            f"the sea state lies outside the table (hs {table.hs[0]:g}-{table.hs[-1]:g} m, "
            f"tp {table.tp[0]:g}-{table.tp[-1]:g} s); extend the table or lower "
            "long_term.survival_hs",
        )
    return table.lookup(hs, tp)


def _get(cfg: WecCase, path: tuple[str, ...]) -> float:
    node = cfg
    for part in path:
        node = getattr(node, part)
    return float(node)


def _with(node, path: tuple[str, ...], value):
    """Copy of the pydantic model ``node`` with the field at ``path`` replaced by ``value``."""
    head, *rest = path
    child = value if not rest else _with(getattr(node, head), tuple(rest), value)
    return node.model_copy(update={head: child})
