r"""A direct-drive linear generator PTO: magnets on one body, coils on the other.

The translator moves at the mount's relative velocity :math:`v_r`
(:mod:`wearlife.wec.mount`). With force constant :math:`K_f` [N/A] (equal to the back-EMF
constant [V s/m] of a permanent-magnet machine), coil resistance :math:`R_c` and a resistive
load :math:`R_L` [ohm], and the coil inductance neglected at wave frequencies
(:math:`\omega L \ll R_c + R_L`), the EMF :math:`e = K_f v_r` drives the current

.. math:: i = \frac{K_f\,v_r}{R_c + R_L}, \qquad f = -K_f\,i
          = -\frac{K_f^2}{R_c + R_L}\,v_r

along the mount (Polinder et al., "Conventional and TFPM linear generators for direct-drive
wave energy conversion", IEEE Trans. Energy Conversion 20, 2005; Falnes, *Ocean Waves and
Oscillating Systems*, ch. 5). It is a linear damper of :math:`c = K_f^2/(R_c + R_L)`; the
mechanical power :math:`-f v_r = i^2 (R_c + R_L)` splits into the power delivered to the
load :math:`i^2 R_L` (useful) and the copper loss :math:`i^2 R_c`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from wearlife.errors import InputError, check_nonnegative, check_positive
from wearlife.wec.component import Output, State, step_cost
from wearlife.wec.mount import Mounted, mount_force, mount_motion


@njit(inline="always")
def linear_generator_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """F = −K_f i, i = K_f v_r / (R_c + R_L); outputs force, x_r, v_r, current, powers."""
    x, v = mount_motion(p, p0, aux, n)
    kf = p[p0 + 2]
    rc = p[p0 + 3]
    rl = p[p0 + 4]
    current = kf * v / (rc + rl)
    f = -kf * current
    mount_force(p, p0, aux, n, f)
    aux[a0] = f
    aux[a0 + 1] = x
    aux[a0 + 2] = v
    aux[a0 + 3] = current
    aux[a0 + 4] = current * rl
    aux[a0 + 5] = -f * v
    aux[a0 + 6] = current * current * rl
    aux[a0 + 7] = current * current * rc


@dataclass(frozen=True, kw_only=True)
class LinearGenerator(Mounted):
    """Direct-drive linear generator on its mount (see the module docstring).

    Attributes
    ----------
    force_constant : float
        K_f, force per ampere and EMF per m/s [N/A].
    coil_resistance : float
        R_c, the copper loss's resistance [ohm].
    load_resistance : float
        R_L, the resistive load the power is delivered to [ohm].
    """

    force_constant: float = field(metadata={"doc": "force constant K_f [N/A]"})
    coil_resistance: float = field(default=0.0, metadata={"doc": "coil resistance R_c [ohm]"})
    load_resistance: float = field(metadata={"doc": "load resistance R_L [ohm]"})
    name: str = "generator"

    def __post_init__(self) -> None:
        check_positive(f"{self.name}.force_constant", self.force_constant, "N/A")
        check_nonnegative(f"{self.name}.coil_resistance", self.coil_resistance, "ohm")
        check_nonnegative(f"{self.name}.load_resistance", self.load_resistance, "ohm")
        if self.coil_resistance + self.load_resistance <= 0.0:
            raise InputError(
                f"{self.name}.load_resistance",
                self.load_resistance,
                "coil_resistance + load_resistance must be > 0 [ohm] (a shorted ideal coil "
                "is a rigid link)",
            )

    @property
    def damping(self) -> float:
        """The equivalent linear damping K_f^2 / (R_c + R_L) [N s/m]."""
        return self.force_constant**2 / (self.coil_resistance + self.load_resistance)

    outputs = (
        Output("force", "N", tags=("pto_force",)),
        Output("relative_position", "m", tags=("stroke",)),
        Output("relative_velocity", "m/s", tags=("stroke_velocity",)),
        Output("current", "A"),
        Output("load_voltage", "V"),
        Output("mechanical", "W", "internal", tags=("absorbed_power",)),
        Output("electrical", "W", "useful"),
        Output("copper_loss", "W", "loss"),
    )
    kernel = staticmethod(linear_generator_kernel)
    cost = step_cost(outputs)

    @property
    def states(self) -> tuple[State, ...]:
        """None (the coil inductance is neglected)."""
        return ()

    def parameters(self, body) -> np.ndarray:
        """[mount, K_f, R_c, R_L]."""
        values = [self.force_constant, self.coil_resistance, self.load_resistance]
        return np.concatenate([self.mount_parameters(body), values])

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """No states."""
        return np.zeros(0)

    def static_force(self, body) -> np.ndarray:
        """No force at rest."""
        return np.zeros(body.n_dof)
