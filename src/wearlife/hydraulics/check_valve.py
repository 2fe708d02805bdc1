r"""Check valves: the orifice law (Yang, Hals & Moan eq. 11) and Borutzky's formula (eq. 12).

Borutzky, Barnard & Le Bihan (2002) give a single laminar–turbulent flow formula.

Orifice law: :math:`Q = c_d A \sqrt{2|\Delta P|/\rho}\,\mathrm{sign}(\Delta P)`. Its slope is
infinite at ΔP = 0; for integration it is regularised as
:math:`Q = c_d A \sqrt{2/\rho}\,\Delta P/(\Delta P^2 + \delta_o^2)^{1/4}` (linear below δ_o).

Borutzky: :math:`Q = \big(c_t A\sqrt{2|\Delta P|/\rho + (\nu R_t/(2 c_t D))^2}
- A \nu R_t/(2D)\big)\,\mathrm{sign}(\Delta P)`, linear (laminar) for small drops with the finite
slope :math:`dQ/d\Delta P|_0 = 2 c_t^2 A D/(\rho \nu R_t)`, and the orifice law plus a constant
offset :math:`-A\nu R_t/(2D)` for large drops.

Check valve (spring-loaded poppet): the flow law is multiplied by an opening fraction σ that
rises linearly from 0 at the cracking pressure p_c to 1 at p_c + Δ_o (fully open), its
corners rounded by softplus functions of width δ_v,

.. math:: \sigma = \frac{\delta_v}{\Delta_o}\Big[s\Big(\frac{\Delta P - p_c}{\delta_v}\Big)
          - s\Big(\frac{\Delta P - p_c - \Delta_o}{\delta_v}\Big)\Big],
          \qquad s(x) = \ln(1 + e^x)

(the area-vs-pressure ramp of WEC-Sim's PTO-Sim check valve). Since the law is odd in ΔP and
σ > 0, :math:`Q\,\Delta P \ge 0` always (a valve never generates power); the reverse
leakage decays as :math:`e^{-(p_c + |\Delta P|)/\delta_v}`, nil beyond a few δ_v.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from wearlife.errors import InputError, check_nonnegative, check_positive

#: Flow-law codes used inside the compiled core.
ORIFICE = 0
BORUTZKY = 1
VALVE_MODELS = {"orifice": ORIFICE, "borutzky": BORUTZKY}


@dataclass(frozen=True, kw_only=True)
class CheckValve:
    """Check-valve parameters.

    Attributes
    ----------
    model : str
        ``"borutzky"`` (Yang, Hals & Moan's choice, eq. 12) or ``"orifice"`` (eq. 11).
    discharge_coefficient : float
        c_d (= c_turb of eq. 12) [-].
    diameter : float
        D_val [m]; flow area A = π D²/4.
    transition_reynolds : float
        R_t of eq. 12 [-].
    cracking_pressure : float
        p_c, drop at which the poppet starts to open [Pa]; default 0.5 bar, a typical
        spring-loaded check valve (the bundled case's value).
    opening_range : float
        Δ_o, further drop to full opening [Pa].
    opening_width : float
        δ_v, corner rounding of the opening ramp [Pa] (regularisation; smaller is sharper).
    orifice_transition : float
        δ_o, the linear range of the regularised orifice law [Pa] (``model = "orifice"``).
    """

    model: str = "borutzky"
    discharge_coefficient: float = 0.6
    diameter: float
    transition_reynolds: float = 10.0
    cracking_pressure: float = 5.0e4
    opening_range: float = 2.0e5
    opening_width: float = 1.0e4
    orifice_transition: float = 1.0e2

    def __post_init__(self) -> None:
        if self.model not in VALVE_MODELS:
            raise InputError("pto.valve.model", self.model, "must be 'borutzky' or 'orifice'")
        check_positive("pto.valve.discharge_coefficient", self.discharge_coefficient)
        check_positive("pto.valve.diameter", self.diameter, "m")
        check_positive("pto.valve.transition_reynolds", self.transition_reynolds)
        check_nonnegative("pto.valve.cracking_pressure", self.cracking_pressure, "Pa")
        check_positive("pto.valve.opening_range", self.opening_range, "Pa")
        check_positive("pto.valve.opening_width", self.opening_width, "Pa")
        check_positive("pto.valve.orifice_transition", self.orifice_transition, "Pa")

    @property
    def area(self) -> float:
        """Flow area π D²/4 [m²]."""
        return math.pi * self.diameter**2 / 4.0

    def tightened(self, factor: float) -> CheckValve:
        """Copy with the regularisation widths divided by ``factor``."""
        return replace(
            self,
            opening_width=self.opening_width / factor,
            orifice_transition=self.orifice_transition / factor,
        )


@njit(cache=True)
def orifice_flow(dp, cd, area, rho, delta_o):
    """Regularised square-root orifice law (eq. 11) [m³/s] for the drop ``dp`` [Pa]."""
    return cd * area * math.sqrt(2.0 / rho) * dp / (dp * dp + delta_o * delta_o) ** 0.25


@njit(cache=True)
def borutzky_flow(dp, cd, area, diameter, nu, rt, rho):
    """Borutzky laminar–turbulent flow law (eq. 12) [m³/s] for the drop ``dp`` [Pa]."""
    lam = nu * rt / (2.0 * cd * diameter)
    q = cd * area * (math.sqrt(2.0 / rho * abs(dp) + lam * lam) - lam)
    return q if dp >= 0.0 else -q


@njit(cache=True)
def flow_law(dp, model, cd, area, diameter, nu, rt, rho, delta_o):
    """Two-way flow law selected by ``model`` (:data:`ORIFICE` or :data:`BORUTZKY`)."""
    if model == ORIFICE:
        return orifice_flow(dp, cd, area, rho, delta_o)
    return borutzky_flow(dp, cd, area, diameter, nu, rt, rho)


@njit(cache=True)
def _softplus(x):
    return max(x, 0.0) + math.log1p(math.exp(-abs(x)))


@njit(cache=True)
def opening_fraction(dp, p_crack, open_range, delta_v):
    """Smoothed linear opening ramp σ(ΔP) in [0, 1] of a spring-loaded check valve."""
    x = (dp - p_crack) / delta_v
    return delta_v / open_range * (_softplus(x) - _softplus(x - open_range / delta_v))


@njit(cache=True)
def check_valve_flow(
    dp, model, cd, area, diameter, nu, rt, rho, delta_o, p_crack, open_range, delta_v
):
    """Check-valve flow [m³/s], forward for ``dp`` > 0: flow law × opening fraction."""
    opening = opening_fraction(dp, p_crack, open_range, delta_v)
    return opening * flow_law(dp, model, cd, area, diameter, nu, rt, rho, delta_o)


def laminar_slope(valve: CheckValve, rho: float, nu: float) -> float:
    """dQ/dΔP of eq. 12 at zero drop, 2 c² A D/(ρ ν R_t) [m³/(s Pa)]."""
    c = valve.discharge_coefficient
    return 2.0 * c * c * valve.area * valve.diameter / (rho * nu * valve.transition_reynolds)


def valve_characteristic(
    valve: CheckValve, pressure_drop: np.ndarray, *, rho: float, nu: float
) -> dict[str, np.ndarray]:
    """Two-way flow of eqs. 11 (unregularised) and 12 over ``pressure_drop`` [Pa] (their Fig. 4).

    Returns ``{"pressure_drop", "orifice", "borutzky"}`` in Pa and m³/s.
    """
    dp = np.asarray(pressure_drop, dtype=float)
    c, a = valve.discharge_coefficient, valve.area
    orifice = c * a * np.sqrt(2.0 / rho * np.abs(dp)) * np.sign(dp)
    borutzky = np.array(
        [borutzky_flow(x, c, a, valve.diameter, nu, valve.transition_reynolds, rho) for x in dp]
    )
    return {"pressure_drop": dp.copy(), "orifice": orifice, "borutzky": borutzky}
