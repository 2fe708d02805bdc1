"""The one WEC runner: any bodies x components x controller in a sea, simulated and reported.

A case kind (``wec``, ``wec_linear``, ``wec_bodies``) translates its tables into a
:class:`MachineCase` (the assembled :class:`~wearlife.wec.model.WecMachine`, its sea, the
solver settings, the statistics window and the wear settings); :func:`run_machine` simulates
it (with the progress bar) and selects the statistics window; the functions below report
what the whole pipeline shares, finding every output by its tag
(:data:`wearlife.wec.component.TAGS`), never by component name:

- the PTO's stroke and stroke velocity (:func:`stroke_of`: the outputs tagged ``stroke`` /
  ``stroke_velocity``, else the difference of its mount's DOFs);
- the energy budget keyed by the component names (:func:`energy_balance`,
  :func:`window_energy`, :func:`mean_powers`);
- the seal wear of the PTO's stroke under its ``seal_normal_force`` (:func:`analyse_wear`),
  and of every other component with a seal on its own stroke (:func:`analyse_seals`);
- the hydraulic circuit, where the machine has one: oil conservation (``oil_volume``),
  accumulators, chamber and accumulator pressures and the seal forces
  (:func:`oil_conservation`, :func:`accumulators`, :func:`pressures`, :func:`seal_summary`,
  :func:`hydraulic_columns`);
- the end stops on their own mount (:func:`end_stops`) and the figures the tags call for
  (:func:`tagged_figures`).

A kind's module adds only what is its own (the Table 1 comparison of Yang, Hals & Moan for
``wec``, the frequency-domain prediction for ``wec_bodies``, the spectra of a single buoy) and
the summary layout its users read.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from wearlife.config.record import AnalysisSection, WearSection
from wearlife.config.wec_linear import SeaStateSection
from wearlife.dynamics.end_stops import EndStops
from wearlife.hydraulics.pto import PTO
from wearlife.plots import flap as plots_flap
from wearlife.plots import pto as plots_pto
from wearlife.progress import task as progress_task
from wearlife.reliability.motion_life import MotionWearAnalysis, analyse_motion
from wearlife.stats import moments
from wearlife.tribology.seal_friction import mean_sealed_pressure
from wearlife.waves.synthesis import WaveComponents
from wearlife.wec.component import Component, pto_component
from wearlife.wec.end_stops import EndStopsComponent
from wearlife.wec.hydraulic_pto import accumulator_check
from wearlife.wec.large_motion import end_stop_contacts, end_stop_summary
from wearlife.wec.model import WecMachine, WecResult, simulate

__all__ = [
    "MachineCase",
    "MachineRun",
    "Window",
    "accumulators",
    "analyse_seals",
    "analyse_wear",
    "end_stop_extras",
    "end_stops",
    "energy_balance",
    "hydraulic_columns",
    "mean_powers",
    "oil_conservation",
    "pressures",
    "run_machine",
    "seal_summary",
    "sealed_pressure",
    "stroke_of",
    "tagged_figures",
    "window_energy",
]

#: Summary names of the pressures, per tag, in the order the PTO declares its outputs.
PRESSURE_KEYS = {
    "chamber_pressure": ("chamber_a", "chamber_b"),
    "accumulator_pressure": ("high_pressure", "low_pressure"),
}


@dataclass(frozen=True, kw_only=True)
class MachineCase:
    """An assembled machine and the settings of its run: what a case kind translates into.

    ``machine`` is what :func:`wearlife.wec.model.simulate` takes; ``sea`` its waves (None in
    calm water); ``sea_state`` the ``[sea_state]`` it was built for (statistics window);
    ``duration`` [s] that of the run; ``dt``, ``output_dt`` [s], ``tolerance`` and the
    initial conditions those of the solver; ``wear`` and ``fit_interval`` [s] the ``[wear]``
    table and the sliding-distance fit (no wear analysis without ``wear``).
    """

    machine: WecMachine
    sea: WaveComponents | None
    sea_state: SeaStateSection
    duration: float
    dt: float
    output_dt: float
    tolerance: float | None = None
    initial_position: Sequence[float] | float | None = None
    initial_velocity: Sequence[float] | float | None = None
    wear: WearSection | None = None
    fit_interval: float = 200.0


@dataclass(frozen=True)
class Window:
    """The statistics window of a record: its span [s], sample mask and end samples."""

    span: tuple[float, float]
    sel: np.ndarray
    first: int
    last: int

    @classmethod
    def of(cls, sea_state: SeaStateSection, t: np.ndarray) -> Window:
        """``[sea_state] stats_window`` on the record's time ``t`` (the whole record if unset)."""
        span = sea_state.stats_window or (float(t[0]), float(t[-1]))
        sel = (t >= span[0]) & (t <= span[1])
        return cls(span, sel, int(np.argmax(sel)), int(len(sel) - 1 - np.argmax(sel[::-1])))


@dataclass(frozen=True, kw_only=True)
class MachineRun:
    """One simulated machine: its case, the run, the window, the PTO, its stops and stroke.

    ``pto`` is the component the case reports on (the first with an ``absorbed_power``
    output), ``stops`` the end stops of the machine (None without them), ``stroke`` and
    ``stroke_velocity`` the PTO's relative motion (:func:`stroke_of`), ``stops_motion`` the
    (position, velocity) of the stops' own mount: the PTO's stroke when they share its mount,
    the hinge angle θ [rad] for stops on a flap driving cylinders on a linkage.
    """

    case: MachineCase
    sim: WecResult
    window: Window
    pto: Component
    stops: EndStops | None
    stroke: np.ndarray
    stroke_velocity: np.ndarray
    stops_motion: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def hydraulic(self) -> PTO | None:
        """The hydraulic parameters of the PTO (None unless it is a hydraulic PTO)."""
        pto = getattr(self.pto, "pto", None)
        return pto if isinstance(pto, PTO) else None


def simulate_case(case: MachineCase) -> WecResult:
    """Simulate ``case`` for its duration, with a progress bar if one is set.

    Always in ~50 chunks reporting progress, even when nobody listens: chunk boundaries can
    change the last bits (with a latching controller), so ``wearlife run`` and a sweep state
    chunk alike.
    """
    duration = case.duration
    options = {} if case.tolerance is None else {"tolerance": case.tolerance}
    with progress_task(f"simulating {duration:g} s of sea", total=1.0) as update:
        return simulate(
            case.machine,
            duration=duration,
            dt=case.dt,
            output_dt=case.output_dt,
            initial_position=case.initial_position,
            initial_velocity=case.initial_velocity,
            progress=update,
            **options,
        )


def run_machine(case: MachineCase) -> MachineRun:
    """Simulate ``case`` (:func:`simulate_case`) and find its window, PTO, stops and stroke."""
    sim = simulate_case(case)
    pto = pto_component(case.machine.components)
    first = case.machine.body.dofs[0]
    stops = next((c for c in case.machine.components if isinstance(c, EndStopsComponent)), None)
    return MachineRun(
        case=case,
        sim=sim,
        window=Window.of(case.sea_state, sim.time),
        pto=pto,
        stops=None if stops is None else stops.stops,
        stroke=stroke_of(sim, pto, "position", first),
        stroke_velocity=stroke_of(sim, pto, "velocity", first),
        stops_motion=None
        if stops is None
        else tuple(stroke_of(sim, stops, what, first) for what in ("position", "velocity")),
    )


def stroke_of(sim: WecResult, pto: Component, what: str, first: str) -> np.ndarray:
    """The PTO's stroke (``what = "position"``) or its rate (``"velocity"``) [m or rad (/s)].

    Its output tagged ``stroke`` / ``stroke_velocity`` where it has one (a cylinder on a
    linkage: the cylinder's stroke s(θ)), else x_a - x_b (v_a - v_b) of its mount; b = fixed:
    x_a (a = ``first``, the body's first DOF, when the mount names none).
    """
    tagged = sim.tagged("stroke" if what == "position" else "stroke_velocity", pto.name)
    if tagged:
        return sim.output(tagged[0])
    value = sim.output(f"{first if pto.dof is None else pto.dof}.{what}")
    if pto.other is not None:
        value = value - sim.output(f"{pto.other}.{what}")
    return value


def analyse_wear(run: MachineRun, component: Component | None = None) -> MotionWearAnalysis | None:
    """Sliding, contact pressure, wear and life of a seal on its stroke (None: no wear).

    ``component`` (default the PTO) with a seal (a hydraulic one) gives its normal force N(t)
    (the output tagged ``seal_normal_force``), so with ``wear.contact_area`` the contact
    pressure is p(t) = N(t)/A_con; any other PTO needs ``wear.contact_pressure`` or
    ``wear.normal_force`` (:func:`wearlife.reliability.motion_life.analyse_motion`).
    """
    case, sim = run.case, run.sim
    if case.wear is None:
        return None
    if component is None or component is run.pto:
        component, stroke, velocity = run.pto, run.stroke, run.stroke_velocity
    else:
        first = case.machine.body.dofs[0]
        stroke = stroke_of(sim, component, "position", first)
        velocity = stroke_of(sim, component, "velocity", first)
    normal = sim.tagged("seal_normal_force", component.name)
    return analyse_motion(
        sim.time,
        stroke,
        case.wear,
        AnalysisSection(window=run.window.span, fit_interval=case.fit_interval),
        normal_force=sim.output(normal[0]) if normal else None,
        velocity=velocity,
    )


def analyse_seals(
    run: MachineRun, first: MotionWearAnalysis | None
) -> dict[str, MotionWearAnalysis]:
    """The wear of every seal: each component with an output tagged ``seal_normal_force``.

    ``first`` is the PTO's analysis (:func:`analyse_wear`, already computed); the others on
    their own strokes ({} without ``[wear]`` or without seals).
    """
    if first is None:
        return {}
    return {
        c.name: first if c is run.pto else analyse_wear(run, c)
        for c in run.case.machine.components
        if run.sim.tagged("seal_normal_force", c.name)
    }


def sealed_pressure(run: MachineRun, component: Component | None = None) -> float:
    r"""Mean sealed pressure :math:`P = E[\Delta p \tanh(\Delta p/\delta_p)]` of a seal [Pa].

    Over the statistics window, :math:`\Delta p` the output of ``component`` (default the PTO)
    tagged ``sealed_pressure`` (:math:`p_A - p_B`) and :math:`\delta_p` its seal's pressure
    regularisation; 0 for a component without a hydraulic seal (a linear PTO). The normal
    force is :math:`N = F_{pre} + k_p\,\Delta p \tanh(\Delta p/\delta_p)` (Yang, Hals & Moan
    after eq. 10, :func:`wearlife.tribology.seal_friction.seal_normal_force`), so the mean
    contact pressure is exactly :math:`p = F_{pre}/A_{con} + (k_p/A_{con})\,P`: the
    ``p_pre + c P`` of the probabilistic life
    (:func:`wearlife.tribology.seal_friction.mean_sealed_pressure`).
    """
    component = run.pto if component is None else component
    params = getattr(component, "pto", None)
    names = run.sim.tagged("sealed_pressure", component.name)
    if not names or not isinstance(params, PTO):
        return 0.0
    dp = run.sim.output(names[0])[run.window.sel]
    return mean_sealed_pressure(dp, params.seal.pressure_regularisation)


def _span(run: MachineRun) -> float:
    return float(run.sim.time[run.window.last] - run.sim.time[run.window.first])


def window_budget(run: MachineRun) -> dict:
    """Energy budget of the statistics window [J] (:meth:`WecResult.energy_balance`)."""
    return run.sim.energy_balance(run.window.first, run.window.last)


def mean_powers(run: MachineRun, budget: dict | None = None) -> dict[str, float]:
    """Mean absorbed and generator power [W] over the statistics window.

    ``budget`` is the window's budget (:func:`window_budget`) when the caller has it.
    """
    budget = window_budget(run) if budget is None else budget
    span = _span(run)
    return {
        "absorbed_mean_power": budget["input"] / span,
        "generator_mean_power": budget["generator"] / span,
    }


def window_energy(run: MachineRun) -> dict:
    """Mean powers of the statistics window [W], the losses keyed by component, the residual.

    Residual = absorbed wave energy - generator (useful) - losses - change of stored energy.
    """
    t, w = run.sim.time, run.window
    budget, span = window_budget(run), _span(run)
    return {
        "window_s": [float(t[w.first]), float(t[w.last])],
        **mean_powers(run, budget),
        "losses_mean_power": sum(budget["losses"].values()) / span,
        "losses_mean_power_by_element": {k: v / span for k, v in budget["losses"].items()},
        "stored_change": budget["stored_change"],
        "balance_residual": budget["relative_residual"],
    }


def energy_balance(run: MachineRun) -> dict:
    """Energy budget of the whole run [J] and mean powers over the statistics window [W].

    Residual = absorbed wave energy - generator (useful) - losses - change of stored energy
    (bodies, radiation, oil, gas, shaft); the losses are listed by component.
    """
    sim, w = run.sim, run.window
    whole = sim.energy_balance()
    window = window_budget(run)
    span = _span(run)
    return {
        "input_J": whole["input"],
        "pto_J": whole["generator"],
        "losses_J": whole["losses"],
        "stored_change_J": sum(whole["stored_change"].values()),
        "stored_change_by_store_J": whole["stored_change"],
        "relative_residual": whole["relative_residual"],
        "window_s": [float(sim.time[w.first]), float(sim.time[w.last])],
        "absorbed_mean_power": window["input"] / span,
        "generator_mean_power": window["generator"] / span,
        "losses_mean_power_by_element": {k: v / span for k, v in window["losses"].items()},
        "stored_mean_power_by_store": {k: v / span for k, v in window["stored_change"].items()},
        "useful_mean_power_by_element": {k: v / span for k, v in window["useful"].items()},
        "window_relative_residual": window["relative_residual"],
    }


def oil_conservation(run: MachineRun) -> dict | None:
    """Largest relative change max|V(t)/V(0) - 1| of each circuit's oil, and of all [-].

    The outputs tagged ``oil_volume``, by component; None when the machine has none.
    """
    sim = run.sim
    by = {}
    for c in run.case.machine.components:
        names = sim.tagged("oil_volume", c.name)
        if names:
            oil = sim.output(names[0])
            by[c.name] = float(np.max(np.abs(oil / oil[0] - 1)))
    if not by:
        return None
    return {"relative_change": max(by.values()), "by_component": by}


def accumulators(run: MachineRun) -> dict[str, float] | None:
    """Least oil held by each accumulator of the hydraulic PTO [m³] (None without them).

    :func:`wearlife.wec.hydraulic_pto.accumulator_check`, which warns when one ran empty.
    """
    if run.hydraulic is None or not run.sim.tagged("accumulator_pressure", run.pto.name):
        return None
    return accumulator_check(run.sim, run.hydraulic, run.pto.name)


def _pressure_outputs(run: MachineRun) -> list[tuple[str, str]]:
    """(summary name, output) of the PTO's chamber and accumulator pressures, by tag."""
    out = []
    for tag, keys in PRESSURE_KEYS.items():
        out += list(zip(keys, run.sim.tagged(tag, run.pto.name), strict=False))
    return out


def pressures(
    run: MachineRun, stats: tuple[str, ...] = ("mean", "std", "min", "max")
) -> dict[str, dict[str, float]]:
    """The ``stats`` of each chamber and accumulator pressure over the window [Pa] ({}: none)."""
    sel = run.window.sel
    return {
        key: _pick(moments(run.sim.output(name)[sel]), *stats)
        for key, name in _pressure_outputs(run)
    }


def seal_summary(run: MachineRun) -> dict | None:
    """Normal force statistics and mean |friction| of the PTO's seal [N] (None: no seal)."""
    sim, sel = run.sim, run.window.sel
    normal = sim.tagged("seal_normal_force", run.pto.name)
    friction = sim.tagged("seal_friction_force", run.pto.name)
    if not normal or not friction:
        return None
    return {
        "normal_force": _pick(moments(sim.output(normal[0])[sel]), "mean", "std", "max"),
        "friction_force_abs_mean": float(np.mean(np.abs(sim.output(friction[0])[sel]))),
    }


def hydraulic_columns(run: MachineRun) -> dict[str, tuple[str, np.ndarray]]:
    """Time-series variables of the PTO's pressures and seal forces, by tag ({}: none).

    The pressures under their output names (``pressure_a``, ...), the seal's forces as
    ``normal_force`` and ``seal_friction_force``.
    """
    sim = run.sim
    columns = {
        name.split(".")[-1]: ("time", sim.output(name)) for _, name in _pressure_outputs(run)
    }
    for tag, column in (
        ("seal_normal_force", "normal_force"),
        ("seal_friction_force", "seal_friction_force"),
    ):
        names = sim.tagged(tag, run.pto.name)
        if names:
            columns[column] = ("time", sim.output(names[0]))
    return columns


def end_stops(run: MachineRun) -> dict:
    """``end_stops`` of the summary: the stops and their contacts on their mount ({}: none)."""
    return end_stop_summary(run.sim, run.stops, run.stops_motion)


def end_stop_extras(run: MachineRun) -> dict[str, float]:
    """A sweep state's end-stop contacts on their mount ({} without stops)."""
    return end_stop_contacts(run.sim, run.stops, run.stops_motion)


def tagged_figures(run: MachineRun, timeseries: Any) -> dict[str, Callable[[], Any]]:
    """The figures the machine's tags call for.

    The pressures where the PTO has chamber pressures; the hinge angle with each cylinder's
    stroke and chamber pressures where cylinders on a linkage report a ``stroke``.
    """
    figures = {}
    if run.sim.tagged("chamber_pressure", run.pto.name):
        figures["pressures"] = lambda: plots_pto.pressures(timeseries)
    if plots_flap.cylinder_names(run.sim):
        dof = run.pto.dof
        figures["flap_cylinders"] = lambda: plots_flap.flap_and_cylinders(run.sim, dof)
    return figures


def _pick(stats: dict[str, float], *keys: str) -> dict[str, float]:
    return {k: stats[k] for k in keys if k in stats}
