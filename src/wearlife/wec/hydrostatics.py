r"""Weakly nonlinear hydrostatics of the sphere/hemisphere buoy as a WEC component.

The cheap option of ``docs/large_motion.md``: the linear model is kept whole (BEM excitation
including the linear Froude–Krylov force, restoring :math:`-C X`) and the exact sphere
hydrostatics about the local incident-wave elevation :math:`\eta(t)` at the body's axis is
added as the correction
(:func:`wearlife.hydro.nonlinear_hydrostatics.sphere_hydrostatic_correction`)

.. math:: \Delta F(s) = \rho g\,[V(s) - V(0)] + C s \;=\; \rho g \pi s^3/3\ \ (|s| < r),
          \qquad s = X - \eta(t),

so that :math:`-C X + C\eta + \Delta F = \rho g V(s) - m g` is the exact hydrostatic force
about the raised surface (the long-wave limit of the body-exact Froude–Krylov force;
Penalba, Giorgi & Ringwood 2017). Radiation and diffraction stay linear.

Energy: :math:`\Delta F` derives from the potential :math:`U(s) = -\int_0^s \Delta F\,d\sigma`
(:func:`correction_potential`), stored (``nonlinear_hydrostatic``); its power on the body is
:math:`\Delta F V = -dU/dt + \Delta F\,\dot\eta`, so the wave's work through the moving
surface, :math:`\Delta F\,\dot\eta`, is an input (``nonlinear_hydrostatic_input``; zero in
still water). :math:`\eta` is sampled on the excitation grid and interpolated linearly (its
derivative is the slope of that interpolation, consistent with the force).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import check_positive
from wearlife.hydro.nonlinear_hydrostatics import sphere_hydrostatic_correction
from wearlife.wec.component import Output, State, step_cost


@njit(cache=True)
def correction_potential(radius, height, rho, g):
    r"""U(s) = -∫_0^s ΔF dσ [J] of the hydrostatic correction (closed form, compiled).

    :math:`-\rho g\pi s^4/12` for |s| < r; beyond, ΔF is linear in s (V = 0 above,
    V = 2V_0 fully submerged) and U is continued by its integral.
    """
    c = rho * g * math.pi * radius * radius
    v0 = 2.0 * math.pi * radius**3 / 3.0
    u_r = -rho * g * math.pi * radius**4 / 12.0
    if abs(height) < radius:
        return -rho * g * math.pi * height**4 / 12.0
    if height >= radius:
        return u_r - (-rho * g * v0 * (height - radius) + 0.5 * c * (height**2 - radius**2))
    return u_r - (rho * g * v0 * (height + radius) + 0.5 * c * (height**2 - radius**2))


@njit(inline="always")
def sphere_hydrostatics_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """ΔF(X - η(t)) on DOF p[0]; outputs force, wave input ΔF η', potential U."""
    k = int(p[p0])
    radius = p[p0 + 1]
    rho = p[p0 + 2]
    g = p[p0 + 3]
    dt = p[p0 + 4]
    m = int(p[p0 + 5])
    u = t / dt
    i = min(max(int(u), 0), m - 2)
    w = u - i
    e0 = p[p0 + 6 + i]
    e1 = p[p0 + 7 + i]
    eta = e0 + w * (e1 - e0)
    s = aux[k] - eta
    f = sphere_hydrostatic_correction(radius, s, rho, g)
    aux[2 * n + k] += f
    aux[a0] = f
    aux[a0 + 1] = f * (e1 - e0) / dt
    aux[a0 + 2] = correction_potential(radius, s, rho, g)


@dataclass(frozen=True, kw_only=True)
class SphereHydrostatics:
    """Exact sphere hydrostatics about the local elevation, as a correction to -C X.

    Attributes
    ----------
    radius : float
        Sphere radius r [m]. As in the linear model, the weight is taken to balance the
        buoyancy at the mean position (the equator): a mass given apart from rho 2/3 pi r^3
        changes the inertia only.
    dt : float
        Spacing of the elevation samples [s] (the excitation grid).
    elevation : numpy.ndarray
        Incident-wave elevation at the body's axis, eta(k dt) [m] (zeros: still water).
    """

    radius: float
    dt: float
    elevation: np.ndarray
    rho: float = RHO_SEAWATER
    g: float = G
    dof: str | None = None
    name: str = "hydrostatics"

    def __post_init__(self) -> None:
        check_positive("buoy.radius", self.radius, "m")
        check_positive("solver.excitation_dt", self.dt, "s")

    outputs = (
        Output("force", "N"),
        Output("nonlinear_hydrostatic_input", "W", "input"),
        Output("nonlinear_hydrostatic", "J", "stored"),
    )
    kernel = staticmethod(sphere_hydrostatics_kernel)
    cost = step_cost(outputs)

    @property
    def states(self) -> tuple[State, ...]:
        """None."""
        return ()

    @classmethod
    def still_water(cls, radius: float, duration: float, dt: float = 1.0) -> SphereHydrostatics:
        """No waves over ``duration`` [s]."""
        return cls(radius=radius, dt=dt, elevation=np.zeros(int(np.ceil(duration / dt)) + 3))

    def parameters(self, body) -> np.ndarray:
        """[DOF index, r, rho, g, dt, n samples, eta...]."""
        eta = np.asarray(self.elevation, dtype=float).ravel()
        head = [body.dof_index(self.dof), self.radius, self.rho, self.g, self.dt, eta.size]
        return np.concatenate([np.array(head, dtype=float), eta])

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """No states."""
        return np.zeros(0)

    def static_force(self, body) -> np.ndarray:
        """Zero at the mean position in still water (ΔF(0) = 0)."""
        return np.zeros(body.n_dof)
