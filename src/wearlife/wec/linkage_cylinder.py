r"""A hydraulic cylinder on a linkage: rod end pinned to a hinged flap, barrel to the base.

The flap turns by θ about the hinge H (a rotation about y, :mod:`wearlife.hydro.hinge`); in
the plane it turns in (x horizontal, z up) the rod-end pin at :math:`P_0 = H + (a, c)` at
θ = 0 moves to

.. math:: P(\theta) = H + (a\cos\theta + c\sin\theta,\; -a\sin\theta + c\cos\theta),

and the cylinder between P and the barrel pin :math:`P_b` (fixed to the base) has the stroke
and stroke rate

.. math:: s(\theta) = |P(\theta) - P_b| - s_0, \qquad
          \dot s = \frac{ds}{d\theta}\,\dot\theta, \qquad
          \frac{ds}{d\theta} = \frac{(P - P_b)\cdot P'(\theta)}{|P - P_b|},

with :math:`s_0` the pin-to-pin length at mid-stroke (the piston position of
:mod:`wearlife.hydraulics.chamber` is s: chamber A grows as the cylinder extends). The
cylinder's force F along its axis (extension positive: oil force minus seal friction, the
hydraulic PTO of Yang, Hals & Moan, eqs. 5-15, :mod:`wearlife.wec.hydraulic_pto`) acts on
the flap as the moment :math:`M = (ds/d\theta)\,F` (virtual work: :math:`M\dot\theta = F\dot s`,
so the linkage is a power-conserving transformer of modulus ds/dθ). Its reaction on the base
goes to ground. Each cylinder has its own circuit (valves, accumulators, motor, generator); two
cylinders are two components.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wearlife.errors import InputError
from wearlife.hydraulics.pto import PTO
from wearlife.wec.component import Output, State, StepCost, step_cost
from wearlife.wec.hydraulic_pto import (
    HYDRAULIC_STEP,
    N_STATES,
    HydraulicPTO,
    hydraulic_pto_kernel,
)
from wearlife.wec.hydraulic_pto import OUTPUTS as CYLINDER_OUTPUTS

#: parameters of the linkage ahead of the hydraulic PTO's
N_GEOMETRY = 7
N_CYLINDER_OUTPUTS = len(CYLINDER_OUTPUTS)


@njit(cache=True)
def linkage_stroke(theta, xh, zh, a, c, xb, zb, mid_length):
    """Stroke s [m] and ds/dθ [m/rad] at the flap angle θ (module docstring)."""
    ct = math.cos(theta)
    st = math.sin(theta)
    dx = xh + a * ct + c * st - xb
    dz = zh - a * st + c * ct - zb
    length = math.sqrt(dx * dx + dz * dz)
    return length - mid_length, (dx * (-a * st + c * ct) + dz * (-a * ct - c * st)) / length


@njit(inline="always")
def linkage_cylinder_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """:func:`hydraulic_pto_kernel` on (s, ṡ) of the hinge DOF; moment (ds/dθ) F on it."""
    k = int(p[p0 + N_GEOMETRY])
    theta = aux[k]
    rate = aux[n + k]
    s, arm = linkage_stroke(
        theta, p[p0], p[p0 + 1], p[p0 + 2], p[p0 + 3], p[p0 + 4], p[p0 + 5], p[p0 + 6]
    )
    f_save = aux[2 * n + k]
    aux[k] = s
    aux[n + k] = arm * rate
    aux[2 * n + k] = 0.0
    hydraulic_pto_kernel(t, y, p, dy, aux, n, s0, p0 + N_GEOMETRY, a0)
    force = aux[2 * n + k]
    aux[k] = theta
    aux[n + k] = rate
    aux[2 * n + k] = f_save + arm * force
    a1 = a0 + N_CYLINDER_OUTPUTS
    aux[a1] = s
    aux[a1 + 1] = arm * rate
    aux[a1 + 2] = arm
    aux[a1 + 3] = arm * force


@dataclass(frozen=True, kw_only=True)
class Linkage:
    """Pin positions in the plane the flap turns in (x horizontal, z up) [m].

    Attributes
    ----------
    hinge : (float, float)
        Hinge H (x, z).
    rod_end : (float, float)
        Rod-end pin on the flap at θ = 0 (x, z).
    barrel : (float, float)
        Barrel pin on the base (x, z).
    mid_length : float, optional
        Pin-to-pin length s_0 at mid-stroke; by default the length at θ = 0 (the piston is
        mid-stroke with the flap upright).
    """

    hinge: tuple[float, float]
    rod_end: tuple[float, float]
    barrel: tuple[float, float]
    mid_length: float | None = None

    def __post_init__(self) -> None:
        for name in ("hinge", "rod_end", "barrel"):
            v = np.asarray(getattr(self, name), dtype=float)
            if v.shape != (2,) or not np.all(np.isfinite(v)):
                raise InputError(f"linkage.{name}", getattr(self, name), "must be (x, z) in m")
        if np.allclose(self.rod_end, self.barrel):
            raise InputError("linkage.barrel", self.barrel, "must differ from the rod end")
        if np.allclose(self.rod_end, self.hinge):
            raise InputError("linkage.rod_end", self.rod_end, "must differ from the hinge")
        if self.mid_length is not None and not self.mid_length > 0:
            raise InputError("linkage.mid_length", self.mid_length, "must be > 0 m")

    def geometry(self) -> np.ndarray:
        """[x_H, z_H, a, c, x_b, z_b, s_0], the kernel's geometry parameters."""
        xh, zh = (float(v) for v in self.hinge)
        a, c = float(self.rod_end[0]) - xh, float(self.rod_end[1]) - zh
        xb, zb = (float(v) for v in self.barrel)
        s0 = (
            math.hypot(float(self.rod_end[0]) - xb, float(self.rod_end[1]) - zb)
            if self.mid_length is None
            else float(self.mid_length)
        )
        return np.array([xh, zh, a, c, xb, zb, s0])

    def stroke(self, theta: float) -> tuple[float, float]:
        """(s [m], ds/dθ [m/rad]) at the flap angle ``theta`` [rad]."""
        return linkage_stroke(float(theta), *self.geometry())


@dataclass(frozen=True, kw_only=True)
class LinkageCylinder:
    """The hydraulic PTO ``pto`` on the ``linkage`` of the hinge DOF ``dof`` (module docstring).

    Outputs: those of :class:`~wearlife.wec.hydraulic_pto.HydraulicPTO` on the stroke (its
    ``piston`` power is :math:`-F\\dot s = -M\\dot\\theta`), then the stroke s, its rate ṡ,
    the modulus ds/dθ and the moment on the flap M (the cylinder force F is its ``force``).
    """

    pto: PTO
    linkage: Linkage
    dof: str | None = None
    name: str = "cylinder"

    extra_outputs: ClassVar[tuple[Output, ...]] = (
        Output("stroke", "m", tags=("stroke",)),
        Output("stroke_velocity", "m/s", tags=("stroke_velocity",)),
        Output("moment_arm", "m/rad"),
        Output("moment", "N m"),
    )
    #: the hydraulic PTO's circuit (its states and step share) and the linkage's outputs
    cost: ClassVar[StepCost] = step_cost(
        (*CYLINDER_OUTPUTS, *extra_outputs), n_states=N_STATES, step=HYDRAULIC_STEP
    )

    @property
    def _cylinder(self) -> HydraulicPTO:
        return HydraulicPTO(pto=self.pto, dof=self.dof, name=self.name)

    @property
    def states(self) -> tuple[State, ...]:
        """Those of :class:`HydraulicPTO`."""
        return self._cylinder.states

    @property
    def outputs(self) -> tuple[Output, ...]:
        """The cylinder's, then stroke, stroke rate, ds/dθ and moment."""
        return (*CYLINDER_OUTPUTS, *self.extra_outputs)

    kernel = staticmethod(linkage_cylinder_kernel)

    def parameters(self, body) -> np.ndarray:
        """The linkage geometry, then :class:`HydraulicPTO`'s parameters."""
        return np.concatenate([self.linkage.geometry(), self._cylinder.parameters(body)])

    def static_force(self, body) -> np.ndarray:
        """Moment at rest at θ = 0: ds/dθ(0) times the cylinder force at the LP pressure."""
        f = self._cylinder.static_force(body)
        return f * self.linkage.stroke(0.0)[1]

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """Those of :class:`HydraulicPTO` at the stroke of the flap angle in ``x0``."""
        k = body.dof_index(self.dof)
        x = np.array(x0, dtype=float)
        x[k] = self.linkage.stroke(float(x[k]))[0]
        half = self.pto.cylinder.stroke / 2.0
        if abs(x[k]) >= half:
            raise InputError(
                "linkage.mid_length",
                self.linkage.mid_length,
                f"puts the piston at s = {x[k]:.4g} m, outside the stroke +/-{half:g} m",
            )
        return self._cylinder.initial_state(body, x)
