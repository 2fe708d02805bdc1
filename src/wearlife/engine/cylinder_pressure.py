"""Cylinder pressure over the 720-degree cycle, IMEP, BMEP and brake power (MSU thesis Sec. 4.2).

The MSU thesis generated its pressure traces so that they give Table 3's peak pressure and IMEP but
does not say how. Here a single-zone model does it: polytropic compression and expansion
(exponent n) with a Wiebe heat release, a blow-down from exhaust-valve opening to BDC and
constant intake and exhaust pressures. The heat released Q and the start of combustion are
fitted per speed (:func:`fit_wiebe`) to the target peak pressure and IMEP.

Closed part (IVC to EVO), first law with p V^n:

.. math:: \\frac{d(pV^n)}{d\\theta} = (n - 1) V^{n-1} \\frac{dQ}{d\\theta},\\qquad
          x_b = 1 - \\exp\\left[-a_w\\left(\\frac{\\theta - \\theta_s}{\\Delta\\theta}\\right)^{m+1}
          \\right]

(Heywood 1988, eq. 9.23 for the Wiebe function, a_w = 5, m = 2). Crank angle as in
:mod:`wearlife.engine`: firing TDC at theta = 2 pi.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from wearlife.constants import P_ATM
from wearlife.engine.kinematics import CrankGeometry, cylinder_volume, volume_derivative
from wearlife.errors import InputError, SimulationError, check_positive

FIRING_TDC = 2.0 * math.pi
CYCLE = 4.0 * math.pi
#: Internal grid of the synthetic trace [rad] (0.1 degree).
_FINE = np.linspace(0.0, CYCLE, 7201)


@dataclass(frozen=True, kw_only=True)
class WiebeCombustion:
    """Single-zone cylinder-pressure model.

    Attributes
    ----------
    heat_released : float
        Total heat released by combustion Q [J].
    start : float
        Start of combustion relative to firing TDC [rad] (negative = before TDC).
    duration : float
        Combustion duration Delta theta [rad].
    wiebe_a, wiebe_m : float
        Wiebe efficiency and form factors [-] (Heywood: 5 and 2).
    polytropic_exponent : float
        Exponent n of compression and expansion [-] (1.35, typical of Diesel cycles).
    intake_pressure, exhaust_pressure : float
        Manifold pressures during the gas-exchange strokes [Pa] (atmospheric: the MSU thesis gives
        no boost pressure).
    intake_closing : float
        Inlet-valve closing, start of compression [rad] (BDC, pi).
    exhaust_opening : float
        Exhaust-valve opening [rad] (140 degrees after firing TDC).
    """

    heat_released: float
    start: float
    duration: float = math.radians(60.0)
    wiebe_a: float = 5.0
    wiebe_m: float = 2.0
    polytropic_exponent: float = 1.35
    intake_pressure: float = P_ATM
    exhaust_pressure: float = P_ATM
    intake_closing: float = math.pi
    exhaust_opening: float = FIRING_TDC + math.radians(140.0)

    def __post_init__(self) -> None:
        check_positive("duration", self.duration, "rad")
        check_positive("intake_pressure", self.intake_pressure, "Pa")
        check_positive("exhaust_pressure", self.exhaust_pressure, "Pa")
        if not 1.0 < self.polytropic_exponent < 1.7:
            raise InputError(
                "polytropic_exponent", self.polytropic_exponent, "must lie in (1, 1.7)"
            )
        if self.heat_released < 0.0:
            raise InputError("heat_released", self.heat_released, "must be >= 0 J")


def burned_fraction(theta: np.ndarray, c: WiebeCombustion) -> np.ndarray:
    """Wiebe mass fraction burned x_b(theta) [-]."""
    z = np.clip((np.asarray(theta) - FIRING_TDC - c.start) / c.duration, 0.0, None)
    return 1.0 - np.exp(-c.wiebe_a * z ** (c.wiebe_m + 1.0))


def _fine_trace(g: CrankGeometry, c: WiebeCombustion) -> np.ndarray:
    th = _FINE
    n = c.polytropic_exponent
    V = cylinder_volume(th, g)
    p = np.empty_like(th)
    p[th < c.intake_closing] = c.intake_pressure
    closed = (th >= c.intake_closing) & (th <= c.exhaust_opening)
    i0 = int(np.argmax(closed))
    idx = np.nonzero(closed)[0]
    q = c.heat_released * burned_fraction(th[idx], c)
    # d(pV^n) = (n-1) V^(n-1) dQ, trapezoid on the 0.1-degree grid
    w = V[idx] ** (n - 1.0)
    dq = np.diff(q)
    pvn = c.intake_pressure * V[i0] ** n + (n - 1.0) * np.concatenate(
        ([0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * dq))
    )
    p[idx] = pvn / V[idx] ** n
    p_evo = p[idx[-1]]
    blow = (th > c.exhaust_opening) & (th < 3.0 * math.pi)
    weight = 0.5 * (
        1.0 + np.cos(math.pi * (th[blow] - c.exhaust_opening) / (3.0 * math.pi - c.exhaust_opening))
    )
    p[blow] = c.exhaust_pressure * (p_evo / c.exhaust_pressure) ** weight
    p[th >= 3.0 * math.pi] = c.exhaust_pressure
    return p


def synthetic_pressure(theta: np.ndarray, g: CrankGeometry, c: WiebeCombustion) -> np.ndarray:
    """Cylinder pressure [Pa] at crank angles ``theta`` [rad] (taken modulo 4 pi)."""
    return np.interp(np.mod(theta, CYCLE), _FINE, _fine_trace(g, c))


def imep(theta: np.ndarray, pressure: np.ndarray, g: CrankGeometry) -> float:
    r"""Net indicated mean effective pressure [Pa] over one closed cycle (eq. 4.10).

    .. math:: \mathrm{IMEP} = \frac{1}{V_D}\oint p\,\frac{dV}{d\theta}\,d\theta

    ``theta`` must span one full cycle [rad]; the integral is closed periodically.
    """
    th = np.asarray(theta, dtype=float)
    p = np.asarray(pressure, dtype=float)
    th_c = np.append(th, th[0] + CYCLE)
    p_c = np.append(p, p[0])
    return float(np.trapezoid(p_c * volume_derivative(th_c, g), th_c) / g.displaced_volume)


def bmep(imep_pa: float, mechanical_efficiency: float) -> float:
    """Brake mean effective pressure BMEP = eta_m IMEP [Pa] (eq. 4.11)."""
    return mechanical_efficiency * imep_pa


def brake_power(
    bmep_pa: float,
    engine_displacement: float,
    speed_rpm: float,
    revolutions_per_power_stroke: int = 2,
) -> float:
    """Brake power P_b = BMEP V_D N / (60 n_R) [W], N in rev/min (eq. 4.12, four stroke n_R=2)."""
    return bmep_pa * engine_displacement * speed_rpm / 60.0 / revolutions_per_power_stroke


def table3_speed_column(speed_rpm: float) -> float:
    """The MSU thesis Table 3's ``N_max [rev/sec]`` column: it equals pi N / 120 (= omega / 4).

    31.4, 39.3, 47.1, 55.0 at 1200-2100 rpm are pi N/120, not N/60 = 20-35 rev/s; using them
    in eq. 4.12 is what makes Table 3's power pi/2 = 1.57 times the four-stroke relation.
    """
    return math.pi * speed_rpm / 120.0


@dataclass(frozen=True, kw_only=True)
class PressureFit:
    """A fitted combustion and how close it came. Pressures in Pa."""

    combustion: WiebeCombustion
    peak_pressure: float
    imep: float
    target_peak_pressure: float
    target_imep: float


def fit_wiebe(
    g: CrankGeometry,
    *,
    peak_pressure: float,
    imep_target: float,
    template: WiebeCombustion | None = None,
) -> PressureFit:
    """Fit heat released Q and combustion start so the trace has the given peak and IMEP.

    Raises
    ------
    SimulationError
        If no combustion within the bounds (start -30..+60 degrees from TDC) reaches both
        targets within 0.5 %.
    """
    check_positive("peak_pressure", peak_pressure, "Pa")
    check_positive("imep", imep_target, "Pa")
    base = template or WiebeCombustion(heat_released=1.0, start=0.0)
    q_scale = imep_target * g.displaced_volume / 0.4  # indicated efficiency ~ 0.4

    def make(x: np.ndarray) -> WiebeCombustion:
        return _replace(base, heat_released=x[0] * q_scale, start=math.radians(x[1]))

    def residual(x: np.ndarray) -> np.ndarray:
        p = _fine_trace(g, make(x))
        return np.array(
            [p.max() / peak_pressure - 1.0, imep(_FINE[:-1], p[:-1], g) / imep_target - 1.0]
        )

    best = None
    for start_deg in (-10.0, 5.0, 20.0):
        sol = least_squares(
            residual,
            x0=[1.0, start_deg],
            bounds=([0.0, -30.0], [5.0, 60.0]),
            xtol=1e-12,
            ftol=1e-12,
        )
        if best is None or sol.cost < best.cost:
            best = sol
    c = make(best.x)
    p = _fine_trace(g, c)
    fit = PressureFit(
        combustion=c,
        peak_pressure=float(p.max()),
        imep=imep(_FINE[:-1], p[:-1], g),
        target_peak_pressure=peak_pressure,
        target_imep=imep_target,
    )
    if np.max(np.abs(residual(best.x))) > 5e-3:
        raise SimulationError(
            f"pressure fit failed: peak {fit.peak_pressure:.4g} Pa (target {peak_pressure:.4g}),"
            f" IMEP {fit.imep:.4g} Pa (target {imep_target:.4g})"
        )
    return fit


def _replace(c: WiebeCombustion, **changes: float) -> WiebeCombustion:
    fields = {k: getattr(c, k) for k in c.__dataclass_fields__}
    fields.update(changes)
    return WiebeCombustion(**fields)


def read_pressure_trace(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a measured trace: CSV with a header naming the units of its two columns.

    The first column is ``crank_angle_deg`` or ``crank_angle_rad`` (firing TDC at 360 degrees),
    the second ``pressure_Pa``, ``pressure_kPa`` or ``pressure_bar`` (absolute). Returns
    (crank angle [rad] in [0, 4 pi), pressure [Pa]) sorted by angle, covering one cycle.
    """
    path = Path(path)
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise InputError(
            "pressure_trace", str(path), f"cannot be read ({exc.__class__.__name__})"
        ) from None
    if len(rows) < 3 or len(rows[0]) < 2:
        raise InputError(
            "pressure_trace", str(path), "needs a header and at least 2 rows of 2 columns"
        )
    angle_units = {"crank_angle_deg": math.pi / 180.0, "crank_angle_rad": 1.0}
    p_units = {"pressure_pa": 1.0, "pressure_kpa": 1e3, "pressure_bar": 1e5}
    head = [h.strip() for h in rows[0][:2]]
    if head[0] not in angle_units or head[1].lower() not in p_units:
        raise InputError(
            "pressure_trace",
            ",".join(head),
            "header must be crank_angle_deg|crank_angle_rad, pressure_Pa|kPa|bar",
        )
    try:
        data = np.array([[float(r[0]), float(r[1])] for r in rows[1:] if r], dtype=float)
    except ValueError:
        raise InputError("pressure_trace", str(path), "all values must be numbers") from None
    theta = data[:, 0] * angle_units[head[0]]
    p = data[:, 1] * p_units[head[1].lower()]
    if not np.all(np.isfinite(data)) or np.any(p <= 0.0):
        raise InputError("pressure_trace", str(path), "pressures must be finite and > 0")
    order = np.argsort(theta)
    theta, p = theta[order], p[order]
    if theta[0] < 0.0 or theta[-1] >= CYCLE or theta[-1] - theta[0] < CYCLE * 0.99:
        raise InputError("pressure_trace", str(path), "crank angles must cover [0, 720) degrees")
    return theta, p


def trace_on_grid(theta_trace: np.ndarray, p_trace: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Periodic linear interpolation of a measured trace onto ``theta`` [rad] -> [Pa]."""
    return np.interp(np.mod(theta, CYCLE), theta_trace, p_trace, period=CYCLE)
