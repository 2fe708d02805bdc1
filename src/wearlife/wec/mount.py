r"""Where a component acts: one DOF, the difference of two, or one DOF against the sea bed.

A mount is two entries at the head of a component's parameter block, the indices of DOF
``a`` and DOF ``b`` (``b = -1``: the fixed reference). Its coordinate is the relative
motion

.. math:: x_r = X_a - X_b, \qquad v_r = V_a - V_b \qquad (X_b = V_b = 0 \text{ when fixed}),

and a force :math:`f` along it acts as :math:`+f` on ``a`` and :math:`-f` on ``b``, so the
pair does work :math:`f\,v_r` on the bodies (Falnes, *Ocean Waves and Oscillating Systems*,
ch. 5, forces between two bodies). This is the kinematics matrix of a WEC power take-off,
:math:`x_r = K X` with :math:`K = e_a - e_b` and the generalised force :math:`K^T f`
(Coe et al., "WecOptTool", the kinematics transformation of a PTO), for one row of K.

Every kernel calls :func:`mount_motion` for the coordinate it acts on and
:func:`mount_force` to put its force back onto the DOFs; :class:`Mounted` is the
dataclass part (``dof``, ``other``) every mounted component shares.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

#: entries of the mount at the head of a component's parameter block
MOUNT_SIZE = 2


@njit(inline="always")
def mount_motion(p, p0, aux, n):
    """(x_r, v_r) of the mount at ``p[p0:p0 + 2]`` from the DOF motion in ``aux``."""
    ia = int(p[p0])
    ib = int(p[p0 + 1])
    x = aux[ia]
    v = aux[n + ia]
    if ib >= 0:
        x -= aux[ib]
        v -= aux[n + ib]
    return x, v


@njit(inline="always")
def mount_force(p, p0, aux, n, f):
    """Add the force ``f`` along the mount: +f on DOF a, -f on DOF b (none when fixed)."""
    ia = int(p[p0])
    ib = int(p[p0 + 1])
    aux[2 * n + ia] += f
    if ib >= 0:
        aux[2 * n + ib] -= f


@dataclass(frozen=True, kw_only=True)
class Mounted:
    """The mount of a component: DOF ``dof`` (None: the body's first) minus DOF ``other``.

    ``other = None`` ties the component to the fixed reference (the sea bed).
    """

    dof: str | None = None
    other: str | None = None

    def mount_parameters(self, body) -> np.ndarray:
        """[index of ``dof``, index of ``other`` (-1: fixed)]."""
        other = -1 if self.other is None else body.dof_index(self.other)
        return np.array([body.dof_index(self.dof), other], dtype=float)

    def relative(self, body, x: np.ndarray) -> float:
        """x_a - x_b of the per-DOF array ``x``."""
        xr = float(x[body.dof_index(self.dof)])
        return xr if self.other is None else xr - float(x[body.dof_index(self.other)])

    def spread(self, body, f: float) -> np.ndarray:
        """The force ``f`` along the mount as a force on each DOF (+f on a, -f on b)."""
        out = np.zeros(body.n_dof)
        out[body.dof_index(self.dof)] += f
        if self.other is not None:
            out[body.dof_index(self.other)] -= f
        return out
