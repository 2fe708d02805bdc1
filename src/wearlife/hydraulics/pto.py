"""The assembled hydraulic PTO of Yang, Hals & Moan Fig. 2.

Double-acting cylinder (chambers A, B) → four check valves in a rectifying bridge
(A→HP, B→HP, LP→A, LP→B) → high-pressure accumulator → motor (→ shaft → generator) → low-pressure
accumulator → back to the chambers. The piston seal rubs on the bore with the friction of
:mod:`wearlife.tribology.seal_friction`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from wearlife.errors import InputError
from wearlife.hydraulics.accumulator import Accumulator
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.check_valve import CheckValve
from wearlife.hydraulics.motor import Generator, Motor, Shaft
from wearlife.hydraulics.oil import Oil
from wearlife.tribology.seal_friction import SealFriction


@dataclass(frozen=True, kw_only=True)
class PTO:
    """All PTO parameters (see each component class for units)."""

    oil: Oil
    cylinder: Cylinder
    valve: CheckValve
    high_pressure: Accumulator
    low_pressure: Accumulator
    motor: Motor
    shaft: Shaft
    generator: Generator
    seal: SealFriction

    def __post_init__(self) -> None:
        if self.high_pressure.initial_pressure < self.low_pressure.initial_pressure:
            raise InputError(
                "pto.high_pressure.initial_pressure",
                self.high_pressure.initial_pressure,
                "must be >= pto.low_pressure.initial_pressure [Pa]",
            )

    def tightened(self, factor: float) -> PTO:
        """Copy with every regularisation sharpened by ``factor``.

        Valve opening and orifice widths, seal-friction sign and |ΔP|, motor Coulomb sign.
        """
        return replace(
            self,
            valve=self.valve.tightened(factor),
            motor=self.motor.tightened(factor),
            seal=self.seal.tightened(factor),
        )
