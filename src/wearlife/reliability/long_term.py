"""Long-term (unconditional) wear life over a scatter diagram of sea states.

Yang, Hals & Moan (sec. 4) computes the life conditional on one sea state and names the
unconditional life over the joint distribution of :math:`(H_s, T)` as the next step. With the
damage intensity of eq. (21), :math:`\\dot h_i = K p_i v_i`, in sea state :math:`i` of
probability :math:`q_i`, the long-term wear rate is the probability-weighted sum

.. math:: \\dot h = \\sum_i q_i\\,\\dot h_i ,

(states outside the operating window :math:`H_{cut-in} \\le H_s \\le H_{survival}` slide not at
all, :math:`\\dot h_i = 0`), and the unconditional time to the wear limit follows eq. (24),

.. math:: t_{max} = \\frac{\\Delta h}{\\dot h} + t_0 .

The share of the damage of state :math:`i` is :math:`q_i \\dot h_i / \\dot h`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from wearlife.errors import InputError, SimulationError, check_nonnegative, check_positive
from wearlife.reliability.life import LifeEstimate
from wearlife.waves.scatter import ScatterDiagram, SeaState


@dataclass(frozen=True, kw_only=True)
class StateResult:
    """What a per-sea-state model returns (the contact history reduced to its means).

    Attributes
    ----------
    mean_sliding_speed : float
        :math:`v = E[s]\\,\\nu` [m/s] in the state.
    mean_contact_pressure : float
        :math:`p` [Pa] in the state.
    wear_rate : float
        Damage intensity :math:`\\dot h = K p v` [m/s] (eq. 21).
    mean_sealed_pressure : float
        Sealed pressure :math:`P` behind the seal [Pa] such that
        :math:`p = p_{pre} + c P`; used by the probabilistic life to resample preload and
        pressure coefficient. 0 when the model does not separate the two.
    operating : bool
        False for a state outside the operating window (no sliding).
    extras : mapping of str to float
        Further numbers of the state (model specific), kept in the result files.
    replicates : tuple of StateResult
        The independent random-phase records this result is the mean of
        (:func:`combine_replicates`); empty for a single record.
    """

    mean_sliding_speed: float
    mean_contact_pressure: float
    wear_rate: float
    mean_sealed_pressure: float = 0.0
    operating: bool = True
    extras: Mapping[str, float] = field(default_factory=dict)
    replicates: tuple[StateResult, ...] = ()

    def __post_init__(self) -> None:
        check_nonnegative("mean_sliding_speed", self.mean_sliding_speed, "m/s")
        check_nonnegative("mean_contact_pressure", self.mean_contact_pressure, "Pa")
        check_nonnegative("wear_rate", self.wear_rate, "m/s")
        check_nonnegative("mean_sealed_pressure", self.mean_sealed_pressure, "Pa")

    def as_dict(self) -> dict:
        """Plain dictionary for JSON."""
        return {
            "mean_sliding_speed": self.mean_sliding_speed,
            "mean_contact_pressure": self.mean_contact_pressure,
            "wear_rate": self.wear_rate,
            "mean_sealed_pressure": self.mean_sealed_pressure,
            "operating": self.operating,
            "extras": dict(self.extras),
        }

    @classmethod
    def from_dict(cls, data: Mapping) -> StateResult:
        """Inverse of :meth:`as_dict`."""
        return cls(
            mean_sliding_speed=float(data["mean_sliding_speed"]),
            mean_contact_pressure=float(data["mean_contact_pressure"]),
            wear_rate=float(data["wear_rate"]),
            mean_sealed_pressure=float(data.get("mean_sealed_pressure", 0.0)),
            operating=bool(data.get("operating", True)),
            extras={k: float(v) for k, v in data.get("extras", {}).items()},
        )


def combine_replicates(records: Sequence[StateResult]) -> StateResult:
    """Mean of independent random-phase records of one sea state.

    The sliding speed and wear rate are the record means, :math:`\\bar v = \\langle v_j
    \\rangle` and :math:`\\bar{\\dot h} = \\langle \\dot h_j \\rangle`; pressures are sliding
    weighted, :math:`\\bar P = \\langle P_j v_j \\rangle / \\bar v` (and likewise the contact
    pressure), so that :math:`\\bar P \\bar v = \\langle P_j v_j \\rangle` enters the aggregates
    of :mod:`wearlife.reliability.aggregation` exactly. A single record is returned as it is.
    """
    if len(records) == 1:
        return records[0]
    v = np.array([r.mean_sliding_speed for r in records])
    vm = float(np.mean(v))

    def weighted(values: list[float]) -> float:
        return float(np.mean(np.array(values) * v) / vm) if vm > 0 else float(np.mean(values))

    keys = set.intersection(*(set(r.extras) for r in records))
    return StateResult(
        mean_sliding_speed=vm,
        mean_contact_pressure=weighted([r.mean_contact_pressure for r in records]),
        wear_rate=float(np.mean([r.wear_rate for r in records])),
        mean_sealed_pressure=weighted([r.mean_sealed_pressure for r in records]),
        operating=records[0].operating,
        extras={k: float(np.mean([r.extras[k] for r in records])) for k in sorted(keys)},
        replicates=tuple(records),
    )


#: ``StateResult.extras`` key prefix of one seal's wear rate in a machine of several [m/s]
#: (``seal_wear_rate.<component>``).
SEAL_WEAR_RATE = "seal_wear_rate."

#: ``StateResult.extras`` key prefixes of one seal's mean sliding speed :math:`v_k` [m/s] and
#: sealed pressure times sliding speed :math:`P_k v_k` [Pa m/s] in a machine of several (the sums
#: of its probabilistic life, :func:`wearlife.reliability.aggregation.seal_aggregates`).
SEAL_SLIDING_SPEED = "seal_sliding_speed."
SEAL_SEALED_SLIDING = "seal_sealed_sliding."

#: The result of a state in which the machine does not operate.
NOT_OPERATING = StateResult(
    mean_sliding_speed=0.0, mean_contact_pressure=0.0, wear_rate=0.0, operating=False
)


def state_failure(sea_state: SeaState, seed: int, exc: SimulationError) -> SimulationError:
    """The error of a state model whose run failed, naming the sea state and its seed."""
    return SimulationError(
        f"sea state Hs = {sea_state.hs:g} m, {sea_state.period_kind} = "
        f"{sea_state.period:g} s (seed {seed}): {exc}; if the machine cannot work there, "
        "lower long_term.survival_hs"
    )


def operates(hs: float, cut_in_hs: float = 0.0, survival_hs: float | None = None) -> bool:
    """True when :math:`H_{cut-in} \\le H_s \\le H_{survival}` (the machine slides)."""
    return hs >= cut_in_hs and (survival_hs is None or hs <= survival_hs)


@dataclass(frozen=True, kw_only=True)
class LongTermLife:
    """Long-term wear rate, unconditional life and each state's share of the damage.

    Attributes
    ----------
    diagram : ScatterDiagram
    results : tuple of StateResult
        One per state of ``diagram``.
    wear_rate : float
        :math:`\\sum_i q_i \\dot h_i` [m/s].
    life : LifeEstimate
        Unconditional time to the wear limit.
    contribution : numpy.ndarray
        :math:`q_i \\dot h_i / \\dot h`, sums to 1.
    mean_sliding_speed : float
        :math:`\\sum_i q_i v_i` [m/s].
    mean_contact_pressure : float
        Sliding-weighted :math:`\\sum_i q_i p_i v_i / \\sum_i q_i v_i` [Pa].
    operating_probability : float
        Probability of the states in which the machine operates.
    """

    diagram: ScatterDiagram
    results: tuple[StateResult, ...]
    wear_rate: float
    life: LifeEstimate
    contribution: np.ndarray
    mean_sliding_speed: float
    mean_contact_pressure: float
    operating_probability: float

    def top_contributors(self, n: int = 10) -> list[dict]:
        """The ``n`` states with the largest share of the damage, largest first."""
        order = np.argsort(-self.contribution, kind="stable")[:n]
        d = self.diagram
        return [
            {
                "index": int(i),
                "hs": float(d.hs[i]),
                "period": float(d.period[i]),
                "period_kind": d.period_kind,
                "probability": float(d.probability[i]),
                "wear_rate": self.results[i].wear_rate,
                "mean_sliding_speed": self.results[i].mean_sliding_speed,
                "contribution": float(self.contribution[i]),
            }
            for i in order
        ]

    def summary(self, top: int = 10) -> dict:
        """Numbers for ``summary.json`` (keys in the README)."""
        return {
            "wear_rate_m_per_s": self.wear_rate,
            "mean_sliding_speed": self.mean_sliding_speed,
            "mean_contact_pressure": self.mean_contact_pressure,
            "operating_probability": self.operating_probability,
            "life": self.life.as_dict(),
            "top_contributors": self.top_contributors(top),
        }


def long_term_life(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    *,
    allowed_wear: float,
    running_in_time: float = 0.0,
) -> LongTermLife:
    """Combine per-state results into the long-term wear rate and life (module docstring).

    Parameters
    ----------
    diagram : ScatterDiagram
        Sea states and probabilities :math:`q_i`.
    results : sequence of StateResult
        One per state, in the diagram's order.
    allowed_wear : float
        :math:`\\Delta h` [m].
    running_in_time : float, default 0
        :math:`t_0` [s].

    Raises
    ------
    InputError
        If the counts differ, or no state wears the seal (the life would be infinite).
    """
    if len(results) != diagram.size:
        raise InputError("results", len(results), f"need one result per state ({diagram.size})")
    dh = check_positive("allowed_wear", allowed_wear, "m")
    t0 = check_nonnegative("running_in_time", running_in_time, "s")
    q = diagram.probability
    rates = np.array([r.wear_rate for r in results])
    speeds = np.array([r.mean_sliding_speed for r in results])
    pressures = np.array([r.mean_contact_pressure for r in results])
    weighted = q * rates
    rate = float(np.sum(weighted))
    if not rate > 0.0:
        raise InputError(
            "long_term", "no wear", "no sea state wears the seal: check cut_in_hs/survival_hs"
        )
    v = float(np.sum(q * speeds))
    return LongTermLife(
        diagram=diagram,
        results=tuple(results),
        wear_rate=rate,
        life=LifeEstimate(seconds=dh / rate + t0, wear_rate=rate, running_in_time=t0),
        contribution=weighted / rate,
        mean_sliding_speed=v,
        mean_contact_pressure=float(np.sum(q * pressures * speeds) / v) if v > 0 else 0.0,
        operating_probability=float(np.sum(q[[r.operating for r in results]])),
    )


def seal_lives(
    lt: LongTermLife,
    *,
    allowed_wear: float,
    running_in_time: float = 0.0,
    prefix: str = SEAL_WEAR_RATE,
) -> dict | None:
    r"""Long-term wear rate and life of each seal of a machine of several; its life the shortest.

    Seal k's long-term rate is :math:`\dot h_k = \sum_i q_i \dot h_{k,i}` with
    :math:`\dot h_{k,i}` its own rate in operating state i (the extras ``<prefix><k>``) and,
    in a state without them (survival, below cut-in, an infeasible state moved to survival),
    the state's rate, the same for every seal (the declared survival motion, or 0 locked);
    its life :math:`\Delta h / \dot h_k + t_0`. None when no state carries such extras
    (a machine of one seal: :attr:`LongTermLife.life` is its life).
    """
    names = sorted({k[len(prefix) :] for r in lt.results for k in r.extras if k.startswith(prefix)})
    if not names:
        return None
    dh = check_positive("allowed_wear", allowed_wear, "m")
    t0 = check_nonnegative("running_in_time", running_in_time, "s")
    q = lt.diagram.probability
    by = {}
    for name in names:
        rates = np.array([r.extras.get(prefix + name, r.wear_rate) for r in lt.results])
        rate = float(np.sum(q * rates))
        life = LifeEstimate(
            seconds=dh / rate + t0 if rate > 0.0 else math.inf,
            wear_rate=rate,
            running_in_time=t0,
        )
        by[name] = {"wear_rate_m_per_s": rate, "life": life.as_dict()}
    limiting = min(by, key=lambda n: by[n]["life"]["seconds"])
    return {
        "by_component": by,
        "machine_life_hours": by[limiting]["life"]["hours"],
        "limiting_component": limiting,
    }
