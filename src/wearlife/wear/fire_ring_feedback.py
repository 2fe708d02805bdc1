"""Fire-ring wear with the worn profile fed back into the engine cycle (``[wear] feedback``).

Per speed: the cycle is re-solved on the ring worn to depth nodes (crown worn flat, end gap
opened, :mod:`wearlife.wear.worn_profile`) with the friction model and coefficients of the
case's wear block; the worn width, crown height, wear power and blow-by over the hours, the
life to the limit, and the film and friction of the new ring (0 h) beside the worn one (after
the stated hours), with the no-feedback worn width for comparison.

The power of each depth node follows ``[wear] wear_law``: ``"continuous"`` the steady-term
power :math:`\\bar P_s(d)` of :mod:`wearlife.wear.mixed_regime_wear` (asperity contact of the
worn face plus a floor), the running-in term held on the new face; ``"thesis"`` the worn
face's wear-active friction power for both terms. Where the limit is not reached the summary
says why, with the numbers: depth where the wear stalls, film margin
:math:`\\lambda_{min}/\\lambda_h` and the life at the floor rate.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.engine.cycle import CycleResult
from wearlife.wear.fire_ring import DieselWear
from wearlife.wear.mixed_regime_wear import contact_power, steady_power
from wearlife.wear.running_in import RunningInCoefficients, integrals_of_cycle
from wearlife.wear.worn_profile import CrownGeometry, FeedbackWear, NodeState, wear_with_feedback

if TYPE_CHECKING:  # the validated case, read by attribute (as wear.fire_ring does)
    from wearlife.config.diesel import DieselCase

__all__ = ["SpeedFeedback", "WearFeedback", "wear_feedback"]


@dataclass(frozen=True, kw_only=True)
class SpeedFeedback:
    """One speed: the history with feedback and the cycles of the new and the worn ring."""

    speed_rpm: float
    history: FeedbackWear
    new: CycleResult
    worn: CycleResult
    worn_width_without_feedback: np.ndarray  # on history.hours [m]
    steady_rate_new: float  # thesis's steady rate c on the new face, gamma P_w(0)/A [m/s]
    history_coefficients: RunningInCoefficients
    face_area: float  # pi D_r T_r [m^2]


@dataclass(frozen=True, kw_only=True)
class WearFeedback:
    """All speeds: summary blocks, the hours dataset and the worn-ring cycles."""

    speeds: list[SpeedFeedback]
    hours: float
    limit: float
    lambda_hydrodynamic: float
    wear_law: str
    floor_share: float

    def summary(self) -> dict[str, dict]:
        """Per speed (key ``f"{rpm:g}"``) the ``feedback`` block of the summary (SI, h)."""
        out = {}
        for s in self.speeds:
            h = s.history
            gamma = s.history_coefficients.gamma
            steady_after = gamma * float(h.wear_power[-1]) / s.face_area
            out[f"{s.speed_rpm:g}"] = {
                "wear_law": self.wear_law,
                "steady_rate_m_per_h": {
                    "new_face": s.steady_rate_new * SECONDS_PER_HOUR,
                    "after_hours": steady_after * SECONDS_PER_HOUR,
                },
                "film_margin": {
                    "0h": float(s.new.film_parameter.min()) / self.lambda_hydrodynamic,
                    "after_hours": float(s.worn.film_parameter.min()) / self.lambda_hydrodynamic,
                },
                "worn_width_after_hours": float(h.worn_width[-1]),
                "worn_width_after_hours_without_feedback": float(s.worn_width_without_feedback[-1]),
                "depth_after_hours": float(h.depth[-1]),
                "crown_height_after_hours": float(h.crown_height[-1]),
                "life_hours": h.life_hours,
                "resolved_cycles": len(h.nodes),
                "blowby_g_per_s": {"0h": s.new.blowby * 1e3, "after_hours": s.worn.blowby * 1e3},
                "min_film_thickness_um": {
                    "0h": float(s.new.film_thickness.min()) * 1e6,
                    "after_hours": float(s.worn.film_thickness.min()) * 1e6,
                },
                "friction_power_W": {
                    "0h": s.new.mean_friction_power,
                    "after_hours": s.worn.mean_friction_power,
                },
                "wear_power_W": {
                    "0h": float(h.wear_power[0]),
                    "after_hours": float(h.wear_power[-1]),
                },
            }
            if h.life_hours is None:
                out[f"{s.speed_rpm:g}"]["life_not_reached"] = self._why(s)
        return out

    def _why(self, s: SpeedFeedback) -> dict:
        """Why the limit is not reached, in numbers.

        Depth after the hours (where the wear stalls, for a law without a floor), film margin
        lambda_min/lambda_h of the worn face, and the life at the floor rate.
        """
        h = s.history
        floor = self.floor_share * s.steady_rate_new if self.wear_law == "continuous" else 0.0
        margin = float(s.worn.film_parameter.min()) / self.lambda_hydrodynamic
        depth = float(h.depth[-1])
        return {
            "reason": (
                f"after {self.hours:g} h the crown tip is worn {depth * 1e6:.3g} um (worn width "
                f"{h.worn_width[-1] * 1e6:.3g} um) and the worn face's minimum film is "
                f"{margin:.3g} x the wear-free film lambda_h sigma; "
                + (
                    f"the limit lies beyond wear.max_hours (at the floor rate alone "
                    f"{self.limit / floor / SECONDS_PER_HOUR:.3g} h)"
                    if floor > 0.0
                    else "the wear stalls there and the law has no film-independent floor, "
                    "so there is no finite life"
                )
            ),
            "saturation_depth": depth,
            "film_margin": margin,
            "floor_rate_life_hours": self.limit / floor / SECONDS_PER_HOUR if floor > 0 else None,
        }

    def hours_dataset(self) -> xr.Dataset:
        """Worn width with feedback, crown height, blow-by, wear power on (speed, hours)."""
        names = {
            "worn_width_feedback": lambda s: s.history.worn_width,
            "crown_height": lambda s: s.history.crown_height,
            "blowby": lambda s: s.history.blowby,
            "wear_power": lambda s: s.history.wear_power,
        }
        dims = ("speed", "engine_hours")
        return xr.Dataset(
            {k: (dims, np.array([get(s) for s in self.speeds])) for k, get in names.items()},
            coords={
                "speed": [s.speed_rpm for s in self.speeds],
                "engine_hours": self.speeds[0].history.hours,
            },
        )

    def cycle_dataset(self) -> xr.Dataset:
        """Film and friction of the new and the worn ring on (speed, crank_angle)."""
        dims = ("speed", "crank_angle")
        data = {
            "film_thickness_new": [s.new.film_thickness for s in self.speeds],
            "film_thickness_worn": [s.worn.film_thickness for s in self.speeds],
            "friction_force_new": [s.new.friction_force for s in self.speeds],
            "friction_force_worn": [s.worn.friction_force for s in self.speeds],
        }
        return xr.Dataset(
            {k: (dims, np.array(v)) for k, v in data.items()},
            coords={
                "speed": [s.speed_rpm for s in self.speeds],
                "crank_angle": self.speeds[0].new.crank_angle,
            },
        )


def wear_feedback(
    cfg: DieselCase,
    results: list[CycleResult],
    wear: DieselWear,
    simulate_worn: Callable[[int, float], CycleResult],
) -> WearFeedback:
    """Wear with feedback at every speed of a ``diesel`` case.

    ``simulate_worn(i, depth)`` re-solves speed ``i`` (order of ``results``) on the ring worn
    to ``depth`` [m]; ``wear`` supplies each speed's coefficients (as the case chose them)
    and the no-feedback worn width.
    """
    w, fr = cfg.wear, cfg.fire_ring
    lam_h = cfg.lubrication.lambda_hydrodynamic
    crown = CrownGeometry(
        face_height=fr.height, crown_height=fr.crown_height, crown_offset=fr.crown_offset
    )
    by_speed = {sw.speed_rpm: sw for sw in wear.speeds}
    hours_ds = wear.hours_dataset()
    continuous = w.wear_law == "continuous"
    out = []
    for i, new in enumerate(results):
        sw = by_speed[float(new.speed_rpm)]
        power_new = sw.integrals.mean_wear_power
        contact_new = contact_power(new)

        def node(
            depth: float,
            i: int = i,
            new: CycleResult = new,
            power_new: float = power_new,
            contact_new: float = contact_new,
        ) -> NodeState:
            cycle = new if depth == 0.0 else simulate_worn(i, depth)
            if continuous:
                power = steady_power(
                    wear_power_new=power_new,
                    contact_new=contact_new,
                    contact_worn=contact_power(cycle),
                    floor_share=w.floor_share,
                )
            else:
                power = integrals_of_cycle(cycle, lambda_hydrodynamic=lam_h).mean_wear_power
            return NodeState(depth=depth, wear_power=power, blowby=cycle.blowby)

        history = wear_with_feedback(
            node,
            coefficients=sw.coefficients,
            geometry=wear.geometry,
            crown=crown,
            mean_sliding_speed=sw.integrals.mean_sliding_speed,
            hours=w.hours,
            limit=w.worn_width_limit,
            max_hours=w.max_hours,
            crown_steps=w.feedback_crown_steps,
            flat_step=w.feedback_flat_step,
            samples=wear.hour_grid.size,
            running_in_power=power_new if continuous else None,
        )
        depth = float(history.depth[-1])
        worn = new if depth == 0.0 else simulate_worn(i, depth)
        out.append(
            SpeedFeedback(
                speed_rpm=float(new.speed_rpm),
                history=history,
                new=new,
                worn=worn,
                worn_width_without_feedback=hours_ds["worn_width"].sel(speed=sw.speed_rpm).values,
                steady_rate_new=sw.coefficients.gamma * power_new / wear.geometry.face_area,
                history_coefficients=sw.coefficients,
                face_area=wear.geometry.face_area,
            )
        )
    return WearFeedback(
        speeds=out,
        hours=w.hours,
        limit=w.worn_width_limit,
        lambda_hydrodynamic=lam_h,
        wear_law=w.wear_law,
        floor_share=w.floor_share,
    )
