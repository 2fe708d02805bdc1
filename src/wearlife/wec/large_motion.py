"""Large-motion components of the WEC cases from their ``[end_stops]`` and ``[buoy]`` tables.

Shared by the ``wec`` and ``wec_linear`` runners (and, for the contacts on the PTO stroke,
``wec_bodies``): the optional end stops
(:class:`~wearlife.wec.end_stops.EndStopsComponent`) and the optional nonlinear sphere
hydrostatics (:class:`~wearlife.wec.hydrostatics.SphereHydrostatics`, ``[buoy] hydrostatics
= "nonlinear"``), and the contact summary of a run. Both are off by default, so the bundled
cases' components, and results, are unchanged.
"""

from __future__ import annotations

from typing import Literal, Protocol

import numpy as np

from wearlife.dynamics.end_stops import EndStops
from wearlife.waves.sea import ramp_factor
from wearlife.waves.synthesis import WaveComponents
from wearlife.wec.component import Component
from wearlife.wec.end_stops import EndStopsComponent, contact_summary
from wearlife.wec.hydrostatics import SphereHydrostatics
from wearlife.wec.model import WecResult


class EndStopsSpec(Protocol):
    """What the runners read of an ``[end_stops]`` table (the case schema's section)."""

    def stops(self, half_stroke: float) -> EndStops:
        """The stops of a PTO whose half stroke is ``half_stroke`` [m]."""
        ...


class BuoySpec(Protocol):
    """What :func:`large_motion_components` reads of a ``[buoy]`` table."""

    hydrostatics: Literal["linear", "nonlinear"]
    radius: float


def end_stops_of(section: EndStopsSpec | None, half_stroke: float) -> EndStops | None:
    """The case's end stops (None when ``[end_stops]`` is absent)."""
    return None if section is None else section.stops(half_stroke)


def large_motion_components(
    buoy: BuoySpec,
    stops: EndStops | None,
    sea: WaveComponents | None,
    grid: np.ndarray,
    ramp: float,
) -> tuple[Component, ...]:
    """End stops and nonlinear hydrostatics components, as the case asks (maybe none).

    ``grid`` is the excitation grid [s] (uniform from 0); the incident elevation at the
    body's axis is sampled on it, with the excitation's ramp.
    """
    parts: list[Component] = []
    if stops is not None:
        parts.append(EndStopsComponent(stops=stops))
    if buoy.hydrostatics == "nonlinear":
        eta = np.zeros_like(grid) if sea is None else sea.elevation(grid) * ramp_factor(grid, ramp)
        parts.append(
            SphereHydrostatics(radius=buoy.radius, dt=float(grid[1] - grid[0]), elevation=eta)
        )
    return tuple(parts)


def end_stop_contacts(
    sim: WecResult, stops: EndStops | None, motion: tuple[np.ndarray, np.ndarray] | None = None
) -> dict[str, float]:
    """The contacts of a run's record with its stops ({} without stops).

    ``motion`` is the (position [m], velocity [m/s]) record the stops act on; default the
    body's (one DOF), the PTO stroke x_a - x_b in the ``wec_bodies`` case.

    ``end_stop_contacts`` (count), ``end_stop_peak_force`` [N], ``end_stop_max_impact_speed``
    [m/s] and ``end_stop_dissipated_energy`` [J] of
    :func:`wearlife.wec.end_stops.contact_summary`; a sweep's state model reports them per
    sea state (``StateResult.extras``).
    """
    if stops is None:
        return {}
    position, velocity = (sim.position, sim.velocity) if motion is None else motion
    return contact_summary(sim.time, position, velocity, stops)


def end_stop_summary(
    sim: WecResult, stops: EndStops | None, motion: tuple[np.ndarray, np.ndarray] | None = None
) -> dict:
    """``end_stops`` of the summary: the stops and their contacts in ``motion`` (or {})."""
    if stops is None:
        return {}
    return {
        "end_stops": {
            "lower": stops.lower,
            "upper": stops.upper,
            "stiffness": stops.stiffness,
            "damping": stops.damping,
            "law": stops.law,
            "exponent": stops.exponent,
            **end_stop_contacts(sim, stops, motion),
        }
    }
