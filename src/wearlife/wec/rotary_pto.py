r"""A rotary PTO at a hinge: a linear damper and spring on the hinge angle.

:math:`M = -c\,\dot\theta - k\,\theta` on the hinge coordinate θ [rad] of a hinged body
(:mod:`wearlife.hydro.hinge`), with c [N m s/rad] and k [N m/rad]: WEC-Sim's rotational PTO
(its OSWEC example puts one at the flap's hinge). The damper absorbs :math:`c\,\dot\theta^2`
(useful power), the spring stores :math:`\tfrac12 k\theta^2`. It is the kernel of
:class:`wearlife.wec.forces.LinearPTO` (the equation is the same on any DOF); this class
names its force a moment and gives the rotational units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wearlife.errors import check_nonnegative
from wearlife.wec.component import Output, State
from wearlife.wec.forces import linear_pto_kernel


@dataclass(frozen=True, kw_only=True)
class RotaryPTO:
    """Damping c [N m s/rad] and stiffness k [N m/rad] on the hinge DOF ``dof``."""

    damping: float = 0.0
    stiffness: float = 0.0
    dof: str | None = None
    name: str = "pto"

    def __post_init__(self) -> None:
        check_nonnegative("pto.damping", self.damping, "N m s/rad")
        check_nonnegative("pto.stiffness", self.stiffness, "N m/rad")

    states: tuple[State, ...] = ()
    outputs = (
        Output("moment", "N m"),
        Output("pto", "W", "useful"),
        Output("spring", "J", "stored"),
    )
    kernel = staticmethod(linear_pto_kernel)

    def parameters(self, body) -> np.ndarray:
        """[DOF index, c, k]."""
        return np.array([body.dof_index(self.dof), self.damping, self.stiffness], dtype=float)

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """No states."""
        return np.zeros(0)

    def static_force(self, body) -> np.ndarray:
        """No moment at rest at θ = 0."""
        return np.zeros(body.n_dof)
