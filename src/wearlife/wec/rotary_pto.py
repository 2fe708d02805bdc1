r"""A rotary PTO at a hinge: a linear damper and spring on the hinge angle.

:math:`M = -c\,\dot\theta - k\,\theta` on the hinge coordinate θ [rad] of a hinged body
(:mod:`wearlife.hydro.hinge`), with c [N m s/rad] and k [N m/rad]: WEC-Sim's rotational PTO
(its OSWEC example puts one at the flap's hinge). The damper absorbs :math:`c\,\dot\theta^2`
(useful power), the spring stores :math:`\tfrac12 k\theta^2`. It is the kernel of
:class:`wearlife.wec.forces.LinearPTO` (the equation is the same on any DOF); this class
names its force a moment and gives the rotational units.
"""

from __future__ import annotations

from dataclasses import dataclass

from wearlife.errors import check_nonnegative
from wearlife.wec.component import Output, step_cost
from wearlife.wec.forces import LinearPTO


@dataclass(frozen=True, kw_only=True)
class RotaryPTO(LinearPTO):
    """Damping c [N m s/rad] and stiffness k [N m/rad] on the hinge DOF ``dof``.

    The mount is :class:`~wearlife.wec.forces.LinearPTO`'s: ``other = None`` is the fixed
    base, another rotational DOF makes it a PTO on the relative angle.
    """

    def __post_init__(self) -> None:
        check_nonnegative(f"{self.name}.damping", self.damping, "N m s/rad")
        check_nonnegative(f"{self.name}.stiffness", self.stiffness, "N m/rad")

    outputs = (
        Output("moment", "N m", tags=("pto_force",)),
        Output("relative_position", "rad", tags=("stroke",)),
        Output("relative_velocity", "rad/s", tags=("stroke_velocity",)),
        Output("pto", "W", "useful", tags=("absorbed_power",)),
        Output("spring", "J", "stored"),
    )
    cost = step_cost(outputs)
