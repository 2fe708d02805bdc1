r"""Wave excitation force in the time domain from F(omega) and the wave harmonics.

.. math:: F_{exc}(t) = \sum_i |F(\omega_i)|\,a_i\cos(\omega_i t + \varphi_i + \arg F(\omega_i))

for the sea eta(t) = sum a_i cos(omega_i t + phi_i) at the body's axis (linear,
Yang, Hals & Moan eq. 1;
exp(+i omega t) convention of :mod:`wearlife.hydro.coefficients`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wearlife.hydro.coefficients import HeaveCoefficients
from wearlife.waves.synthesis import WaveComponents, harmonic_sum


@dataclass(frozen=True, kw_only=True)
class ForceHarmonics:
    """Harmonics of the excitation force: amplitude [N], phase [rad] at omega [rad/s]."""

    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    def force(self, time: np.ndarray) -> np.ndarray:
        """F_exc(t) [N] at ``time`` [s]."""
        t = np.ascontiguousarray(time, dtype=float)
        return harmonic_sum(t, self.omega, self.amplitude, self.phase)


def excitation_harmonics(coeffs: HeaveCoefficients, sea: WaveComponents) -> ForceHarmonics:
    """Force harmonics of ``sea`` on the body of ``coeffs`` (F interpolated at the sea's omega)."""
    _, _, force = coeffs.at(sea.omega)
    return ForceHarmonics(
        omega=sea.omega.copy(),
        amplitude=np.abs(force) * sea.amplitude,
        phase=sea.phase + np.angle(force),
    )
