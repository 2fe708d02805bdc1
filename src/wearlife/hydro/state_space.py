r"""Low-order state-space model of the radiation memory force (Yang, Hals & Moan eqs. 3-4).

Method: frequency-domain identification (Perez & Fossen 2009, "A Matlab toolbox for parametric
identification of radiation-force models of ships and offshore structures"). The transfer
function of the memory force, from velocity to force, is

.. math:: \hat K(i\omega) = \int_0^\infty K(t) e^{-i\omega t}dt
          = B(\omega) + i\omega\,[A(\omega) - A_\infty],

and is fitted by a strictly proper rational function of order n with a zero at s = 0
(B(0) = 0) and relative degree 1 (K(0) finite),

.. math:: H(s) = \frac{s\,(p_{n-2}s^{n-2}+\dots+p_0)}{s^n + q_{n-1}s^{n-1}+\dots+q_0},

by Sanathanan-Koerner iterations (linear least squares weighted by the previous denominator),
in frequency scaled by the table's mean frequency for conditioning. Unstable poles are
reflected into the left half plane and the numerator refitted. The realisation is the
controllable canonical form, :math:`\dot z = A_r z + B_r \dot X`, :math:`F_R = C_r z`
(:math:`D_r = 0`).

The fit error is reported in both domains: relative RMS of H - K-hat over the table, and of
the impulse response C_r exp(A_r t) B_r against K(t) from eq. 2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr
from scipy import linalg, signal

from wearlife.errors import InputError
from wearlife.hydro.coefficients import HeaveCoefficients
from wearlife.hydro.dataset import select_dofs, split_dof
from wearlife.hydro.retardation import retardation_function

SK_ITERATIONS = 30
COUPLING_THRESHOLD = 0.05  # pairs below 5 % of sqrt(K_jj K_ii) are not fitted
FIT_BAND_DECAY = 0.01  # the MIMO fit stops where B_jj and B_ii fall below 1 % of their peak
AUTO = "auto"  # order chosen by the fit errors (:func:`fit_kernel`)
ORDERS = range(2, 11)  # orders tried by the automatic choice
FREQUENCY_TARGET = 0.03  # automatic order: frequency error at most 3 %
TIME_TARGET = 0.05  # and time error at most 5 %


@dataclass(frozen=True, kw_only=True)
class RadiationStateSpace:
    """State-space radiation memory model and its fit errors.

    Attributes
    ----------
    a, b, c : numpy.ndarray
        A_r (n x n) [1/s], B_r (n) [1/s], C_r (n) [kg/s] so that F_R = C_r z [N] for
        velocity input [m/s] (b carries the time scale, z has units m).
    d : float
        D_r [kg/s] (0 for the strictly proper fit).
    order : int
        Number of states n.
    frequency_error : float
        Relative RMS of the fitted minus the table K-hat(omega) over the table.
    time_error : float
        Relative RMS of the fitted minus the eq. 2 K(t) over ``error_time``.
    error_time : numpy.ndarray
        Times [s] of the time-domain check.
    """

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: float
    order: int
    frequency_error: float
    time_error: float
    error_time: np.ndarray

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """H(i omega) = C_r (i omega I - A_r)^-1 B_r + D_r [kg/s]."""
        w = np.asarray(omega, dtype=float)
        eye = np.eye(self.order)
        return np.array(
            [self.c @ np.linalg.solve(1j * wk * eye - self.a, self.b) + self.d for wk in w]
        )

    def impulse_response(self, time: np.ndarray) -> np.ndarray:
        """K_fit(t) = C_r exp(A_r t) B_r [kg/s^2].

        On a uniform grid from t = 0 the states are stepped by the one transition matrix
        exp(A_r dt) (exact up to rounding); otherwise exp(A_r t) is taken at each time.
        """
        t = np.asarray(time, dtype=float)
        steps = np.diff(t)
        if t.size > 2 and t[0] == 0.0 and np.allclose(steps, steps[0], rtol=1e-9, atol=0.0):
            phi = linalg.expm(self.a * steps[0])
            out = np.empty(t.size)
            z = np.array(self.b, dtype=float)
            for k in range(t.size):
                out[k] = self.c @ z
                z = phi @ z
            return out
        return np.array([self.c @ linalg.expm(self.a * tk) @ self.b for tk in t])


def memory_transfer(coeffs: HeaveCoefficients) -> np.ndarray:
    """K-hat(i omega) = B + i omega (A - A_inf) [kg/s] on the table frequencies."""
    return transfer_of(coeffs.omega, coeffs.added_mass, coeffs.damping, coeffs.added_mass_inf)


def transfer_of(
    omega: np.ndarray, added_mass: np.ndarray, damping: np.ndarray, added_mass_inf: float
) -> np.ndarray:
    """K-hat(i omega) = B + i omega (A - A_inf) [kg/s] from arrays on ``omega`` [rad/s]."""
    return damping + 1j * omega * (added_mass - added_mass_inf)


def _design(s: np.ndarray, h: np.ndarray, n: int, weight: np.ndarray) -> tuple:
    """Rows of the linearised SK problem, unknowns [p_0..p_{n-2}, q_0..q_{n-1}]."""
    cols = [s ** (k + 1) for k in range(n - 1)] + [-h * s**k for k in range(n)]
    mat = np.column_stack(cols) * weight[:, None]
    rhs = h * s**n * weight
    return np.vstack([mat.real, mat.imag]), np.concatenate([rhs.real, rhs.imag])


def _fit_numerator(s: np.ndarray, h: np.ndarray, q: np.ndarray, n: int) -> np.ndarray:
    """Least-squares numerator (zero at s = 0) for a fixed monic denominator q (low->high)."""
    den = np.polyval(np.concatenate([[1.0], q[::-1]]), s)
    cols = [s ** (k + 1) / den for k in range(n - 1)]
    mat = np.column_stack(cols)
    lhs = np.vstack([mat.real, mat.imag])
    rhs = np.concatenate([h.real, h.imag])
    return np.linalg.lstsq(lhs, rhs, rcond=None)[0]


def fit_radiation_state_space(
    coeffs: HeaveCoefficients, order: int = 4, *, error_time: np.ndarray | None = None
) -> RadiationStateSpace:
    """Fit the radiation memory force of ``coeffs`` by a state-space model of ``order`` states.

    Parameters
    ----------
    coeffs : HeaveCoefficients
        The frequency-domain coefficients (table frequencies are the fit points).
    order : int
        Number of states n, 2 to 10.
    error_time : numpy.ndarray, optional
        Times [s] for the time-domain error; default 0 to 60 / (mean table frequency).
    """
    return fit_memory(
        coeffs.omega,
        coeffs.added_mass,
        coeffs.damping,
        coeffs.added_mass_inf,
        order,
        error_time=error_time,
    )


def fit_memory(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    added_mass_inf: float,
    order: int = 4,
    *,
    error_time: np.ndarray | None = None,
    omega_max: float | None = None,
) -> RadiationStateSpace:
    """State-space fit of one memory kernel given by A(omega), B(omega) and A_inf.

    The single-DOF-pair fit behind :func:`fit_radiation_state_space` (see the module
    docstring); ``omega`` [rad/s] increasing, A [kg], B [kg/s], A_inf [kg]. With
    ``omega_max`` [rad/s] only the table up to it is fitted, and both errors are taken
    against that part of the data (K(t) of eq. 2 from B up to ``omega_max`` with its
    power-law tail).
    """
    band = _band(omega, omega_max, order)
    error_time = _error_time(omega, band, error_time)
    k_ref = retardation_function(np.asarray(omega)[band], np.asarray(damping)[band], error_time)
    return _fit_band(omega, added_mass, damping, added_mass_inf, order, band, error_time, k_ref)


def fit_kernel(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    added_mass_inf: float,
    order: int | str = AUTO,
    *,
    error_time: np.ndarray | None = None,
    omega_max: float | None = None,
) -> RadiationStateSpace:
    """:func:`fit_memory` with the order chosen by the errors in both domains.

    ``order = "auto"`` fits every order n in 2..10 and keeps the lowest whose frequency
    error is <= ``FREQUENCY_TARGET`` and time error <= ``TIME_TARGET``; when none meets
    both, the one with the smallest max(e_f / FREQUENCY_TARGET, e_t / TIME_TARGET). An
    integer order is fitted as given.
    """
    if order != AUTO:
        return fit_memory(
            omega,
            added_mass,
            damping,
            added_mass_inf,
            order,
            error_time=error_time,
            omega_max=omega_max,
        )
    band = _band(omega, omega_max, max(ORDERS))
    error_time = _error_time(omega, band, error_time)
    k_ref = retardation_function(np.asarray(omega)[band], np.asarray(damping)[band], error_time)
    best, best_score = None, np.inf
    for n in ORDERS:
        fit = _fit_band(omega, added_mass, damping, added_mass_inf, n, band, error_time, k_ref)
        score = max(fit.frequency_error / FREQUENCY_TARGET, fit.time_error / TIME_TARGET)
        if score <= 1.0:
            return fit
        if score < best_score:
            best, best_score = fit, score
    return best


def _band(omega: np.ndarray, omega_max: float | None, order: int) -> np.ndarray:
    """Mask of the table frequencies fitted (all, or those <= ``omega_max``)."""
    if int(order) != order or not 2 <= order <= 10:
        raise InputError("solver.radiation_order", order, "must be an integer in [2, 10]")
    w_all = np.asarray(omega, dtype=float)
    band = np.ones(w_all.size, dtype=bool) if omega_max is None else w_all <= omega_max
    if np.count_nonzero(band) < 2 * order:
        raise InputError("omega_max", omega_max, f"must leave >= {2 * order} table frequencies")
    return band


def _error_time(omega: np.ndarray, band: np.ndarray, error_time: np.ndarray | None) -> np.ndarray:
    """Times of the time-domain check: default 0 to 60 / (mean fitted frequency) [s]."""
    if error_time is not None:
        return np.asarray(error_time, dtype=float)
    return np.linspace(0.0, 60.0 / float(np.mean(np.asarray(omega)[band])), 601)


def _fit_band(
    omega: np.ndarray,
    added_mass: np.ndarray,
    damping: np.ndarray,
    added_mass_inf: float,
    order: int,
    band: np.ndarray,
    error_time: np.ndarray,
    k_ref: np.ndarray,
) -> RadiationStateSpace:
    """The fit of order ``order`` on the table frequencies ``band``, K(t) ``k_ref`` given."""
    n = int(order)
    w = np.asarray(omega, dtype=float)[band]
    h_data = transfer_of(
        w,
        np.asarray(added_mass, dtype=float)[band],
        np.asarray(damping, dtype=float)[band],
        added_mass_inf,
    )
    scale_w = float(np.mean(w))
    scale_h = float(np.max(np.abs(h_data)))
    s = 1j * w / scale_w
    h = h_data / scale_h
    weight = np.ones_like(w)
    q = np.zeros(n)
    for _ in range(SK_ITERATIONS):
        lhs, rhs = _design(s, h, n, weight)
        sol = np.linalg.lstsq(lhs, rhs, rcond=None)[0]
        q = sol[n - 1 :]
        den = np.abs(np.polyval(np.concatenate([[1.0], q[::-1]]), s))
        weight = 1.0 / np.maximum(den, 1e-12)
    poles = np.roots(np.concatenate([[1.0], q[::-1]]))
    poles = -np.abs(poles.real) + 1j * poles.imag  # reflect unstable poles
    q = np.real(np.poly(poles))[1:][::-1]
    p = _fit_numerator(s, h, q, n)
    num = np.concatenate([p[::-1], [0.0]]) * scale_h  # highest power first, zero at s = 0
    den = np.concatenate([[1.0], q[::-1]])
    a_s, b_s, c_s, d_s = signal.tf2ss(num, den)
    a = a_s * scale_w
    b = b_s.ravel() * scale_w
    c = c_s.ravel()
    d = float(np.ravel(d_s)[0])
    model = RadiationStateSpace(
        a=a, b=b, c=c, d=d, order=n, frequency_error=0.0, time_error=0.0, error_time=error_time
    )
    h_fit = model.frequency_response(w)
    f_err = float(np.sqrt(np.sum(np.abs(h_fit - h_data) ** 2) / np.sum(np.abs(h_data) ** 2)))
    k_fit = model.impulse_response(error_time)
    t_err = float(np.sqrt(np.mean((k_fit - k_ref) ** 2) / np.mean(k_ref**2)))
    return RadiationStateSpace(
        a=a,
        b=b,
        c=c,
        d=d,
        order=n,
        frequency_error=f_err,
        time_error=t_err,
        error_time=error_time,
    )


@dataclass(frozen=True, kw_only=True)
class RadiationStateSpaceMIMO:
    r"""Block state-space model of the radiation memory forces of several DOFs.

    One SISO fit (:func:`fit_memory`) per (radiating j, influenced i) pair with
    non-negligible kernel, stacked block-diagonally:

    .. math:: \dot z = A_r z + B_r \dot X,\qquad F_{mem} = C_r z + D_r \dot X,

    with input the velocities of ``dofs`` [m/s, rad/s] and output the memory forces on
    ``dofs`` [N, N m]; the total radiation force on DOF i is
    :math:`-\sum_j A_{\infty,ji}\ddot X_j - F_{mem,i}`. Block k (states
    ``slices[k]``) reads velocity ``pairs[k][0]`` and adds to force ``pairs[k][1]``.

    Attributes
    ----------
    dofs : tuple of str
        DOF names, the order of inputs and outputs.
    a : numpy.ndarray
        A_r (n x n), block diagonal [1/s].
    b : numpy.ndarray
        B_r (n x n_dof).
    c : numpy.ndarray
        C_r (n_dof x n).
    d : numpy.ndarray
        D_r (n_dof x n_dof), zero for the strictly proper fits.
    pairs : tuple of (str, str)
        (radiating, influenced) DOF of each block.
    slices : tuple of slice
        State indices of each block.
    fits : tuple of RadiationStateSpace
        The SISO fit of each block (its errors in both domains).
    """

    dofs: tuple[str, ...]
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    pairs: tuple[tuple[str, str], ...]
    slices: tuple[slice, ...]
    fits: tuple[RadiationStateSpace, ...]

    @property
    def order(self) -> int:
        """Total number of states."""
        return self.a.shape[0]

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """H[omega, j, i]: memory force on DOF i per unit velocity of DOF j [kg/s].

        Indexed like the dataset's (omega, radiating_dof, influenced_dof).
        """
        w = np.asarray(omega, dtype=float)
        eye = np.eye(self.order)
        out = np.empty((w.size, len(self.dofs), len(self.dofs)), dtype=complex)
        for k, wk in enumerate(w):
            out[k] = (self.c @ np.linalg.solve(1j * wk * eye - self.a, self.b) + self.d).T
        return out

    def errors(self) -> xr.Dataset:
        """Per-pair fit errors on (radiating_dof, influenced_dof); order 0 = pair not fitted."""
        n = len(self.dofs)
        freq, time, order = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n), dtype=int)
        for (rad, inf), fit in zip(self.pairs, self.fits, strict=True):
            j, i = self.dofs.index(rad), self.dofs.index(inf)
            freq[j, i], time[j, i], order[j, i] = fit.frequency_error, fit.time_error, fit.order
        dims = ("radiating_dof", "influenced_dof")
        return xr.Dataset(
            {"frequency_error": (dims, freq), "time_error": (dims, time), "order": (dims, order)},
            coords={"radiating_dof": list(self.dofs), "influenced_dof": list(self.dofs)},
        )


def fit_band_top(omega: np.ndarray, damping: np.ndarray) -> float:
    """Highest table frequency where B is still >= ``FIT_BAND_DECAY`` of its peak [rad/s].

    Above it the radiation is negligible and BEM data are least reliable (irregular
    frequencies, panels coarse against the wavelength), so the MIMO fit leaves it out.
    """
    b = np.abs(damping)
    above = np.flatnonzero(b >= FIT_BAND_DECAY * b.max())
    return float(omega[above[-1]]) if above.size else float(omega[-1])


def fit_radiation_mimo(
    ds: xr.Dataset,
    order: int | str = 4,
    *,
    dofs: list[str] | None = None,
    threshold: float = COUPLING_THRESHOLD,
    omega_max: float | None = None,
) -> RadiationStateSpaceMIMO:
    """Fit every non-negligible DOF pair of the dataset ``ds`` (:mod:`wearlife.hydro.dataset`).

    A pair (j, i) is fitted when both DOFs radiate (max |K-hat_kk| above ``threshold`` times
    the largest of the DOFs of its kind, translation or rotation: the yaw of an axisymmetric
    body does not) and max |K-hat_ji| over the table exceeds ``threshold`` times
    sqrt(max |K-hat_jj| max |K-hat_ii|); the others are left out (zero kernel). Each pair is
    fitted up to the frequency where B_jj and B_ii fall below ``FIT_BAND_DECAY`` of their
    peaks (:func:`fit_band_top`). Each pair's
    error is reported in the frequency domain (relative RMS of H - K-hat) and the time domain
    (relative RMS of the impulse response against K(t) of eq. 2), relative to the pair's own
    kernel.

    Parameters
    ----------
    ds : xarray.Dataset
        Hydrodynamics dataset.
    order : int or "auto"
        States per pair, 2 to 10, or ``"auto"``: chosen per pair by its errors
        (:func:`fit_kernel`).
    dofs : list of str, optional
        DOFs to include (default all of ``ds``).
    threshold : float
        Coupling level below which a pair is negligible, in [0, 1).
    omega_max : float, optional
        Upper bound [rad/s] of every pair's fit band (e.g. below a file's irregular
        frequencies); default the B-decay band alone.
    """
    if not 0.0 <= threshold < 1.0:
        raise InputError("threshold", threshold, "must lie in [0, 1)")
    sub = select_dofs(ds, dofs) if dofs is not None else ds
    names = tuple(str(d) for d in sub["radiating_dof"].values)
    w = sub["omega"].values
    amass = sub["added_mass"].values
    damp = sub["radiation_damping"].values
    a_inf = sub["added_mass_inf"].values
    h = damp + 1j * w[:, None, None] * (amass - a_inf[None])
    peak = np.abs(h).max(axis=0)
    diag = np.diag(peak)
    rotation = np.array([split_dof(d)[1] in ("Roll", "Pitch", "Yaw") for d in names])
    radiates = np.zeros(len(names), dtype=bool)
    for kind in (rotation, ~rotation):
        if kind.any():
            radiates |= kind & (diag > threshold * diag[kind].max())
    cut = [fit_band_top(w, damp[:, k, k]) for k in range(len(names))]
    error_time = np.linspace(0.0, 60.0 / float(np.mean(w)), 601)
    pairs, fits = [], []
    for j in range(len(names)):
        for i in range(len(names)):
            if not (radiates[j] and radiates[i]):
                continue
            if peak[j, i] <= threshold * np.sqrt(diag[j] * diag[i]):
                continue
            fit = fit_kernel(
                w,
                amass[:, j, i],
                damp[:, j, i],
                a_inf[j, i],
                order,
                error_time=error_time,
                omega_max=min(max(cut[j], cut[i]), omega_max or np.inf),
            )
            pairs.append((names[j], names[i]))
            fits.append(fit)
    n_states = sum(f.order for f in fits)
    a = np.zeros((n_states, n_states))
    b = np.zeros((n_states, len(names)))
    c = np.zeros((len(names), n_states))
    slices = []
    start = 0
    for (rad, inf), fit in zip(pairs, fits, strict=True):
        block = slice(start, start + fit.order)
        a[block, block] = fit.a
        b[block, names.index(rad)] = fit.b
        c[names.index(inf), block] = fit.c
        slices.append(block)
        start += fit.order
    return RadiationStateSpaceMIMO(
        dofs=names,
        a=a,
        b=b,
        c=c,
        d=np.zeros((len(names), len(names))),
        pairs=tuple(pairs),
        slices=tuple(slices),
        fits=tuple(fits),
    )
