r"""State-free force components: linear PTO, Morison (quadratic) drag, mooring spring.

Each acts along its mount (:mod:`wearlife.wec.mount`: one DOF, or the relative motion
:math:`x_r = X_a - X_b`, :math:`v_r = V_a - V_b` of two) and follows
:mod:`wearlife.wec.component`:

* :class:`LinearPTO` — damper and spring, :math:`f = -c\,v_r - k\,x_r` on ``a`` (and
  :math:`-f` on ``b``; Falnes, *Ocean Waves and Oscillating Systems*, ch. 5, the two-body
  point absorber; WEC-Sim's translational PTO); the damper power :math:`c\,v_r^2` is the
  delivered (useful) power, the spring stores :math:`\tfrac12 k x_r^2`;
* :class:`QuadraticDrag` — Morison drag :math:`f = -B_q |v_r| v_r` with
  :math:`B_q = \tfrac12 \rho C_d A_p` (Morison et al. 1950), dissipating :math:`B_q |v_r|^3`;
* :class:`MooringSpring` — a linear mooring line to the sea bed (or between two bodies),
  :math:`f = -k\,x_r`, storing :math:`\tfrac12 k x_r^2`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit

from wearlife.errors import check_nonnegative
from wearlife.wec.component import Output, State, step_cost
from wearlife.wec.mount import Mounted, mount_force, mount_motion


@njit(inline="always")
def linear_pto_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """F = −c v_r − k x_r on the mount; outputs force, x_r, v_r, damper power, spring energy."""
    x, v = mount_motion(p, p0, aux, n)
    c = p[p0 + 2]
    stiffness = p[p0 + 3]
    f = -c * v - stiffness * x
    mount_force(p, p0, aux, n, f)
    aux[a0] = f
    aux[a0 + 1] = x
    aux[a0 + 2] = v
    aux[a0 + 3] = c * v * v
    aux[a0 + 4] = 0.5 * stiffness * x * x


@njit(inline="always")
def quadratic_drag_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """F = −B_q |v_r| v_r on the mount; outputs force and dissipated power."""
    _, v = mount_motion(p, p0, aux, n)
    fdrag = p[p0 + 2] * abs(v) * v
    mount_force(p, p0, aux, n, -fdrag)
    aux[a0] = -fdrag
    aux[a0 + 1] = fdrag * v


@njit(inline="always")
def mooring_spring_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """F = −k x_r on the mount; outputs force and stored energy."""
    x, _ = mount_motion(p, p0, aux, n)
    f = -p[p0 + 2] * x
    mount_force(p, p0, aux, n, f)
    aux[a0] = f
    aux[a0 + 1] = 0.5 * p[p0 + 2] * x * x


@dataclass(frozen=True, kw_only=True)
class _MountedForce(Mounted):
    """Shared parts of the state-free forces: no states, no force at rest."""

    name: str = ""

    @property
    def states(self) -> tuple[State, ...]:
        """None."""
        return ()

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """No states."""
        return np.zeros(0)

    def static_force(self, body) -> np.ndarray:
        """No force at rest in the reference position."""
        return np.zeros(body.n_dof)

    #: the fields the kernel reads after the mount, in order
    coefficients: ClassVar[tuple[str, ...]] = ()

    def parameters(self, body) -> np.ndarray:
        """[mount, then the fields named in ``coefficients``]."""
        values = [float(getattr(self, f)) for f in self.coefficients]
        return np.concatenate([self.mount_parameters(body), np.array(values, dtype=float)])


@dataclass(frozen=True, kw_only=True)
class LinearPTO(_MountedForce):
    """Linear damper/spring PTO: damping c [N s/m], stiffness k [N/m] on its mount."""

    damping: float = field(default=0.0, metadata={"doc": "damping c [N s/m]"})
    stiffness: float = field(default=0.0, metadata={"doc": "stiffness k [N/m]"})
    name: str = "pto"

    def __post_init__(self) -> None:
        check_nonnegative(f"{self.name}.damping", self.damping, "N s/m")
        check_nonnegative(f"{self.name}.stiffness", self.stiffness, "N/m")

    outputs = (
        Output("force", "N", tags=("pto_force",)),
        Output("relative_position", "m", tags=("stroke",)),
        Output("relative_velocity", "m/s", tags=("stroke_velocity",)),
        Output("pto", "W", "useful", tags=("absorbed_power",)),
        Output("spring", "J", "stored"),
    )
    kernel = staticmethod(linear_pto_kernel)
    cost = step_cost(outputs)

    coefficients = ("damping", "stiffness")


@dataclass(frozen=True, kw_only=True)
class QuadraticDrag(_MountedForce):
    """Morison drag with coefficient B_q = ½ ρ C_d A_p [N s²/m²] on its mount."""

    coefficient: float = field(metadata={"doc": "B_q = rho C_d A_p / 2 [N s^2/m^2]"})
    name: str = "drag"

    def __post_init__(self) -> None:
        check_nonnegative("buoy.drag", self.coefficient, "N s^2/m^2")

    outputs = (Output("force", "N"), Output("viscous_drag", "W", "loss"))
    kernel = staticmethod(quadratic_drag_kernel)
    cost = step_cost(outputs)

    coefficients = ("coefficient",)


@dataclass(frozen=True, kw_only=True)
class MooringSpring(_MountedForce):
    """Linear mooring stiffness k [N/m] on its mount (to the sea bed by default)."""

    stiffness: float = field(metadata={"doc": "mooring stiffness k [N/m]"})
    name: str = "mooring"

    def __post_init__(self) -> None:
        check_nonnegative(f"{self.name}.stiffness", self.stiffness, "N/m")

    outputs = (Output("force", "N"), Output("mooring", "J", "stored"))
    kernel = staticmethod(mooring_spring_kernel)
    cost = step_cost(outputs)

    coefficients = ("stiffness",)
