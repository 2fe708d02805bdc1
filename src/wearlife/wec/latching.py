"""Latching as a controller of the WEC model (:mod:`wearlife.wec.controller`).

The settings and release rules are those of :class:`wearlife.hydraulics.latching.Latching`
(see that module for the rules and their sources). The event kernel :func:`latch_event`

* while free, at the end of a step in which the velocity of the controlled DOF changed sign
  inside the band |X| < ``position_limit``: locates the reversal instant inside the step by
  linear interpolation of V, clamps the DOF (V := 0) and returns the kinetic energy
  ½ (M + A∞) V² removed, the latching loss;
* while latched, at the step start ``t``: releases the latch engaged at the reversal
  instant when its rule holds. Timed rules open at the step start nearest to the due time
  (elapsed ≥ duration − h/2): with the reversal instant located inside its step, the hold is
  right to ±h/2 without bias (rather than always up to h too long).

Parameter array (:meth:`LatchController.parameters`): velocity state index, clamped
effective mass, the settings, the position state index and the output columns of the DOF's
excitation and net force. State array: the reversal instant of the latch and the direction
of the motion before it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.hydraulics.latching import RULE_DURATION, RULE_FORCE, RULES, Latching
from wearlife.wec import solver

(_V, _MASS, _ENABLED, _RULE, _DURATION, _MAX, _FREL, _XLIM, _X, _FEXC, _FNET) = range(11)
(_T_LATCH, _DIRECTION) = range(2)


@njit(solver.EVENT_SIGNATURE, cache=True)
def latch_event(t, h, y, ynew, aux, clamped, cs, cp):
    """Latch at a reversal inside [t, t + h], or release at ``t``; energy removed, or −1."""
    if clamped:
        elapsed = t - cs[_T_LATCH] + 0.5 * h
        rule = int(cp[_RULE])
        if rule == RULE_DURATION:
            opens = elapsed >= cp[_DURATION]
        elif rule == RULE_FORCE:
            opens = abs(aux[int(cp[_FNET])]) > cp[_FREL] or elapsed >= cp[_MAX]
        else:
            opens = aux[int(cp[_FEXC])] * cs[_DIRECTION] < -cp[_FREL] or elapsed >= cp[_MAX]
        return 0.0 if opens else -1.0
    iv = int(cp[_V])
    if cp[_ENABLED] < 0.5 or not (y[iv] * ynew[iv] < 0.0) or abs(ynew[int(cp[_X])]) >= cp[_XLIM]:
        return -1.0
    cs[_T_LATCH] = t + h * y[iv] / (y[iv] - ynew[iv])
    cs[_DIRECTION] = 1.0 if y[iv] > 0.0 else -1.0
    removed = 0.5 * cp[_MASS] * ynew[iv] ** 2
    ynew[iv] = 0.0
    return removed


@dataclass(frozen=True, kw_only=True)
class LatchController:
    """Latching of one body DOF with the settings ``latching``."""

    latching: Latching
    dof: str | None = None
    name: str = "latching"
    loss: str = "latching"

    @property
    def event(self) -> Callable[..., float]:
        """:func:`latch_event`."""
        return latch_event

    def parameters(self, body, *, outputs: Sequence[str], prescribed: bool) -> np.ndarray:
        """Parameter array (see the module docstring)."""
        k = body.dof_index(self.dof)
        lat = self.latching
        dof = body.dofs[k]
        return np.array(
            [
                body.n_dof + k,
                body.total_mass[k, k],
                float(lat.enabled and not prescribed),
                RULES[lat.rule],
                lat.duration,
                lat.max_duration,
                lat.release_force,
                lat.position_limit,
                k,
                outputs.index(f"{dof}.excitation_force"),
                outputs.index(f"{dof}.net_force"),
            ],
            dtype=float,
        )

    def initial_state(self) -> np.ndarray:
        """Reversal instant and direction of the current latch (none yet)."""
        return np.zeros(2)
