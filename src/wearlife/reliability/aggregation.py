"""Exact aggregation of a finished sweep into the sums the probabilistic life needs.

The random inputs of :mod:`wearlife.reliability.probabilistic` (:math:`K, \\Delta h, p_{pre},
c, \\phi`) never enter the dynamics, so the long-term wear rate of every Monte Carlo sample
follows exactly from sums over the simulated states (probabilities :math:`q_i`, sliding speeds
:math:`v_i`, sealed pressures :math:`P_i`, regime factors :math:`f_i = K_i/K`, 1 without a
regime model, :mod:`wearlife.reliability.wear_regime`):

.. math:: \\dot h = \\phi K (p_{pre} V_1 + c V_2), \\qquad
          V_1 = \\sum_i q_i f_i v_i, \\quad V_2 = \\sum_i q_i f_i P_i v_i .

Phase-seed scatter. State :math:`i` has :math:`S_i` independent random-phase records
:math:`j`; its nominal wear intensity is :math:`w_{ij} = f_i (p_{pre} + c P_{ij}) v_{ij}` (inputs
at their nominal values). The sum :math:`W = \\sum_i q_i \\bar w_i` then has the standard error

.. math:: \\mathrm{se}(W)^2 = \\sum_i q_i^2 \\frac{s_i^2}{S_i} ,

with :math:`s_i` the records' sample standard deviation; an operating state with one record takes
:math:`s_i = \\bar c\\,\\bar w_i` with the pooled record c.o.v.
:math:`\\bar c^2 = \\langle (s_i/\\bar w_i)^2 \\rangle` of the replicated states. The relative
error :math:`\\mathrm{se}(W)/W` is the c.o.v. of the ``phase_seed`` factor on the wear rate.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from wearlife.config.long_term import WearRegimeSection
from wearlife.reliability.long_term import SEAL_SEALED_SLIDING, SEAL_SLIDING_SPEED, StateResult
from wearlife.reliability.wear_regime import state_factor
from wearlife.waves.scatter import ScatterDiagram


def regime_factors(results: Sequence[StateResult], regime: WearRegimeSection | None) -> np.ndarray:
    """:math:`f_i = K_i/K` per state (all 1 without a regime model)."""
    if regime is None:
        return np.ones(len(results))
    return np.array(
        [state_factor(r.mean_sliding_speed, r.mean_contact_pressure, regime) for r in results]
    )


def aggregates(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    factors: np.ndarray | None = None,
    keep: np.ndarray | None = None,
) -> tuple[float, float]:
    """:math:`V_1` [m/s] and :math:`V_2` [Pa m/s] (module docstring).

    ``keep`` (bool per state) leaves the other states out (no sliding), e.g. for another
    operating window.
    """
    q = diagram.probability * (1.0 if factors is None else factors)
    if keep is not None:
        q = np.where(keep, q, 0.0)
    v = np.array([r.mean_sliding_speed for r in results])
    pv = np.array([r.mean_sealed_pressure for r in results]) * v
    return float(np.sum(q * v)), float(np.sum(q * pv))


def seal_aggregates(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    factors: np.ndarray | None = None,
) -> dict[str, tuple[float, float]] | None:
    """:math:`(V_{1,k}, V_{2,k})` of each seal :math:`k` of a machine of several.

    As :func:`aggregates` with the seal's own sliding speed :math:`v_{k,i}` and
    :math:`P_{k,i} v_{k,i}` (the extras ``seal_sliding_speed.<k>``, ``seal_sealed_sliding.<k>``)
    and, in a state without them (survival, below cut-in), the state's own, the same for every
    seal. The regime factors :math:`f_i` are the state's (its first seal's). None when no state
    carries such extras (a machine of one seal: :func:`aggregates` is its sums).
    """
    n = len(SEAL_SLIDING_SPEED)
    names = sorted({k[n:] for r in results for k in r.extras if k.startswith(SEAL_SLIDING_SPEED)})
    if not names:
        return None
    q = diagram.probability * (1.0 if factors is None else factors)
    out = {}
    for name in names:
        v = np.array(
            [r.extras.get(SEAL_SLIDING_SPEED + name, r.mean_sliding_speed) for r in results]
        )
        own = [r.mean_sealed_pressure * r.mean_sliding_speed for r in results]
        pv = np.array(
            [r.extras.get(SEAL_SEALED_SLIDING + name, p) for r, p in zip(results, own, strict=True)]
        )
        out[name] = (float(np.sum(q * v)), float(np.sum(q * pv)))
    return out


@dataclass(frozen=True, kw_only=True)
class PhaseSeedScatter:
    """Seed-to-seed scatter of the sweep's records, carried to the long-term wear rate.

    Attributes
    ----------
    cov : float or None
        :math:`\\mathrm{se}(W)/W`; None when no state has two records.
    pooled_record_cov : float or None
        :math:`\\bar c`, c.o.v. of one record's wear intensity.
    replicated_states : int
        States with at least two records.
    records : int
        Records of the replicated states, in all.
    states : list of dict
        Per replicated state: index, Hs, period, records, mean and c.o.v. of the intensity,
        offset of record 0 (the one-record sweep's value) from the mean, largest share first.
    """

    cov: float | None
    pooled_record_cov: float | None
    replicated_states: int
    records: int
    states: list[dict]

    def summary(self, top: int = 10) -> dict:
        """Numbers for ``summary.json``."""
        return {
            "wear_rate_cov": self.cov,
            "pooled_record_cov": self.pooled_record_cov,
            "replicated_states": self.replicated_states,
            "records": self.records,
            "top_states": self.states[:top],
        }


def phase_seed_scatter(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    *,
    preload_pressure: float,
    pressure_coefficient: float,
    factors: np.ndarray | None = None,
) -> PhaseSeedScatter:
    """Standard error of the aggregate wear intensity from the records (module docstring)."""
    f = np.ones(len(results)) if factors is None else factors
    q = diagram.probability

    def intensity(r: StateResult) -> float:
        return (preload_pressure + pressure_coefficient * r.mean_sealed_pressure) * (
            r.mean_sliding_speed
        )

    mean = np.array([f[i] * intensity(r) for i, r in enumerate(results)])
    total = float(np.sum(q * mean))
    rows, var_mean, rel_var = [], np.zeros(len(results)), []
    for i, r in enumerate(results):
        if len(r.replicates) < 2:
            continue
        w = f[i] * np.array([intensity(x) for x in r.replicates])
        s2 = float(np.var(w, ddof=1))
        var_mean[i] = s2 / w.size
        rel_var.append(s2 / float(np.mean(w)) ** 2)
        rows.append(
            {
                "index": i,
                "hs": float(diagram.hs[i]),
                "period": float(diagram.period[i]),
                "records": int(w.size),
                "share": float(q[i] * mean[i] / total) if total > 0 else 0.0,
                "intensity_mean": float(np.mean(w)),
                "intensity_cov": float(np.sqrt(s2) / np.mean(w)),
                "first_record_offset": float(w[0] / np.mean(w) - 1.0),
                "wear_rate_cov": float(
                    np.std([x.wear_rate for x in r.replicates], ddof=1)
                    / np.mean([x.wear_rate for x in r.replicates])
                ),
            }
        )
    if not rows or not total > 0:
        return PhaseSeedScatter(
            cov=None, pooled_record_cov=None, replicated_states=0, records=0, states=[]
        )
    pooled = float(np.mean(rel_var))
    # a declared survival motion (not operating) is no random-phase record: no scatter
    single = np.array([len(r.replicates) < 2 and r.operating for r in results])
    var_mean = np.where(single, pooled * mean**2, var_mean)
    rows.sort(key=lambda row: -row["share"])
    return PhaseSeedScatter(
        cov=float(np.sqrt(np.sum(q**2 * var_mean)) / total),
        pooled_record_cov=float(np.sqrt(pooled)),
        replicated_states=len(rows),
        records=int(sum(row["records"] for row in rows)),
        states=rows,
    )


def window_neighbours(
    diagram: ScatterDiagram, results: Sequence[StateResult]
) -> dict[str, np.ndarray]:
    """Operating windows one Hs bin narrower than the swept one, as masks of kept states.

    ``survival one bin lower`` drops the operating states of the highest Hs bin, ``cut-in one
    bin higher`` those of the lowest. A wider window needs states the sweep did not simulate.
    """
    on = np.array([r.operating and r.mean_sliding_speed > 0 for r in results])
    if not on.any():
        return {}
    hs = diagram.hs
    top, bottom = hs[on].max(), hs[on].min()
    out = {}
    if top > bottom:
        out["survival one Hs bin lower"] = on & (hs < top)
        out["cut-in one Hs bin higher"] = on & (hs > bottom)
    return out
