"""One engine cycle of the fire ring: the assembled chain of the MSU thesis chapters 3-4.

crank kinematics -> cylinder pressure (fitted or measured) -> ring-pack gas flow (periodic)
-> fire-ring motion in its groove (pressure behind the ring) -> liner temperature and oil
viscosity at the ring -> oil film (Reynolds + load balance) -> mixed friction, by the thesis' rule
or by load sharing (:mod:`wearlife.tribology.mixed_friction`).

:func:`simulate_cycle` is the interface the running-in wear model consumes (:class:`CycleResult`).
Samples are periodic over one 720-degree cycle, theta_k = k * step, k = 0..n-1, without the
duplicated end point: a cycle integral is ``sum(f) * dt``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from wearlife.constants import ZERO_CELSIUS
from wearlife.engine.cylinder_pressure import (
    CYCLE,
    WiebeCombustion,
    fit_wiebe,
    imep,
    synthetic_pressure,
    trace_on_grid,
)
from wearlife.engine.kinematics import (
    CrankGeometry,
    crank_speed,
    piston_acceleration,
    piston_position,
    piston_velocity,
)
from wearlife.engine.ring_dynamics import GroovedRing, RingMotion, fire_ring_motion
from wearlife.engine.ring_pack_gas import GasFlowResult, RingPack, periodic_gas_flow
from wearlife.errors import InputError, SimulationError, check_positive
from wearlife.tribology.asperity_contact import AsperityContact
from wearlife.tribology.mixed_friction import (
    FRICTION_MODELS,
    MixedFriction,
    asperity_load,
    load_sharing_friction,
)
from wearlife.tribology.ring_film import FilmResult, RingFace, solve_film
from wearlife.tribology.viscosity import VogelOil


@dataclass(frozen=True, kw_only=True)
class LinerTemperature:
    """Measured liner temperatures vs depth below the deck, linearly interpolated (flat beyond).

    Attributes
    ----------
    depths : tuple of float
        Depths below the cylinder-head deck [m], increasing.
    temperatures : tuple of float
        Liner temperatures there [K].
    """

    depths: tuple[float, ...]
    temperatures: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.depths) != len(self.temperatures) or len(self.depths) < 1:
            raise InputError("liner.depths", self.depths, "need one temperature per depth")
        if np.any(np.diff(self.depths) <= 0.0):
            raise InputError("liner.depths", self.depths, "must increase [m]")
        for t in self.temperatures:
            check_positive("liner.temperatures", t, "K")

    def at(self, depth: np.ndarray) -> np.ndarray:
        """Liner temperature [K] at ``depth`` below the deck [m]."""
        return np.interp(depth, self.depths, self.temperatures)


@dataclass(frozen=True, kw_only=True)
class FilmTemperature:
    r"""Oil temperature of the ring film: a weighted mean of the liner and the ring.

    .. math:: T_{film} = (1 - w)\,T_{liner}(x) + w\,T_{ring}

    The thesis takes the viscosity at the liner temperature (w = 0, the MSU thesis Sec. 4.3: "the
    cylinder bore temperatures at the ring locations"). The oil in the film is sheared
    between the liner and the hotter ring face (the top groove at 210 degC in Table 1 against
    124-159 degC on the liner near TDC). The film is micrometres thick, so its temperature
    lies between the two walls'; w = 0.5, the mean of the walls, is this code's default
    (an assumption, not from the thesis).

    Attributes
    ----------
    ring : float or None
        Ring (or groove) temperature T_ring [K]; None: the liner temperature alone.
    ring_weight : float
        w in [0, 1] [-]; used only with ``ring``.
    """

    ring: float | None = None
    ring_weight: float = 0.5

    def __post_init__(self) -> None:
        if self.ring is not None:
            check_positive("film.ring_temperature", self.ring, "K")
        if not 0.0 <= self.ring_weight <= 1.0:
            raise InputError("film.ring_temperature_weight", self.ring_weight, "must be in [0, 1]")

    def at(self, liner: np.ndarray) -> np.ndarray:
        """Film temperature [K] for the liner temperature ``liner`` [K] under the ring."""
        if self.ring is None:
            return liner
        return (1.0 - self.ring_weight) * liner + self.ring_weight * self.ring


@dataclass(frozen=True, kw_only=True)
class DieselEngine:
    """Everything one cycle of the fire ring needs (SI).

    Attributes
    ----------
    crank : CrankGeometry
    ring_pack : RingPack
    ring : GroovedRing
        Fire ring in its groove.
    face : RingFace
        Fire-ring face (axial height T_r, crown) and tension.
    oil : VogelOil
    friction : MixedFriction
    liner : LinerTemperature
    ring_depth_at_tdc : float
        Depth of the middle of the fire-ring face below the deck at TDC [m]
        (deck-to-TDC + ring location below the crown + T_r/2).
    cavitation_pressure : float
        Film rupture pressure [Pa].
    asperities : AsperityContact
        Greenwood-Tripp asperity load in the film balance.
    mechanical_efficiency : float
        eta_m [-] (eq. 4.11).
    cylinders : int
        Number of cylinders (engine displacement = cylinders * V_d).
    cavitation : str
        Film rupture model, ``"half_sommerfeld"`` or ``"mass_conserving"``
        (:func:`wearlife.tribology.ring_film.solve_film`).
    oil_supply : float or None
        Oil layer the liner brings to the ring's inlet edge [m] (mass-conserving film only);
        None: fully flooded.
    film_temperature : FilmTemperature
        Oil temperature in the film from the liner and the ring (default: the liner's).
    friction_model : {"thesis", "load_sharing"}
        Friction law of the ring (:mod:`wearlife.tribology.mixed_friction`).
    """

    crank: CrankGeometry
    ring_pack: RingPack
    ring: GroovedRing
    face: RingFace
    oil: VogelOil
    friction: MixedFriction
    liner: LinerTemperature
    ring_depth_at_tdc: float
    cavitation_pressure: float
    asperities: AsperityContact = field(default_factory=AsperityContact)
    mechanical_efficiency: float = 0.9
    cylinders: int = 6
    cavitation: str = "half_sommerfeld"
    oil_supply: float | None = None
    film_temperature: FilmTemperature = field(default_factory=FilmTemperature)
    friction_model: str = "thesis"

    def __post_init__(self) -> None:
        if self.friction_model not in FRICTION_MODELS:
            raise InputError(
                "lubrication.friction_model", self.friction_model, f"one of {FRICTION_MODELS}"
            )


@dataclass(frozen=True, kw_only=True)
class CycleResult:
    """The fire ring over one 720-degree cycle at one speed (n periodic samples).

    Arrays [unit]: crank_angle [rad], time [s], piston_position [m] (from TDC, down),
    piston_velocity [m/s] (down +), piston_acceleration [m/s^2], cylinder_pressure [Pa],
    inter_ring_pressure [Pa] (below the fire ring, P2), third_land_pressure [Pa] (P3),
    behind_ring_pressure [Pa], mass_flow [kg/s] (n, 3; gaps of rings 1-3, down +),
    ring_groove_position [m] (0 bottom flank, side clearance = top flank),
    liner_temperature [K], viscosity [Pa s] (at the film temperature, FilmTemperature),
    film_thickness [m] (minimum film h_0),
    film_parameter [-] (lambda = h_0/sigma), boundary_fraction [-] (alpha),
    normal_load [N] (eq. 4.19), asperity_load [N] (Greenwood-Tripp share of the radial load),
    hydrodynamic_friction [N], boundary_friction [N] (the metal-contact part of
    friction_force), friction_force [N] (of ``friction_model``, on the fire
    ring along the bore, down +; it opposes the sliding: friction_force * piston_velocity <= 0
    except for small pressure-gradient shear), friction_power [W] (-friction_force *
    piston_velocity).

    Scalars: speed_rpm [rev/min], peak_pressure [Pa], imep [Pa], gasflow_residual [-],
    gasflow_cycles, blowby [kg/s] (mean flow to the crankcase, one cylinder), bore [m],
    ring_height [m] (axial face width T_r), ring_radial_width [m], composite_roughness [m],
    boundary_coefficient [-], film_capped_samples, friction_model.
    """

    crank_angle: np.ndarray
    time: np.ndarray
    piston_position: np.ndarray
    piston_velocity: np.ndarray
    piston_acceleration: np.ndarray
    cylinder_pressure: np.ndarray
    inter_ring_pressure: np.ndarray
    third_land_pressure: np.ndarray
    behind_ring_pressure: np.ndarray
    mass_flow: np.ndarray
    ring_groove_position: np.ndarray
    liner_temperature: np.ndarray
    viscosity: np.ndarray
    film_thickness: np.ndarray
    film_parameter: np.ndarray
    boundary_fraction: np.ndarray
    normal_load: np.ndarray
    asperity_load: np.ndarray
    hydrodynamic_friction: np.ndarray
    boundary_friction: np.ndarray
    friction_force: np.ndarray
    friction_power: np.ndarray
    speed_rpm: float
    peak_pressure: float
    imep: float
    gasflow_residual: float
    gasflow_cycles: int
    blowby: float
    bore: float
    ring_height: float
    ring_radial_width: float
    composite_roughness: float
    boundary_coefficient: float
    film_capped_samples: int
    friction_model: str = "thesis"

    @property
    def period(self) -> float:
        """Cycle duration 4 pi / omega [s]."""
        return CYCLE / crank_speed(self.speed_rpm)

    @property
    def ring_face_width(self) -> float:
        """Axial width of the ring's running face T_r [m] (same as ``ring_height``)."""
        return self.ring_height

    @property
    def mean_friction_force(self) -> float:
        """Cycle mean of |friction_force| [N]."""
        return float(np.mean(np.abs(self.friction_force)))

    @property
    def wear_friction_force(self) -> np.ndarray:
        """Friction whose work wears the ring [N].

        All of it under the thesis' rule (eq. 5.13); the asperity (boundary) part under load
        sharing: the film's shear carries no metal contact and wears nothing (as eq. 5.15
        takes the hydrodynamic film to wear nothing).
        """
        if self.friction_model == "load_sharing":
            return self.boundary_friction
        return self.friction_force

    @property
    def mean_friction_power(self) -> float:
        """Cycle mean friction power [W]."""
        return float(np.mean(self.friction_power))


def fire_ring_film(
    engine: DieselEngine,
    viscosity: np.ndarray,
    velocity: np.ndarray,
    p_top: np.ndarray,
    gas: GasFlowResult,
    motion: RingMotion,
    dt: float,
) -> FilmResult:
    """Oil film under the fire ring over the cycle (MSU thesis eqs. 4.13-4.25).

    The gas above the ring is ``p_top`` (cylinder), below it the inter-ring pressure of
    ``gas`` and behind it the pressure set by the ring's groove ``motion``.
    """
    return solve_film(
        face=engine.face,
        viscosity=viscosity,
        velocity=velocity,
        p_top=p_top,
        p_bottom=gas.p2,
        p_back=motion.behind_pressure,
        dt=dt,
        cavitation_pressure=engine.cavitation_pressure,
        roughness=engine.friction.roughness,
        asperities=engine.asperities,
        cavitation=engine.cavitation,
        oil_supply=engine.oil_supply,
    )


def simulate_cycle(
    engine: DieselEngine,
    speed_rpm: float,
    *,
    combustion: WiebeCombustion | None = None,
    pressure_trace: tuple[np.ndarray, np.ndarray] | None = None,
    step: float = math.radians(0.5),
) -> CycleResult:
    """Simulate the fire ring over one cycle at ``speed_rpm``.

    Parameters
    ----------
    engine : DieselEngine
    speed_rpm : float
        Crank speed N [rev/min].
    combustion : WiebeCombustion, optional
        Synthetic cylinder pressure (e.g. ``fit_wiebe(...).combustion``).
    pressure_trace : (theta [rad], pressure [Pa]), optional
        Measured cylinder pressure over [0, 4 pi) instead (see ``read_pressure_trace``).
        Give exactly one of ``combustion`` and ``pressure_trace``.
    step : float
        Crank-angle step [rad] (0.5 degree); 4 pi / step must be an integer.
    """
    omega = crank_speed(speed_rpm)
    check_positive("step", step, "rad")
    n = round(CYCLE / step)
    if n < 8 or abs(n * step - CYCLE) > 1e-9 * CYCLE:
        raise InputError("step", step, "4 pi / step must be an integer >= 8 [rad]")
    if (combustion is None) == (pressure_trace is None):
        raise InputError(
            "pressure",
            "combustion/pressure_trace",
            "give exactly one of combustion and pressure_trace",
        )
    theta = np.arange(n + 1) * step
    dt = step / omega
    g = engine.crank
    if combustion is not None:
        p1 = synthetic_pressure(theta, g, combustion)
    else:
        p1 = trace_on_grid(pressure_trace[0], pressure_trace[1], theta)
    p1[-1] = p1[0]
    s = piston_position(theta, g)
    u = piston_velocity(theta, omega, g)
    acc = piston_acceleration(theta, omega, g)

    gas = periodic_gas_flow(p1, dt, engine.ring_pack)
    motion = fire_ring_motion(p1, gas.p2, acc, dt, engine.ring)
    temp = engine.liner.at(engine.ring_depth_at_tdc + s)
    mu = np.asarray(engine.oil.viscosity(engine.film_temperature.at(temp) - ZERO_CELSIUS))
    film = fire_ring_film(engine, mu, u, p1, gas, motion, dt)
    fr = engine.friction
    lam = fr.film_parameter(film.min_film_thickness)
    alpha = fr.boundary_fraction(lam)
    w_a = asperity_load(
        film.min_film_thickness,
        face=engine.face,
        roughness=fr.roughness,
        asperities=engine.asperities,
    )
    force, boundary = model_friction(
        engine.friction_model,
        friction=fr,
        film_parameter=lam,
        normal_load=film.normal_load,
        asperity_load=w_a,
        velocity=u,
        hydrodynamic_force=film.hydrodynamic_friction,
    )
    if not np.all(np.isfinite(force)):
        k = int(np.argmax(~np.isfinite(force)))
        raise SimulationError(
            f"friction force not finite at crank angle {theta[k]:.4f} rad "
            f"(film {film.min_film_thickness[k]:.3g} m)"
        )
    sl = slice(0, n)
    return CycleResult(
        crank_angle=theta[sl],
        time=theta[sl] / omega,
        piston_position=s[sl],
        piston_velocity=u[sl],
        piston_acceleration=acc[sl],
        cylinder_pressure=p1[sl],
        inter_ring_pressure=gas.p2[sl],
        third_land_pressure=gas.p3[sl],
        behind_ring_pressure=motion.behind_pressure[sl],
        mass_flow=gas.mass_flow[sl],
        ring_groove_position=motion.position[sl],
        liner_temperature=temp[sl],
        viscosity=mu[sl],
        film_thickness=film.min_film_thickness[sl],
        film_parameter=lam[sl],
        boundary_fraction=alpha[sl],
        normal_load=film.normal_load[sl],
        asperity_load=w_a[sl],
        hydrodynamic_friction=film.hydrodynamic_friction[sl],
        boundary_friction=boundary[sl],
        friction_force=force[sl],
        friction_power=-(force * u)[sl],
        speed_rpm=float(speed_rpm),
        peak_pressure=float(p1.max()),
        imep=imep(theta[sl], p1[sl], g),
        gasflow_residual=gas.residual,
        gasflow_cycles=gas.cycles,
        blowby=gas.blowby,
        bore=g.bore,
        ring_height=engine.face.height,
        ring_radial_width=engine.ring.radial_width,
        composite_roughness=fr.roughness,
        boundary_coefficient=fr.boundary_coefficient,
        film_capped_samples=film.capped_samples,
        friction_model=engine.friction_model,
    )


def model_friction(
    model: str,
    *,
    friction: MixedFriction,
    film_parameter: np.ndarray,
    normal_load: np.ndarray,
    asperity_load: np.ndarray,
    velocity: np.ndarray,
    hydrodynamic_force: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Friction force on the ring along +x [N] by ``model``: (total, boundary part).

    ``thesis``: boundary part alpha f_b F_n (-sign U); ``load_sharing``: f_b W_a (-sign U)
    (:mod:`wearlife.tribology.mixed_friction`).
    """
    if model == "thesis":
        total = friction.friction_force(film_parameter, normal_load, velocity, hydrodynamic_force)
        boundary = friction.friction_force(film_parameter, normal_load, velocity, 0.0)
        return total, boundary
    if model == "load_sharing":
        return load_sharing_friction(
            asperity_load=asperity_load,
            velocity=velocity,
            hydrodynamic_force=hydrodynamic_force,
            boundary_coefficient=friction.boundary_coefficient,
        )
    raise InputError("lubrication.friction_model", model, f"one of {FRICTION_MODELS}")


def with_friction_model(cycle: CycleResult, engine: DieselEngine, model: str) -> CycleResult:
    """The same cycle (same film) with the friction of another model; nothing is re-solved.

    The friction model does not enter the film balance, so both models share one film.
    """
    force, boundary = model_friction(
        model,
        friction=engine.friction,
        film_parameter=cycle.film_parameter,
        normal_load=cycle.normal_load,
        asperity_load=cycle.asperity_load,
        velocity=cycle.piston_velocity,
        hydrodynamic_force=cycle.hydrodynamic_friction,
    )
    return dataclasses.replace(
        cycle,
        friction_force=force,
        boundary_friction=boundary,
        friction_power=-force * cycle.piston_velocity,
        friction_model=model,
    )


def simulate_for_targets(
    engine: DieselEngine,
    speed_rpm: float,
    *,
    peak_pressure: float,
    imep_target: float,
    step: float = math.radians(0.5),
) -> CycleResult:
    """Fit the Wiebe combustion to (peak pressure, IMEP) [Pa] and simulate the cycle."""
    fit = fit_wiebe(engine.crank, peak_pressure=peak_pressure, imep_target=imep_target)
    return simulate_cycle(engine, speed_rpm, combustion=fit.combustion, step=step)
