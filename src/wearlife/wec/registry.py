"""The component types a case file can name in ``[[components]]``: one line per type.

A type maps to its component class (a frozen dataclass of :mod:`wearlife.wec.component`,
mounted by :mod:`wearlife.wec.mount`); the case-file table of each type is generated from
the class's fields (:mod:`wearlife.config.components`), so a new component is its own file
plus one line here.
"""

from __future__ import annotations

from wearlife.wec.end_stops import EndStopsComponent
from wearlife.wec.forces import LinearPTO, MooringSpring, QuadraticDrag
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.linear_generator import LinearGenerator
from wearlife.wec.linkage_cylinder import LinkageCylinder
from wearlife.wec.rotary_pto import RotaryPTO

COMPONENTS: dict[str, type] = {
    "linear_pto": LinearPTO,
    "hydraulic_pto": HydraulicPTO,
    "linear_generator": LinearGenerator,
    "drag": QuadraticDrag,
    "mooring": MooringSpring,
    "end_stops": EndStopsComponent,
    "rotary_pto": RotaryPTO,
    "linkage_cylinder": LinkageCylinder,
}
