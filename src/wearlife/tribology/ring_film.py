"""Oil film between the ring face and the liner: Reynolds equation and load balance.

The MSU thesis eqs. 4.13-4.20, 4.23-4.25. Axial coordinate x across the ring face, 0 at the top
(combustion-side) edge, T_r at the bottom edge, positive down like the piston velocity U.
In the ring's frame the liner slides at -U, and the axisymmetric Reynolds equation (eq. 4.15)

.. math:: \\frac{d}{dx}\\left(h^3\\frac{dp}{dx}\\right) = -6\\mu U\\frac{dh}{dx}
          + 12\\mu\\frac{\\partial h}{\\partial t}

integrates once to eq. 4.16 and twice to eq. 4.17,

.. math:: p(x) = -6\\mu U I_1 + 12\\mu\\dot h I_2 + C_1 I_3 + C_2,\\quad
          I_1 = \\int_0^x\\frac{dx}{h^2},\\ I_2 = \\int_0^x\\frac{x\\,dx}{h^3},\\
          I_3 = \\int_0^x\\frac{dx}{h^3}

with p(0) = P_above, p(T_r) = P_below (eq. 4.18). The integrals are evaluated by the
trapezoidal rule on a uniform grid (:func:`film_pressure`). Where p falls below the cavitation
pressure the film ruptures; the half-Sommerfeld condition p = max(p, p_cav) is used for the load
and the shear acts only in the full film (an assumption: the thesis does not state one).

Parabolic face (Table 1 "crown height", "crown offset"):
h(x) = h_0 + delta ((x - x_c)/(T_r/2))^2, x_c = T_r/2 + offset, h_0 the minimum film.
A face worn to a radial depth d at its crown tip keeps the parabola outside a flat worn land:
h(x) = h_0 + max(delta ((x - x_c)/(T_r/2))^2 - d, 0).

Load balance per unit circumference (eq. 4.20): :math:`\\int_0^{T_r} (p + p_a)\\,dx = (P_{behind} +
P_{ten}) T_r` (p_a: asperity contact, :mod:`wearlife.tribology.asperity_contact`), with
the elastic pressure of the ring :math:`P_{ten} = 2F_t/(D T_r)` from the diametral tension
F_t. Marched in time with backward Euler in h_0 (the squeeze term makes the
problem stiff at small films): at each step the h_0 that balances the load with
dh_0/dt = (h_0 - h_0^{prev})/dt is found by Newton's method in log h_0 with the analytic
slope of the load (:func:`_film_state`), safeguarded by bisection.

``cavitation = "mass_conserving"`` replaces the half-Sommerfeld film by the Elrod-Adams /
JFO film of :mod:`wearlife.tribology.ring_film_jfo` (same load balance), which also takes a
finite oil supply at the inlet.

Hydrodynamic friction on the ring along +x per unit area (eq. 4.23, signed):
tau = -(h/2 dp/dx + mu U/h), integrated over the face and the circumference (eqs. 4.24-4.25).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.errors import InputError, SimulationError, check_nonnegative, check_positive
from wearlife.tribology.asperity_contact import AsperityContact, asperity_pressure
from wearlife.tribology.ring_film_jfo import jfo_film_cycle


@dataclass(frozen=True, kw_only=True)
class RingFace:
    """Fire-ring face and tension (MSU thesis Table 1), SI.

    Attributes
    ----------
    height : float
        Axial height (Table 1 "thickness") T_r [m], the width of the lubricated face.
    crown_height : float
        Parabolic crown drop delta at the edges of a centred crown [m].
    crown_offset : float
        Offset of the crown from mid-face, positive down [m].
    diametral_tension : float
        F_t [N].
    bore : float
        D [m].
    worn_depth : float
        Radial wear d of the crown tip [m]: the face is worn flat where the new profile stood
        proud of the worn surface (0: a new ring).
    """

    height: float
    crown_height: float
    crown_offset: float
    diametral_tension: float
    bore: float
    worn_depth: float = 0.0

    def __post_init__(self) -> None:
        check_positive("height", self.height, "m")
        check_nonnegative("crown_height", self.crown_height, "m")
        check_positive("diametral_tension", self.diametral_tension, "N")
        check_positive("bore", self.bore, "m")
        check_nonnegative("worn_depth", self.worn_depth, "m")

    @property
    def elastic_pressure(self) -> float:
        """P_ten = 2 F_t / (D T_r) [Pa], the ring's own radial pressure."""
        return 2.0 * self.diametral_tension / (self.bore * self.height)


def face_profile(x: np.ndarray, face: RingFace, h0: float) -> np.ndarray:
    """Film thickness h(x) [m] over the face for a minimum film h0 [m] (worn land flat)."""
    half = face.height / 2.0
    xc = half + face.crown_offset
    crown = face.crown_height * ((np.asarray(x) - xc) / half) ** 2
    return h0 + np.maximum(crown - face.worn_depth, 0.0)


@njit(cache=True)
def film_pressure(x, h, mu, u, hdot, p_top, p_bottom, p_out, dpdx_out):
    """Full-film pressure (eq. 4.17) and its gradient (eq. 4.16) on nodes x [m] for h [m]."""
    n = x.shape[0]
    i1 = 0.0
    i2 = 0.0
    i3 = 0.0
    c_u = -6.0 * mu * u
    c_s = 12.0 * mu * hdot
    # cumulative I1, I2, I3: I1 is kept in p_out, I2 in dpdx_out, I3 in acc3
    acc3 = np.empty(n)
    p_out[0] = 0.0
    dpdx_out[0] = 0.0
    acc3[0] = 0.0
    for k in range(1, n):
        dx = x[k] - x[k - 1]
        a0 = 1.0 / (h[k - 1] * h[k - 1])
        a1 = 1.0 / (h[k] * h[k])
        b0 = a0 / h[k - 1]
        b1 = a1 / h[k]
        i1 += 0.5 * dx * (a0 + a1)
        i2 += 0.5 * dx * (x[k - 1] * b0 + x[k] * b1)
        i3 += 0.5 * dx * (b0 + b1)
        p_out[k] = i1
        dpdx_out[k] = i2
        acc3[k] = i3
    c1 = (p_bottom - p_top - c_u * i1 - c_s * i2) / i3
    for k in range(n):
        p_out[k] = c_u * p_out[k] + c_s * dpdx_out[k] + c1 * acc3[k] + p_top
        hk = h[k]
        dpdx_out[k] = c_u / (hk * hk) + (c_s * x[k] + c1) / (hk * hk * hk)


@njit(cache=True)
def _film_state(x, shape, h0, mu, u, hdot, dhdot, p_top, p_bottom, p_cav, sigma, asp, work):
    """Half-Sommerfeld load W [N/m], its slope dW/dh_0 [N/m^2] and the shear [N/m] at h_0.

    W = int (max(p, p_cav) + p_a) dx with p from eq. 4.17 (trapezoidal I_1, I_2, I_3) and
    the squeeze rate ``hdot`` with d(hdot)/dh_0 = ``dhdot``. The slope differentiates the
    same quadrature: dI_1/dh_0 = -2 I_3, dI_2/dh_0 = -3 int x/h^4, dI_3/dh_0 = -3 int 1/h^4,
    dp_a/dh_0 = -6.804 p_a / ((4 - lambda) sigma). Shear: eq. 4.23 in the full film only.
    ``work`` holds (6, n) scratch rows.
    """
    n = x.shape[0]
    h, i1, i2, i3, k2, k3 = work[0], work[1], work[2], work[3], work[4], work[5]
    i1[0] = 0.0
    i2[0] = 0.0
    i3[0] = 0.0
    k2[0] = 0.0
    k3[0] = 0.0
    h[0] = h0 + shape[0]
    r = 1.0 / h[0]
    a0 = r * r
    b0 = a0 * r
    c0 = b0 * r
    xb0 = x[0] * b0
    xc0 = x[0] * c0
    for k in range(1, n):
        h[k] = h0 + shape[k]
        r = 1.0 / h[k]
        a1 = r * r
        b1 = a1 * r
        c1 = b1 * r
        xb1 = x[k] * b1
        xc1 = x[k] * c1
        half_dx = 0.5 * (x[k] - x[k - 1])
        i1[k] = i1[k - 1] + half_dx * (a0 + a1)
        i2[k] = i2[k - 1] + half_dx * (xb0 + xb1)
        i3[k] = i3[k - 1] + half_dx * (b0 + b1)
        k2[k] = k2[k - 1] + half_dx * (xc0 + xc1)
        k3[k] = k3[k - 1] + half_dx * (c0 + c1)
        a0, b0, c0, xb0, xc0 = a1, b1, c1, xb1, xc1
    m = n - 1
    c_u = -6.0 * mu * u
    c_s = 12.0 * mu * hdot
    dc_s = 12.0 * mu * dhdot
    c_1 = (p_bottom - p_top - c_u * i1[m] - c_s * i2[m]) / i3[m]
    dc_1 = (2.0 * c_u * i3[m] - dc_s * i2[m] + 3.0 * c_s * k2[m] + 3.0 * c_1 * k3[m]) / i3[m]
    load = 0.0
    slope = 0.0
    shear = 0.0
    q_prev = 0.0
    dq_prev = 0.0
    s_prev = 0.0
    for k in range(n):
        hk = h[k]
        p = c_u * i1[k] + c_s * i2[k] + c_1 * i3[k] + p_top
        if p < p_cav:
            p = p_cav
            dp = 0.0
            tau = 0.0
        else:
            dp = -2.0 * c_u * i3[k] + dc_s * i2[k] - 3.0 * c_s * k2[k]
            dp += dc_1 * i3[k] - 3.0 * c_1 * k3[k]
            dpdx = (c_u + (c_s * x[k] + c_1) / hk) / (hk * hk)
            tau = -(0.5 * hk * dpdx + mu * u / hk)
        lam = hk / sigma
        if lam < 4.0:
            pa = asperity_pressure(lam, asp)
            p += pa
            dp -= 6.804 * pa / ((4.0 - lam) * sigma)
        if k > 0:
            half_dx = 0.5 * (x[k] - x[k - 1])
            load += half_dx * (q_prev + p)
            slope += half_dx * (dq_prev + dp)
            shear += half_dx * (s_prev + tau)
        q_prev = p
        dq_prev = dp
        s_prev = tau
    return load, slope, shear


@njit(cache=True)
def _balance_film(
    x, shape, guess, mu, u, h_prev, dt, p_top, p_bottom, p_cav, sigma, asp, target, lo, hi, work
):
    """Film that balances the load, log(W/target) = 0, by safeguarded Newton in s = log h_0.

    W decreases with h_0, so every evaluation shrinks the bracket [a, b] (initially the
    bounds ``lo``, ``hi`` in log h_0); a Newton step that leaves it is replaced by bisection.
    Returns (s, load W, shear, capped) at the last evaluated s; capped is 1 when the load
    exceeds the target even at ``hi``.
    """
    a = lo
    b = hi
    a_tried = False
    b_tried = False
    s = min(max(guess, lo), hi)
    w = 0.0
    sh = 0.0
    for _ in range(100):
        h0 = math.exp(s)
        w, dw, sh = _film_state(
            x,
            shape,
            h0,
            mu,
            u,
            (h0 - h_prev) / dt,
            1.0 / dt,
            p_top,
            p_bottom,
            p_cav,
            sigma,
            asp,
            work,
        )
        g = math.log(max(w, 1e-300) / target)
        if g >= 0.0:
            a = s
            a_tried = True
            if s >= hi:
                return s, w, sh, 1
        else:
            b = s
            b_tried = True
            if s <= lo:
                break
        if abs(g) < 1e-10:
            break
        dg = dw * h0 / max(w, 1e-300)
        step = -g / dg if dg < 0.0 else 0.0
        t = min(max(s + step, lo), hi)
        inside = (t > a or (t == a and not a_tried)) and (t < b or (t == b and not b_tried))
        if step == 0.0 or not inside:
            t = 0.5 * (a + b)
        if abs(t - s) < 1e-13:
            break
        s = t
    return s, w, sh, 0


@njit(cache=True)
def film_cycle(
    x,
    shape,
    mu,
    u,
    p_top,
    p_bottom,
    p_back,
    p_ten,
    dt,
    h_start,
    p_cav,
    sigma,
    asp,
    h_lo,
    h_hi,
    h_min_out,
    shear_out,
    load_out,
):
    """March the minimum film h_0 over the samples (backward Euler, half-Sommerfeld).

    At each sample the load balance log(W/target) = 0 is solved for log h_0 by Newton's method
    with the analytic slope (:func:`_balance_film`), started from the previous film
    extrapolated linearly in log h_0. Per unit circumference: shear_out [N/m] along +x on the
    ring, load_out [N/m] carried by the film and asperities. Returns the number of samples
    where h_0 hit ``h_hi``.
    """
    n = u.shape[0]
    nx = x.shape[0]
    work = np.empty((6, nx))
    width = x[nx - 1] - x[0]
    lo_bound = math.log(h_lo)
    hi_bound = math.log(h_hi)
    h_prev = h_start
    s_prev = math.log(h_start)
    trend = 0.0
    capped = 0
    for k in range(n):
        target = (p_back[k] + p_ten) * width
        s, w, sh, cap = _balance_film(
            x,
            shape,
            s_prev + trend,
            mu[k],
            u[k],
            h_prev,
            dt,
            p_top[k],
            p_bottom[k],
            p_cav,
            sigma,
            asp,
            target,
            lo_bound,
            hi_bound,
            work,
        )
        capped += cap
        h_min_out[k] = math.exp(s)
        shear_out[k] = sh
        load_out[k] = w
        trend = s - s_prev if k > 0 else 0.0
        s_prev = s
        h_prev = h_min_out[k]
    return capped


#: Film rupture models of :func:`solve_film`.
CAVITATION_MODELS = ("half_sommerfeld", "mass_conserving")


@dataclass(frozen=True, kw_only=True)
class FilmResult:
    """Oil film over the cycle.

    Attributes
    ----------
    min_film_thickness : numpy.ndarray
        h_0 [m].
    hydrodynamic_friction : numpy.ndarray
        Viscous friction on the ring along +x (down) [N], whole circumference.
    normal_load : numpy.ndarray
        Radial load of the ring on the liner, eq. 4.19: 2 pi r T_r (P_behind + P_ten) [N].
    capped_samples : int
        Samples where the film reached the upper search bound (ring collapse).
    oil_volume : numpy.ndarray or None
        Mass-conserving model only: oil in the gap over the interior cells after each sample,
        per unit circumference [m^2].
    oil_flux : numpy.ndarray or None
        Mass-conserving model only: (n, 2) oil flux through the top and bottom cell faces
        along +x (down), per unit circumference [m^2/s].
    """

    min_film_thickness: np.ndarray
    hydrodynamic_friction: np.ndarray
    normal_load: np.ndarray
    capped_samples: int
    oil_volume: np.ndarray | None = None
    oil_flux: np.ndarray | None = None


def solve_film(
    *,
    face: RingFace,
    viscosity: np.ndarray,
    velocity: np.ndarray,
    p_top: np.ndarray,
    p_bottom: np.ndarray,
    p_back: np.ndarray,
    dt: float,
    cavitation_pressure: float,
    roughness: float,
    asperities: AsperityContact | None = None,
    nodes: int = 201,
    cycles: int = 2,
    h_start: float = 2e-6,
    h_bounds: tuple[float, float] = (1e-9, 1e-4),
    cavitation: str = "half_sommerfeld",
    oil_supply: float | None = None,
) -> FilmResult:
    """Film thickness and hydrodynamic friction over the samples (repeated ``cycles`` times).

    ``roughness`` is the composite sigma [m]; ``asperities`` (default
    :class:`AsperityContact`) adds the asperity load to the balance. ``cavitation``:
    ``"half_sommerfeld"`` (p = max(p, p_cav), :func:`film_cycle`) or ``"mass_conserving"``
    (Elrod-Adams / JFO, :mod:`wearlife.tribology.ring_film_jfo`). ``oil_supply`` [m]: oil
    layer the liner brings to the inlet edge (mass-conserving model only; None = flooded).
    """
    check_positive("dt", dt, "s")
    check_positive("roughness", roughness, "m")
    if cavitation not in CAVITATION_MODELS:
        raise InputError("cavitation", cavitation, "must be one of " + ", ".join(CAVITATION_MODELS))
    if oil_supply is not None:
        check_positive("oil_supply", oil_supply, "m")
        if cavitation != "mass_conserving":
            raise InputError(
                "oil_supply", oil_supply, "needs cavitation = mass_conserving (oil is tracked)"
            )
    asp = (asperities or AsperityContact()).scale
    x = np.linspace(0.0, face.height, nodes)
    shape = face_profile(x, face, 0.0)
    arrays = [
        np.ascontiguousarray(a, dtype=float) for a in (viscosity, velocity, p_top, p_bottom, p_back)
    ]
    n = arrays[0].size
    h_min, shear, load = np.empty(n), np.empty(n), np.empty(n)
    common = (face.elastic_pressure, dt)
    h0 = h_start
    capped = 0
    volume = flux = None
    if cavitation == "mass_conserving":
        volume, flux = np.empty(n), np.empty((n, 2))
        theta = np.ones(nodes)
        full = np.ones(nodes, dtype=np.int8)
        supply = math.inf if oil_supply is None else float(oil_supply)
    for _ in range(cycles):
        if cavitation == "mass_conserving":
            capped, failed = jfo_film_cycle(
                x,
                shape,
                *arrays,
                *common,
                h0,
                cavitation_pressure,
                supply,
                roughness,
                asp,
                *h_bounds,
                theta,
                full,
                h_min,
                shear,
                load,
                volume,
                flux,
            )
            if failed:
                raise SimulationError(
                    f"mass-conserving film: cavitation set did not settle at {failed} samples"
                )
        else:
            capped = film_cycle(
                x,
                shape,
                *arrays,
                *common,
                h0,
                cavitation_pressure,
                roughness,
                asp,
                *h_bounds,
                h_min,
                shear,
                load,
            )
        h0 = h_min[-1]
    circumference = math.pi * face.bore
    return FilmResult(
        min_film_thickness=h_min.copy(),
        hydrodynamic_friction=shear * circumference,
        normal_load=(arrays[4] + face.elastic_pressure) * face.height * circumference,
        capped_samples=int(capped),
        oil_volume=volume,
        oil_flux=flux,
    )
