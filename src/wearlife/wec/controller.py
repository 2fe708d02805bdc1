"""What a WEC controller declares: its event kernel, parameters, state and loss.

A controller switches the machine between running free and holding one body DOF
(``clamped``: the body freezes X and V of that DOF, :mod:`wearlife.wec.body`). It is an
object that provides

* ``name`` — its label;
* ``dof`` — the body DOF it acts on (``None``: the first);
* ``loss`` — the name of the energy its switches remove, booked in the energy budget with
  role ``"loss"`` (``None``: it removes none, and no energy of it is booked);
* ``event`` — a numba first-class function with :data:`wearlife.wec.solver.EVENT_SIGNATURE`,
  ``event(t, h, y, y_new, aux, clamped, cs, cp) -> float``, called by the solver

  - while free, at the end of each accepted step [t, t + h] from ``y`` to ``y_new``
    (outputs ``aux`` at ``y_new``): to hold, it applies its jump to ``y_new`` in place (the
    held velocity := 0) and returns the energy the jump removes [J]; otherwise −1;
  - while holding, at the step start ``t`` (``y`` = ``y_new`` the state, ``aux`` the
    outputs there): to release, it returns the energy the release removes (≥ 0); otherwise
    −1. The solver also asks this right after a hold at t + h; a hold that would release at
    once is not applied (the solver restores ``y_new``);

  ``cs`` is the controller's own state (event time, direction...), which it updates in
  place, and ``cp`` its parameters;
* ``parameters(body, *, outputs, prescribed)`` — its float parameter array ``cp``, given
  the machine's output names (to find the columns it reads in ``aux``);
* ``initial_state()`` — its state array ``cs`` at t = 0.

The solver (:mod:`wearlife.wec.solver`) knows nothing of a particular controller. Latching
(:mod:`wearlife.wec.latching`) is one; :class:`NullController`, which never switches, is the
controller of a machine that has none.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numba import njit

from wearlife.wec import solver


class Controller(Protocol):
    """The interface every controller provides (see the module docstring)."""

    name: str
    dof: str | None

    @property
    def loss(self) -> str | None:
        """Name of the energy its switches remove (role ``"loss"``), or ``None``."""

    @property
    def event(self) -> Callable[..., float]:
        """The compiled event kernel (:data:`wearlife.wec.solver.EVENT_SIGNATURE`)."""

    def parameters(self, body: Any, *, outputs: Sequence[str], prescribed: bool) -> np.ndarray:
        """The event kernel's parameter array for ``body`` and the machine's ``outputs``."""

    def initial_state(self) -> np.ndarray:
        """The controller's state at t = 0."""


@njit(solver.EVENT_SIGNATURE, cache=True)
def never(t, h, y, ynew, aux, clamped, cs, cp):
    """The null controller's event kernel: never switches."""
    return -1.0


@dataclass(frozen=True, kw_only=True)
class NullController:
    """No control: the machine always runs free and no controller energy is booked."""

    name: str = "none"
    dof: str | None = None
    loss: None = None

    @property
    def event(self) -> Callable[..., float]:
        """:func:`never`."""
        return never

    def parameters(self, body: Any, *, outputs: Sequence[str], prescribed: bool) -> np.ndarray:
        """No parameters (an empty array)."""
        return np.zeros(0)

    def initial_state(self) -> np.ndarray:
        """No state (an empty array)."""
        return np.zeros(0)
