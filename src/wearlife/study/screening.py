r"""Screening of a study's designs with the frequency-domain estimate of ``[control]``.

Before the time domain, each design is estimated state by state with the equivalent
(stochastic) linearisation of the hydraulic PTO that the stroke rule of ``[control]`` uses
(:func:`wearlife.control.hydraulic_linearisation.linearise`; Roberts & Spanos, "Random
Vibration and Statistical Linearization", ch. 5): a Gaussian heave velocity of standard
deviation :math:`\sigma_v` under the equivalent damping :math:`B_{eq}` (PTO, seal and drag)
with the estimated HP - LP pressure difference :math:`\Delta P`. Per operating state

.. math:: P_{abs} = B_{eq}\,\sigma_v^2, \qquad
          \dot h = K\,\frac{F_{pre} + k_p \Delta P}{A_{con}}\,\sqrt{2/\pi}\,\sigma_v

(the mean power of the equivalent linear damper, and Yang, Hals & Moan's eq. 21 with
:math:`E|v| = \sqrt{2/\pi}\,\sigma_v`), summed over the climate as the time domain's metrics
are: :math:`\bar P = \sum_i q_i P_{abs,i}` and :math:`T = \Delta h / \sum_i q_i \dot h_i + t_0`.
The estimate is for the unlatched machine on its linear hydrostatics, with the ``[control]``
settings of each state (the stroke rule's generator damping); latching, end stops, nonlinear
hydrostatics and the valves' dynamics are outside it, so the study reports its error on every
design that ran both.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy import stats

from wearlife.cases.wec import sea_state_for
from wearlife.config.wec import KIND, pto_from_config
from wearlife.config.wec_settings import N_OMEGA, state_controls
from wearlife.constants import RHO_SEAWATER, SECONDS_PER_HOUR
from wearlife.control.hydraulic_linearisation import Linearisation, linearise
from wearlife.errors import InputError
from wearlife.hydro.buoy import case_hydrodynamics
from wearlife.reliability.long_term import operates
from wearlife.study.designs import Design
from wearlife.sweep.engine import state_seed
from wearlife.waves.scatter import ScatterDiagram, SeaState
from wearlife.waves.sea import input_density, sea_of

#: Screening metrics and the time-domain metric each estimates.
SCREENED = {"screening_absorbed_power": "absorbed_power", "screening_life_hours": "life_hours"}


def _linearised(cfg, sea_state: SeaState, seed: int) -> tuple[Linearisation, object]:
    sea_cfg = sea_state_for(cfg, sea_state, seed)
    sea, _ = sea_of(sea_cfg)
    coeffs, _, mass = case_hydrodynamics(
        cfg.buoy, cfg.solver.radiation_order, sea, sea_cfg.omega_max
    )
    used, control = state_controls(cfg, sea_cfg, coeffs, mass, pto_from_config)
    if control is not None and control.stroke is not None:
        return control.stroke.used, used
    w = np.linspace(sea_cfg.omega_min, sea_cfg.omega_max, N_OMEGA)
    lin = linearise(
        pto_from_config(used.pto),
        coeffs,
        mass,
        w,
        input_density(sea_cfg, w),
        drag=cfg.buoy.drag_factor(RHO_SEAWATER),
    )
    return lin, used


def screen_state(cfg, sea_state: SeaState, seed: int) -> tuple[float, float]:
    """Estimated absorbed power [W] and wear rate [m/s] of one sea state (module docstring)."""
    lin, used = _linearised(cfg, sea_state, seed)
    sigma_v = lin.response.velocity_std
    seal = used.pto.seal
    pressure = (seal.preload + seal.pressure_coefficient * lin.pressure) / cfg.wear.contact_area
    speed = math.sqrt(2.0 / math.pi) * sigma_v
    return lin.damping * sigma_v**2, cfg.wear.wear_coefficient * pressure * speed


def screen_design(design: Design, diagram: ScatterDiagram) -> dict[str, float]:
    """The screening metrics of one design (:data:`SCREENED`)."""
    if design.case.kind != KIND:
        raise InputError(
            "study.screening", True, f"estimates {KIND!r} cases only, not {design.case.kind!r}"
        )
    cfg = design.case.config
    lt = cfg.long_term
    power = wear = 0.0
    for i, ss in enumerate(diagram.states()):
        if not operates(ss.hs, lt.cut_in_hs, lt.survival_hs):
            continue
        p, h = screen_state(cfg, ss, state_seed(lt.seed, i))
        power += diagram.probability[i] * p
        wear += diagram.probability[i] * h
    life = cfg.wear.allowed_wear / wear / SECONDS_PER_HOUR + cfg.wear.running_in_hours
    return {"screening_absorbed_power": power, "screening_life_hours": life}


def screening_error(
    screened: dict[str, np.ndarray], metrics: dict[str, np.ndarray], ran: Sequence[bool]
) -> dict[str, dict]:
    """Per screening metric: relative error (mean, largest |.|) and rank correlation.

    Over the designs that ran both; the rank correlation is Spearman's, which tells whether
    the screening orders the designs as the time domain does.
    """
    out = {}
    mask = np.asarray(ran, dtype=bool)
    for name, target in SCREENED.items():
        est, ref = screened[name][mask], metrics[target][mask]
        rel = est / ref - 1.0
        rho = stats.spearmanr(est, ref).statistic if mask.sum() > 2 else None
        out[name] = {
            "estimates": target,
            "designs": int(mask.sum()),
            "relative_error_mean": float(np.mean(rel)),
            "relative_error_max_abs": float(np.max(np.abs(rel))),
            "rank_correlation": None if rho is None or not np.isfinite(rho) else float(rho),
        }
    return out
