"""The ``diesel`` case: the fire ring over one engine cycle at each speed (MSU thesis chs. 3-4).

Per speed: cylinder pressure (Wiebe fit to peak pressure and IMEP, or a measured trace), BMEP
and brake power, periodic ring-pack gas flow and blow-by, fire-ring groove motion, oil film and
mixed friction (:func:`wearlife.engine.cycle.simulate_cycle`). Writes a summary per speed, a
``timeseries`` dataset over (speed, crank_angle) and the thesis' figures 3.5-4.18.

Power check: Table 3's power column is BMEP V_D N_max / 2 with its "N_max [rev/sec]" column,
which is pi N / 120 (31.4 at 1200 rpm), not N / 60 (20 rev/s); the four-stroke relation
P = BMEP V_D N / 120 (N in rev/min) gives 2/pi = 0.64 of the table. Both are reported.
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import xarray as xr

from wearlife.config import LoadedCase
from wearlife.config.diesel import KIND, DieselCase
from wearlife.engine.cycle import (
    CycleResult,
    DieselEngine,
    FilmTemperature,
    LinerTemperature,
    simulate_cycle,
    with_friction_model,
)
from wearlife.engine.cylinder_pressure import (
    WiebeCombustion,
    bmep,
    brake_power,
    fit_wiebe,
    read_pressure_trace,
    table3_speed_column,
)
from wearlife.engine.kinematics import CrankGeometry
from wearlife.engine.ring_dynamics import GroovedRing
from wearlife.engine.ring_pack_gas import RingPack
from wearlife.errors import InputError, SimulationError
from wearlife.plots import engine as plots
from wearlife.plots import running_in as wear_plots
from wearlife.results import CaseResult, annotate
from wearlife.tribology.asperity_contact import AsperityContact
from wearlife.tribology.mixed_friction import (
    FRICTION_MODELS,
    MixedFriction,
    composite_roughness,
)
from wearlife.tribology.ring_film import RingFace
from wearlife.tribology.viscosity import vogel_oil
from wearlife.wear.fire_ring import DieselWear, PerSpeedTrendWarning, wear_from_case
from wearlife.wear.fire_ring_feedback import WearFeedback, wear_feedback
from wearlife.wear.mixed_regime_wear import wear_integrals
from wearlife.wear.running_in import CycleWearIntegrals, time_to_worn_width

__all__ = ["KIND", "engine_from_config", "run", "simulate_speeds"]


def engine_from_config(cfg: DieselCase) -> DieselEngine:
    """Build the engine model from a validated ``diesel`` case."""
    e, t, rp, fr, lub = cfg.engine, cfg.temperatures, cfg.ring_pack, cfg.fire_ring, cfg.lubrication
    crank = CrankGeometry(
        bore=e.bore,
        stroke=e.stroke,
        conrod_length=e.conrod_length,
        compression_ratio=e.compression_ratio,
    )
    pack = RingPack(
        gap_areas=rp.gap_areas,
        volumes=rp.volumes,
        temperatures=(t.cylinder_gas, t.second_land, t.third_land, t.crankcase),
        discharge_coefficient=rp.discharge_coefficient,
        gamma=rp.gamma,
        crankcase_pressure=rp.crankcase_pressure,
    )
    asperities = (
        AsperityContact()
        if lub.asperity_modulus is None
        else AsperityContact(modulus=lub.asperity_modulus)
    )
    return DieselEngine(
        crank=crank,
        ring_pack=pack,
        ring=GroovedRing(
            mass=fr.mass,
            radial_width=fr.radial_width,
            diameter=e.bore,
            side_clearance=fr.side_clearance,
        ),
        face=RingFace(
            height=fr.height,
            crown_height=fr.crown_height,
            crown_offset=fr.crown_offset,
            diametral_tension=fr.diametral_tension,
            bore=e.bore,
        ),
        oil=vogel_oil(lub.oil),
        friction=MixedFriction(
            boundary_coefficient=lub.boundary_friction_coefficient,
            lambda_boundary=lub.lambda_boundary,
            lambda_hydrodynamic=lub.lambda_hydrodynamic,
            roughness=composite_roughness(fr.roughness, lub.bore_roughness),
        ),
        liner=LinerTemperature(depths=tuple(t.liner_depths), temperatures=tuple(t.liner)),
        ring_depth_at_tdc=e.deck_to_tdc + fr.location_below_crown + fr.height / 2.0,
        cavitation_pressure=lub.cavitation_pressure,
        asperities=asperities,
        mechanical_efficiency=e.mechanical_efficiency,
        cylinders=e.cylinders,
        cavitation=cfg.film.cavitation,
        oil_supply=cfg.film.oil_supply,
        film_temperature=FilmTemperature(
            ring=cfg.film.ring_temperature, ring_weight=cfg.film.ring_temperature_weight
        ),
        friction_model=lub.friction_model,
    )


def speed_inputs(loaded: LoadedCase, engine: DieselEngine) -> list[dict]:
    """Per speed, the cylinder-pressure keyword of :func:`simulate_cycle` (fitted or measured)."""
    cfg: DieselCase = loaded.config
    pr = cfg.pressure
    inputs = []
    for i in range(len(cfg.engine.speeds_rpm)):
        if pr.traces is not None:
            inputs.append({"pressure_trace": read_pressure_trace(loaded.resolve(pr.traces[i]))})
            continue
        template = WiebeCombustion(
            heat_released=1.0,
            start=0.0,
            duration=pr.combustion_duration,
            polytropic_exponent=pr.polytropic_exponent,
            intake_pressure=pr.intake_pressure,
            exhaust_pressure=pr.exhaust_pressure,
        )
        fit = fit_wiebe(
            engine.crank,
            peak_pressure=pr.peak_pressure[i],
            imep_target=pr.imep[i],
            template=template,
        )
        inputs.append({"combustion": fit.combustion})
    return inputs


def simulate_speeds(loaded: LoadedCase) -> tuple[DieselEngine, list[CycleResult]]:
    """The engine and one :class:`CycleResult` per speed of the case."""
    engine, _, results = simulate(loaded)
    return engine, results


def simulate(loaded: LoadedCase) -> tuple[DieselEngine, list[dict], list[CycleResult]]:
    """The engine, each speed's cylinder-pressure input and its :class:`CycleResult`."""
    cfg: DieselCase = loaded.config
    engine = engine_from_config(cfg)
    inputs = speed_inputs(loaded, engine)
    step = cfg.simulation.crank_angle_step
    results = [
        simulate_cycle(engine, rpm, step=step, **kw)
        for rpm, kw in zip(cfg.engine.speeds_rpm, inputs, strict=True)
    ]
    return engine, inputs, results


def ring_wear(
    loaded: LoadedCase,
    engine: DieselEngine,
    inputs: list[dict],
    results: list[CycleResult],
    *,
    uncertainty: bool = True,
) -> tuple[DieselWear, WearFeedback | None, dict[float, CycleWearIntegrals]]:
    """Fire-ring wear of the simulated cycles (thesis ch. 5 law, ``[wear]``).

    Returns the no-feedback wear, the feedback wear (None without ``[wear] feedback``) and the
    thesis-rule wear-active friction work of the same cycles, the work Table 4 is applied to
    (under the continuous law its metal-contact part, :func:`wearlife.wear.mixed_regime_wear.
    wear_integrals`).
    """
    cfg: DieselCase = loaded.config
    lam_h = cfg.lubrication.lambda_hydrodynamic
    thesis_work = {
        r.speed_rpm: wear_integrals(
            with_friction_model(r, engine, "thesis"),
            wear_law=cfg.wear.wear_law,
            lambda_hydrodynamic=lam_h,
        )
        for r in results
    }
    calibrated_on = None if engine.friction_model == "thesis" else thesis_work
    wear = wear_from_case(
        cfg, results, loaded.resolve, calibrated_on=calibrated_on, uncertainty=uncertainty
    )
    if not cfg.wear.feedback:
        return wear, None, thesis_work

    def simulate_worn(i: int, depth: float) -> CycleResult:
        worn = worn_engine(engine, depth, cfg.wear.gap_flow_depth)
        step = cfg.simulation.crank_angle_step
        return simulate_cycle(worn, cfg.engine.speeds_rpm[i], step=step, **inputs[i])

    return wear, wear_feedback(cfg, results, wear, simulate_worn), thesis_work


def worn_engine(engine: DieselEngine, depth: float, gap_flow_depth: float) -> DieselEngine:
    """The engine with its fire ring worn to a crown-tip depth [m] (wear.worn_profile).

    The face is worn flat there (``RingFace.worn_depth``) and the top-ring gap area grows by
    2 pi depth x ``gap_flow_depth`` (end gap + 2 pi d over the leakage path's radial depth).
    """
    pack = engine.ring_pack
    a1, a2, a3 = pack.gap_areas
    return dataclasses.replace(
        engine,
        face=dataclasses.replace(engine.face, worn_depth=depth),
        ring_pack=dataclasses.replace(
            pack, gap_areas=(a1 + 2.0 * math.pi * depth * gap_flow_depth, a2, a3)
        ),
    )


#: Largest solver residuals a run may report as a result (above them it is an error):
#: periodic gas-flow pressure change over the last cycle, relative to the peak pressure
#: (converged to 1e-7; the bundled case 2e-8 - 1e-7); ring-pack mass imbalance, gap-1 inflow
#: minus gap-3 outflow over a cycle relative to the gap-1 throughput (bundled: < 1.2e-6);
#: pressure-fit error against the peak and IMEP targets [%] (bundled: < 0.01 %).
SOLUTION_LIMITS = {
    "gasflow_residual": 1e-5,
    "gasflow_mass_imbalance": 1e-4,
    "peak_pressure_error_pct": 1.0,
    "imep_error_pct": 1.0,
}


def check_solution(rpm: str, out: dict) -> None:
    """Raise :class:`SimulationError` if a speed's residuals exceed :data:`SOLUTION_LIMITS`.

    Also a negative blow-by (gas drawn from the crankcase over the cycle) is an error: with
    the crankcase at the lowest pressure of the pack it signals an unconverged gas flow.
    """
    for key, limit in SOLUTION_LIMITS.items():
        value = out.get(key)
        if value is not None and not abs(value) <= limit:
            raise SimulationError(
                f"{rpm} rpm: {key} = {value:.3g} exceeds {limit:g}: the solution is not a result "
                "(check engine.speeds_rpm, simulation.crank_angle_step and the pressure targets)"
            )
    if not out["blowby_g_per_s"] >= 0.0:
        raise SimulationError(
            f"{rpm} rpm: blow-by {out['blowby_g_per_s']:.3g} g/s < 0 (gas drawn from the "
            "crankcase): the ring-pack gas flow is not a result"
        )


def _speed_summary(r: CycleResult, engine: DieselEngine, cfg: DieselCase, i: int) -> dict:
    displacement = engine.cylinders * engine.crank.displaced_volume
    b = bmep(r.imep, engine.mechanical_efficiency)
    out = {
        "peak_pressure_kPa": r.peak_pressure / 1e3,
        "imep_kPa": r.imep / 1e3,
        "bmep_kPa": b / 1e3,
        "brake_power_kW": brake_power(b, displacement, r.speed_rpm) / 1e3,
        "brake_power_table3_convention_kW": b
        * displacement
        * table3_speed_column(r.speed_rpm)
        / 2.0
        / 1e3,
        "blowby_g_per_s": r.blowby * 1e3,
        "blowby_engine_g_per_s": r.blowby * 1e3 * engine.cylinders,
        "min_film_thickness_um": float(r.film_thickness.min()) * 1e6,
        "max_film_thickness_um": float(r.film_thickness.max()) * 1e6,
        "mean_friction_force_N": r.mean_friction_force,
        "friction_power_W": r.mean_friction_power,
        "gasflow_residual": r.gasflow_residual,
        "gasflow_cycles": r.gasflow_cycles,
        "gasflow_mass_imbalance": float(
            abs(r.mass_flow[:, 0].sum() - r.mass_flow[:, 2].sum()) / np.abs(r.mass_flow[:, 0]).sum()
        ),
        "max_inter_ring_pressure_kPa": float(r.inter_ring_pressure.max()) / 1e3,
        "boundary_share_of_cycle": float(
            np.mean(r.film_parameter <= cfg.lubrication.lambda_boundary)
        ),
        "film_capped_samples": r.film_capped_samples,
    }
    pr = cfg.pressure
    if pr.peak_pressure is not None:
        out["peak_pressure_error_pct"] = 100.0 * (r.peak_pressure / pr.peak_pressure[i] - 1.0)
        out["imep_error_pct"] = 100.0 * (r.imep / pr.imep[i] - 1.0)
    if cfg.reference.power is not None:
        out["reference_power_kW"] = cfg.reference.power[i] / 1e3
    return out


def _friction_models(
    loaded: LoadedCase,
    engine: DieselEngine,
    results: list[CycleResult],
    wear: DieselWear,
    thesis_work: dict[float, CycleWearIntegrals],
) -> dict:
    """Both friction models side by side per speed on the same film: power and wear.

    The model of the case is ``wear``; the other is evaluated on the same cycles (the friction
    law does not enter the film balance), Table 4 recalibrated onto its friction work where it
    is ``load_sharing``. No wear-geometry feedback here: the new ring's cycle.
    """
    cfg: DieselCase = loaded.config
    out: dict = {"case_model": engine.friction_model}
    for model in FRICTION_MODELS:
        cycles = [with_friction_model(r, engine, model) for r in results]
        if model == engine.friction_model:
            w = wear
        else:
            calibrated_on = None if model == "thesis" else thesis_work
            with warnings.catch_warnings():  # a comparison: the case's own run has warned
                warnings.simplefilter("ignore", PerSpeedTrendWarning)
                w = wear_from_case(
                    cfg, cycles, loaded.resolve, calibrated_on=calibrated_on, uncertainty=False
                )
        block = {}
        for c, sw in zip(cycles, w.speeds, strict=True):
            s = w.summary["speeds"][f"{c.speed_rpm:g}"]
            block[f"{c.speed_rpm:g}"] = {
                "friction_power_W": c.mean_friction_power,
                "boundary_friction_power_W": float(
                    np.mean(-c.boundary_friction * c.piston_velocity)
                ),
                "wear_power_W": sw.integrals.mean_wear_power,
                **sw.coefficients.as_dict(),
                "worn_width_after_hours": s["wear_after_hours"]["worn_width"],
                "worn_width_rate_m_per_h": {
                    k: s["worn_width_rate_m_per_h"][k] for k in ("mean_at_0h", "steady")
                },
                "life_hours": s["life_hours"],
            }
        out[model] = block
        if "recalibration" in w.summary:  # Table 4's measured fits (a, b, c) and the new set
            out["recalibration"] = w.summary["recalibration"]
    return out


def _model_form(
    loaded: LoadedCase,
    results: list[CycleResult],
    wear: DieselWear,
    thesis_work: dict[float, CycleWearIntegrals],
) -> dict[str, dict]:
    """Model-form spread of the new-face worn width beside the calibration uncertainty.

    The other coefficient mode (``average`` <-> ``per_speed``: Table 4's rows do not agree on
    one set) is run on the same cycles; per speed the worn width after the hours of both, their
    factor, and the range that covers both with the calibration block's Monte Carlo 95 %
    interval (``uncertainty.worn_width.mc_normal_95``) around each.
    """
    cfg: DieselCase = loaded.config
    other = "per_speed" if cfg.wear.coefficients == "average" else "average"
    alt_cfg = cfg.model_copy(update={"wear": cfg.wear.model_copy(update={"coefficients": other})})
    calibrated_on = None if cfg.lubrication.friction_model == "thesis" else thesis_work
    with warnings.catch_warnings():  # the other mode is a comparison here, not the result
        warnings.simplefilter("ignore", PerSpeedTrendWarning)
        alt = wear_from_case(
            alt_cfg, results, loaded.resolve, calibrated_on=calibrated_on, uncertainty=False
        )
    out = {}
    for key, block in wear.summary["speeds"].items():
        own = block["wear_after_hours"]["worn_width"]
        widths = [own, alt.summary["speeds"][key]["wear_after_hours"]["worn_width"]]
        lo_rel, hi_rel = (
            block.get("uncertainty", {}).get("worn_width", {}).get("mc_normal_95", (0.0, 0.0))
        )
        out[key] = {
            "coefficients": {cfg.wear.coefficients: widths[0], other: widths[1]},
            "factor": max(widths) / min(widths) if min(widths) > 0.0 else None,
            "worn_width_range": [min(widths) * (1.0 + lo_rel), max(widths) * (1.0 + hi_rel)],
        }
    return out


def _life_interval(out: dict, wear: DieselWear, cfg: DieselCase, key: str) -> dict:
    """Interval of the reported life and worn width: calibration inputs times model form.

    The wear factor range [f_lo, f_hi] is ``model_form.worn_width_range`` over the case's own
    new-face worn width after the hours: the 95 % Monte Carlo interval of the thesis's +-10 %
    on the calibration inputs (eqs. 5.24-5.32) around both coefficient modes. The interval is
    applied as one factor f on the whole wear history W(t), as the wear power and alpha,
    gamma scale it (beta's share, which moves the running-in time instead, is carried the
    same way): on the new face the life at f is the time at which the closed-form W(t)
    reaches L/f; the worn face's life is scaled by the same ratio t_new(L/f)/t_new(L), and
    its worn width after the hours by f.
    """
    own = out["wear_after_hours"]["worn_width"]
    lo_w, hi_w = out["model_form"]["worn_width_range"]
    fb = out.get("feedback")
    life = out["life_hours"] if fb is None else fb["life_hours"]
    width = own if fb is None else fb["worn_width_after_hours"]
    covers = {
        "of": "worn face" if fb is not None else "new face",
        "covers": "95 % Monte Carlo of the +-10 % calibration inputs around both coefficient "
        "modes (average and per-speed rows); not the other inputs of "
        "scripts/diesel_sensitivity.py",
    }
    if own <= 0.0:
        return {"factor": None, "worn_width_after_hours": [width, width], "hours": None, **covers}
    factors = (lo_w / own, hi_w / own)
    sw = next(w for w in wear.speeds if f"{w.speed_rpm:g}" == key)
    limit = cfg.wear.worn_width_limit

    def new_face_life(target: float) -> float | None:
        try:
            return time_to_worn_width(
                target,
                integrals=sw.integrals,
                coefficients=sw.coefficients,
                geometry=wear.geometry,
                max_hours=cfg.wear.max_hours,
            )
        except InputError as exc:  # beyond the horizon: no life at this end
            if exc.field != "limit":
                raise
            return None

    hours = None
    base = out["life_hours"]
    if life is not None and base is not None:
        ends = [new_face_life(limit / f) for f in (factors[1], factors[0])]
        hours = [None if t is None else life * t / base for t in ends]
    return {
        "factor": list(factors),
        "worn_width_after_hours": [width * factors[0], width * factors[1]],
        "hours": hours,
        **covers,
    }


def _dataset(results: list[CycleResult]) -> xr.Dataset:
    names = {
        "cylinder_pressure": "cylinder_pressure",
        "inter_ring_pressure": "inter_ring_pressure",
        "third_land_pressure": "third_land_pressure",
        "behind_ring_pressure": "behind_ring_pressure",
        "ring_groove_position": "ring_groove_position",
        "piston_position": "piston_position",
        "piston_velocity": "piston_velocity",
        "piston_acceleration": "piston_acceleration",
        "liner_temperature": "liner_temperature",
        "viscosity": "oil_viscosity",
        "film_thickness": "film_thickness",
        "film_parameter": "film_parameter",
        "boundary_fraction": "boundary_fraction",
        "normal_load": "ring_normal_load",
        "asperity_load": "asperity_load",
        "boundary_friction": "boundary_friction",
        "friction_force": "friction_force",
        "friction_power": "friction_power",
    }
    dims = ("speed", "crank_angle")
    data = {
        out: (dims, np.stack([getattr(r, attr) for r in results])) for attr, out in names.items()
    }
    data["blowby_flow"] = (dims, np.stack([r.mass_flow[:, 2] for r in results]))
    ds = xr.Dataset(
        data,
        coords={"speed": [r.speed_rpm for r in results], "crank_angle": results[0].crank_angle},
    )
    return ds


def run(loaded: LoadedCase) -> CaseResult:
    """Run all speeds of a ``diesel`` case."""
    cfg: DieselCase = loaded.config
    engine, inputs, results = simulate(loaded)
    speeds = {f"{r.speed_rpm:g}": _speed_summary(r, engine, cfg, i) for i, r in enumerate(results)}
    for rpm, out in speeds.items():
        check_solution(rpm, out)
    wear, feedback, thesis_work = ring_wear(loaded, engine, inputs, results)
    for key, block in wear.summary["speeds"].items():
        speeds[key].update(block)
    if feedback is not None:
        for key, block in feedback.summary().items():
            speeds[key]["feedback"] = block
    for key, block in _model_form(loaded, results, wear, thesis_work).items():
        speeds[key]["model_form"] = block
        speeds[key]["life_interval"] = _life_interval(speeds[key], wear, cfg, key)
    summary = {
        "case": {"kind": KIND, "name": cfg.case.name},
        "engine": {
            "displacement_L": engine.cylinders * engine.crank.displaced_volume * 1e3,
            "compression_ratio": engine.crank.compression_ratio,
            "ring_elastic_pressure_kPa": engine.face.elastic_pressure / 1e3,
            "composite_roughness_um": engine.friction.roughness * 1e6,
        },
        "speeds": speeds,
        "wear": {k: v for k, v in wear.summary.items() if k != "speeds"},
        "friction_models": _friction_models(loaded, engine, results, wear, thesis_work),
        "notes": {
            "power": "brake_power_kW = BMEP V_D N/120 (four stroke, N rev/min) is the brake "
            "power. Validation record: the thesis's Table 3 prints reference_power_kW, which "
            "brake_power_table3_convention_kW reproduces with its N_max column = pi N/120 in "
            "place of N/60 (31.4 'rev/s' at 1200 rpm): a factor pi/2 = 1.571 above the "
            "four-stroke relation.",
            "life": "speeds.<rpm>.feedback.life_hours (with [wear] feedback) else "
            "speeds.<rpm>.life_hours is the life to wear.worn_width_limit; "
            "speeds.<rpm>.wear_after_hours is the new face without feedback, the thesis's "
            "calibration history; a life_not_reached block says why where there is no life.",
            "life_interval": "speeds.<rpm>.life_interval.hours: low and high end of the "
            "life, the 95 % Monte Carlo interval of the +-10 % calibration inputs widened to "
            "cover both coefficient modes (average and per-speed Table 4 rows); the other "
            "uncertain inputs (lambda bounds, roughness, film temperature, oil supply, floor "
            "share) are in scripts/diesel_sensitivity.py, not in this interval.",
            "blowby": "blowby_g_per_s: mean mass flow through the oil-ring gap into the "
            "crankcase, one cylinder; blowby_engine_g_per_s: all cylinders",
        },
    }
    ds = annotate(
        xr.merge([_dataset(results), wear.cycle_dataset()]),
        case=cfg.case.name,
        kind=KIND,
        crank_angle_step=cfg.simulation.crank_angle_step,
    )
    figures = {
        "pressures": lambda: plots.ring_pack_pressures(ds),
        "ring_position": lambda: plots.ring_groove_position(ds, cfg.fire_ring.side_clearance),
        "film_thickness": lambda: plots.film_thickness(ds),
        "friction_force": lambda: plots.friction_force(ds),
        "pv_diagram": lambda: plots.pv_diagram(ds, engine.crank),
        **wear_plots.fire_ring_figures(wear),
    }
    hours_ds = wear.hours_dataset()
    if feedback is not None:
        hours_ds = xr.merge([hours_ds, feedback.hours_dataset()])
        worn = annotate(feedback.cycle_dataset(), case=cfg.case.name)
        figures["wear_feedback"] = lambda: plots.wear_feedback_hours(
            hours_ds, cfg.wear.worn_width_limit
        )
        figures["worn_ring_cycle"] = lambda: plots.worn_ring_cycle(worn, cfg.wear.hours)
    datasets = {"timeseries": ds, "wear": annotate(hours_ds, case=cfg.case.name)}
    if feedback is not None:
        datasets["worn_ring"] = worn
    return CaseResult(
        summary=summary, datasets=datasets, figures=figures, table=_table(speeds, cfg)
    )


def _table(speeds: dict[str, dict], cfg: DieselCase) -> list[tuple[str, float, float | None]]:
    """Rows for the CLI: per speed pressures beside Table 3's targets, power, and ring wear.

    Per speed one brake power (four stroke, BMEP V_D N/120; Table 3's printed value and its
    convention are in the summary's validation record) and one life: the row named "life"
    (with ``[wear] feedback`` the worn face fed back, else the new face). The worn width after
    the stated hours is of the same model; "new face (calibration)" is the calibration
    history (the thesis's law on the new ring, no feedback). Where the limit is not reached,
    no life row but the reason in numbers: crown-tip depth where the wear stalls, film margin
    lambda_min/lambda_h and the life at the floor rate (where the law has a floor). Below the
    life its interval (``life_interval``: the 95 % calibration interval around both coefficient
    modes).
    """
    pr = cfg.pressure
    w = cfg.wear
    hours, limit_mm = w.hours, w.worn_width_limit * 1e3
    model = "worn face" if w.feedback else "new face"
    rows: list[tuple[str, float, float | None]] = []
    for i, (rpm, out) in enumerate(speeds.items()):
        peak = None if pr.peak_pressure is None else pr.peak_pressure[i] / 1e3
        imep = None if pr.imep is None else pr.imep[i] / 1e3
        rows += [
            (f"{rpm} rpm peak pressure [kPa]", out["peak_pressure_kPa"], peak),
            (f"{rpm} rpm IMEP [kPa]", out["imep_kPa"], imep),
            (f"{rpm} rpm brake power, four-stroke [kW]", out["brake_power_kW"], None),
            (f"{rpm} rpm friction power [W]", out["friction_power_W"], None),
        ]
        fb = out.get("feedback")
        life = out["life_hours"] if fb is None else fb["life_hours"]
        width = (
            out["wear_after_hours"]["worn_width"] if fb is None else fb["worn_width_after_hours"]
        )
        if life is not None:
            rows.append((f"{rpm} rpm life to {limit_mm:g} mm worn width, {model} [h]", life, None))
            ends = out["life_interval"]["hours"] or (None, None)
            for end, t in zip(("low", "high"), ends, strict=True):
                if t is not None:
                    rows.append((f"{rpm} rpm life, {end} end of interval [h]", t, None))
        else:
            if fb is None:
                rows.append(
                    (
                        f"{rpm} rpm no life: steady rate [nm/h]",
                        out["life_not_reached"]["steady_rate_m_per_h"] * 1e9,
                        None,
                    )
                )
            else:
                why = fb["life_not_reached"]
                rows += [
                    (
                        f"{rpm} rpm no life: wear stalls at depth [um]",
                        why["saturation_depth"] * 1e6,
                        None,
                    ),
                    (
                        f"{rpm} rpm no life: film margin lambda_min/lambda_h",
                        why["film_margin"],
                        None,
                    ),
                ]
                if why["floor_rate_life_hours"] is not None:
                    rows.append(
                        (
                            f"{rpm} rpm life at the floor rate [h]",
                            why["floor_rate_life_hours"],
                            None,
                        )
                    )
        rows.append((f"{rpm} rpm worn width after {hours:g} h, {model} [um]", width * 1e6, None))
        if fb is not None:
            rows.append(
                (
                    f"{rpm} rpm worn width after {hours:g} h, new face (calibration) [um]",
                    out["wear_after_hours"]["worn_width"] * 1e6,
                    None,
                )
            )
    return rows
