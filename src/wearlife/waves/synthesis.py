r"""Random-phase synthesis of an irregular sea from a spectrum (Yang, Hals & Moan sec. 4).

The sea is a sum of N harmonics at the axis of the body,

.. math:: \eta(t) = \sum_i a_i \cos(\omega_i t + \varphi_i),\quad a_i = \sqrt{2 S(\omega_i)
          \Delta\omega_i},

with phases uniform on [0, 2 pi) from a seeded generator (fixed in time). Frequencies are the
midpoints of N equal bins over [omega_min, omega_max] (Yang, Hals & Moan:
N = 200, d_omega = 0.01 rad/s,
0.25-2.25 rad/s), or, with ``random_spacing``, one uniformly drawn point inside each bin, which
breaks the repeat period T = 2 pi / d_omega of the equally spaced record (every harmonic
advances by a whole number of half turns over T: the record repeats itself or its mirror
image -eta, which has the same motion and wear statistics).

Time convention: exp(+i omega t); a complex amplitude X of a harmonic means Re(X e^{i omega t}).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.errors import InputError, check_positive
from wearlife.waves.spectra import moment_period, spectral_moment


class RepeatPeriodWarning(UserWarning):
    """The simulated duration exceeds the repeat period 2 pi / d_omega of an equally spaced sea."""


@dataclass(frozen=True, kw_only=True)
class WaveComponents:
    """Discretised sea: the harmonics of the wave elevation at the body's axis.

    Attributes
    ----------
    omega : numpy.ndarray
        Angular frequencies [rad/s].
    d_omega : numpy.ndarray
        Bin widths [rad/s].
    amplitude : numpy.ndarray
        Amplitudes a_i = sqrt(2 S d_omega) [m].
    phase : numpy.ndarray
        Phases [rad].
    density : numpy.ndarray
        Spectral density at omega [m^2 s/rad].
    equally_spaced : bool
        True when the record repeats every 2 pi / d_omega.
    """

    omega: np.ndarray
    d_omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    density: np.ndarray
    equally_spaced: bool

    @property
    def repeat_period(self) -> float:
        """2 pi / d_omega [s] for equal spacing, infinity for random spacing."""
        return 2.0 * math.pi / float(self.d_omega[0]) if self.equally_spaced else math.inf

    def elevation(self, time: np.ndarray) -> np.ndarray:
        """Wave elevation eta(t) [m] at the given times [s]."""
        t = np.ascontiguousarray(time, dtype=float)
        return harmonic_sum(t, self.omega, self.amplitude, self.phase)

    def moments(self) -> dict[str, float]:
        """Discrete spectral moments m0, m1, m2 of the synthesised sea."""
        return {
            f"m{n}": spectral_moment(self.omega, self.density, n, self.d_omega) for n in (0, 1, 2)
        }

    def check(self, hs: float, period: float | None, period_definition: str) -> dict[str, float]:
        """Hs = 4 sqrt(m0) and the moment period of the discrete sea against the inputs.

        Returns the discrete values and their relative errors.
        """
        m = self.moments()
        hs_discrete = 4.0 * math.sqrt(m["m0"])
        out = {
            **m,
            "m0_target": hs**2 / 16.0,
            "hs": hs_discrete,
            "hs_rel_error": hs_discrete / hs - 1.0,
            "T01": moment_period(m["m0"], m["m1"], m["m2"], "T01"),
            "T02": moment_period(m["m0"], m["m1"], m["m2"], "T02"),
        }
        if period is not None:
            out["period_rel_error"] = out[period_definition] / period - 1.0
        return out


#: Samples per block of :func:`harmonic_sum` on an equally spaced grid.
_BLOCK = 256


def harmonic_sum(
    time: np.ndarray, omega: np.ndarray, amplitude: np.ndarray, phase: np.ndarray
) -> np.ndarray:
    r"""Sum of harmonics :math:`\sum_i a_i \cos(\omega_i t + \varphi_i)` at each time.

    On the equally spaced grid :math:`t_k = k\,\Delta t` (``np.arange(n) * dt``, how the
    excitation and output grids are built) the sum is evaluated in blocks of
    :math:`B` samples from the addition theorem,

    .. math:: a_i\cos(\omega_i (t_0 + j\Delta t) + \varphi_i) = c_i \cos(\omega_i j\Delta t)
              - s_i \sin(\omega_i j\Delta t),

    with :math:`c_i + \mathrm{i}\,s_i = a_i e^{\mathrm{i}(\omega_i t_0 + \varphi_i)}` once
    per block and the rotations :math:`\omega_i j \Delta t` once per call: about
    :math:`N (B + 2n/B)` trigonometric evaluations instead of :math:`N n`, for any
    frequencies (equally or randomly spaced). It agrees with the direct sum to rounding
    (the phases differ by the rounding of :math:`\omega_i t`, ~1e-13 rad at
    :math:`\omega t \sim 10^3`). Any other times get the direct sum.
    """
    t = np.ascontiguousarray(time, dtype=float)
    if t.size > _BLOCK and np.array_equal(t, np.arange(t.size) * t[1]):
        return _harmonic_sum_uniform(t.size, float(t[1]), omega, amplitude, phase, _BLOCK)
    return _harmonic_sum_direct(t, omega, amplitude, phase)


@njit(cache=True)
def _harmonic_sum_direct(
    time: np.ndarray, omega: np.ndarray, amplitude: np.ndarray, phase: np.ndarray
) -> np.ndarray:
    """Sum of harmonics sum_i a_i cos(omega_i t + phi_i) at each time (compiled)."""
    out = np.zeros(time.size)
    for k in range(time.size):
        s = 0.0
        for i in range(omega.size):
            s += amplitude[i] * math.cos(omega[i] * time[k] + phase[i])
        out[k] = s
    return out


@njit(cache=True)
def _harmonic_sum_uniform(
    n: int, dt: float, omega: np.ndarray, amplitude: np.ndarray, phase: np.ndarray, block: int
) -> np.ndarray:
    """The sum at t_k = k dt, k < n, blockwise by the addition theorem (compiled)."""
    m = omega.size
    rot_c = np.empty((block, m))
    rot_s = np.empty((block, m))
    for j in range(block):
        for i in range(m):
            arg = omega[i] * (j * dt)
            rot_c[j, i] = math.cos(arg)
            rot_s[j, i] = math.sin(arg)
    c = np.empty(m)
    s = np.empty(m)
    out = np.empty(n)
    for k0 in range(0, n, block):
        t0 = k0 * dt
        for i in range(m):
            arg = omega[i] * t0 + phase[i]
            c[i] = amplitude[i] * math.cos(arg)
            s[i] = amplitude[i] * math.sin(arg)
        for j in range(min(block, n - k0)):
            acc = 0.0
            for i in range(m):
                acc += c[i] * rot_c[j, i] - s[i] * rot_s[j, i]
            out[k0 + j] = acc
    return out


def discretise(
    spectrum: Callable[[np.ndarray], np.ndarray],
    *,
    n_harmonics: int,
    omega_min: float,
    omega_max: float,
    seed: int,
    d_omega: float | None = None,
    random_spacing: bool = False,
) -> WaveComponents:
    """Discretise ``spectrum`` into ``n_harmonics`` harmonics with random phases.

    Parameters
    ----------
    spectrum : callable
        S(omega) [m^2 s/rad] of an array of angular frequencies.
    n_harmonics : int
        Number of harmonics N, >= 1.
    omega_min, omega_max : float
        Frequency range [rad/s], 0 <= omega_min < omega_max.
    seed : int
        Seed of the phase (and spacing) generator, ``numpy.random.default_rng(seed)``.
    d_omega : float, optional
        Bin width [rad/s]; when given it must equal (omega_max - omega_min) / N (1e-6
        relative), since the three together over-determine the grid.
    random_spacing : bool
        Draw each frequency uniformly inside its bin instead of at its midpoint.

    Raises
    ------
    InputError
        For N < 1, an empty range, inconsistent d_omega, or a spectrum with no energy.
    """
    if int(n_harmonics) != n_harmonics or n_harmonics < 1:
        raise InputError("sea_state.n_harmonics", n_harmonics, "must be an integer >= 1")
    n = int(n_harmonics)
    if not math.isfinite(omega_min) or omega_min < 0.0:
        raise InputError("sea_state.omega_min", omega_min, "must be >= 0 rad/s")
    if not (math.isfinite(omega_max) and omega_max > omega_min):
        raise InputError(
            "sea_state.omega_max", omega_max, f"must be > omega_min = {omega_min:g} rad/s"
        )
    width = (omega_max - omega_min) / n
    if d_omega is not None:
        check_positive("sea_state.d_omega", d_omega, "rad/s")
        if abs(d_omega / width - 1.0) > 1e-6:
            raise InputError(
                "sea_state.d_omega",
                d_omega,
                f"must equal (omega_max - omega_min)/n_harmonics = {width:.6g} rad/s",
            )
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * math.pi, n)
    offset = rng.uniform(0.0, 1.0, n) if random_spacing else np.full(n, 0.5)
    omega = omega_min + (np.arange(n) + offset) * width
    density = np.asarray(spectrum(omega), dtype=float)
    if density.shape != omega.shape or not np.all(np.isfinite(density)) or np.any(density < 0):
        raise InputError("sea_state.spectrum", "S(omega)", "must be finite and >= 0")
    bins = np.full(n, width)
    if not np.any(density * bins > 0.0):
        raise InputError(
            "sea_state.spectrum",
            f"[{omega_min:g}, {omega_max:g}] rad/s",
            "spectrum has no energy in the frequency range",
        )
    return WaveComponents(
        omega=omega,
        d_omega=bins,
        amplitude=np.sqrt(2.0 * density * bins),
        phase=phase,
        density=density,
        equally_spaced=not random_spacing,
    )


def warn_if_repeating(components: WaveComponents, duration: float) -> None:
    """Warn (:class:`RepeatPeriodWarning`) when ``duration`` exceeds the repeat period."""
    if duration > components.repeat_period:
        finest = 2.0 * math.pi / duration
        span = float(components.omega[-1] - components.omega[0] + components.d_omega[0])
        warnings.warn(
            f"duration {duration:g} s exceeds the repeat period 2*pi/d_omega = "
            f"{components.repeat_period:.4g} s of the equally spaced sea, so the record repeats "
            "itself; for a record that does not, set [sea_state] random_spacing = true, or "
            f"d_omega <= {finest:.3g} rad/s (n_harmonics >= {math.ceil(span / finest)} over "
            "the same band)",
            RepeatPeriodWarning,
            stacklevel=2,
        )


def state_seed(base_seed: int, index: int) -> int:
    """Seed of sea state (sweep case) ``index`` of a sweep with ``base_seed``.

    ``numpy.random.SeedSequence(base_seed, spawn_key=(index,))``, i.e. the ``index``-th child
    of ``SeedSequence(base_seed).spawn``, reduced to one 32-bit word: independent streams for
    the cases, the same on any number of workers and in any order of completion.
    """
    ss = np.random.SeedSequence(int(base_seed), spawn_key=(int(index),))
    return int(ss.generate_state(1, dtype=np.uint32)[0])
