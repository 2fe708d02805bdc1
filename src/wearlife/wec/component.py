"""What a WEC component declares: its states, outputs, parameters and compiled kernel.

A component (a PTO, a drag force, a mooring line, ...) is a frozen dataclass that provides

* ``name`` — its label in state and output names (``"pto.pressure_a"``);
* ``states`` — :class:`State` specs (name, typical scale for the Newton weights, units,
  whether it must stay positive);
* ``outputs`` — :class:`Output` specs (name, units, role in the energy budget);
* ``kernel`` — a numba function ``kernel(t, y, p, dy, aux, n, s0, p0, a0)`` on the flat
  state, parameter, derivative and output arrays of the machine: its own states are
  ``y[s0:]``, its parameters ``p[p0:]``, its outputs ``aux[a0:]``; the body's DOF positions
  and velocities are ``aux[0:n]`` and ``aux[n:2n]``. It writes its state derivatives into
  ``dy[s0:]``, its outputs into ``aux[a0:]`` and *adds* its force on each body DOF to
  ``aux[2n:3n]`` [N]. (Offsets rather than array views: a view per argument costs a
  reference count per call, measured at ~40 % of the right-hand side.)
* ``parameters(body)`` — its float parameter array (built from its fields by name);
* ``initial_state(body, x0)`` — its states at t = 0 for the body at ``x0``;
* ``static_force(body)`` — its force on the DOFs at rest (for the static equilibrium).

:func:`wearlife.wec.model.simulate` assembles the body and any list of components into one
right-hand side; a new component is a new class, with no edit of the kernel or solver.

Roles of outputs in the energy budget (:meth:`wearlife.wec.model.WecResult.energy_balance`):
``"input"`` (power into the machine), ``"useful"`` (delivered power), ``"loss"``
(dissipated), ``"internal"`` (a power between parts, integrated but not in the budget),
``"stored"`` (an energy, whose change is in the budget) and ``"signal"`` (anything else).

Outputs also carry **tags** (:data:`TAGS`), what an output *is* independently of the
component that writes it, so that the wear, the plots and the checks find the seal's normal
force or a PTO's absorbed power by tag rather than by component and output name
(:meth:`wearlife.wec.model.WecResult.tagged`). States carry tags too (an accumulator's gas
volume).

Each component class also declares its **cost** (:class:`StepCost`, a class attribute
``cost``): what it adds to one integrator step of the machine and to each output sample, so
that the cost guard (:func:`wearlife.config.guards.estimate_cost`) sums it over the machine a
case file describes before anything is built.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from operator import attrgetter
from typing import Any, ClassVar, Protocol

import numpy as np

from wearlife.errors import InputError

POWER_ROLES = ("input", "useful", "loss", "internal")
ROLES = (*POWER_ROLES, "stored", "signal")

#: output tags: what an output is, for whoever needs it whatever the component
TAGS = {
    "pto_force": "force of a PTO along its mount, on the mount's first DOF [N or N m]",
    "stroke": "relative position of a PTO's mount, x_a - x_b [m or rad]",
    "stroke_velocity": "relative velocity of a PTO's mount, v_a - v_b [m/s or rad/s]",
    "absorbed_power": "power a PTO takes from the bodies [W]",
    "seal_normal_force": "normal force of a piston seal on its bore [N]",
    "seal_friction_force": "friction force of a piston seal on its bore [N]",
    "sealed_pressure": "pressure difference across a piston seal [Pa]",
    "chamber_pressure": "pressure of a cylinder chamber [Pa]",
    "oil_force": "force of the oil on a cylinder's piston, p_A A_A - p_B A_B [N]",
    "oil_flow_loss": "power a hydraulic circuit's oil flow dissipates: check-valve throttling "
    "and the chambers' compressibility exchange [W]",
    "accumulator_pressure": "gas pressure of an accumulator [Pa]",
    "oil_volume": "oil held by a closed hydraulic circuit, conserved [m3]",
    "contact_force": "end-stop contact force [N]",
    "accumulator_gas_volume": "gas volume of an accumulator [m3]",
}


def _check_tags(name: str, tags: tuple[str, ...]) -> None:
    unknown = [t for t in tags if t not in TAGS]
    if unknown:
        raise ValueError(f"{name!r}: unknown tag(s) {unknown}; see TAGS")


@dataclass(frozen=True)
class State:
    """A component state: name, typical magnitude (Newton weight), units, positivity, tags."""

    name: str
    scale: float
    units: str
    positive: bool = False
    tags: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        _check_tags(f"state {self.name}", self.tags)


@dataclass(frozen=True)
class Output:
    """A component output: name, units, role in the energy budget, positivity, tags."""

    name: str
    units: str
    role: str = "signal"
    positive: bool = False
    tags: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        _check_tags(f"output {self.name}", self.tags)


@dataclass(frozen=True)
class StepCost:
    """What a component adds to a run of its machine, for the cost guard.

    Attributes
    ----------
    step : float
        Its share of one integrator step, in units of the step of one body DOF (its motion,
        its radiation states and the solver's work on them): 0 for a state-free force (a
        few operations in a right-hand side that costs about a microsecond), about 3 for a
        hydraulic circuit, whose seven stiff states (valves, chamber compressibility) make
        the Newton iteration refresh its Jacobian often (measured figures:
        :data:`wearlife.config.guards.SECONDS_PER_DOF_STEP`).
    columns : int
        float64 columns it keeps per output sample (see :func:`step_cost`).
    """

    step: float
    columns: int


def step_cost(outputs: Sequence[Output], n_states: int = 0, step: float = 0.0) -> StepCost:
    """The :class:`StepCost` of a component with ``outputs`` and ``n_states`` states.

    A run keeps, per output sample, each output, each state and the energy integral of each
    power output (roles :data:`POWER_ROLES`): that many columns.
    """
    powers = sum(o.role in POWER_ROLES for o in outputs)
    return StepCost(step=step, columns=len(outputs) + n_states + powers)


class Component(Protocol):
    """The interface every component class provides (see the module docstring)."""

    name: str
    #: what it adds to a step and to an output sample (see :class:`StepCost`)
    cost: ClassVar[StepCost]

    @property
    def states(self) -> tuple[State, ...]:
        """The component's states."""

    @property
    def outputs(self) -> tuple[Output, ...]:
        """The component's outputs."""

    @property
    def kernel(self) -> Callable[..., None]:
        """The compiled kernel (``numba.njit(inline="always")``)."""

    def parameters(self, body: Any) -> np.ndarray:
        """The kernel's parameter array for ``body``."""

    def initial_state(self, body: Any, x0: np.ndarray) -> np.ndarray:
        """The states at t = 0 with the body at ``x0``."""

    def static_force(self, body: Any) -> np.ndarray:
        """The force on each body DOF at rest [N]."""


def parameter_array(source: object, fields: Sequence[str | tuple[str, Callable]]) -> np.ndarray:
    """Float array of ``source``'s (dotted) attributes, in the order of ``fields``.

    An entry is a dotted attribute path (``"cylinder.piston_area"``) or a pair
    ``(name, function of source)`` for a derived value.
    """
    values = []
    for f in fields:
        values.append(f[1](source) if isinstance(f, tuple) else attrgetter(f)(source))
    return np.array(values, dtype=float)


def pto_component(components: tuple) -> Component:
    """The first component with an ``absorbed_power`` output (the PTO the case reports on)."""
    for c in components:
        if any("absorbed_power" in o.tags for o in c.outputs):
            return c
    raise InputError(
        "components",
        [c.name for c in components],
        "needs a PTO: a component with an absorbed power (linear_pto, hydraulic_pto, "
        "linear_generator)",
    )
