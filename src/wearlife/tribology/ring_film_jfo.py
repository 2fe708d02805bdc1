"""Mass-conserving (JFO) ring oil film: Elrod-Adams cavitation in complementarity form.

Same ring, load balance and backward-Euler march as :mod:`wearlife.tribology.ring_film`, but
the film may rupture and reform with the oil conserved (Jakobsson-Floberg-Olsson conditions).
Unknowns at each node: pressure p and fractional film content theta (oil volume per gap
volume). In the ring frame the liner slides at -U, so the mean oil velocity is c = -U/2 and
the transient Reynolds equation (MSU thesis eq. 4.15 with the oil content theta h in the
transport terms; Elrod 1981, "A cavitation algorithm", J. Lubrication Technology 103) is

.. math:: \\frac{\\partial (\\theta h)}{\\partial t} + \\frac{\\partial q}{\\partial x} = 0,\\quad
          q = -\\frac{h^3}{12\\mu}\\frac{\\partial p}{\\partial x} + c\\,\\theta h,

with the complementarity conditions of Giacopini, Fowell, Dini and Strozzi (2010, "A
mass-conserving complementarity formulation to study lubricant films in the presence of
cavitation", J. Tribology 132, 041702):
:math:`p - p_c \\ge 0,\\ 1 - \\theta \\ge 0,\\ (p - p_c)(1 - \\theta) = 0` (full film where
p > p_c, cavitated at p = p_c with theta < 1).

Discretisation: finite volumes on the uniform nodes of the face, cells of width dx around the
interior nodes, conductance k = ((h_i + h_{i+1})/2)^3 / (12 mu) at the faces, the Couette
flux c theta h as c (theta_up h_up + h_face - h_up): the oil content taken upwind (Elrod's type
differencing, which keeps the matrix below an M-matrix) plus a term independent of the
cavitation set that makes it central in the full film (second order there, first order in
the rupture position), backward Euler in time. The two edge nodes carry the gas pressures
(MSU thesis eq. 4.18). Summing the cell equations telescopes the fluxes, so the oil volume
V = sum theta h dx changes by exactly dt (q_top - q_bottom) per step (tested to 1e-6 over a
cycle).

For a given active set (which nodes are full) the cell equations are linear and tridiagonal:
a full node's unknown is p (theta = 1), a cavitated node's is theta (p = p_c). The set is found
by the primal-dual active-set iteration (Hintermueller, Ito and Kunisch 2002, "The
primal-dual active set strategy as a semismooth Newton method", SIAM J. Optim. 13): solve,
move full nodes with p < p_c to cavitated and cavitated nodes with theta > 1 to full (beyond
a round-off margin of 1e-12), repeat until no node moves. The system is an M-matrix (positive
diagonal, non-positive neighbours, column sums >= 0), for which this iteration terminates
when the cavity pressures are fixed; here a cavity joined to a gas edge takes that edge's
pressure (below), so the cavity pressures follow the set for ``CAVITY_PRESSURE_UPDATES``
passes and are then frozen (a solve that still does not settle in ``MAX_ACTIVE_SET_PASSES``
is reported as an error). Each pass is one Thomas solve.

Edges. Both edge nodes are oil reservoirs at the gas pressures (MSU thesis eq. 4.18, the
flooded ring of the thesis and of the half-Sommerfeld film), and a cavity that reaches an edge
is open to that edge's gas, at max(p_gas, p_c). Limitation: a reservoir at the outlet edge
(the liner slides out of the gap there) can feed oil back into the gap when the gas pressure
across the ring drives it; an outlet that only borders gas made some cycle solves drain
cavitated cells below theta = 0 and was not adopted.

Oil supply (starvation). The liner carries an oil layer of ``supply`` [m] (oil volume per
unit area) into the inlet, the edge the liner slides into the gap (the bottom edge while the
piston moves down). Where the inlet gap is wider than the layer, the inlet is a gas edge: its
node holds theta = supply / h_edge < 1 at the gas pressure, the inlet face passes exactly
the layer's flux c supply, and the partial film joined to it is at that gas pressure (the
gas fills the unwetted inlet and loads the face; the first full node beyond must reach it or
rupture). The full film then starts at a reformation front set by the JFO conditions, the
mass-conserving counterpart of the inlet-meniscus treatments of ring starvation (e.g. Tian
2002, "Modeling the performance of the piston ring-pack in internal combustion engines",
MIT thesis): for a steady parabolic face it ruptures where h(x_r) = supply and starts at
x_in with p(x_in) = p(x_r) (tested against that closed form). A supply at least the inlet
gap is the flooded case.

Shear along +x on the ring per unit area: tau = -(h/2 dp/dx + theta mu U / h), the
pressure-driven part in the full film and the Couette part on the oil fraction theta of the
gap (striated film).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from wearlife.tribology.asperity_contact import asperity_pressure

#: Active-set passes allowed per film solve before it is reported as not converged.
MAX_ACTIVE_SET_PASSES = 400
#: Passes during which the cavity pressures follow the active set (then frozen).
CAVITY_PRESSURE_UPDATES = 30


@njit(cache=True)
def jfo_film(
    x,
    shape,
    h0,
    h_prev,
    mu,
    u,
    inv_dt,
    p_top,
    p_bottom,
    p_cav,
    supply,
    theta_old,
    full,
    p,
    theta,
    work,
):
    """Mass-conserving film at minimum film ``h0`` [m] after one step from ``h_prev``.

    ``inv_dt`` is 1/dt [1/s] (0 for the steady film), ``theta_old`` the content of the previous
    step, ``full`` (int8, 1 = full film) the active set, updated in place with ``p`` [Pa] and
    ``theta`` [-]. ``supply`` is the liner's oil layer entering the inlet [m] (inf: flooded).
    ``work``: (8, n) scratch.
    Returns the number of active-set passes, or -1 if it did not settle.
    """
    n = x.shape[0]
    dx = x[1] - x[0]
    c = -0.5 * u
    h, kf, pc = work[0], work[1], work[2]
    lo, di, up, rhs, z = work[3], work[4], work[5], work[6], work[7]
    for i in range(n):
        h[i] = h0 + shape[i]
    # edge nodes at the gas pressures; an inlet wider than the liner's oil layer is a gas
    # edge with oil content theta = supply / h < 1 (at the outlet theta plays no part)
    p[0] = p_top
    p[n - 1] = p_bottom
    theta[0] = min(1.0, supply / h[0])
    theta[n - 1] = min(1.0, supply / h[n - 1])
    top_gas = theta[0] < 1.0
    bottom_gas = theta[n - 1] < 1.0
    p_top_gas = max(p_top, p_cav)
    p_bottom_gas = max(p_bottom, p_cav)
    m = n - 2
    for i in range(n - 1):
        hm = 0.5 * (h[i] + h[i + 1])
        kf[i] = hm * hm * hm / (12.0 * mu * dx)
    store = dx * inv_dt
    for sweep in range(MAX_ACTIVE_SET_PASSES):
        # cavity pressure p_c, but a cavity joined to an edge is open to that edge's gas; past
        # a gas edge's partial film the first full node must reach the gas pressure. Updated
        # with the set for the first passes, then frozen: with fixed thresholds the
        # iteration on the M-matrix system terminates.
        if sweep < CAVITY_PRESSURE_UPDATES:
            for i in range(n):
                pc[i] = p_cav
            i = 1
            while i < n - 1 and full[i] == 0:
                pc[i] = p_top_gas
                i += 1
            if top_gas and i < n - 1:
                pc[i] = p_top_gas
            i = n - 2
            while i > 0 and full[i] == 0:
                pc[i] = max(pc[i], p_bottom_gas)
                i -= 1
            if bottom_gas and i > 0:
                pc[i] = max(pc[i], p_bottom_gas)
        for r in range(m):
            i = r + 1
            b = store * theta_old[i] * (h_prev + shape[i])
            # coefficients of cell i on the pressure (cp) and content (ct) of nodes i-1, i, i+1
            cp_l, cp_d, cp_u = -kf[i - 1], kf[i - 1] + kf[i], -kf[i]
            ct_l, ct_d, ct_u = 0.0, store * h[i], 0.0
            # Couette flux c theta h through the faces: theta h upwind, plus the set-independent
            # c (h_face - h_upwind) that makes it central in the full film (theta = 1); a
            # face into the gap from a gas edge passes exactly c theta h of the liner's layer
            if c >= 0.0:
                ct_d += c * h[i]
                ct_l -= c * h[i - 1]
                b -= 0.5 * c * (h[i + 1] - h[i])
                if not (top_gas and i == 1):
                    b += 0.5 * c * (h[i] - h[i - 1])
            else:
                ct_u += c * h[i + 1]
                ct_d -= c * h[i]
                b += 0.5 * c * (h[i - 1] - h[i])
                if not (bottom_gas and i == n - 2):
                    b -= 0.5 * c * (h[i] - h[i + 1])
            # a full node's unknown is p (theta = 1), a cavitated one's theta (p = p_c); the
            # edge nodes are known
            lo[r] = 0.0
            up[r] = 0.0
            if i - 1 == 0:
                b -= cp_l * p[0] + ct_l * theta[0]
            elif full[i - 1] == 1:
                lo[r] = cp_l
                b -= ct_l
            else:
                lo[r] = ct_l
                b -= cp_l * pc[i - 1]
            if full[i] == 1:
                di[r] = cp_d
                b -= ct_d
            else:
                di[r] = ct_d
                b -= cp_d * pc[i]
            if i + 1 == n - 1:
                b -= cp_u * p[n - 1] + ct_u * theta[n - 1]
            elif full[i + 1] == 1:
                up[r] = cp_u
                b -= ct_u
            else:
                up[r] = ct_u
                b -= cp_u * pc[i + 1]
            rhs[r] = b
        # Thomas algorithm
        for r in range(1, m):
            w = lo[r] / di[r - 1]
            di[r] -= w * up[r - 1]
            rhs[r] -= w * rhs[r - 1]
        z[m - 1] = rhs[m - 1] / di[m - 1]
        for r in range(m - 2, -1, -1):
            z[r] = (rhs[r] - up[r] * z[r + 1]) / di[r]
        moved = 0
        # switch only on violations beyond round-off (a film at rest sits exactly at p_c)
        p_tol = 1e-12 * max(abs(p_top), abs(p_bottom), p_cav)
        for r in range(m):
            i = r + 1
            if full[i] == 1:
                p[i] = z[r]
                theta[i] = 1.0
                if z[r] < pc[i] - p_tol:
                    full[i] = 0
                    moved += 1
            else:
                p[i] = pc[i]
                theta[i] = z[r]
                if z[r] > 1.0 + 1e-12:
                    full[i] = 1
                    moved += 1
        if moved == 0:
            return sweep + 1
    return -1


@njit(cache=True)
def _face_flux(c, mu, dx, h_a, h_b, p_a, p_b, th_a, th_b, starved):
    """Oil flux [m^2/s] along +x through the face between nodes a and b (as in the cells)."""
    hm = 0.5 * (h_a + h_b)
    h_up = h_a if c >= 0.0 else h_b
    conv = c * ((th_a if c >= 0.0 else th_b) * h_up + (0.0 if starved else hm - h_up))
    return -hm * hm * hm / (12.0 * mu * dx) * (p_b - p_a) + conv


@njit(cache=True)
def _jfo_load(x, shape, h0, mu, u, sigma, asp, p, theta):
    """Film + asperity load [N/m] and shear [N/m] (along +x on the ring) of a solved film."""
    n = x.shape[0]
    dx = x[1] - x[0]
    load = 0.0
    couette = 0.0
    poiseuille = 0.0
    q_prev = 0.0
    t_prev = 0.0
    for i in range(n):
        hi = h0 + shape[i]
        q = p[i] + asperity_pressure(hi / sigma, asp)
        t = theta[i] / hi
        if i > 0:
            load += 0.5 * dx * (q_prev + q)
            couette += 0.5 * dx * (t_prev + t)
            poiseuille += 0.25 * (hi + h0 + shape[i - 1]) * (p[i] - p[i - 1])
        q_prev = q
        t_prev = t
    return load, -(poiseuille + mu * u * couette)


@njit(cache=True)
def _jfo_excess(x, shape, s, args, theta_old, full, p, theta, work):
    """log(W / target) at s = log h_0 (decreasing in s); -inf if the active set did not settle.

    ``args`` = (mu, U, h_prev, 1/dt, p_top, p_bottom, p_cav, supply, sigma, K E', target).
    """
    mu, u, h_prev, inv_dt, p_top, p_bottom, p_cav, supply, sigma, asp, target = args
    h0 = math.exp(s)
    passes = jfo_film(
        x,
        shape,
        h0,
        h_prev,
        mu,
        u,
        inv_dt,
        p_top,
        p_bottom,
        p_cav,
        supply,
        theta_old,
        full,
        p,
        theta,
        work,
    )
    if passes < 0:
        return -math.inf
    w, _ = _jfo_load(x, shape, h0, mu, u, sigma, asp, p, theta)
    return math.log(max(w, 1e-300) / target)


@njit(cache=True)
def _jfo_balance(x, shape, guess, slope, args, lo, hi, theta_old, full, p, theta, work):
    """Log film s = log h_0 with log(W/target) = 0 by the secant method, with a bracket.

    Starts at ``guess`` with the slope d log W / d log h_0 = ``slope`` of the previous sample;
    a step that leaves the bracket [a, b] (W decreases with h_0) is replaced by bisection.
    ``p`` and ``theta`` hold the film at the returned s. Returns (s, slope, capped, failed).
    """
    a = lo
    b = hi
    a_tried = False
    b_tried = False
    s = min(max(guess, lo), hi)
    dg = slope
    g_last = 0.0
    s_last = s
    for it in range(100):
        g = _jfo_excess(x, shape, s, args, theta_old, full, p, theta, work)
        if g == -math.inf:
            return s, dg, 0, 1
        if it > 0 and s != s_last:
            d = (g - g_last) / (s - s_last)
            if d < 0.0:
                dg = d
        if g >= 0.0:
            a = s
            a_tried = True
            if s >= hi:
                return s, dg, 1, 0
        else:
            b = s
            b_tried = True
            if s <= lo:
                return s, dg, 0, 0
        if abs(g) < 1e-10:
            return s, dg, 0, 0
        step = max(min(-g / dg, 1.0), -1.0)
        t = min(max(s + step, lo), hi)
        inside = (t > a or (t == a and not a_tried)) and (t < b or (t == b and not b_tried))
        if not inside:
            t = 0.5 * (a + b)
        if abs(t - s) < 1e-13:
            return s, dg, 0, 0
        s_last = s
        g_last = g
        s = t
    return s, dg, 0, 0


@njit(cache=True)
def jfo_film_cycle(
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
    supply,
    sigma,
    asp,
    h_lo,
    h_hi,
    theta,
    full,
    h_min_out,
    shear_out,
    load_out,
    volume_out,
    flux_out,
):
    """March the mass-conserving film over the samples (backward Euler in h_0 and theta h).

    Per sample the load balance log(W/target) = 0 is solved for s = log h_0 by
    :func:`_jfo_balance` from the previous film extrapolated linearly in s, each evaluation a
    :func:`jfo_film` solve from the previous sample's content. ``theta`` and ``full`` carry the
    film state in and out (periodic restarts). Outputs per unit circumference: shear [N/m],
    load [N/m], oil volume over the interior cells [m^2], and the oil flux through the top and
    bottom cell faces along +x [m^2/s]. Returns (samples capped at ``h_hi``, samples whose
    active set did not settle).
    """
    n = u.shape[0]
    nx = x.shape[0]
    dx = x[1] - x[0]
    width = x[nx - 1] - x[0]
    lo_bound = math.log(h_lo)
    hi_bound = math.log(h_hi)
    inv_dt = 1.0 / dt
    p = np.empty(nx)
    th = np.empty(nx)
    work = np.empty((8, nx))
    theta_old = theta.copy()
    h_prev = h_start
    s_prev = math.log(h_start)
    trend = 0.0
    slope = -2.0
    capped = 0
    failed = 0
    for k in range(n):
        target = (p_back[k] + p_ten) * width
        for i in range(nx):
            theta_old[i] = theta[i]
        args = (
            mu[k],
            u[k],
            h_prev,
            inv_dt,
            p_top[k],
            p_bottom[k],
            p_cav,
            supply,
            sigma,
            asp,
            target,
        )
        s, slope, cap, fail = _jfo_balance(
            x,
            shape,
            s_prev + trend,
            slope,
            args,
            lo_bound,
            hi_bound,
            theta_old,
            full,
            p,
            th,
            work,
        )
        capped += cap
        failed += fail
        h_new = math.exp(s)
        w, sh = _jfo_load(x, shape, h_new, mu[k], u[k], sigma, asp, p, th)
        h_min_out[k] = h_new
        shear_out[k] = sh
        load_out[k] = w
        vol = 0.0
        for i in range(1, nx - 1):
            vol += th[i] * (h_new + shape[i]) * dx
        volume_out[k] = vol
        c = -0.5 * u[k]
        flux_out[k, 0] = _face_flux(
            c,
            mu[k],
            dx,
            h_new + shape[0],
            h_new + shape[1],
            p[0],
            p[1],
            th[0],
            th[1],
            c > 0.0 and th[0] < 1.0,
        )
        flux_out[k, 1] = _face_flux(
            c,
            mu[k],
            dx,
            h_new + shape[nx - 2],
            h_new + shape[nx - 1],
            p[nx - 2],
            p[nx - 1],
            th[nx - 2],
            th[nx - 1],
            c < 0.0 and th[nx - 1] < 1.0,
        )
        for i in range(nx):
            theta[i] = th[i]
        trend = s - s_prev if k > 0 else 0.0
        s_prev = s
        h_prev = h_new
    return capped, failed
