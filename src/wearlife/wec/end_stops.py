r"""End stops of the PTO stroke as a WEC component (:mod:`wearlife.wec.component`).

Wraps the cushioned end-stop law of :mod:`wearlife.dynamics.end_stops` on its mount
(:mod:`wearlife.wec.mount`: one DOF, or the stroke of two):
force :math:`F = -F_c` beyond the upper stop and :math:`+F_c` below the lower one, with the
contact force :math:`F_c(\delta, \dot\delta)` of the chosen law (linear Kelvin–Voigt,
Hunt & Crossley 1975, or a hydraulic cushion). Energy: the dissipated power
:math:`D = (F_c - k\delta^n)\dot\delta` is a loss (``end_stop_loss``) and the elastic energy
:math:`E_s = k\delta^{n+1}/(n+1)` is stored (``end_stop``), so the machine's budget closes.

The solver has no event location for component forces. The default law is therefore
Hunt–Crossley with n = 1, :math:`F_c = k\delta(1 + c\dot\delta)`: the force is continuous at
engagement and separation (zero at :math:`\delta = 0`), so the fixed-step BDF2 sees a
continuous right-hand side; convergence with the step is checked in ``tests/test_wec_end_stops.py``.
The linear law's force jumps to :math:`c\dot\delta` at impact; it is accepted but then
converges only to first order in the step.

Contacts (number, peak force, impact speed, dissipated energy) are counted on the output
record by :func:`wearlife.dynamics.end_stops.count_contacts` (:func:`contact_summary`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from wearlife.dynamics.end_stops import EndStops, count_contacts, end_stop_force
from wearlife.wec.component import Output, State, step_cost
from wearlife.wec.mount import Mounted, mount_force, mount_motion

#: the default stops engage this far before the ends of the stroke [m], so that the
#: cushion's penetration (about v0 sqrt((M + A_inf)/k) = 0.6 m at 3 m/s for k = 1e7 N/m,
#: less with damping) stays mostly inside the stroke
CUSHION_LENGTH = 0.5
#: damping of each law when the case gives none: linear 2e6 N s/m (about 50 % of critical for
#: the r = 5 m buoy on k = 1e7 N/m), Hunt-Crossley 0.5 s/m (e ~ 1 - 2/3 c v0 = 0.33 at 2 m/s),
#: hydraulic cushion 5e5 kg/m (2 MN at 2 m/s)
DEFAULT_DAMPING = {"linear": 2.0e6, "hunt_crossley": 0.5, "hydraulic": 5.0e5}


@njit(inline="always")
def end_stops_kernel(t, y, p, dy, aux, n, s0, p0, a0):
    """End-stop force on the mount; outputs force, dissipated power, stored elastic energy."""
    x, v = mount_motion(p, p0, aux, n)
    lower = p[p0 + 2]
    upper = p[p0 + 3]
    stiff = p[p0 + 4]
    expo = p[p0 + 6]
    f, d = end_stop_force(x, v, lower, upper, stiff, p[p0 + 5], expo, int(p[p0 + 7]))
    delta = max(x - upper, 0.0) + max(lower - x, 0.0)
    mount_force(p, p0, aux, n, f)
    aux[a0] = f
    aux[a0 + 1] = d
    aux[a0 + 2] = stiff * delta ** (expo + 1.0) / (expo + 1.0)


@dataclass(frozen=True, kw_only=True)
class EndStopsComponent(Mounted):
    """Cushioned stroke limits ``stops`` on the mount's x_r (relative to the mean position).

    On one DOF (``other = None``) the stops hold that DOF's excursion; between two
    (``other``) they hold the PTO stroke x_a - x_b, as the cylinder's end caps do between
    float and spar, +f on ``dof`` and -f on ``other``; the pair does work f v_r on the
    bodies, so the dissipated power and the stored elastic energy close the budget.
    """

    stops: EndStops
    name: str = "end_stops"

    outputs = (
        Output("force", "N", tags=("contact_force",)),
        Output("end_stop_loss", "W", "loss"),
        Output("end_stop", "J", "stored"),
    )
    kernel = staticmethod(end_stops_kernel)
    cost = step_cost(outputs)

    @property
    def states(self) -> tuple[State, ...]:
        """None."""
        return ()

    def parameters(self, body) -> np.ndarray:
        """[mount, lower, upper, k, c, n, law code]."""
        lower, upper, k, c, n, law = self.stops.kernel_args()
        return np.concatenate([self.mount_parameters(body), [lower, upper, k, c, n, law]])

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """No states."""
        return np.zeros(0)

    def static_force(self, body) -> np.ndarray:
        """No force at rest (the mean position lies between the stops)."""
        return np.zeros(body.n_dof)


def contact_summary(time, position, velocity, stops: EndStops) -> dict[str, float]:
    """Count, largest peak force [N] and impact speed [m/s], dissipated energy [J] of a record.

    From the sampled record (``count_contacts``): a contact shorter than the sample interval
    can be missed and the peak force is the largest sampled one.
    """
    return count_contacts(time, position, velocity, stops).summary()
