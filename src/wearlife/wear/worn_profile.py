"""Wear-geometry feedback of the fire ring: the crown worn flat, the cycle re-solved on it.

Geometry (a rigid ring worn by a rigid bore). The new face stands proud of the liner by
:math:`\\delta u^2`, :math:`u = (x - x_c)/(T_r/2)` (parabolic crown of height :math:`\\delta`,
offset :math:`x_c - T_r/2`). Wearing the running surface down by a radial depth :math:`d`
removes :math:`\\max(d - \\delta u^2, 0)` at each x: a flat worn land where
:math:`\\delta u^2 < d`, the parabola outside it (:class:`wearlife.tribology.ring_film.RingFace`
``worn_depth``). The volume removed, spread over the face as the MSU thesis eq. (5.19) spreads it,
gives the worn width

.. math:: W_w(d) = \\frac{1}{T_r}\\int_0^{T_r}\\max(d - \\delta u^2, 0)\\,dx ,

:math:`\\tfrac23 d\\sqrt{d/\\delta}` for a centred crown while :math:`d \\le \\delta` and
:math:`d - \\delta/3` beyond (the whole face worn). The ring's outer radius falls by :math:`d`,
so the free ring closes less: the end gap grows by :math:`2\\pi d` and its leakage area by
:math:`2\\pi d\\,c`, :math:`c` the radial depth of the leakage path.

Feedback. The wear law of :mod:`wearlife.wear.running_in`, cycle-averaged,

.. math:: \\frac{dW_w}{dt} = \\left[\\alpha e^{-\\beta \\bar U_p t} + \\gamma\\right]
          \\frac{\\bar P_w(d(W_w))}{\\pi D_r T_r} ,

now with the wear-active friction power :math:`\\bar P_w` of the cycle re-solved on the worn
face (``wear_law = "thesis"``). The thesis's :math:`\\alpha` term was fitted to the measured
running-in of rings whose face edges wore away as they ran in: it already stands for the
change of geometry. The continuous law (:mod:`wearlife.wear.fire_ring_feedback`) therefore
keeps the running-in term on the new face's power :math:`\\bar P_w(0)` (``running_in_power``)
and lets only the steady term follow the worn face,

.. math:: \\frac{dW_w}{dt} = \\frac{\\alpha e^{-\\beta \\bar U_p t}\\,\\bar P_w(0)
          + \\gamma\\,\\bar P_s(d)}{\\pi D_r T_r} ,

with :math:`\\bar P_s(d)` the steady-term power the caller supplies per depth node.

The cycle is re-solved at depth nodes (``crown_steps`` uniform steps over the crown
height, then ``flat_step`` apart once the crown is gone and only the gap still changes),
computed when the wear first reaches them (an interval across which the wear power changes
more than twofold or falls to nothing, the wear stalling there, is bisected up to eight
times more); between nodes
:math:`\\bar P_w` is geometric in :math:`d` (linear into a zero), the blow-by linear, and the
equation is integrated in time by an adaptive Runge-Kutta method
(``scipy.integrate.solve_ivp``, rtol 1e-9). The node spacing is the re-solve interval whose
convergence is checked by halving it (``scripts/wear_feedback_convergence.py`` and the tests).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy import integrate, optimize

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_nonnegative, check_positive
from wearlife.wear.running_in import RingGeometry, RunningInCoefficients

__all__ = [
    "CrownGeometry",
    "FeedbackWear",
    "NodeState",
    "wear_with_feedback",
]


@dataclass(frozen=True, kw_only=True)
class CrownGeometry:
    """Parabolic crown of the ring face (MSU thesis Table 1), SI.

    Attributes
    ----------
    face_height : float
        Axial height T_r [m].
    crown_height : float
        Crown drop delta at the edges of a centred crown [m].
    crown_offset : float
        Offset of the crown from mid-face, positive down [m].
    """

    face_height: float
    crown_height: float
    crown_offset: float = 0.0

    def __post_init__(self) -> None:
        check_positive("face_height", self.face_height, "m")
        check_nonnegative("crown_height", self.crown_height, "m")

    @property
    def full_depth(self) -> float:
        """Depth at which the whole face is worn flat [m] (the larger edge drop)."""
        half = self.face_height / 2.0
        u_edge = (half + abs(self.crown_offset)) / half
        return self.crown_height * u_edge**2

    def worn_width(self, depth: float) -> float:
        """Worn width W_w(d) [m]: removed volume per face area (module docstring)."""
        d = check_nonnegative("depth", depth, "m")
        delta, half = self.crown_height, self.face_height / 2.0
        if delta == 0.0:
            return d
        u_lo = -(half + self.crown_offset) / half
        u_hi = (half - self.crown_offset) / half
        u0 = math.sqrt(d / delta)
        a, b = max(-u0, u_lo), min(u0, u_hi)
        if b <= a:
            return 0.0

        def primitive(u: float) -> float:
            return d * u - delta * u**3 / 3.0

        return half * (primitive(b) - primitive(a)) / self.face_height

    def depth(self, worn_width: float) -> float:
        """Inverse of :meth:`worn_width`: the crown-tip depth d for a worn width [m]."""
        w = check_nonnegative("worn_width", worn_width, "m")
        if w == 0.0 or self.crown_height == 0.0:
            return w
        top = self.full_depth
        if w >= self.worn_width(top):  # whole face worn: W grows one to one with d
            return top + w - self.worn_width(top)
        return float(optimize.brentq(lambda d: self.worn_width(d) - w, 0.0, top, xtol=1e-15))

    def remaining_crown(self, depth: float) -> float:
        """Drop from the worn land to the face edge of a centred crown, max(delta - d, 0) [m]."""
        return max(self.crown_height - check_nonnegative("depth", depth, "m"), 0.0)


@dataclass(frozen=True, kw_only=True)
class NodeState:
    """The cycle re-solved on the face worn to one depth.

    Attributes
    ----------
    depth : float
        Crown-tip radial wear d [m].
    wear_power : float
        Mean wear-active friction power of the cycle [W].
    blowby : float
        Mean flow to the crankcase [kg/s].
    """

    depth: float
    wear_power: float
    blowby: float


@dataclass(frozen=True, kw_only=True)
class FeedbackWear:
    """Worn width over hours with the profile and gap fed back (one speed).

    Arrays on ``hours`` [h]: worn_width [m], depth [m], crown_height [m] (remaining drop),
    wear_power [W], blowby [kg/s]. ``life_hours`` [h] or None; ``nodes``: the re-solved cycles.
    """

    hours: np.ndarray
    worn_width: np.ndarray
    depth: np.ndarray
    crown_height: np.ndarray
    wear_power: np.ndarray
    blowby: np.ndarray
    life_hours: float | None
    nodes: list[NodeState]


class _Nodes:
    """Depth nodes, each cycle solved the first time the wear reaches it.

    Base nodes: ``crown_steps`` uniform steps over the crown, then ``flat`` apart. Where the
    wear power changes by more than a factor 2 across an interval, or falls to zero (the film
    becomes fully hydrodynamic, or the asperities lift off, and the wear stops), the interval
    is bisected, at most ``refine`` times, so the depth where the wear stalls is located to
    1/2^refine of a step.
    Between two nodes with wear the power is interpolated geometrically (the asperity load
    falls off nearly exponentially with the film), else linearly; the blow-by linearly.
    """

    def __init__(
        self,
        solve: Callable[[float], NodeState],
        crown_depth: float,
        crown_steps: int,
        flat: float,
        refine: int = 8,
    ) -> None:
        self._solve = solve
        self._crown = crown_depth
        self._steps = crown_steps if crown_depth > 0.0 else 0
        self._flat = flat
        self._refine = refine
        self._states: dict[float, NodeState] = {}

    def _base(self, depth: float) -> tuple[float, float]:
        if depth < self._crown:
            k = min(int(depth / self._crown * self._steps), self._steps - 1)
            return self._crown * k / self._steps, self._crown * (k + 1) / self._steps
        k = int((depth - self._crown) / self._flat)
        return self._crown + k * self._flat, self._crown + (k + 1) * self._flat

    def state(self, depth: float) -> NodeState:
        if depth not in self._states:
            self._states[depth] = self._solve(depth)
        return self._states[depth]

    def at(self, depth: float) -> tuple[float, float]:
        """(wear power [W], blow-by [kg/s]) linear between the nodes around ``depth``."""
        lo, hi = self._base(depth)
        a, b = self.state(lo), self.state(hi)
        smallest = (hi - lo) / 2**self._refine
        while b.depth - a.depth > smallest * 1.0001 and _too_coarse(a.wear_power, b.wear_power):
            mid = self.state(0.5 * (a.depth + b.depth))
            a, b = (a, mid) if depth < mid.depth else (mid, b)
        inner = sorted(d for d in self._states if a.depth <= d <= b.depth)
        k = min(max(bisect.bisect_right(inner, depth) - 1, 0), len(inner) - 2)
        a, b = self._states[inner[k]], self._states[inner[k + 1]]
        f = (depth - a.depth) / (b.depth - a.depth)
        if a.wear_power > 0.0 and b.wear_power > 0.0:  # geometric: exact for exponential decay
            power = a.wear_power * (b.wear_power / a.wear_power) ** f
        else:
            power = a.wear_power + f * (b.wear_power - a.wear_power)
        return power, a.blowby + f * (b.blowby - a.blowby)

    def solved(self) -> list[NodeState]:
        return [self._states[d] for d in sorted(self._states)]


def _too_coarse(p_a: float, p_b: float) -> bool:
    """Whether the wear power changes over twofold across an interval (or falls to nothing)."""
    return min(p_a, p_b) < 0.5 * max(p_a, p_b)


def wear_with_feedback(
    solve_at_depth: Callable[[float], NodeState],
    *,
    coefficients: RunningInCoefficients,
    geometry: RingGeometry,
    crown: CrownGeometry,
    mean_sliding_speed: float,
    hours: float,
    limit: float,
    max_hours: float = 1.0e6,
    crown_steps: int = 16,
    flat_step: float = 10e-6,
    samples: int = 201,
    running_in_power: float | None = None,
) -> FeedbackWear:
    """Worn width over ``hours`` with the worn profile fed back into the cycle.

    Parameters
    ----------
    solve_at_depth : callable
        Depth d [m] -> :class:`NodeState` of the cycle re-solved on the face worn to d (and
        the end gap opened by 2 pi d).
    coefficients, geometry : RunningInCoefficients, RingGeometry
        The wear law and the face that carries the volume (eq. 5.19).
    crown : CrownGeometry
        The new face's crown.
    mean_sliding_speed : float
        :math:`\\bar U_p` [m/s] (running-in distance S = U_p t).
    hours, limit, max_hours : float
        End of the reported history [h]; worn-width limit [m] for ``life_hours`` searched up
        to ``max_hours`` [h].
    crown_steps : int
        Re-solves over the crown height (node spacing delta / crown_steps).
    flat_step : float
        Node spacing once the crown is gone [m].
    samples : int
        Points of the reported history.
    running_in_power : float, optional
        Power of the running-in (:math:`\\alpha`) term [W], held at the new face's value
        (continuous law); None: the node's power as for the steady term (thesis law).
    """
    check_positive("hours", hours, "h")
    check_positive("limit", limit, "m")
    check_positive("flat_step", flat_step, "m")
    if crown_steps < 1:
        raise InputError("wear.feedback_crown_steps", crown_steps, "must be >= 1")
    if max_hours < hours:
        raise InputError("wear.max_hours", max_hours, f"must be >= hours = {hours:g}")
    nodes = _Nodes(solve_at_depth, crown.full_depth, crown_steps, flat_step)
    decay = coefficients.beta * check_positive("mean_sliding_speed", mean_sliding_speed, "m/s")
    area = geometry.face_area

    if running_in_power is not None:
        check_nonnegative("running_in_power", running_in_power, "W")

    def rate(t: float, w: np.ndarray) -> list[float]:
        power = max(nodes.at(crown.depth(max(w[0], 0.0)))[0], 0.0)
        running_in = power if running_in_power is None else running_in_power
        excess = coefficients.alpha * math.exp(-decay * t)
        return [(excess * running_in + coefficients.gamma * power) / area]

    def reached(t: float, w: np.ndarray) -> float:
        return w[0] - limit

    def run(start: float, end: float, w0: float, terminal: bool):
        reached.terminal = terminal
        sol = integrate.solve_ivp(
            rate,
            (start * SECONDS_PER_HOUR, end * SECONDS_PER_HOUR),
            [w0],
            method="RK45",
            rtol=1e-9,
            atol=1e-15,
            dense_output=True,
            events=reached,
        )
        if not sol.success:  # pragma: no cover - RK45 on a bounded, piecewise smooth rate
            raise InputError("wear.feedback", sol.message, "the integration must converge")
        crossing = sol.t_events[0]
        return sol, float(crossing[0]) / SECONDS_PER_HOUR if crossing.size else None

    grid = np.linspace(0.0, hours, samples)
    sol, life = run(0.0, hours, 0.0, terminal=False)
    if life is None and max_hours > hours:
        _, life = run(hours, max_hours, float(sol.y[0, -1]), terminal=True)
    # the rate is >= 0: the dense output's last-digit wiggles are no wear going back
    width = np.maximum.accumulate(np.maximum(sol.sol(grid * SECONDS_PER_HOUR)[0], 0.0))
    depth = np.array([crown.depth(w) for w in width])
    power, blowby = np.array([nodes.at(d) for d in depth]).T
    return FeedbackWear(
        hours=grid,
        worn_width=width,
        depth=depth,
        crown_height=np.array([crown.remaining_crown(d) for d in depth]),
        wear_power=power,
        blowby=blowby,
        life_hours=life,
        nodes=nodes.solved(),
    )
