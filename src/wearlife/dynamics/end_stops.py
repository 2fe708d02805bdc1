r"""Cushioned end stops of the PTO stroke: a compressive penetration force law and contacts.

Heave x positive up. The stops engage at ``lower`` and ``upper`` (heave of the body at which
the piston reaches its cushion). Penetration and its rate are

.. math:: \delta = x - x_{up},\ \dot\delta = \dot x\ \ (\text{upper});\qquad
          \delta = x_{low} - x,\ \dot\delta = -\dot x\ \ (\text{lower}),

and the contact force magnitude, acting only while :math:`\delta > 0` and only in
compression (never pulling the body back into the stop), is one of

* ``"linear"`` (Kelvin-Voigt spring-damper): :math:`F_c = \max(k\delta + c\dot\delta, 0)`,
  k [N/m], c [N s/m]. The force jumps to :math:`c\dot\delta` at impact. With the
  no-tension clamp the contact ends when the force returns to zero, before :math:`\delta`
  does, and the coefficient of restitution of a mass m is exactly (Schwager & Pöschel 2007,
  "Coefficient of restitution and linear-dashpot model revisited", Granular Matter 9:465)

  .. math:: e = \exp(-\beta t_c),\quad t_c = \frac{\pi - 2\arctan(\beta/\omega)}{\omega},
            \quad \beta = \frac{c}{2m},\ \omega = \sqrt{k/m - \beta^2};

* ``"hunt_crossley"`` (Hunt & Crossley 1975, "Coefficient of restitution interpreted as
  damping in vibroimpact", J. Appl. Mech. 42:440): :math:`F_c = \max(k\delta^n(1 +
  c\dot\delta), 0)`, k [N/m^n], c [s/m], exponent n (1.5 Hertzian, 1 linear). The damping
  grows with penetration, so the force is zero at impact and at separation (no sticky
  tension, no force jump); for small :math:`c v_0`, :math:`e \approx 1 - \tfrac23 c v_0`
  at impact speed v_0.

* ``"hydraulic"`` (cylinder cushion: a spear closes the main port at the stroke end, the
  trapped oil leaves through a cushion orifice, and a check valve bypasses it on the way out;
  Merritt 1967, "Hydraulic Control Systems", ch. 3 orifice law):
  :math:`F_c = \max(k\delta + q\,\max(\dot\delta, 0)^2, 0)` with the orifice coefficient
  :math:`q = \rho_{oil} A_c^3 / (2 C_d^2 A_o^2)` [kg/m] (cushion area A_c, orifice area A_o)
  and k [N/m] the cushion's oil-column stiffness; no damping while leaving.

Energy: the elastic energy stored in a stop is :math:`E_s = k\delta^{n+1}/(n+1)`, and the
power dissipated is the contact power less the rate of elastic storage,

.. math:: D = F_c\dot\delta - \frac{dE_s}{dt} = (F_c - k\delta^n)\,\dot\delta \ \ge 0,

(c k δ^n δ̇² for Hunt-Crossley, c δ̇² for the linear law, and :math:`-k\delta^n\dot\delta`
while the clamp holds the force at zero during a fast release), so that the buoy's energy
budget closes with :math:`\int D\,dt` as the end-stop loss.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.errors import InputError, check_nonnegative, check_positive

#: Contact force laws (codes used inside the compiled kernel).
LAWS = {"linear": 0, "hunt_crossley": 1, "hydraulic": 2}


@dataclass(frozen=True, kw_only=True)
class EndStops:
    """Stroke limits with cushions.

    Defaults: Yang, Hals & Moan's cylinder stroke 6 m (+/-3 m about mid-stroke), and a cushion that
    stops the r = 5 m buoy (M + A_inf ~ 4e5 kg) from 2 m/s within ~0.4 m at ~50 % of
    critical damping.

    Attributes
    ----------
    lower, upper : float
        Heave [m] at which the lower / upper stop engages (lower < upper).
    stiffness : float
        k [N/m] (linear) or [N/m^n] (Hunt-Crossley).
    damping : float
        c [N s/m] (linear), [s/m] (Hunt-Crossley) or q [kg/m] (hydraulic).
    law : str
        ``"linear"``, ``"hunt_crossley"`` or ``"hydraulic"``.
    exponent : float
        n of the Hunt-Crossley law [-] (1 to 3); the linear law uses 1.
    """

    lower: float = -3.0
    upper: float = 3.0
    stiffness: float = 1.0e7
    damping: float = 2.0e6
    law: str = "linear"
    exponent: float = 1.0

    def __post_init__(self) -> None:
        if not float(self.lower) < float(self.upper):
            raise InputError(
                "end_stops.lower", self.lower, f"must be < end_stops.upper = {self.upper} m"
            )
        check_positive("end_stops.stiffness", self.stiffness, "N/m^n")
        check_nonnegative("end_stops.damping", self.damping)
        if self.law not in LAWS:
            raise InputError("end_stops.law", self.law, f"must be one of {tuple(LAWS)}")
        if self.law != "hunt_crossley" and self.exponent != 1.0:
            raise InputError("end_stops.exponent", self.exponent, f"must be 1 for law '{self.law}'")
        if not 1.0 <= float(self.exponent) <= 3.0:
            raise InputError("end_stops.exponent", self.exponent, "must lie in [1, 3]")

    def kernel_args(self) -> tuple[float, float, float, float, float, int]:
        """(lower, upper, stiffness, damping, exponent, law code) for :func:`end_stop_force`."""
        return (
            float(self.lower),
            float(self.upper),
            float(self.stiffness),
            float(self.damping),
            float(self.exponent),
            LAWS[self.law],
        )

    def force(self, position, velocity) -> tuple[np.ndarray, np.ndarray]:
        """Force on the body [N] and dissipated power [W] at heave x [m] and velocity [m/s]."""
        x = np.atleast_1d(np.asarray(position, dtype=float))
        v = np.broadcast_to(np.asarray(velocity, dtype=float), x.shape)
        return end_stop_force_array(x, np.ascontiguousarray(v), *self.kernel_args())

    def stored_energy(self, position) -> np.ndarray:
        """Elastic energy k delta^(n+1) / (n+1) [J] stored in the stops at heave x [m]."""
        x = np.asarray(position, dtype=float)
        delta = np.maximum(x - self.upper, 0.0) + np.maximum(self.lower - x, 0.0)
        return self.stiffness * delta ** (self.exponent + 1.0) / (self.exponent + 1.0)


@njit(cache=True)
def contact_force(delta, rate, k, c, n, law):
    """(compressive force magnitude [N], dissipated power [W]) at penetration delta, rate.

    Also defined for delta <= 0 as the smooth continuation of the law (the linear law's
    k delta + c rate, Hunt-Crossley's zero), for integrators that hold the contact mode fixed
    between located engagement and release events (compiled).
    """
    d = max(delta, 0.0)
    elastic = k * d**n
    if law == 0:
        fc = k * delta + c * rate
    elif law == 1:
        fc = elastic * (1.0 + c * rate)
    else:
        fc = k * delta + c * max(rate, 0.0) ** 2
    fc = max(fc, 0.0)
    return fc, (fc - elastic) * rate


@njit(cache=True)
def end_stop_force(x, v, lower, upper, k, c, n, law):
    """(force on the body [N], dissipated power [W]) of the end stops at x, v (compiled)."""
    if x > upper:
        fc, d = contact_force(x - upper, v, k, c, n, law)
        return -fc, d
    if x < lower:
        fc, d = contact_force(lower - x, -v, k, c, n, law)
        return fc, d
    return 0.0, 0.0


@njit(cache=True)
def end_stop_force_array(x, v, lower, upper, k, c, n, law):
    """:func:`end_stop_force` over arrays of x and v (compiled)."""
    f = np.empty_like(x)
    d = np.empty_like(x)
    for i in range(x.shape[0]):
        f[i], d[i] = end_stop_force(x[i], v[i], lower, upper, k, c, n, law)
    return f, d


def restitution_linear(mass: float, stiffness: float, damping: float) -> float:
    """Closed-form coefficient of restitution of the linear law with no-tension clamp [-].

    Schwager & Pöschel (2007); see the module docstring. ``mass`` [kg] is the impacting mass
    (body plus A_inf for a floating body), valid for damping below critical (beta < sqrt(k/m)).
    """
    m = check_positive("mass", mass, "kg")
    k = check_positive("stiffness", stiffness, "N/m")
    beta = check_nonnegative("damping", damping, "N s/m") / (2.0 * m)
    if beta**2 >= k / m:
        raise InputError(
            "damping", damping, f"must be < critical 2 sqrt(k m) = {2 * math.sqrt(k * m):.4g} N s/m"
        )
    omega = math.sqrt(k / m - beta**2)
    return math.exp(-beta * (math.pi - 2.0 * math.atan(beta / omega)) / omega)


#: Time steps over the duration of a free-spring contact in :func:`single_impact`.
IMPACT_STEPS = 1000


@njit(cache=True)
def _impact(v0, m, k, c, n, law, dt, max_steps):
    """(peak force [N], separation speed [m/s]) of one impact, RK4 in time (compiled)."""
    d, r, peak = 0.0, v0, 0.0
    for _ in range(max_steps):
        a1 = -contact_force(d, r, k, c, n, law)[0] / m
        a2 = -contact_force(d + 0.5 * dt * r, r + 0.5 * dt * a1, k, c, n, law)[0] / m
        d3, r3 = d + 0.5 * dt * (r + 0.5 * dt * a1), r + 0.5 * dt * a2
        a3 = -contact_force(d3, r3, k, c, n, law)[0] / m
        a4 = -contact_force(d + dt * (r + 0.5 * dt * a2), r + dt * a3, k, c, n, law)[0] / m
        d += dt * (r + dt * (a1 + a2 + a3) / 6.0)
        r += dt * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0
        f = contact_force(d, r, k, c, n, law)[0]
        peak = max(peak, f)
        if d <= 0.0 or (r < 0.0 and f == 0.0):
            break
    return peak, -r


def single_impact(stops: EndStops, mass: float, speed) -> tuple[np.ndarray, np.ndarray]:
    r"""Peak force [N] and dissipated energy [J] of a mass hitting a stop at ``speed`` [m/s].

    The contact alone, :math:`m\ddot\delta = -F_c(\delta, \dot\delta)` from
    :math:`\delta = 0,\ \dot\delta = v_0` until the force is zero again with the mass
    leaving at :math:`v_1` (4th-order Runge-Kutta, :data:`IMPACT_STEPS` steps over the
    free-spring contact time :math:`\delta_0 / v_0`,
    :math:`k\delta_0^{n+1}/(n+1) = m v_0^2/2`); the dissipated energy is
    :math:`m (v_0^2 - v_1^2)/2` (the energy still stored when the no-tension clamp lets go is
    lost with it, as in :func:`contact_force`). Other forces on the body (waves, PTO) are left
    out: the contact, of the order of :math:`\pi\sqrt{m/k}`, is short against the wave
    period. ``mass`` is the impacting mass (a floating body's M + A_inf).
    """
    m = check_positive("mass", mass, "kg")
    v = np.atleast_1d(np.asarray(speed, dtype=float))
    _, _, k, c, n, law = stops.kernel_args()
    peak = np.zeros_like(v)
    energy = np.zeros_like(v)
    for i, v0 in enumerate(v):
        if not v0 > 0.0:
            continue
        d0 = (0.5 * (n + 1.0) * m * v0**2 / k) ** (1.0 / (n + 1.0))
        dt = d0 / v0 / IMPACT_STEPS
        peak[i], v1 = _impact(v0, m, k, c, n, law, dt, 100 * IMPACT_STEPS)
        energy[i] = 0.5 * m * (v0**2 - v1**2)
    return peak, energy


@dataclass(frozen=True, kw_only=True)
class EndStopContacts:
    """Contacts with the end stops in one time history.

    Attributes
    ----------
    side : numpy.ndarray
        +1 upper, -1 lower stop, per contact.
    start_time : numpy.ndarray
        Engagement time of each contact [s] (interpolated crossing of the stop position).
    impact_speed : numpy.ndarray
        |velocity| at engagement [m/s] (interpolated).
    peak_force : numpy.ndarray
        Largest contact force magnitude [N].
    dissipated_energy : numpy.ndarray
        Energy dissipated in the contact, trapezoidal integral of D [J].
    """

    side: np.ndarray
    start_time: np.ndarray
    impact_speed: np.ndarray
    peak_force: np.ndarray
    dissipated_energy: np.ndarray

    @property
    def count(self) -> int:
        """Number of contacts."""
        return len(self.side)

    def summary(self) -> dict[str, float]:
        """Count, largest peak force [N] and impact speed [m/s], total dissipated energy [J]."""
        empty = self.count == 0
        return {
            "end_stop_contacts": float(self.count),
            "end_stop_peak_force": 0.0 if empty else float(self.peak_force.max()),
            "end_stop_max_impact_speed": 0.0 if empty else float(self.impact_speed.max()),
            "end_stop_dissipated_energy": float(self.dissipated_energy.sum()),
        }


def _crossing(t, x, v, level, i):
    """(time, velocity) where x crosses ``level`` between samples i-1 and i (ends: sample)."""
    if i == 0 or i == len(t):
        j = min(i, len(t) - 1)
        return t[j], v[j]
    w = (level - x[i - 1]) / (x[i] - x[i - 1])
    return t[i - 1] + w * (t[i] - t[i - 1]), v[i - 1] + w * (v[i] - v[i - 1])


def count_contacts(time, position, velocity, stops: EndStops) -> EndStopContacts:
    """The contacts with ``stops`` in a sampled time history (time [s], heave [m], vel [m/s]).

    A contact is a maximal run of samples beyond one stop. Sample finely enough to resolve the
    contact (its duration is about pi sqrt(m/k)).
    """
    t = np.asarray(time, dtype=float)
    x = np.asarray(position, dtype=float)
    v = np.asarray(velocity, dtype=float)
    if not t.shape == x.shape == v.shape or t.ndim != 1:
        raise InputError(
            "time/position/velocity",
            (t.shape, x.shape, v.shape),
            "must be 1-D arrays of one length",
        )
    force, power = stops.force(x, v)
    _, _, k, c, n, law = stops.kernel_args()
    rows = []
    for side, beyond, level in (
        (1, x > stops.upper, stops.upper),
        (-1, x < stops.lower, stops.lower),
    ):
        edges = np.diff(np.concatenate([[0], beyond.astype(np.int8), [0]]))
        for i0, i1 in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True):
            t_in, v_in = _crossing(t, x, v, level, i0)
            t_out, v_out = _crossing(t, x, v, level, i1)
            # dissipation at the interpolated engagement and release (delta = 0) closes the
            # trapezoidal integral of D over the contact
            d_in = contact_force(0.0, side * v_in, k, c, n, law)[1] if i0 > 0 else power[i0]
            d_out = contact_force(0.0, side * v_out, k, c, n, law)[1] if i1 < len(t) else 0.0
            ts = np.concatenate([[t_in], t[i0:i1], [t_out]])
            ds = np.concatenate([[d_in], power[i0:i1], [d_out]])
            rows.append((side, t_in, abs(v_in), np.abs(force[i0:i1]).max(), np.trapezoid(ds, ts)))
    rows.sort(key=lambda r: r[1])
    cols = list(zip(*rows, strict=True)) if rows else [[]] * 5
    return EndStopContacts(
        side=np.array(cols[0], dtype=int),
        start_time=np.array(cols[1], dtype=float),
        impact_speed=np.array(cols[2], dtype=float),
        peak_force=np.array(cols[3], dtype=float),
        dissipated_energy=np.array(cols[4], dtype=float),
    )
