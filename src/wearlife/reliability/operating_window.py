"""Operating window of a long-term life: the mode of each sea state and what the seal sees.

Each sea state :math:`i` of a scatter diagram (probability :math:`q_i`) is in one mode,

* ``idle``: :math:`H_s < H_{cut-in}`, the PTO is held still (no sliding);
* ``operating``: :math:`H_{cut-in} \\le H_s \\le H_{survival}`, simulated by the case's model;
* ``survival``: :math:`H_s > H_{survival}`, the machine is in survival mode; the seal is
  ``locked`` (no sliding) or slides at a declared mean speed :math:`v_s` under a declared mean
  contact pressure :math:`p_s`, with Archard's damage intensity :math:`\\dot h_s = K p_s v_s`
  (Yang, Hals & Moan, eq. 21).

The wave energy flux of a state in deep water (the default) is
:math:`J_i = \\rho g^2 H_s^2 T_e / (64\\pi)` (DNV-RP-C205 sec. 3.5; IEC TS 62600-101), with
the energy period :math:`T_e = T_{-10}` obtained from the diagram's period with the
Pierson-Moskowitz ratios of :mod:`wearlife.waves.periods` (:math:`T_e = 0.8572\\,T_p =
1.1106\\,T_1 = 1.2066\\,T_z`). The share of the climate's energy in mode :math:`m` is
:math:`\\sum_{i \\in m} q_i H_{s,i}^2 T_{e,i} / \\sum_i q_i H_{s,i}^2 T_{e,i}`; the constants
cancel. With ``[long_term] water_depth`` :math:`h` the flux is
:math:`\\rho g \\int S(\\omega)\\,c_g(\\omega, h)\\,d\\omega` of each state's Pierson-Moskowitz
spectrum, with the finite-depth group velocity (:mod:`wearlife.waves.dispersion`).

The life is reported in calendar hours :math:`T` (:mod:`wearlife.reliability.long_term`) and
in operating hours :math:`T\\,P_{op}`, the hours the machine works before the seal reaches its
wear limit, :math:`P_{op} = \\sum_{i \\in op} q_i`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from wearlife.config.long_term import LongTermSection
from wearlife.constants import RHO_SEAWATER, G
from wearlife.reliability.long_term import LongTermLife, StateResult
from wearlife.waves.dispersion import energy_flux
from wearlife.waves.periods import convert_period, pierson_moskowitz
from wearlife.waves.scatter import ScatterDiagram
from wearlife.wear.archard import wear_rate

#: The modes of a sea state, in the order of the reported table.
MODES: tuple[str, ...] = ("idle", "operating", "survival")

#: ``StateResult.extras`` key of the end-stop contacts of a state, once the WEC core reports
#: them; ``end_stops_engaged`` is null for a state without it.
END_STOP_CONTACTS = "end_stop_contacts"


def state_mode(hs: float, cut_in_hs: float = 0.0, survival_hs: float | None = None) -> str:
    """Mode of a state: ``idle``, ``operating`` or ``survival`` (module docstring).

    The bounds belong to the operating window, as in
    :func:`wearlife.reliability.long_term.operates`.
    """
    if hs < cut_in_hs:
        return "idle"
    if survival_hs is not None and hs > survival_hs:
        return "survival"
    return "operating"


def energy_period(diagram: ScatterDiagram) -> np.ndarray:
    """Energy period :math:`T_e` [s] of every state (PM ratios from the diagram's kind)."""
    return np.asarray(convert_period(diagram.period, diagram.period_kind, "Te"), dtype=float)


#: Frequency grid of the finite-depth energy flux [rad/s]: PM spectra of periods 2-30 s hold
#: all but < 1e-6 of their m_{-1} on it.
FLUX_OMEGA = np.linspace(0.02, 8.0, 4000)


def state_energy_flux(diagram: ScatterDiagram, depth: float | None = None) -> np.ndarray:
    """Energy flux :math:`J_i` [W/m] of every state of ``diagram`` in water of ``depth`` [m].

    Deep water (None): the closed form :math:`\\rho g^2 H_s^2 T_e/(64\\pi)`; finite depth:
    :math:`\\rho g \\int S(\\omega) c_g(\\omega, h) d\\omega` of the state's Pierson-Moskowitz
    spectrum (:func:`wearlife.waves.dispersion.energy_flux`).
    """
    if depth is None:
        return RHO_SEAWATER * G**2 * diagram.hs**2 * energy_period(diagram) / (64.0 * np.pi)
    tp = np.asarray(convert_period(diagram.period, diagram.period_kind, "Tp"), dtype=float)
    return np.array(
        [
            energy_flux(FLUX_OMEGA, pierson_moskowitz(FLUX_OMEGA, hs, t), depth)
            for hs, t in zip(diagram.hs, tp, strict=True)
        ]
    )


def survival_result(long_term: LongTermSection, wear_coefficient: float) -> StateResult | None:
    """What the seal sees in a survival state: :math:`v_s`, :math:`p_s`, :math:`K p_s v_s`.

    None when ``locked`` (the sweep's no-sliding result stands).

    The sealed pressure is 0: in survival the PTO's pressure side is bypassed, so the
    probabilistic life (:mod:`wearlife.reliability.aggregation`) takes the state's contact
    pressure as the preload pressure :math:`p_{pre}` of each sample.
    """
    if long_term.survival_motion == "locked":
        return None
    v, p = long_term.survival_sliding_speed, long_term.survival_contact_pressure
    return StateResult(
        mean_sliding_speed=v,
        mean_contact_pressure=p,
        wear_rate=wear_rate(wear_coefficient, p, v),
        operating=False,
        extras={"survival": 1.0},
    )


def with_survival_motion(
    diagram: ScatterDiagram,
    results: Sequence[StateResult],
    long_term: LongTermSection,
    wear_coefficient: float,
) -> list[StateResult]:
    """The sweep's results with every survival state given the declared survival motion."""
    survival = survival_result(long_term, wear_coefficient)
    if survival is None:
        return list(results)
    return [
        survival if state_mode(hs, long_term.cut_in_hs, long_term.survival_hs) == "survival" else r
        for hs, r in zip(diagram.hs, results, strict=True)
    ]


def end_stops_engaged(result: StateResult) -> bool | None:
    """True/False once the state's model reports its end-stop contacts, else None."""
    contacts = result.extras.get(END_STOP_CONTACTS)
    return None if contacts is None else bool(contacts > 0)


@dataclass(frozen=True, kw_only=True)
class OperatingWindow:
    """Probability, energy share and wear share of each mode, and the life in both clocks.

    Attributes
    ----------
    modes : tuple of str
        Mode of every state (:func:`state_mode`).
    probability, energy_share, wear_share : dict of str to float
        :math:`\\sum_{i \\in m} q_i`, energy share (module docstring) and share of the
        long-term wear rate of each mode in :data:`MODES`; each sums to 1 over the modes.
    life_calendar_hours : float
        :math:`T` [h].
    life_operating_hours : float
        :math:`T P_{op}` [h].
    end_stops : tuple of (bool or None)
        Per state, :func:`end_stops_engaged`.
    """

    cut_in_hs: float
    survival_hs: float | None
    survival_motion: str
    modes: tuple[str, ...]
    probability: dict[str, float]
    energy_share: dict[str, float]
    wear_share: dict[str, float]
    life_calendar_hours: float
    life_operating_hours: float
    end_stops: tuple[bool | None, ...]

    def end_stop_states(self) -> dict[str, int | None]:
        """States whose end stops engaged (None when no state reports) and states reporting."""
        reported = [e for e in self.end_stops if e is not None]
        return {"engaged": sum(reported) if reported else None, "reporting": len(reported)}

    def summary(self, diagram: ScatterDiagram) -> dict:
        """Keys added to ``summary.json``'s ``long_term`` (docs/operating_window.md)."""
        return {
            "operating_window": {
                "cut_in_hs": self.cut_in_hs,
                "survival_hs": self.survival_hs,
                "survival_motion": self.survival_motion,
            },
            "survival_probability": self.probability["survival"],
            "idle_probability": self.probability["idle"],
            "probability": dict(self.probability),
            "energy_share": dict(self.energy_share),
            "wear_share": dict(self.wear_share),
            "life_calendar_hours": self.life_calendar_hours,
            "life_operating_hours": self.life_operating_hours,
            "end_stop_states": self.end_stop_states(),
            "states": [
                {
                    "index": i,
                    "hs": float(diagram.hs[i]),
                    "period": float(diagram.period[i]),
                    "mode": self.modes[i],
                    "end_stops_engaged": self.end_stops[i],
                }
                for i in range(diagram.size)
            ],
        }


def _shares(modes: np.ndarray, weights: np.ndarray) -> dict[str, float]:
    total = float(np.sum(weights))
    return {m: float(np.sum(weights[modes == m]) / total) if total > 0 else 0.0 for m in MODES}


def operating_window(
    lt: LongTermLife, long_term: LongTermSection, moved: Sequence[int] = ()
) -> OperatingWindow:
    """The operating window of a long-term life (module docstring).

    ``moved``: indices of operating states moved to survival by the infeasible-state policy
    (:mod:`wearlife.reliability.infeasible`).
    """
    d = lt.diagram
    modes = np.array([state_mode(hs, long_term.cut_in_hs, long_term.survival_hs) for hs in d.hs])
    modes[list(moved)] = "survival"
    q = d.probability
    probability = _shares(modes, q)
    return OperatingWindow(
        cut_in_hs=long_term.cut_in_hs,
        survival_hs=long_term.survival_hs,
        survival_motion=long_term.survival_motion,
        modes=tuple(str(m) for m in modes),
        probability=probability,
        energy_share=_shares(modes, q * state_energy_flux(d, long_term.water_depth)),
        wear_share=_shares(modes, lt.contribution),
        life_calendar_hours=lt.life.hours,
        life_operating_hours=lt.life.hours * probability["operating"],
        end_stops=tuple(end_stops_engaged(r) for r in lt.results),
    )


__all__ = [
    "END_STOP_CONTACTS",
    "FLUX_OMEGA",
    "MODES",
    "OperatingWindow",
    "end_stops_engaged",
    "energy_period",
    "operating_window",
    "state_energy_flux",
    "state_mode",
    "survival_result",
    "with_survival_motion",
]
