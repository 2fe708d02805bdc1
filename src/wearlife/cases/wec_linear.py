"""The ``wec_linear`` case: the hemisphere of Yang, Hals & Moan, irregular sea, linear PTO.

sea state -> harmonics (random phases) -> excitation force (shipped hemisphere table) ->
Cummins body with state-space radiation and the machine's components
(:func:`machine_components`: the ``[pto]`` and ``[end_stops]`` tables translated to a
component list, then any ``[[components]]`` on the buoy: a mooring, ...), run by the one WEC
runner (:mod:`wearlife.machine_run`: simulation, statistics window, end stops, energy
residual and, with a ``[wear]`` table, sliding, wear and life; every output found by its tag)
-> this kind's own part: the motion statistics, the spectra and the discretised sea's check.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from wearlife.config import LoadedCase
from wearlife.config.wec_linear import KIND, PAPER_HALF_STROKE, WecLinearCase
from wearlife.hydro.buoy import case_hydrodynamics, excitation_force, hydro_summary
from wearlife.hydro.report import hydro_datasets
from wearlife.machine_run import (
    MachineCase,
    analyse_wear,
    end_stops,
    energy_balance,
    run_machine,
)
from wearlife.plots import wec as plots_wec
from wearlife.results import HEAVE_LONG_NAMES, CaseResult, annotate
from wearlife.stats import moments
from wearlife.waves.analysis import record_spectrum, spectral_peak
from wearlife.waves.sea import input_density, ramp_factor, sea_of
from wearlife.waves.synthesis import WaveComponents, warn_if_repeating
from wearlife.wec.body import Body
from wearlife.wec.forces import LinearPTO
from wearlife.wec.large_motion import (
    end_stops_of,
    large_motion_components,
)
from wearlife.wec.model import Excitation, WecMachine

__all__ = ["KIND", "machine_components", "run"]


def machine_components(cfg: WecLinearCase, sea: WaveComponents | None, grid: np.ndarray) -> tuple:
    """The machine of a ``wec_linear`` case as a component list, in the order the kernel sums.

    The case's tables translated to components on the buoy's heave: ``[pto]`` (the linear
    PTO), the large-motion components of ``[buoy] hydrostatics`` and ``[end_stops]``
    (:func:`wearlife.wec.large_motion.large_motion_components`; the stops at Yang, Hals &
    Moan's 3 m half-stroke, the case having no cylinder), then its ``[[components]]``.
    ``sea`` and ``grid`` [s] are those of the excitation.
    """
    stops = end_stops_of(cfg.end_stops, half_stroke=PAPER_HALF_STROKE)
    return (
        LinearPTO(damping=cfg.pto.damping, stiffness=cfg.pto.stiffness),
        *large_motion_components(cfg.buoy, stops, sea, grid, cfg.sea_state.ramp),
        *cfg.extra_components(),
    )


def run(loaded: LoadedCase) -> CaseResult:
    """Run a ``wec_linear`` case."""
    cfg: WecLinearCase = loaded.config  # type: ignore[assignment]
    sea_cfg = cfg.sea_state
    sea, input_peak = sea_of(sea_cfg)
    if sea is not None:
        warn_if_repeating(sea, sea_cfg.duration)
    coeffs, rad, mass = case_hydrodynamics(
        cfg.buoy, cfg.solver.radiation_order, sea, sea_cfg.omega_max, cfg.hydrodynamics
    )
    body = Body.heave_from_fit(mass=mass, coeffs=coeffs, rad=rad)
    edt = cfg.solver.excitation_dt or cfg.solver.dt
    grid = np.arange(round(sea_cfg.duration / edt) + 2) * edt
    machine = WecMachine(
        body=body,
        components=machine_components(cfg, sea, grid),
        excitation=Excitation(dt=edt, force=excitation_force(coeffs, sea, grid, sea_cfg.ramp)),
    )
    run = run_machine(
        MachineCase(
            machine=machine,
            sea=sea,
            sea_state=sea_cfg,
            duration=sea_cfg.duration,
            dt=cfg.solver.dt,
            output_dt=cfg.solver.output_dt,
            initial_position=cfg.buoy.initial_position,
            initial_velocity=cfg.buoy.initial_velocity,
            wear=cfg.wear,
            fit_interval=cfg.analysis.fit_interval,
        )
    )
    response, dof = run.sim, body.dofs[0]
    pto_force = response.by_tag("pto_force", run.pto.name)
    t = response.time
    eta = np.zeros_like(t) if sea is None else sea.elevation(t) * ramp_factor(t, sea_cfg.ramp)
    window, sel = run.window.span, run.window.sel

    omega_s, wave_s = record_spectrum(t[sel], eta[sel])
    _, heave_s = record_spectrum(t[sel], response.position[sel])
    peaks = {"wave": spectral_peak(omega_s, wave_s), "heave": spectral_peak(omega_s, heave_s)}
    irregular = sea_cfg.kind == "irregular"
    period = sea_cfg.T2 if sea_cfg.spectrum == "modified_pierson_moskowitz" else None
    check = sea.check(sea_cfg.Hs, period, sea_cfg.period_definition) if irregular else None

    timeseries = annotate(
        xr.Dataset(
            {
                "wave_elevation": ("time", eta),
                "position": ("time", response.position),
                "velocity": ("time", response.velocity),
                "excitation_force": ("time", response.output(f"{dof}.excitation_force")),
                "radiation_force": ("time", response.output(f"{dof}.radiation_force")),
                "pto_force": ("time", pto_force),
            },
            coords={"time": t},
        ),
        long_names=HEAVE_LONG_NAMES,
        case_kind=KIND,
        case_name=cfg.case.name,
    )
    spec = annotate(
        xr.Dataset(
            {
                "wave_spectrum": ("omega", wave_s),
                "heave_spectrum": ("omega", heave_s),
                "input_spectrum": (
                    "omega",
                    input_density(sea_cfg, omega_s) if irregular else np.zeros_like(omega_s),
                ),
            },
            coords={"omega": omega_s},
        )
    )
    hydro = {k: annotate(v) for k, v in hydro_datasets(coeffs, rad).items()}
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name, "file": str(loaded.path)},
        "sea_state": {
            **sea_cfg.model_dump(mode="json"),
            "repeat_period_s": None if sea is None else sea.repeat_period,
            "discrete": check,
            "spectral_peak_input": input_peak,
            "spectral_peak_discrete": None
            if sea is None
            else float(sea.omega[np.argmax(sea.density)]),
            "spectral_peak_record": peaks["wave"],
        },
        "hydro": {
            **hydro_summary(cfg.buoy, mass, coeffs, rad),
            "fit_time_error": rad.time_error,
            "source": coeffs.source,
        },
        "pto": cfg.pto.model_dump(),
        "motion": {
            "window_s": list(window),
            "position": moments(response.position[sel], with_cov=False),
            "velocity": moments(response.velocity[sel], with_cov=False),
            "wave_elevation": moments(eta[sel], with_cov=False),
            "spectral_peak": peaks["heave"],
            "pto_power_mean": float(np.mean(-pto_force[sel] * run.stroke_velocity[sel])),
        },
        **end_stops(run),
    }
    if run.stops is not None or cfg.buoy.hydrostatics != "linear":
        summary["energy_balance_residual"] = energy_balance(run)["relative_residual"]
    datasets = {"timeseries": timeseries, "spectra": spec, **hydro}
    figures = {
        "wave_elevation": lambda: plots_wec.wave_elevation(timeseries),
        "heave_motion": lambda: plots_wec.heave_motion(timeseries),
        "spectra": lambda: plots_wec.spectra(spec, peaks),
    }
    wear = analyse_wear(run)
    if wear is not None:
        summary.update(wear.summary())
        datasets["wear"] = wear.timeseries
        figures.update(wear.figures())
    return CaseResult(summary=summary, datasets=datasets, figures=figures)
