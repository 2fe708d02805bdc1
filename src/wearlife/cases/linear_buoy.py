"""The ``linear_buoy`` case: a cheap per-sea-state stand-in for the WEC simulation.

A heaving buoy with the PTO piston rigidly tied to it, linear in the frequency domain
(convention :math:`x = \\mathrm{Re}[\\hat x e^{i\\omega t}]`, heave up):

.. math:: \\frac{\\hat x}{a}(\\omega) = \\frac{F_{exc}/a}
          {C - (M + m_a)\\,\\omega^2 + i\\,\\omega\\,(B + B_{pto})},
          \\qquad \\frac{F_{exc}}{a} = C\\,e^{-\\omega^2 d / g} ,

(the long-wave Froude-Krylov force of a body of effective depth :math:`d`; :math:`d = 0` is a
buoy that follows the surface at long periods), or with ``buoy.radius`` the frequency-dependent
coefficients of Yang, Hals & Moan's hemisphere (:func:`heave_rao`), which makes the model a
frequency-domain cross-check of the time-domain ``wec_linear`` case. For the
Pierson-Moskowitz spectrum :math:`S(\\omega)` of the sea state on ``n_omega`` harmonics the velocity
variance is

.. math:: \\sigma_v^2 = \\int \\omega^2 \\left|\\frac{\\hat x}{a}\\right|^2 S(\\omega)\\,d\\omega ,

and, the response being Gaussian, the mean sliding speed is
:math:`E|v| = \\sigma_v\\sqrt{2/\\pi}` (method ``spectral``). Method ``realisation`` instead
synthesises a seeded random-phase record and takes :math:`E[s]\\,\\nu` from its turning points
(Yang, Hals & Moan eq. 20, :func:`wearlife.wear.cycles.sliding_statistics`), like the WEC case will.

Seal: sealed pressure :math:`P = E|F_{pto}|/A_{piston} = B_{pto} E|v| / A_{piston}`, contact
pressure :math:`p = p_{pre} + c\\,P`, wear rate :math:`K p v` (eq. 21).

The model ignores the latching, check valves and non-Gaussian motion of Yang, Hals & Moan's PTO (the
``wec`` case has them); it is a cheap state model for sweeps and a linear reference.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from wearlife.config import LoadedCase
from wearlife.config.linear_buoy import KIND, LinearBuoyCase
from wearlife.constants import SECONDS_PER_HOUR, G
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.plots import wec as plots_wec
from wearlife.reliability.life import time_to_wear_limit
from wearlife.reliability.long_term import StateResult
from wearlife.results import CaseResult
from wearlife.waves.periods import pierson_moskowitz
from wearlife.waves.scatter import SeaState
from wearlife.waves.synthesis import state_seed
from wearlife.wear.archard import wear_rate
from wearlife.wear.cycles import sliding_statistics

__all__ = ["KIND", "heave_rao", "run", "state_model"]


def heave_rao(omega: np.ndarray, cfg: LinearBuoyCase) -> np.ndarray:
    """Complex heave response per unit wave amplitude :math:`\\hat x / a` [m/m].

    Constant coefficients (module docstring), or with ``buoy.radius`` the hemisphere's
    :math:`A(\\omega)`, :math:`B(\\omega)`, :math:`F(\\omega)` and :math:`C` from
    :func:`wearlife.hydro.coefficients.hemisphere`:
    :math:`\\hat x/a = F/[C - (M + A)\\omega^2 + i\\omega (B + B_{pto})]`.
    """
    b = cfg.buoy
    if b.radius is not None:
        coeffs = hemisphere(b.radius)
        added, damping, force = coeffs.at(omega)
        stiffness = coeffs.stiffness
        mass = b.mass if b.mass is not None else displaced_mass(b.radius)
    else:
        added, damping, stiffness, mass = b.added_mass, b.radiation_damping, b.stiffness, b.mass
        force = b.stiffness * np.exp(-(omega**2) * (b.excitation_depth or 0.0) / G)
    impedance = stiffness - (mass + added) * omega**2 + 1j * omega * (damping + b.pto_damping)
    return force / impedance


def _grid(cfg: LinearBuoyCase) -> tuple[np.ndarray, float]:
    s = cfg.spectrum
    omega = np.linspace(s.omega_min, s.omega_max, s.n_omega)
    return omega, float(omega[1] - omega[0])


def state_model(sea_state: SeaState, seed: int, cfg: LinearBuoyCase) -> StateResult:
    """Mean sliding speed, contact pressure and wear rate in one sea state (module docstring).

    Parameters
    ----------
    sea_state : SeaState
        :math:`H_s` [m] and period (converted to :math:`T_p` with the PM ratios).
    seed : int
        Seed of the random phases (method ``realisation``; unused by ``spectral``).
    cfg : LinearBuoyCase
        The validated case.
    """
    omega, d_omega = _grid(cfg)
    tp = sea_state.period_as("Tp")
    spectrum = pierson_moskowitz(omega, sea_state.hs, tp)
    rao = heave_rao(omega, cfg)
    sigma_v = math.sqrt(float(np.sum(omega**2 * np.abs(rao) ** 2 * spectrum)) * d_omega)
    if cfg.spectrum.method == "spectral":
        speed = sigma_v * math.sqrt(2.0 / math.pi)
    else:
        speed = _realised_speed(omega, d_omega, spectrum, rao, seed, cfg)
    sealed = cfg.buoy.pto_damping * speed / cfg.seal.piston_area
    pressure = cfg.seal.preload_pressure + cfg.seal.pressure_coefficient * sealed
    return StateResult(
        mean_sliding_speed=speed,
        mean_contact_pressure=pressure,
        wear_rate=wear_rate(cfg.wear.wear_coefficient, pressure, speed),
        mean_sealed_pressure=sealed,
        extras={"tp": tp, "sigma_velocity": sigma_v},
    )


def _realised_speed(
    omega: np.ndarray,
    d_omega: float,
    spectrum: np.ndarray,
    rao: np.ndarray,
    seed: int,
    cfg: LinearBuoyCase,
) -> float:
    s = cfg.spectrum
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * math.pi, omega.size)
    amplitude = np.abs(rao) * np.sqrt(2.0 * spectrum * d_omega)
    t = np.arange(0.0, s.duration + 0.5 * s.time_step, s.time_step)
    x = np.cos(np.outer(t, omega) + (phase + np.angle(rao))) @ amplitude
    stats = sliding_statistics(t, x, threshold=cfg.wear.amplitude_threshold, window=s.window)
    return stats.mean_speed


def _velocity_spectrum(cfg: LinearBuoyCase, sea_state: SeaState) -> Figure:
    """The wave and piston-velocity spectra of one state, for the case figure."""
    omega, _ = _grid(cfg)
    spectrum = pierson_moskowitz(omega, sea_state.hs, sea_state.period_as("Tp"))
    velocity = omega**2 * np.abs(heave_rao(omega, cfg)) ** 2 * spectrum
    title = f"Hs = {sea_state.hs:g} m, {sea_state.period_kind} = {sea_state.period:g} s"
    return plots_wec.velocity_spectrum(omega, spectrum, velocity, title=title)


def run(loaded: LoadedCase) -> CaseResult:
    """Run a ``linear_buoy`` case for its single ``[sea_state]`` (seeded as state 0)."""
    cfg: LinearBuoyCase = loaded.config  # type: ignore[assignment]
    ss = cfg.sea_state
    sea_state = SeaState(hs=ss.hs, period=ss.period, period_kind=ss.period_kind)
    seed = state_seed(cfg.long_term.seed, 0)
    result = state_model(sea_state, seed, cfg)
    life = time_to_wear_limit(
        allowed_wear=cfg.wear.allowed_wear,
        wear_coefficient=cfg.wear.wear_coefficient,
        contact_pressure=result.mean_contact_pressure,
        sliding_speed=result.mean_sliding_speed,
        running_in_time=cfg.wear.running_in_hours * SECONDS_PER_HOUR,
    )
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name, "file": str(loaded.path)},
        "sea_state": {
            "hs": ss.hs,
            "period": ss.period,
            "period_kind": ss.period_kind,
            "tp": sea_state.period_as("Tp"),
            "tz": sea_state.period_as("Tz"),
            "seed": seed,
        },
        "sliding": {
            "mean_speed": result.mean_sliding_speed,
            "sigma_velocity": result.extras["sigma_velocity"],
            "method": cfg.spectrum.method,
        },
        "wear": {
            "wear_coefficient": cfg.wear.wear_coefficient,
            "contact_pressure": result.mean_contact_pressure,
            "sealed_pressure": result.mean_sealed_pressure,
            "wear_rate_m_per_s": result.wear_rate,
        },
        "life": {
            **life.as_dict(),
            "allowed_wear": cfg.wear.allowed_wear,
            "running_in_hours": cfg.wear.running_in_hours,
        },
    }
    return CaseResult(
        summary=summary, figures={"velocity_spectrum": lambda: _velocity_spectrum(cfg, sea_state)}
    )
