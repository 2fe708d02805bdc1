"""The ``wec_bodies`` case: several floating bodies with a PTO on their relative motion.

``[[bodies]]`` -> one hydrodynamics dataset (their coupling kept) -> one Cummins body over all
their DOFs with the MIMO radiation fit (:func:`wearlife.wec.multibody.multibody`) -> the PTO
between the two ``pto.between`` ends, on the one WEC kernel and solver: the linear
:class:`~wearlife.wec.forces.LinearPTO` (``pto.kind = "linear"``) or the
hydraulic PTO of Yang, Hals & Moan, :class:`~wearlife.wec.hydraulic_pto.HydraulicPTO`
(``"hydraulic"``), each mounted on the relative motion (:mod:`wearlife.wec.mount`) ->
per-body and relative (stroke) statistics, the energy budget, the frequency-domain
prediction of a regular wave with a linear PTO beside them, and (with a ``[wear]`` table)
the piston-seal wear from the relative motion
(:func:`wearlife.reliability.motion_life.analyse_motion`; with the hydraulic PTO the contact
pressure is its seal normal force over the contact area).
An ``[end_stops]`` table adds cushioned stroke limits on the PTO's relative motion
(:class:`~wearlife.wec.end_stops.EndStopsComponent` on the same mount), with their contacts in
the summary's ``end_stops`` and a sweep's extras.

:func:`state_model` runs the case in one sea state of a scatter diagram for ``wearlife
sweep`` (registered in :data:`wearlife.sweep.registry.STATE_MODELS`).
"""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from wearlife.config import LoadedCase
from wearlife.config.bodies import FIXED, HydroBodiesSection, bodies_dataset
from wearlife.config.components import build_components
from wearlife.config.paths import case_file_path
from wearlife.config.wec import pto_from_config, swept_sea_state
from wearlife.config.wec_bodies import KIND, WecBodiesCase
from wearlife.config.wec_linear import SeaStateSection
from wearlife.dynamics.end_stops import EndStops
from wearlife.errors import InputError, SimulationError
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.dataset import dof_name, split_dof, with_ogilvie_added_mass_inf
from wearlife.hydro.fit_quality import check_fits
from wearlife.hydro.frequency_response import LinearPTO as FrequencyPTO
from wearlife.hydro.frequency_response import frequency_response
from wearlife.hydro.state_space import AUTO, RadiationStateSpaceMIMO
from wearlife.machine_run import (
    MachineCase,
    MachineRun,
    accumulators,
    analyse_seals,
    end_stop_extras,
    end_stops,
    energy_balance,
    hydraulic_columns,
    oil_conservation,
    pressures,
    run_machine,
    seal_summary,
    sealed_pressure,
    tagged_figures,
)
from wearlife.machine_run import analyse_wear as analyse_machine_wear
from wearlife.plots import wec as plots_wec
from wearlife.reliability.long_term import (
    SEAL_SEALED_SLIDING,
    SEAL_SLIDING_SPEED,
    SEAL_WEAR_RATE,
    StateResult,
    state_failure,
)
from wearlife.reliability.motion_life import MotionWearAnalysis, seals_summary
from wearlife.results import CaseResult, annotate
from wearlife.stats import moments
from wearlife.waves.scatter import SeaState
from wearlife.waves.sea import ramp_factor, sea_of
from wearlife.waves.synthesis import WaveComponents, warn_if_repeating
from wearlife.wec.component import pto_component
from wearlife.wec.end_stops import EndStopsComponent
from wearlife.wec.forces import LinearPTO
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.linkage_cylinder import LinkageCylinder
from wearlife.wec.model import ROTATIONS, Excitation, WecMachine
from wearlife.wec.multibody import excitation_forces, multibody

__all__ = ["KIND", "BodiesModel", "machine_case", "model_from_config", "run", "state_model"]


@dataclass(frozen=True, kw_only=True)
class BodiesModel:
    """Simulation inputs of a ``wec_bodies`` case for one sea state, and their pieces.

    ``machine`` (multibody, components, excitation) is what :func:`wearlife.wec.model.simulate`
    takes; ``pto_component`` the component whose stroke and power the case reports (the
    first with an ``absorbed_power`` output); ``pto`` its hydraulic parameters (None unless
    it is the hydraulic PTO); ``stops`` the end stops (None without them).
    """

    sea: WaveComponents | None
    dataset: xr.Dataset
    masses: dict[str, float]
    moments_of_inertia: dict[str, list[float]]
    dofs: list[str]
    radiation: RadiationStateSpaceMIMO
    machine: WecMachine
    pto: PTO | None
    stops: EndStops | None = None
    pto_component: Any = None


def model_from_config(
    cfg: WecBodiesCase, sea_cfg: SeaStateSection | None = None, base: Path | None = None
) -> BodiesModel:
    """Bodies, radiation fit, excitation and PTO of ``cfg`` in the sea ``sea_cfg``.

    ``sea_cfg`` defaults to the case's ``[sea_state]``; ``base`` is the folder relative
    hydrodynamics paths are taken from (a loaded case's are absolute already).
    """
    sea_cfg = cfg.sea_state if sea_cfg is None else sea_cfg
    sea, _ = sea_of(sea_cfg)
    folder = (Path() if base is None else base).resolve()
    files = sorted(
        {case_file_path(b.hydrodynamics, folder, "bodies.hydrodynamics") for b in cfg.bodies}
    )
    stamp = tuple((str(f), f.stat().st_mtime_ns if f.is_file() else 0) for f in files)
    hydro = cfg.hydrodynamics
    ds, masses, body, rad = _hydrodynamics(
        cfg.multibody.hydro_bodies.model_dump_json(),
        str(folder),
        cfg.solver.radiation_order or AUTO,
        hydro.fit_omega_max,
        hydro.coupling,
        hydro.added_mass_inf,
        stamp,
    )
    check_fits(
        [("/".join(p), f) for p, f in zip(rad.pairs, rad.fits, strict=True)],
        accept=hydro.accept_poor_fit,
    )
    inertia = {b.name: b.moments_of_inertia for b in cfg.bodies if b.moments_of_inertia}
    dofs = [dof_name(b.name, m) for b in cfg.bodies for m in b.dofs]
    components = machine_components(cfg)
    component = pto_component(components)
    stops = next((c.stops for c in components if isinstance(c, EndStopsComponent)), None)
    edt = cfg.solver.excitation_dt or cfg.solver.dt
    grid = np.arange(round(sea_cfg.duration / edt) + 2) * edt
    force = excitation_forces(ds, dofs, sea, grid, sea_cfg.ramp)
    machine = WecMachine(
        body=body, components=components, excitation=Excitation(dt=edt, force=force)
    )
    return BodiesModel(
        sea=sea,
        dataset=ds,
        masses=masses,
        moments_of_inertia=inertia,
        dofs=dofs,
        radiation=rad,
        machine=machine,
        pto=component.pto if isinstance(getattr(component, "pto", None), PTO) else None,
        stops=stops,
        pto_component=component,
    )


def machine_components(cfg: WecBodiesCase) -> tuple:
    """The machine's components: its ``[[components]]``, or its ``[pto]`` (and ``[end_stops]``).

    The ``[pto]`` form is the same machine in one table: the linear or hydraulic PTO, and the
    end stops, mounted between the two ``pto.between`` ends in ``pto.mode``.
    """
    if cfg.components is not None:
        return build_components(cfg.components, cfg.body_modes)
    a, b = cfg.pto.between
    dof = dof_name(a, cfg.pto.mode)
    other = None if b == FIXED else dof_name(b, cfg.pto.mode)
    if cfg.pto.kind == "hydraulic":
        component = HydraulicPTO(pto=pto_from_config(cfg.pto.hydraulic()), dof=dof, other=other)
    else:
        component = LinearPTO(
            dof=dof,
            other=other,
            damping=float(cfg.pto.damping),
            stiffness=cfg.pto.stiffness or 0.0,
        )
    stops = cfg.stops()
    if stops is None:
        return (component,)
    return (component, EndStopsComponent(stops=stops, dof=dof, other=other))


@functools.lru_cache(maxsize=4)
def _hydrodynamics(
    tables: str,
    folder: str,
    order: int | str,
    omega_max: float | None,
    coupling: bool,
    added_mass_inf: str,
    stamp: tuple,
) -> tuple:
    """Dataset, masses, multibody and radiation fit of the ``[[bodies]]`` and ``[water]`` tables.

    Cached per process, keyed by those tables (as JSON), the folder, the fit settings, the
    coupling and the files' modification times, and by nothing else: the fit is most of a
    short run's cost, a sweep's states share it, and a change of the PTO does not refit.
    """
    section = HydroBodiesSection.model_validate_json(tables)
    ds, masses = bodies_dataset(section, Path(folder))
    if added_mass_inf == "ogilvie":
        ds = with_ogilvie_added_mass_inf(ds)
    inertia = {b.name: b.moments_of_inertia for b in section.bodies if b.moments_of_inertia}
    dofs = [dof_name(b.name, m) for b in section.bodies for m in b.dofs]
    body, rad = multibody(
        ds,
        masses=masses,
        dofs=dofs,
        order=order,
        coupling=coupling,
        omega_max=omega_max,
        moments_of_inertia=inertia,
    )
    return ds, masses, body, rad


def machine_case(cfg: WecBodiesCase, model: BodiesModel, sea_cfg: SeaStateSection) -> MachineCase:
    """The built ``model`` of ``cfg`` in the sea ``sea_cfg`` as the one runner's input."""
    return MachineCase(
        machine=model.machine,
        sea=model.sea,
        sea_state=sea_cfg,
        duration=sea_cfg.duration,
        dt=cfg.solver.dt,
        output_dt=cfg.solver.output_dt,
        wear=cfg.wear,
        fit_interval=cfg.analysis.fit_interval,
    )


def _stroke_check(model: BodiesModel, xr_: np.ndarray) -> dict[str, float]:
    """Largest stroke and the fraction of samples beyond the hydraulic cylinder's half stroke.

    Beyond +/- stroke/2 the cylinder's chamber is its dead volume only, so a run that gets
    there warns (without ``[end_stops]``, or with stops too soft to hold the stroke).
    """
    out = {"max_abs": float(np.max(np.abs(xr_)))}
    if model.pto is not None:
        half = 0.5 * model.pto.cylinder.stroke
        beyond = float(np.mean(np.abs(xr_) > half))
        out |= {"half_stroke": half, "beyond_half_stroke_fraction": beyond}
        if beyond > 0.0:
            warnings.warn(
                f"pto.cylinder.stroke: the stroke reached {out['max_abs']:.3g} m, beyond the "
                f"half stroke {half:g} m ("
                + ("no end stops" if model.stops is None else "through the end stops")
                + "); lengthen the cylinder or add (stiffen) [end_stops]",
                stacklevel=2,
            )
    return out


def _seal_extras(run: MachineRun, seals: dict[str, MotionWearAnalysis]) -> dict[str, float]:
    r"""Each seal's wear rate, sliding speed :math:`v_k` and :math:`P_k v_k` [Pa m/s] (extras).

    :math:`P_k = E[\Delta p \tanh(\Delta p/\delta_p)]` of its own cylinder (0 without a
    sealed pressure), so that the probabilistic life of each seal resamples
    :math:`p_{pre} + c P_k` exactly as the first seal's
    (:func:`wearlife.reliability.aggregation.seal_aggregates`).
    """
    extras = {}
    by_name = {c.name: c for c in run.case.machine.components}
    for name, a in seals.items():
        sealed = sealed_pressure(run, by_name[name])
        v = a.sliding.mean_speed
        extras |= {
            SEAL_WEAR_RATE + name: a.life.wear_rate,
            SEAL_SLIDING_SPEED + name: v,
            SEAL_SEALED_SLIDING + name: sealed * v,
        }
    return extras


def state_model(sea_state: SeaState, seed: int, cfg: WecBodiesCase) -> StateResult:
    r"""Per-sea-state model of long-term sweeps: the two-body run in one sea state.

    Returns the mean sliding speed, contact pressure and wear rate :math:`K p v` (Yang, Hals &
    Moan eq. 21) of the statistics window, exactly as ``wearlife run`` computes them for that
    sea state, the mean sealed pressure :math:`E[\Delta p \tanh(\Delta p/\delta_p)]` (hydraulic
    PTO; 0 for a linear one), and as extras the stroke std and largest stroke, the mean
    generator power and the energy residual of the window, and (hydraulic) the fraction of
    samples beyond the half stroke and the least oil in each accumulator, and with
    ``[end_stops]`` their contacts on the stroke (``end_stop_contacts``, ``end_stop_peak_force``,
    ``end_stop_max_impact_speed``, ``end_stop_dissipated_energy``;
    :func:`wearlife.wec.large_motion.end_stop_contacts`), and in a machine of several seals
    (two cylinders on a flap) each one's wear rate ``seal_wear_rate.<component>`` on its own
    stroke (:func:`wearlife.reliability.long_term.seal_lives`), with its sliding speed and
    sealed pressure for the probabilistic life (:func:`_seal_extras`).
    """
    if cfg.wear is None:
        raise InputError("wear", None, "a sweep needs a [wear] table (the seal's wear and life)")
    sea_cfg = swept_sea_state(cfg.sea_state, cfg.long_term, sea_state, seed)
    try:
        model = model_from_config(cfg, sea_cfg)
        run = run_machine(machine_case(cfg, model, sea_cfg))
    except SimulationError as exc:
        raise state_failure(sea_state, seed, exc) from exc
    sel = run.window.sel
    wear = analyse_machine_wear(run)
    result = wear.state_result(mean_sealed_pressure=sealed_pressure(run))
    stroke = run.stroke[sel]
    energy = energy_balance(run)
    extras = {
        **result.extras,
        "period_simulated": sea_cfg.Tp if sea_cfg.spectrum == "jonswap" else sea_cfg.T2,
        "stroke_std": float(np.std(stroke)),
        "stroke_max_abs": float(np.max(np.abs(stroke))),
        "generator_mean_power": energy["generator_mean_power"],
        "energy_residual": energy["window_relative_residual"],
        **end_stop_extras(run),
    }
    seals = analyse_seals(run, wear)
    if len(seals) > 1:
        extras |= _seal_extras(run, seals)
    if model.pto is not None:
        extras["beyond_half_stroke_fraction"] = _stroke_check(model, stroke)[
            "beyond_half_stroke_fraction"
        ]
        extras |= accumulators(run) or {}
        extras["oil_relative_change"] = oil_conservation(run)["relative_change"]
    return replace(result, extras=extras)


def run(loaded: LoadedCase) -> CaseResult:
    """Run a ``wec_bodies`` case."""
    cfg: WecBodiesCase = loaded.config  # type: ignore[assignment]
    sea_cfg = cfg.sea_state
    model = model_from_config(cfg, sea_cfg, loaded.path.parent)
    sea, ds, masses, dofs = model.sea, model.dataset, model.masses, model.dofs
    if sea is not None:
        warn_if_repeating(sea, sea_cfg.duration)
    machine = run_machine(machine_case(cfg, model, sea_cfg))
    response, pto, sel = machine.sim, machine.pto, machine.window.sel
    mode = split_dof(pto.dof)[1]
    t = response.time
    eta = np.zeros_like(t) if sea is None else sea.elevation(t) * ramp_factor(t, sea_cfg.ramp)
    window = machine.window.span
    names = [bb.name for bb in cfg.bodies]
    heave = [dof_name(n, mode) for n in names]
    pos = np.stack([response.output(f"{d}.position") for d in heave])
    vel = np.stack([response.output(f"{d}.velocity") for d in heave])
    xr_, vr = machine.stroke, machine.stroke_velocity
    pto_force = response.output(response.tagged("pto_force", pto.name)[0])
    power = response.output(response.tagged("absorbed_power", pto.name)[0])
    force_name = "PTO force f on the relative motion (+f on the first body, -f on the second)"
    linkage = isinstance(pto, LinkageCylinder)
    rotational = () if mode not in ROTATIONS else ("position", "velocity", "excitation_force")
    if rotational and not linkage:  # a rotary PTO on the hinge: its stroke is the angle
        rotational += ("relative_position", "relative_velocity", "pto_force")
    timeseries = annotate(
        xr.Dataset(
            {
                "wave_elevation": ("time", eta),
                "position": (("body", "time"), pos),
                "velocity": (("body", "time"), vel),
                "excitation_force": (
                    ("body", "time"),
                    np.stack([response.output(f"{d}.excitation_force") for d in heave]),
                ),
                "relative_position": ("time", xr_),
                "relative_velocity": ("time", vr),
                "pto_force": ("time", pto_force),
                **hydraulic_columns(machine),
            },
            coords={"time": t, "body": names},
        ),
        long_names={
            "position": f"{mode} of each body (m or rad)",
            "velocity": f"{mode} velocity of each body",
            "excitation_force": f"wave excitation force on each body, {mode}",
            "pto_force": force_name,
            **(
                {
                    "relative_position": f"stroke s(θ) of {pto.name} on the linkage",
                    "relative_velocity": f"stroke rate of {pto.name} (its seals' sliding)",
                    "pto_force": f"axial force of {pto.name}",
                }
                if linkage
                else {}
            ),
        },
        rotational=rotational,
        case_kind=KIND,
        case_name=cfg.case.name,
    )
    regular = sea_cfg.kind == "regular"
    steady = _whole_periods(t, sel, sea_cfg.period) if regular else sel
    rad = model.radiation
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name, "file": str(loaded.path)},
        "sea_state": {
            **sea_cfg.model_dump(mode="json"),
            "repeat_period_s": None if sea is None else sea.repeat_period,
        },
        "hydro": {
            "source": str(ds.attrs.get("source", "")),
            "dofs": dofs,
            "masses_kg": masses,
            "radiation_pairs": [list(p) for p in rad.pairs],
            "radiation_order": cfg.solver.radiation_order or AUTO,
            "radiation_states": rad.order,
            "coupling": cfg.hydrodynamics.coupling,
            "fit_omega_max": cfg.hydrodynamics.fit_omega_max,
            "added_mass_inf": cfg.hydrodynamics.added_mass_inf,
            "fit_order": {"/".join(p): f.order for p, f in zip(rad.pairs, rad.fits, strict=True)},
            "fit_frequency_error": {
                "/".join(p): f.frequency_error for p, f in zip(rad.pairs, rad.fits, strict=True)
            },
            "fit_time_error": {
                "/".join(p): f.time_error for p, f in zip(rad.pairs, rad.fits, strict=True)
            },
        },
        **(
            {"pto": cfg.pto.model_dump(exclude_none=True)}
            if cfg.pto is not None
            else {"components": [c.model_dump(exclude_none=True) for c in cfg.components]}
        ),
        "solver": {**cfg.solver.model_dump(), "fallback_steps": response.fallback_steps},
        "motion": {
            "window_s": list(window),
            "bodies": {
                n: {
                    "position": moments(pos[k, sel], with_cov=False),
                    "velocity": moments(vel[k, sel], with_cov=False),
                }
                for k, n in enumerate(names)
            },
            "relative": {
                "position": moments(xr_[sel], with_cov=False),
                "velocity": moments(vr[sel], with_cov=False),
            },
            "stroke": _stroke_check(model, xr_),
            "pto_power_mean": float(np.mean(power[steady])),
            "wave_elevation": moments(eta[sel], with_cov=False),
        },
        "energy_balance": energy_balance(machine),
        **end_stops(machine),
    }
    hydraulic = {
        "oil_conservation": oil_conservation(machine),
        "accumulators": accumulators(machine),
        "pressures": pressures(machine) or None,
        "seal": seal_summary(machine),
    }
    summary |= {k: v for k, v in hydraulic.items() if v is not None}
    if regular:
        ts = t[steady]
        summary["motion"]["steady"] = {
            "window_s": [float(ts[0]), float(ts[-1])],
            "amplitude": {
                n: _amplitude(ts, pos[k, steady], sea_cfg.period) for k, n in enumerate(names)
            },
            "relative_amplitude": _amplitude(ts, xr_[steady], sea_cfg.period),
        }
        fpto = _frequency_pto(model)
        if fpto is not None:
            summary["frequency_domain"] = _frequency_domain(cfg, model, fpto)
    datasets = {"timeseries": timeseries}
    figures = {
        "wave_elevation": lambda: plots_wec.wave_elevation(timeseries),
        "bodies_motion": lambda: plots_wec.bodies_motion(timeseries),
        **tagged_figures(machine, timeseries),
    }
    wear = analyse_machine_wear(machine)
    if wear is not None:
        summary.update(wear.summary())
        seals = analyse_seals(machine, wear)
        if seals:
            summary["seals"] = seals_summary(seals)
        datasets["wear"] = wear.timeseries
        figures.update(wear.figures())
    return CaseResult(summary=summary, datasets=datasets, figures=figures)


def _whole_periods(t: np.ndarray, sel: np.ndarray, period: float) -> np.ndarray:
    """The samples of the last whole number of wave periods inside the window ``sel``."""
    ts = t[sel]
    n = int((ts[-1] - ts[0]) / period + 1e-9)
    if n < 1:
        return sel
    dt = float(t[1] - t[0])
    return sel & (t > ts[-1] - n * period + 0.5 * dt)


def _amplitude(t: np.ndarray, x: np.ndarray, period: float) -> float:
    """First-harmonic amplitude abs(2 mean(x e^{-i omega t})) over whole periods [m or m/s]."""
    omega = 2.0 * np.pi / period
    return float(abs(2.0 * np.mean(x * np.exp(-1j * omega * t))))


def _frequency_pto(model: BodiesModel) -> FrequencyPTO | None:
    """The PTO as a linear damper/spring for the frequency domain (None if it is not one).

    A machine of one linear component (a linear PTO, or a linear generator: a damper of
    K_f^2/(R_c + R_L)) and at most end stops (the prediction is then the unstopped
    response); any other component has no place in the impedance.
    """
    pto = model.pto_component
    others = [
        c for c in model.machine.components if c is not pto and not isinstance(c, EndStopsComponent)
    ]
    if others or not hasattr(pto, "damping"):
        return None
    a, mode = split_dof(pto.dof)
    return FrequencyPTO(
        a,
        None if pto.other is None else split_dof(pto.other)[0],
        damping=float(pto.damping),
        stiffness=float(getattr(pto, "stiffness", 0.0)),
        mode=mode,
    )


def _frequency_domain(cfg: WecBodiesCase, model: BodiesModel, fpto: FrequencyPTO) -> dict:
    """Steady amplitudes and mean PTO power of the regular wave from the 2x2 (NxN) impedance."""
    sea_cfg = cfg.sea_state
    amp = 0.5 * sea_cfg.height
    fr = frequency_response(
        model.dataset,
        np.array([2.0 * np.pi / sea_cfg.period]),
        dofs=model.dofs,
        ptos=[fpto],
        masses=model.masses,
        moments_of_inertia=model.moments_of_inertia,
        coupling=cfg.hydrodynamics.coupling,
    )
    return {
        "coupling": cfg.hydrodynamics.coupling,
        "amplitude": {
            b.name: amp * float(abs(fr.rao(dof_name(b.name, fpto.mode))[0])) for b in cfg.bodies
        },
        "relative_amplitude": amp * float(abs(fr.relative(fpto)[0])),
        "pto_power_mean": amp**2 * float(fr.pto_power(fpto)[0]),
    }
