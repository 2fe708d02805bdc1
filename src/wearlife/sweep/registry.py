"""Case kind -> per-sea-state model, the plug-in point of long-term sweeps.

A state model is a module-level (picklable) function

    model(sea_state: SeaState, seed: int, config: <case schema>) -> StateResult

that simulates one short-term sea state and reduces the contact history to its means
(:class:`wearlife.reliability.long_term.StateResult`). It must depend on nothing but its
arguments (all randomness from ``seed``), so that a sweep gives the same numbers on any number
of workers. Its case schema must have the tables ``wear`` (``allowed_wear`` [m],
``running_in_hours`` [h]) and ``long_term`` (:class:`wearlife.config.long_term.LongTermSection`),
and may have ``reliability`` (:class:`wearlife.config.long_term.ReliabilitySection`).

A new case kind adds one line to :data:`STATE_MODELS`. A model that ends with
:func:`wearlife.reliability.motion_life.analyse_motion` (as the WEC case does) returns
:meth:`~wearlife.reliability.motion_life.MotionWearAnalysis.state_result` of its analysis.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from wearlife.cases import linear_buoy, wec, wec_bodies
from wearlife.errors import InputError
from wearlife.reliability.long_term import StateResult
from wearlife.waves.scatter import SeaState

#: Signature of a per-sea-state model.
StateModel = Callable[[SeaState, int, Any], StateResult]

#: Case kind -> per-sea-state model.
STATE_MODELS: dict[str, StateModel] = {
    linear_buoy.KIND: linear_buoy.state_model,
    wec.KIND: wec.state_model,
    wec_bodies.KIND: wec_bodies.state_model,
}


def state_model_for(kind: str) -> StateModel:
    """The registered state model of a case kind, or InputError naming those that sweep."""
    if kind not in STATE_MODELS:
        raise InputError(
            "case.kind",
            kind,
            "cannot be swept; kinds with a state model: " + ", ".join(STATE_MODELS),
        )
    return STATE_MODELS[kind]
