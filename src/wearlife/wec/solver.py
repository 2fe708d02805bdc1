r"""The one stiff solver of the WEC model: fixed-step BDF2 with a simplified Newton iteration.

The coupled body + PTO system is stiff: with Borutzky's valve law the laminar slope at zero
drop of a D = 0.02 m valve is ~1e-5 m³/(s Pa), so a chamber of 0.01 m³ at β = 1.5 GPa relaxes
in V/(β dQ/dΔP) ~ 1 ms (µs for the dead volume), the motor/accumulator loop and the shaft
spring add further fast modes — against a 9 s wave period. An explicit method would need
~1e-6 s steps. The solver uses the L-stable, second-order BDF2 formula with a fixed step h,

.. math:: y_{n+1} - \tfrac43 y_n + \tfrac13 y_{n-1} = \tfrac23 h f(t_{n+1}, y_{n+1}),

solved by a damped simplified Newton iteration (finite-difference Jacobian; the factorised
iteration matrix is kept from step to step and refreshed whenever the iteration contracts
slowly or needs a line-search cut; backtracking line search; convergence when the weighted
Newton update, or the error left after it estimated from the contraction rate θ as
θ/(1 − θ)·|Δ| (Hairer & Wanner, *Solving Ordinary Differential Equations II*, sec. IV.8), is
below ``tol`` of each state's scale). Implicit Euler starts the run and restarts it after each
controller event; a step whose Newton iteration fails is retried as 1, 2, 4 ...
:data:`MAX_SUBSTEPS` implicit-Euler substeps. BDF2 preserves linear invariants (total oil
mass) to round-off. (A linearly implicit Rosenbrock scheme, ROS2, was tried first and rejected:
one linearisation per step of the diode-like valves left the chamber pressures chattering and
a 12 % energy-balance residual.)

The solver knows nothing of the machine. It takes, as numba first-class functions (so that
this kernel is compiled once and cached for every machine):

* ``rhs(t, y, p, fexc, clamped, dy, aux)`` — the assembled right-hand side
  (:mod:`wearlife.wec.model`), writing dy/dt and the auxiliary outputs ``aux``, with the
  controller's DOF held (``clamped``) or free;
* ``event(t, h, y, y_new, aux, clamped, cs, cp)`` — the controller's event kernel
  (:mod:`wearlife.wec.controller`): while free, called at the end of each accepted step, it
  returns −1 or holds (applying its jump to ``y_new``); while held, called at each step
  start, it returns −1 or releases. A switch returns the energy it removes [J], booked into
  the energy column ``loss_column`` the controller declared; a hold that would release at
  once is not applied. ``cs`` is the controller's state, carried between calls.

Plus data: the typical scale of each state, the states and outputs that must stay positive
(oil and gas volumes, chamber volumes) and the output columns that are powers, integrated
(trapezoidal rule) into cumulative energies.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types

#: default Newton tolerance (relative and absolute, in units of each state's scale)
NEWTON_TOLERANCE = 1e-8
#: most Newton iterations per implicit stage
MAX_NEWTON = 30
#: most implicit-Euler substeps (powers of two) of a step whose BDF2 iteration failed
MAX_SUBSTEPS = 64
#: backtracking line-search halvings per Newton iteration
MAX_LINE_SEARCH = 12
#: relative finite-difference increment of the Jacobian columns
JACOBIAN_INCREMENT = 1e-7
#: contraction ratio above which the simplified iteration refreshes its Jacobian
SLOW_CONTRACTION = 0.3
#: leading scalars of the ``resume`` array (see :func:`resume_size`)
N_RESUME = 4

_VEC = types.float64[::1]
_IVEC = types.int64[::1]
_MAT = types.float64[:, ::1]
#: ``rhs(t, y, p, fexc, clamped, dy, aux)``
RHS_SIGNATURE = types.void(types.float64, _VEC, _VEC, _MAT, types.boolean, _VEC, _VEC)
#: ``event(t, h, y, y_new, aux, clamped, cs, cp) -> energy removed by a switch [J], or -1``
EVENT_SIGNATURE = types.float64(
    types.float64, types.float64, _VEC, _VEC, _VEC, types.boolean, _VEC, _VEC
)
RHS = types.FunctionType(RHS_SIGNATURE)
EVENT = types.FunctionType(EVENT_SIGNATURE)


def resume_size(n: int, n_energy: int) -> int:
    """Length of the ``resume`` array of :func:`integrate` for ``n`` states."""
    return N_RESUME + 2 * n + n_energy + n * n + n


@njit(cache=True)
def _lu_factor(a, piv):
    n = a.shape[0]
    for k in range(n):
        imax = k
        amax = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > amax:
                amax = abs(a[i, k])
                imax = i
        piv[k] = imax
        if imax != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[imax, j]
                a[imax, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[i, k] *= inv
            f = a[i, k]
            if f != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= f * a[k, j]


@njit(cache=True)
def _lu_solve(a, piv, b):
    n = a.shape[0]
    for k in range(n):
        if piv[k] != k:
            tmp = b[k]
            b[k] = b[piv[k]]
            b[piv[k]] = tmp
    for i in range(n):
        s = b[i]
        for j in range(i):
            s -= a[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= a[i, j] * b[j]
        b[i] = s / a[i, i]


@njit(cache=True)
def _domain_ok(y, positive):
    for i in range(y.size):
        if not math.isfinite(y[i]):
            return False
    for k in range(positive.size):
        if y[positive[k]] <= 0.0:
            return False
    return True


@njit(cache=True)
def _state_ok(y, aux, positive, positive_aux):
    if not _domain_ok(y, positive):
        return False
    for k in range(positive_aux.size):
        if aux[positive_aux[k]] <= 0.0:
            return False
    return True


@njit(cache=True)
def _newton(
    rhs,
    t1,
    y,
    a,
    alpha,
    h,
    p,
    fexc,
    clamped,
    typ,
    tol,
    positive,
    ws,
    jac,
    w,
    piv,
    f,
    fj,
    g,
    dlt,
    ytry,
    scratch,
    reuse,
):
    """Solve y − a − α h f(t1, y) = 0 in place by damped Newton; True when converged.

    With ``reuse`` the factorised iteration matrix of the previous call (same α h) is tried
    first; the Jacobian is refreshed whenever the simplified iteration contracts slowly or
    needs a line-search cut. ``scratch`` holds the outputs of the last evaluation (at y).
    """
    n = y.size
    refresh = not reuse
    have_f = False
    prev = np.inf
    for _ in range(MAX_NEWTON):
        if not have_f:
            rhs(t1, y, p, fexc, clamped, f, scratch)
        gnorm = 0.0
        for i in range(n):
            g[i] = y[i] - a[i] - alpha * h * f[i]
            ws[i] = 1.0 / (tol * (abs(y[i]) + typ[i]))
            gnorm = max(gnorm, abs(g[i]) * ws[i])
        fresh = refresh
        if refresh:
            for j in range(n):
                yj = y[j]
                d = JACOBIAN_INCREMENT * max(abs(yj), typ[j])
                y[j] = yj + d
                rhs(t1, y, p, fexc, clamped, fj, scratch)
                y[j] = yj
                for i in range(n):
                    jac[i, j] = (fj[i] - f[i]) / d
            for i in range(n):
                for j in range(n):
                    w[i, j] = -alpha * h * jac[i, j]
                w[i, i] += 1.0
            _lu_factor(w, piv)
            refresh = False
        for i in range(n):
            dlt[i] = -g[i]
        _lu_solve(w, piv, dlt)
        dnorm = 0.0
        for i in range(n):
            dnorm = max(dnorm, abs(dlt[i]) * ws[i])
        if not fresh and dnorm > 1.0 and dnorm > SLOW_CONTRACTION * prev:
            refresh = True  # simplified Newton contracts too slowly: new Jacobian
            have_f = True
            continue
        lam = 1.0
        accepted = False
        for _ls in range(MAX_LINE_SEARCH):
            for i in range(n):
                ytry[i] = y[i] + lam * dlt[i]
            if _domain_ok(ytry, positive):
                rhs(t1, ytry, p, fexc, clamped, fj, scratch)
                tnorm = 0.0
                for i in range(n):
                    tnorm = max(tnorm, abs(ytry[i] - a[i] - alpha * h * fj[i]) * ws[i])
                if math.isfinite(tnorm) and (tnorm < gnorm or dnorm * lam <= 1.0):
                    accepted = True
                    break
            lam *= 0.5
        if not accepted:
            if fresh:
                return False
            refresh = True
            have_f = True
            continue
        for i in range(n):
            y[i] = ytry[i]
            f[i] = fj[i]
        have_f = True
        if lam == 1.0:
            if dnorm <= 1.0:
                return True
            theta = dnorm / prev  # contraction rate: the error left is ~θ/(1−θ)·|Δ|
            if prev < np.inf and theta < 1.0 and theta / (1.0 - theta) * dnorm <= 1.0:
                return True
        if lam < 1.0:
            refresh = True
        prev = dnorm
    return False


@njit(
    types.Tuple(
        (
            types.int64,
            types.float64,
            types.float64[:],
            types.float64[:, :],
            types.float64[:, :],
            types.float64[:, :],
            types.int8[:],
            types.int64,
        )
    )(
        RHS,
        EVENT,
        _VEC,
        _VEC,
        _MAT,
        _VEC,
        _VEC,
        _VEC,
        _IVEC,
        _IVEC,
        _IVEC,
        types.int64,
        types.int64,
        types.int64,
        types.float64,
        types.float64,
        types.int64,
        types.int64,
        _VEC,
    ),
    cache=True,
)
def integrate(
    rhs,
    event,
    y0,
    p,
    fexc,
    cp,
    cs,
    typ,
    positive,
    positive_aux,
    power,
    n_aux,
    n_energy,
    loss_column,
    tol,
    h,
    n_steps,
    out_every,
    resume,
):
    """Integrate ``n_steps`` BDF2 steps of size ``h``; sample every ``out_every`` steps.

    ``cp`` and ``cs`` are the controller's parameters and state (``cs`` is updated in place
    by its ``event`` kernel). The energies are ``n_energy`` columns: the ``power`` outputs
    integrated, then the energies the controller's switches remove, booked into column
    ``loss_column`` (−1: the controller declares none).

    ``resume`` (float array of :func:`resume_size`) carries the integrator between calls:
    [first step index, clamped, restart flag, iteration matrix valid flag, y_prev (n),
    y (n), energies, LU-factorised iteration matrix (n²), pivots (n)]; ``resume[0] < 0``
    starts fresh at t = 0 from ``y0`` (the first sample is then the initial state). It is
    updated in place at return, so a long run can be integrated in chunks (for a progress
    display) with identical results (with the same ``cs`` array): the Newton iteration
    stops at an error *estimate* below its tolerance, so its result depends (well below the
    tolerance) on the iteration matrix, which is therefore carried over too.

    Returns
    -------
    status : int
        0 on success; 1 if the state left its domain (NaN, a positive state or output <= 0)
        or the Newton iteration failed even on the finest implicit-Euler substeps.
    t_fail : float
        Time of the failed step [s] (status 1).
    y_fail : numpy.ndarray
        Last valid state (status 1).
    out_y, out_aux, out_e : numpy.ndarray
        Sampled states, outputs and cumulative energies [J] (the ``n_energy`` columns).
    out_clamped : numpy.ndarray
        1 where the controller held the velocity state at the sample.
    out_substeps : int
        Number of steps that needed the implicit-Euler substep fallback.
    """
    n = y0.size
    n_power = power.size
    n_out = n_steps // out_every + (1 if resume[0] < 0.0 else 0)
    out_y = np.empty((n_out, n))
    out_aux = np.empty((n_out, n_aux))
    out_e = np.zeros((n_out, n_energy))
    out_clamped = np.zeros(n_out, dtype=np.int8)
    fresh = resume[0] < 0.0
    y = y0.copy()
    yprev = y0.copy()
    ynew = np.empty(n)
    ysub = np.empty(n)
    a = np.empty(n)
    f = np.empty(n)
    fj = np.empty(n)
    g = np.empty(n)
    dlt = np.empty(n)
    ytry = np.empty(n)
    ws = np.empty(n)
    jac = np.empty((n, n))
    w = np.empty((n, n))
    piv = np.empty(n, dtype=np.int64)
    aux0 = np.empty(n_aux)
    aux1 = np.empty(n_aux)
    scratch = np.empty(n_aux)
    energy = np.zeros(n_energy)
    esub = np.zeros(n_energy)
    auxs = np.empty(n_aux)
    clamped = False
    restart = True
    step0 = 0
    i_out = 0
    if fresh:
        rhs(0.0, y, p, fexc, clamped, f, aux0)
        out_y[0] = y
        out_aux[0] = aux0
        i_out = 1
    else:
        step0 = int(resume[0])
        clamped = resume[1] > 0.5
        restart = resume[2] > 0.5
        for i in range(n):
            yprev[i] = resume[N_RESUME + i]
            y[i] = resume[N_RESUME + n + i]
        for k in range(n_energy):
            energy[k] = resume[N_RESUME + 2 * n + k]
    # w/piv hold the LU of a BDF2 iteration matrix at the current clamp state
    bdf2_lu = not fresh and resume[3] > 0.5
    if bdf2_lu:
        off = N_RESUME + 2 * n + n_energy
        for i in range(n):
            piv[i] = int(resume[off + n * n + i])
            for j in range(n):
                w[i, j] = resume[off + i * n + j]
    have_aux0 = False  # aux0 holds the outputs at (t, y)
    n_sub = 0
    for step in range(step0, step0 + n_steps):
        t = step * h
        if not have_aux0:
            rhs(t, y, p, fexc, clamped, f, aux0)
        if clamped:
            removed = event(t, h, y, y, aux0, clamped, cs, cp)
            if removed >= 0.0:
                clamped = False
                restart = True
                bdf2_lu = False
                if loss_column >= 0:
                    energy[loss_column] += removed
                rhs(t, y, p, fexc, clamped, f, aux0)
        ok = False
        substepped = False
        if not restart:
            for i in range(n):
                a[i] = (4.0 * y[i] - yprev[i]) / 3.0
                ynew[i] = 2.0 * y[i] - yprev[i]
            if not _domain_ok(ynew, positive):
                for i in range(n):
                    ynew[i] = y[i]
            ok = _newton(
                rhs,
                t + h,
                ynew,
                a,
                2.0 / 3.0,
                h,
                p,
                fexc,
                clamped,
                typ,
                tol,
                positive,
                ws,
                jac,
                w,
                piv,
                f,
                fj,
                g,
                dlt,
                ytry,
                scratch,
                bdf2_lu,
            )
            bdf2_lu = ok
        if not ok:
            # implicit Euler on 1, 2, 4, ... substeps (first step, restarts, hard switches)
            if not restart:
                n_sub += 1
            m = 1
            while not ok and m <= MAX_SUBSTEPS:
                hs = h / m
                for i in range(n):
                    ysub[i] = y[i]
                for k in range(n_energy):
                    esub[k] = 0.0
                for k in range(n_aux):
                    auxs[k] = aux0[k]
                ok = True
                for s in range(m):
                    for i in range(n):
                        a[i] = ysub[i]
                        ynew[i] = ysub[i]
                    bdf2_lu = False
                    if not _newton(
                        rhs,
                        t + (s + 1) * hs,
                        ynew,
                        a,
                        1.0,
                        hs,
                        p,
                        fexc,
                        clamped,
                        typ,
                        tol,
                        positive,
                        ws,
                        jac,
                        w,
                        piv,
                        f,
                        fj,
                        g,
                        dlt,
                        ytry,
                        scratch,
                        False,
                    ):
                        ok = False
                        break
                    for k in range(n_aux):
                        aux1[k] = scratch[k]  # _newton's last evaluation is at ynew
                    for k in range(n_power):
                        c = power[k]
                        esub[k] += 0.5 * hs * (auxs[c] + aux1[c])
                    for k in range(n_aux):
                        auxs[k] = aux1[k]
                    for i in range(n):
                        ysub[i] = ynew[i]
                m *= 2
            substepped = ok
        if ok and not substepped:
            for k in range(n_aux):
                aux1[k] = scratch[k]  # _newton's last evaluation is at ynew
        if not ok or not _state_ok(ynew, aux1, positive, positive_aux):
            return (
                1,
                t + h,
                y,
                out_y[:i_out],
                out_aux[:i_out],
                out_e[:i_out],
                out_clamped[:i_out],
                n_sub,
            )
        for k in range(n_power):
            if substepped:
                energy[k] += esub[k]
            else:
                c = power[k]
                energy[k] += 0.5 * h * (aux0[c] + aux1[c])
        restart = False
        if not clamped:
            for i in range(n):
                ytry[i] = ynew[i]  # the free end state, restored if the hold is not applied
            removed = event(t, h, y, ynew, aux1, clamped, cs, cp)
            if removed >= 0.0:
                rhs(t + h, ynew, p, fexc, True, fj, scratch)
                if event(t + h, h, ynew, ynew, scratch, True, cs, cp) >= 0.0:
                    for i in range(n):
                        ynew[i] = ytry[i]
                else:
                    clamped = True
                    restart = True
                    bdf2_lu = False
                    if loss_column >= 0:
                        energy[loss_column] += removed
                    rhs(t + h, ynew, p, fexc, clamped, fj, aux1)
        for i in range(n):
            yprev[i] = y[i]
            y[i] = ynew[i]
        for k in range(n_aux):
            aux0[k] = aux1[k]  # the next step starts where this one ended
        have_aux0 = True
        if (step + 1 - step0) % out_every == 0 and i_out < n_out:
            out_y[i_out] = y
            out_aux[i_out] = aux1
            out_e[i_out] = energy
            out_clamped[i_out] = 1 if clamped else 0
            i_out += 1
    resume[0] = step0 + n_steps
    resume[1] = 1.0 if clamped else 0.0
    resume[2] = 1.0 if restart else 0.0
    resume[3] = 1.0 if bdf2_lu else 0.0
    for i in range(n):
        resume[N_RESUME + i] = yprev[i]
        resume[N_RESUME + n + i] = y[i]
    for k in range(n_energy):
        resume[N_RESUME + 2 * n + k] = energy[k]
    off = N_RESUME + 2 * n + n_energy
    for i in range(n):
        resume[off + n * n + i] = piv[i]
        for j in range(n):
            resume[off + i * n + j] = w[i, j]
    return 0, (step0 + n_steps) * h, y, out_y, out_aux, out_e, out_clamped, n_sub
