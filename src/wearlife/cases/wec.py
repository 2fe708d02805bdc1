"""The ``wec`` case: the WEC of Yang, Hals & Moan: hemisphere, hydraulic PTO, seal wear life.

sea state -> random-phase harmonics -> excitation force (shipped hemisphere table) ->
Cummins body (state-space radiation) + the machine's components (:func:`machine_components`:
the ``[pto]``, ``[buoy]`` drag and ``[end_stops]`` tables translated to a component list) and
latching, run by the one WEC runner (:mod:`wearlife.machine_run`: simulation, statistics
window, energy budget, seal wear and life, oil, accumulators, pressures, end stops, every
output found by its tag) -> this kind's own part: the statistics, spectra and the comparison
with Yang, Hals & Moan's Table 1 (:data:`PAPER_TABLE1`).

:func:`simulate_sea_state` is that chain without files or plots; :func:`state_model` runs it in
one sea state of a scatter diagram for ``wearlife sweep`` (registered in
:data:`wearlife.sweep.registry.STATE_MODELS`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import xarray as xr

from wearlife.config import LoadedCase
from wearlife.config.wec import KIND, WecCase, pto_from_config, swept_sea_state
from wearlife.config.wec_linear import SeaStateSection
from wearlife.config.wec_settings import StateControl, state_controls
from wearlife.constants import RHO_SEAWATER
from wearlife.dynamics.end_stops import EndStops
from wearlife.errors import SimulationError
from wearlife.hydraulics.latching import Latching
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.buoy import case_hydrodynamics, excitation_force, hydro_summary
from wearlife.hydro.coefficients import HeaveCoefficients
from wearlife.hydro.state_space import RadiationStateSpace
from wearlife.machine_run import (
    MachineCase,
    MachineRun,
    accumulators,
    analyse_wear,
    end_stop_extras,
    end_stops,
    hydraulic_columns,
    mean_powers,
    oil_conservation,
    pressures,
    run_machine,
    sealed_pressure,
    tagged_figures,
    window_energy,
)
from wearlife.plots import pto as plots_pto
from wearlife.plots import wec as plots_wec
from wearlife.reliability.extremes import peak_extras, stop_extras
from wearlife.reliability.long_term import StateResult, state_failure
from wearlife.results import HEAVE_LONG_NAMES, CaseResult, annotate
from wearlife.stats import moments
from wearlife.waves.analysis import record_spectrum, spectral_peak
from wearlife.waves.scatter import SeaState
from wearlife.waves.sea import ramp_factor, sea_of
from wearlife.waves.synthesis import WaveComponents, warn_if_repeating
from wearlife.wec.body import Body
from wearlife.wec.component import pto_component
from wearlife.wec.forces import QuadraticDrag
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.large_motion import (
    end_stops_of,
    large_motion_components,
)
from wearlife.wec.latching import LatchController
from wearlife.wec.model import Excitation, WecMachine, WecResult

__all__ = [
    "KIND",
    "PAPER_TABLE1",
    "WecModel",
    "WecRun",
    "machine_case",
    "machine_components",
    "model_from_config",
    "run",
    "sea_state_for",
    "simulate_model",
    "simulate_sea_state",
    "state_model",
]

#: Yang, Hals & Moan Table 1 (statistics over 200-1400 s) and their life, keyed by summary path.
PAPER_TABLE1 = {
    "statistics.normal_force.mean": 4737.0,
    "statistics.normal_force.std": 20.61,
    "statistics.normal_force.cov": 0.0044,
    "statistics.velocity.mean_abs": 0.2854,
    "statistics.velocity.std": 0.3526,
    # the same Table 1 entry read as the std of the speed |v| (its column's mean is a speed)
    "statistics.speed.std": 0.3526,
    "statistics.velocity.max_abs": 1.3639,
    "statistics.position.mean": 0.0485,
    "statistics.position.std": 0.5688,
    "statistics.position.skewness": 0.1010,
    "statistics.position.kurtosis": 4.162,
    "spectral_peaks.wave": 0.5522,
    "spectral_peaks.motion": 0.5329,
    "sliding.mean_speed": 0.28,
    "life.hours": 3307.0,
}


@dataclass(frozen=True, kw_only=True)
class WecModel:
    """Simulation inputs of a ``wec`` case for one sea state, and the pieces they came from.

    ``machine`` (body, hydraulic PTO, drag, latching, excitation) is what
    :func:`wearlife.wec.model.simulate` takes; ``config`` is the case with the sea state's
    ``[control]`` settings applied (the case itself without ``[control]``) and ``control``
    their record.
    """

    sea: WaveComponents | None
    coeffs: HeaveCoefficients
    radiation: RadiationStateSpace
    mass: float
    machine: WecMachine
    pto: PTO
    latching: Latching
    config: WecCase
    control: StateControl | None = None

    @property
    def pto_name(self) -> str:
        """Name of the PTO component (the one with an absorbed power) in the run's outputs."""
        return pto_component(self.machine.components).name


@dataclass(frozen=True, kw_only=True)
class WecRun:
    """One simulated sea state: the model built for it and the coupled run (the one runner's)."""

    model: WecModel
    machine: MachineRun

    @property
    def sim(self) -> WecResult:
        """The coupled run."""
        return self.machine.sim

    @property
    def sea(self) -> WaveComponents:
        """The wave components of the run."""
        return self.model.sea

    @property
    def coeffs(self) -> HeaveCoefficients:
        """The heave coefficients of the buoy."""
        return self.model.coeffs

    @property
    def radiation(self) -> RadiationStateSpace:
        """The fitted radiation state-space model."""
        return self.model.radiation

    @property
    def mass(self) -> float:
        """Buoy mass [kg]."""
        return self.model.mass

    @property
    def pto(self) -> PTO:
        """The power take-off."""
        return self.model.pto


def model_from_config(cfg: WecCase, sea_cfg: SeaStateSection | None = None) -> WecModel:
    """Sea, hydrodynamics, buoy, excitation, PTO and latch of ``cfg`` for the sea ``sea_cfg``.

    ``sea_cfg`` defaults to the case's own ``[sea_state]``. The PTO and latch are those of
    the case's ``[control]`` in that sea (:func:`wearlife.config.wec_settings.state_controls`).
    """
    sea_cfg = cfg.sea_state if sea_cfg is None else sea_cfg
    sea, _ = sea_of(sea_cfg)
    coeffs, rad, mass = case_hydrodynamics(
        cfg.buoy, cfg.solver.radiation_order, sea, sea_cfg.omega_max
    )
    cfg, control = state_controls(cfg, sea_cfg, coeffs, mass, pto_from_config)
    body = Body.heave_from_fit(mass=mass, coeffs=coeffs, rad=rad)
    edt = cfg.solver.excitation_dt
    grid = np.arange(round(sea_cfg.duration / edt) + 2) * edt
    pto = pto_from_config(cfg.pto)
    latching = Latching(**cfg.latching.model_dump())
    machine = WecMachine(
        body=body,
        components=machine_components(cfg, pto, sea, grid, sea_cfg.ramp),
        controller=LatchController(latching=latching),
        excitation=Excitation(dt=edt, force=excitation_force(coeffs, sea, grid, sea_cfg.ramp)),
    )
    return WecModel(
        sea=sea,
        coeffs=coeffs,
        radiation=rad,
        mass=mass,
        machine=machine,
        pto=pto,
        latching=latching,
        config=cfg,
        control=control,
    )


def machine_components(
    cfg: WecCase, pto: PTO, sea: WaveComponents | None, grid: np.ndarray, ramp: float
) -> tuple:
    """The machine of a ``wec`` case as a component list, in the order the kernel sums them.

    The case's tables translated to components on the buoy's heave: ``[pto]`` (``pto``, the
    hydraulic PTO as built for this sea state's ``[control]``), the ``[buoy]`` quadratic
    drag, and the large-motion components of ``[buoy] hydrostatics`` and ``[end_stops]``
    (:func:`wearlife.wec.large_motion.large_motion_components`; the stops at the cylinder's
    half-stroke). ``sea``, ``grid`` [s] and ``ramp`` [s] are those of the excitation.
    """
    stops = end_stops_of(cfg.end_stops, half_stroke=0.5 * cfg.pto.cylinder.stroke)
    return (
        HydraulicPTO(pto=pto),
        QuadraticDrag(coefficient=cfg.buoy.drag_factor(RHO_SEAWATER)),
        *large_motion_components(cfg.buoy, stops, sea, grid, ramp),
    )


def machine_case(
    cfg: WecCase, model: WecModel, sea_cfg: SeaStateSection, duration: float
) -> MachineCase:
    """The built ``model`` of ``cfg`` in the sea ``sea_cfg`` as the one runner's input."""
    return MachineCase(
        machine=model.machine,
        sea=model.sea,
        sea_state=sea_cfg,
        duration=duration,
        dt=cfg.solver.dt,
        output_dt=cfg.solver.output_dt,
        tolerance=cfg.solver.newton_tolerance,
        initial_position=cfg.buoy.initial_position,
        initial_velocity=cfg.buoy.initial_velocity,
        wear=cfg.wear,
        fit_interval=cfg.analysis.fit_interval,
    )


def simulate_sea_state(cfg: WecCase, sea_cfg: SeaStateSection) -> WecRun:
    """Build the model of ``cfg`` for the sea ``sea_cfg`` and simulate it (writes nothing)."""
    return simulate_model(cfg, model_from_config(cfg, sea_cfg), sea_cfg.duration, sea_cfg)


def simulate_model(
    cfg: WecCase, model: WecModel, duration: float, sea_cfg: SeaStateSection | None = None
) -> WecRun:
    """Simulate a built ``model`` of ``cfg`` for ``duration`` [s] on the one runner.

    ``sea_cfg`` (default the case's ``[sea_state]``) gives the statistics window. ``run``
    (one sea state, model built first so its sea is checked before the run) and
    :func:`simulate_sea_state` (sweeps, via :func:`state_model`) both use it; both integrate
    in chunks (:func:`wearlife.machine_run.simulate_case`).
    """
    sea_cfg = cfg.sea_state if sea_cfg is None else sea_cfg
    return WecRun(model=model, machine=run_machine(machine_case(cfg, model, sea_cfg, duration)))


def sea_state_for(cfg: WecCase, sea_state: SeaState, seed: int) -> SeaStateSection:
    """``[sea_state]`` of the case for one sea state of a sweep (:func:`swept_sea_state`)."""
    return swept_sea_state(cfg.sea_state, cfg.long_term, sea_state, seed)


def state_model(sea_state: SeaState, seed: int, cfg: WecCase) -> StateResult:
    r"""Per-sea-state model of long-term sweeps: the full WEC run in one sea state.

    Returns the mean sliding speed :math:`E[s]\,\nu`, the mean contact pressure, the wear rate
    :math:`K p v` (Yang, Hals & Moan eq. 21) and the mean sealed pressure
    (:func:`wearlife.machine_run.sealed_pressure`) of
    the statistics window, exactly as ``wearlife run`` computes them for that sea state, with
    the state's ``[control]`` settings in the extras (``control.*``) and the mean absorbed and
    generator power (:func:`wearlife.machine_run.mean_powers`). With ``[end_stops]`` the
    extras also hold the end-stop contacts of the whole record
    (:func:`wearlife.wec.large_motion.end_stop_contacts`: count, largest peak force and
    impact speed, energy dissipated in the stops), as ``wearlife run``'s ``end_stops``, and the
    Weibull tails of the heave's peaks with the stops, the impacting mass M + A_inf and the
    velocity std (``extremes.*``, :mod:`wearlife.reliability.extremes`).
    """
    sea_cfg = sea_state_for(cfg, sea_state, seed)
    try:
        wec = simulate_sea_state(cfg, sea_cfg)
    except SimulationError as exc:
        raise state_failure(sea_state, seed, exc) from exc
    machine = wec.machine
    sim, stops = wec.sim, machine.stops
    wear = analyse_wear(machine)
    result = wear.state_result(mean_sealed_pressure=sealed_pressure(machine))
    extras = {
        **result.extras,
        "period_simulated": sea_cfg.Tp if sea_cfg.spectrum == "jonswap" else sea_cfg.T2,
        "velocity_std": float(np.std(wear.timeseries["velocity"].values)),
        "position_std": float(np.std(wear.timeseries["position"].values)),
        "position_max_abs": float(np.max(np.abs(wear.timeseries["position"].values))),
        "latched_fraction": float(np.mean(sim.clamped[machine.window.sel])),
        "fallback_steps": float(sim.fallback_steps),
        "energy_residual": window_energy(machine)["balance_residual"],
        "oil_relative_change": oil_conservation(machine)["relative_change"],
        **mean_powers(machine),
        **({} if wec.model.control is None else wec.model.control.extras()),
        **end_stop_extras(machine),
        **(
            {}
            if stops is None
            else _peak_extras(machine, stops, wec.mass + wec.coeffs.added_mass_inf)
        ),
    }
    return replace(result, extras=extras)


def _peak_extras(machine: MachineRun, stops: EndStops, mass: float) -> dict[str, float]:
    """Peak tails of the heave over the statistics window, the stops, impacting mass, sigma_v.

    :func:`wearlife.reliability.extremes.peak_extras`: the extremes of the state over its real
    duration (``[long_term] state_duration``) follow from them after the sweep.
    """
    sim, window, sel = machine.sim, machine.window.span, machine.window.sel
    tails = peak_extras(sim.position[sel], window[1] - window[0], (stops.lower, stops.upper))
    if not tails:
        return {}
    return {**tails, **stop_extras(stops, mass, float(np.std(sim.velocity[sel])))}


def run(loaded: LoadedCase) -> CaseResult:
    """Run a ``wec`` case."""
    cfg: WecCase = loaded.config  # type: ignore[assignment]
    sea_cfg = cfg.sea_state
    model = model_from_config(cfg, sea_cfg)
    sea = model.sea
    if sea is not None:
        warn_if_repeating(sea, sea_cfg.duration)
    wec = simulate_model(cfg, model, sea_cfg.duration, sea_cfg)
    machine = wec.machine
    sim, pto, coeffs, rad, mass = wec.sim, wec.pto, wec.coeffs, wec.radiation, wec.mass
    used = model.config  # the case with this sea state's [control] settings

    t = sim.time
    eta = np.zeros_like(t) if sea is None else sea.elevation(t) * ramp_factor(t, sea_cfg.ramp)
    sel = machine.window.sel
    omega_s, wave_s = record_spectrum(t[sel], eta[sel])
    _, motion_s = record_spectrum(t[sel], sim.position[sel])
    peaks = {"wave": spectral_peak(omega_s, wave_s), "motion": spectral_peak(omega_s, motion_s)}

    wear = analyse_wear(machine)
    name = machine.pto.name
    columns = hydraulic_columns(machine)
    normal_force = sim.by_tag("seal_normal_force", name)
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name, "file": str(loaded.path)},
        "sea_state": {
            **sea_cfg.model_dump(mode="json"),
            "repeat_period_s": None if sea is None else sea.repeat_period,
        },
        "hydro": hydro_summary(cfg.buoy, mass, coeffs, rad),
        "pto": used.pto.model_dump(),
        "latching": {
            **used.latching.model_dump(),
            "latched_fraction": float(np.mean(sim.clamped[sel])),
        },
        **({} if model.control is None else {"control": model.control.summary()}),
        "solver": {**cfg.solver.model_dump(), "fallback_steps": sim.fallback_steps},
        **wear.summary(),
        "statistics": {
            "normal_force": _pick(moments(normal_force[sel]), "mean", "std", "cov", "max"),
            "velocity": _pick(moments(sim.velocity[sel]), "mean", "std", "max", "mean_abs")
            | {"max_abs": float(np.max(np.abs(sim.velocity[sel])))},
            "speed": _pick(moments(np.abs(sim.velocity[sel])), "mean", "std", "max"),
            "position": _pick(moments(sim.position[sel]), "mean", "std", "skewness", "kurtosis"),
            "wave_elevation": _pick(moments(eta[sel]), "mean", "std"),
        },
        "spectral_peaks": peaks,
        "energy": window_energy(machine),
        **end_stops(machine),
        "oil_conservation": {"relative_change": oil_conservation(machine)["relative_change"]},
        "accumulators": accumulators(machine),
        "pressures": pressures(machine, ("mean", "min", "max")),
    }
    summary["paper_comparison"] = {
        key: {"wearlife": _lookup(summary, key), "paper": ref} for key, ref in PAPER_TABLE1.items()
    }
    timeseries = annotate(
        xr.Dataset(
            {
                "wave_elevation": ("time", eta),
                "position": ("time", sim.position),
                "velocity": ("time", sim.velocity),
                "normal_force": columns.pop("normal_force"),
                "excitation_force": ("time", sim.output(f"{sim.dof}.excitation_force")),
                "radiation_force": ("time", sim.output(f"{sim.dof}.radiation_force")),
                "pto_force": ("time", sim.by_tag("pto_force", name)),
                **columns,
                "latched": ("time", sim.clamped.astype(np.int8)),
            },
            coords={"time": t},
        ),
        long_names=HEAVE_LONG_NAMES,
        case_kind=KIND,
        case_name=cfg.case.name,
    )
    spec = annotate(
        xr.Dataset(
            {"wave_spectrum": ("omega", wave_s), "heave_spectrum": ("omega", motion_s)},
            coords={"omega": omega_s},
        )
    )
    figures = {
        "wave_elevation": lambda: plots_wec.wave_elevation(timeseries),
        "normal_force": lambda: plots_pto.normal_force(timeseries),
        "velocity_position": lambda: plots_pto.velocity_and_position(timeseries),
        **tagged_figures(machine, timeseries),
        "valve_characteristic": lambda: plots_pto.valve_characteristic_figure(
            pto.valve, rho=pto.oil.density, nu=pto.oil.kinematic_viscosity
        ),
        "spectra": lambda: plots_wec.spectra(
            spec, {"wave": peaks["wave"], "heave": peaks["motion"]}
        ),
        **wear.figures(),
    }
    table = [
        (key, pair["wearlife"], pair["paper"]) for key, pair in summary["paper_comparison"].items()
    ]
    return CaseResult(
        summary=summary,
        datasets={
            "timeseries": timeseries,
            "spectra": spec,
            "wear": annotate(wear.timeseries, long_names=HEAVE_LONG_NAMES),
        },
        figures=figures,
        table=table,
    )


def _lookup(tree: dict, dotted: str) -> float:
    for part in dotted.split("."):
        tree = tree[part]
    return float(tree)


def _pick(stats: dict[str, float], *keys: str) -> dict[str, float]:
    return {k: stats[k] for k in keys if k in stats}
