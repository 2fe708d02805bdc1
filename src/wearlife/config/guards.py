"""Plausibility and resolution guards on a validated case, and its cost estimate.

The schemas check each field on its own (type, sign, range); the guards check what only the
whole case shows, before any work:

* **magnitudes**: every number of a case file is SI, so a magnitude outside
  [:data:`TINY`, :data:`HUGE`] (1e-100, 1e100) is a unit slip or a typo, never a physical
  value, and would overflow or underflow in the models (Hs = 1e308, K = 1e-320);
* **plausible ranges** of the sea state and the buoy (:data:`RANGES`): significant wave height,
  wave periods, hemisphere radius, Archard coefficient;
* **typical ranges** (:data:`TYPICAL`): a contact pressure, allowed wear, wear coefficient,
  sliding speed, wave height or period far outside what the quantity is in practice is
  used, with a warning naming the unit the number would make sense in (6 for a pressure in
  Pa reads as MPa);
* **time resolution**: a time step must resolve the highest frequency of the synthesised wave
  spectrum, omega_max: with the shortest wave period T_min = 2 pi / omega_max, integrator steps
  (``solver.dt``, ``solver.excitation_dt``) must satisfy dt <= T_min / 20 and output samples
  (``solver.output_dt``, the ``linear_buoy`` realisation's ``spectrum.time_step``)
  dt <= T_min / 10. Twenty steps per period keep the phase error of RK4/BDF2 and of the linear
  interpolation of the excitation below 1 % of a period (interpolation error (pi/20)^2 / 2 =
  1.2 % of the amplitude); ten samples per period locate the turning points of the motion
  within 1/20 of a period. A step longer than the wave period gives numbers with no meaning
  (life 59 619 h instead of 3718 h at dt = 20 s);
* **integers are integers**: ``n_harmonics = 1e7`` is refused, not read as 10 000 000;
* **breaking limit** of a regular wave: its steepness H / L, with the deep-water wavelength
  L = g T^2 / (2 pi), must not exceed Michell's limit 1/7 (0.142; J. H. Michell, "The highest
  waves in water", Phil. Mag. 1893) — a steeper wave breaks and linear wave theory, on which
  every excitation model here rests, does not describe it;
* **resonance of a linear buoy** with constant coefficients (:func:`check_resonance`): the
  half-power width of the heave resonance, Delta omega = (B + B_pto) / (M + m_a), must span
  at least :data:`GRID_STEPS_PER_RESONANCE` steps of the frequency grid when the natural
  frequency omega_n = sqrt(C / (M + m_a)) lies on it (a spectral sum of a narrower peak
  depends on where the grid points fall: 8 % at one step per width, 0.3 % at two); without
  damping the response at resonance is unbounded and the life is not defined;
* **sea states of a scatter diagram** (:func:`check_sea_states`) obey the same ranges of Hs
  and period as a case file's sea state.

:func:`estimate_cost` gives the memory and time a case needs from its size (time steps,
output samples, harmonics) and, for a WEC case, from its machine (body DOFs and the cost each
component class declares, :func:`machine_parts`); :func:`check_cost` refuses a case above
:data:`MEMORY_FRACTION` of the machine's memory or :data:`TIME_LIMIT_S` of estimated run time
unless the user passes ``--force``.
"""

from __future__ import annotations

import math
import os
import typing
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel, ValidationInfo

from wearlife.constants import G
from wearlife.errors import InputError

TINY = 1e-100
HUGE = 1e100
#: Fraction of the machine's physical memory above which a case is refused.
MEMORY_FRACTION = 0.5
#: Estimated run time [s] above which a case is refused (one day).
TIME_LIMIT_S = 86400.0
#: Steps per shortest wave period of an integrator step, and of an output sample.
STEPS_PER_PERIOD = 20
SAMPLES_PER_PERIOD = 10
#: Grid steps per half-power width of a linear buoy's resonance (see :func:`check_resonance`).
GRID_STEPS_PER_RESONANCE = 2
#: Michell's breaking limit of the steepness H / L of a regular wave in deep water.
BREAKING_STEEPNESS = 1.0 / 7.0

#: (field name, low, high, unit): plausible ranges, wherever the field appears in a case.
RANGES: tuple[tuple[str, float, float, str], ...] = (
    ("Hs", 0.01, 30.0, "m"),
    ("hs", 0.01, 30.0, "m"),
    ("T2", 0.5, 40.0, "s"),
    ("Tp", 0.5, 40.0, "s"),
    ("period", 0.5, 40.0, "s"),
    ("radius", 0.1, 100.0, "m"),
    ("wear_coefficient", 1e-30, 1e-6, "m^2/N"),
)

#: (field name, low, high, unit, hint below, hint above): where the quantity lies in practice
#: (seal contact pressures 0.01-500 MPa; allowed wear depths 0.1 um-10 mm; dimensional Archard
#: coefficients of lubricated to severe dry wear 1e-21-1e-12 m^2/N, Yang, Hals & Moan use
#: 1e-17; sliding speeds of seals 10 um/s-30 m/s; sea states of wave-energy sites). A number
#: outside is accepted with a warning that says which unit it would make sense in.
TYPICAL: tuple[tuple[str, float, float, str, str, str], ...] = (
    (
        "contact_pressure",
        1e4,
        5e8,
        "Pa",
        "a number this small reads as MPa or bar: 6 MPa is 6e6 Pa",
        "check the unit (1 GPa = 1e9 Pa)",
    ),
    (
        "allowed_wear",
        1e-7,
        1e-2,
        "m",
        "check the unit (1 um = 1e-6 m)",
        "a number this large reads as mm: 0.2 mm is 2e-4 m",
    ),
    (
        "wear_coefficient",
        1e-21,
        1e-12,
        "m^2/N",
        "check the unit (1 mm^3/(N m) = 1e-9 m^2/N)",
        "a dimensionless Archard coefficient k is K = k / hardness [Pa]; 1 mm^3/(N m) = 1e-9 m^2/N",
    ),
    (
        "sliding_speed",
        1e-5,
        30.0,
        "m/s",
        "check the unit (1 um/s = 1e-6 m/s)",
        "a number this large reads as mm/s: 200 mm/s is 0.2 m/s",
    ),
    ("Hs", 0.1, 20.0, "m", "a number this small reads as cm or a height ratio", "check the unit"),
    ("hs", 0.1, 20.0, "m", "a number this small reads as cm or a height ratio", "check the unit"),
    ("T2", 2.0, 25.0, "s", "wave periods at sea are seconds long", "check the unit"),
    ("Tp", 2.0, 25.0, "s", "wave periods at sea are seconds long", "check the unit"),
    ("period", 1.0, 25.0, "s", "wave periods at sea are seconds long", "check the unit"),
)


class ImplausibleInputWarning(UserWarning):
    """An input far outside what its quantity is in practice (likely a unit slip)."""


#: Cost model of a WEC run, following its machine: one integrator step costs
#: SECONDS_PER_DOF_STEP per body DOF (its motion and radiation states, the solver's Newton
#: iteration on them) plus, per component, its declared share of a step in those units
#: (``cost.step`` of the component class, :class:`wearlife.wec.component.StepCost`: 0 for a
#: state-free force, 3 for a hydraulic circuit). CPU per BDF2 step of the core measured by
#: ``benchmarks/cost_model.py`` (best of 3, 2-core machine shared at load 5-10, 2026-12-20):
#: 0.68e-6 s (``wec_linear``, 1 DOF, linear PTO), 0.94e-6 s (``oswec_linear``, 1 DOF, rotary
#: PTO), 1.9e-6 s and 2.1e-6 s (``rm3_linear``, ``rm3_direct_drive``: 2 DOFs, a linear PTO or
#: generator), so about 1e-6 s per DOF; 2.7e-6 s (the bundled ``wec_sphere``, 1 DOF and a
#: hydraulic PTO), 4.4e-6 s (``rm3_hydraulic``, 2 DOFs and a hydraulic PTO: the circuit
#: 2.5e-6 s, 2.6 DOF steps), 7.9e-6 s (``oswec_hydraulic``, 1 DOF and two hydraulic
#: cylinders: 3.5e-6 s, 3.7 DOF steps each). SECONDS_PER_DOF_STEP is 2.5 times the 1e-6 s of
#: a DOF, for the wall time of a shared machine: the estimates are 2.2-3.7 times the measured
#: CPU, on the long side, and the bundled case's 1 + 3 DOF steps are the 1e-5 s per step it
#: was estimated at when the model was keyed by case kind.
SECONDS_PER_DOF_STEP = 2.5e-6
SECONDS_PER_HARMONIC_SAMPLE = 5.0e-9
#: float64 columns a WEC run keeps per output sample for each body DOF (its outputs,
#: radiation states and energies: 17-18 in the examples above), besides each component's
#: ``cost.columns``; each column is held three times (solver output, dataset, file).
COLUMNS_PER_DOF = 18
BYTES_PER_COLUMN = 8 * 3
#: Bytes per sample of a ``linear_buoy`` realisation (about 12 columns).
BYTES_PER_LINEAR_SAMPLE = 12 * 8 * 3
#: Cost of the ``diesel`` kind per crank-angle step: [s] per step of one cycle solution (one
#: speed; the wear feedback solves each speed again at feedback_crown_steps + 1 worn depths)
#: and [bytes] per step per speed kept for the output. Timing ``wearlife run
#: examples/diesel_12l.toml`` at 1440, 5760 and 23040 steps per cycle on a shared 2-core
#: machine gave 7-10 ms of wall time per step for its 4 speeds x 18 cycle solutions
#: (1.0e-4-1.4e-4 s each) and 1.2-1.9 kB per step per speed of peak memory; the constants are
#: about twice that.
SECONDS_PER_DIESEL_STEP = 3.0e-4
BYTES_PER_DIESEL_STEP = 4.0e3


def strict_integer(model: type[BaseModel], value: Any, info: ValidationInfo) -> Any:
    """Refuse a decimal number for an integer field (pydantic would accept 1e7 as 10000000)."""
    field = model.model_fields.get(info.field_name or "")
    if field is None or not isinstance(value, float):
        return value
    annotation = field.annotation
    if annotation is int or (
        int in typing.get_args(annotation) and float not in typing.get_args(annotation)
    ):
        raise ValueError("must be an integer (write it without a decimal point or exponent)")
    return value


def check_case(kind: str, config: BaseModel) -> None:
    """Run the magnitude, range and time-resolution guards on a validated case.

    Raises
    ------
    InputError
        Naming the first field that fails, its value and what is allowed.
    """
    for path, value in _numbers(config):
        check_plausible(path, value)
    if kind == "linear_buoy":
        check_resonance(config)
    sea = getattr(config, "sea_state", None)
    if getattr(sea, "kind", None) == "regular" and sea.height is not None and sea.period:
        check_steepness("sea_state.height", sea.height, sea.period)
    for path, value, limit in _time_steps(kind, config):
        if value > limit:
            raise InputError(
                path,
                value,
                f"must be <= {limit:.4g} s to resolve the highest wave frequency "
                f"(T_min / {_per_period(path)} with T_min = 2 pi / omega_max)",
            )


def check_plausible(path: str, value: float) -> float:
    """Refuse a magnitude outside [TINY, HUGE] and a value outside its :data:`RANGES` entry.

    ``path`` is the field's dotted path or option (``sea_state.Hs``, ``--wear-coefficient``);
    its last word (dashes read as underscores) selects the range.
    """
    magnitude = abs(value)
    if magnitude != 0.0 and not TINY <= magnitude <= HUGE:
        raise InputError(
            path, value, f"magnitude outside [{TINY:g}, {HUGE:g}]: inputs are in SI units"
        )
    name = path.rsplit(".", 1)[-1].lstrip("-").replace("-", "_")
    for field, low, high, unit in RANGES:
        if name == field and not low <= value <= high:
            raise InputError(path, value, f"must lie in [{low:g}, {high:g}] {unit}")
    warn_implausible(path, value)
    return value


def warn_implausible(path: str, value: float) -> None:
    """Warn (:class:`ImplausibleInputWarning`) for a value outside its :data:`TYPICAL` range.

    The value is still used: a warning, not a refusal. ``path`` selects the range as in
    :func:`check_plausible`.
    """
    name = path.rsplit(".", 1)[-1].lstrip("-").replace("-", "_")
    for field, low, high, unit, below, above in TYPICAL:
        if name == field and math.isfinite(value) and not low <= value <= high:
            side = "below" if value < low else "above"
            warnings.warn(
                f"{path} = {value:g} {unit} is {side} the {low:g}-{high:g} {unit} this quantity "
                f"has in practice: {below if value < low else above}; used as given",
                ImplausibleInputWarning,
                stacklevel=2,
            )


def check_steepness(path: str, height: float, period: float) -> float:
    """Refuse a regular wave steeper than the breaking limit: H / L <= 1/7, L = g T^2 / (2 pi).

    Deep-water wavelength (the longest for the period, so the test is the most lenient one);
    Michell, "The highest waves in water", Phil. Mag. 1893.
    """
    wavelength = G * period**2 / (2.0 * math.pi)
    if height / wavelength > BREAKING_STEEPNESS:
        raise InputError(
            path,
            height,
            f"gives the steepness H/L = {height / wavelength:.3g} at T = {period:g} s "
            f"(L = {wavelength:.4g} m); a wave breaks above H/L = 1/7, so H must be "
            f"<= {BREAKING_STEEPNESS * wavelength:.4g} m",
        )
    return height


def check_resonance(config: Any) -> None:
    """Refuse an undamped, or an unresolved, heave resonance of a ``linear_buoy`` case.

    With constant coefficients the heave response is that of a linear oscillator,
    H(omega) = 1 / (C - (M + m_a) omega^2 + i (B + B_pto) omega), whose resonance at
    omega_n = sqrt(C / (M + m_a)) has the half-power width Delta omega = (B + B_pto) / (M + m_a).
    When omega_n lies in the range of the frequency grid: without damping the response
    variance, an integral of |H|^2 S over omega, diverges at omega_n; with a width narrower
    than :data:`GRID_STEPS_PER_RESONANCE` steps of the frequency grid, its sum on the grid
    depends on the grid. (The shipped hemisphere table, ``radius``,
    has its own frequency-dependent radiation damping and is not checked.)
    """
    buoy, spectrum = config.buoy, config.spectrum
    if buoy.radius is not None:
        return
    damping = buoy.radiation_damping + buoy.pto_damping
    inertia = buoy.mass + buoy.added_mass
    omega_n = math.sqrt(buoy.stiffness / inertia)
    if not spectrum.omega_min <= omega_n <= spectrum.omega_max:
        return  # a resonance off the sea's frequency grid (a stiff buoy that follows the surface)
    if damping == 0.0:
        raise InputError(
            "buoy.pto_damping",
            buoy.pto_damping,
            f"with buoy.radiation_damping = 0 the heave resonance at omega_n = {omega_n:.4g} "
            "rad/s is undamped: its response is unbounded and the life is not defined; give "
            "a damping > 0 [N s/m]",
        )
    step = (spectrum.omega_max - spectrum.omega_min) / (spectrum.n_omega - 1)
    width = damping / inertia
    if width < GRID_STEPS_PER_RESONANCE * step:
        needed = (
            math.ceil(GRID_STEPS_PER_RESONANCE * (spectrum.omega_max - spectrum.omega_min) / width)
            + 1
        )
        raise InputError(
            "spectrum.n_omega",
            spectrum.n_omega,
            f"the heave resonance at {omega_n:.4g} rad/s has the half-power width "
            f"{width:.3g} rad/s (damping {damping:.3g} N s/m), narrower than "
            f"{GRID_STEPS_PER_RESONANCE} grid steps of {step:.3g} rad/s: the result would "
            f"depend on the grid; use n_omega >= {needed} or more damping",
        )


def check_sea_states(hs: Any, period: Any, source: str) -> None:
    """Refuse a scatter diagram state outside the ranges of a case file's Hs and period.

    ``source`` names the diagram in the error. Hs may be 0 (a calm bin); otherwise Hs and the
    period obey :data:`RANGES` (Hs <= 30 m, 0.5 s <= period <= 40 s).
    """
    limits = {field: (low, high, unit) for field, low, high, unit in RANGES}
    for i, (h, t) in enumerate(zip(hs, period, strict=True)):
        h, t = float(h), float(t)
        for name, value, low in (("Hs", h, 0.0), ("period", t, limits["period"][0])):
            high, unit = limits[name][1], limits[name][2]
            if not low <= value <= high:  # NaN fails too
                raise InputError(
                    f"scatter {source} state {i} {name}",
                    value,
                    f"must lie in [{low:g}, {high:g}] {unit}, as in a case file",
                )


def _per_period(path: str) -> int:
    return STEPS_PER_PERIOD if path.endswith(("solver.dt", "excitation_dt")) else SAMPLES_PER_PERIOD


def _time_steps(kind: str, config: BaseModel) -> Iterator[tuple[str, float, float]]:
    """(field path, step, largest allowed step) of every time step the case sets."""
    if kind in {"wec", "wec_linear", "wec_bodies"}:
        t_min = 2.0 * math.pi / config.sea_state.omega_max
        solver = config.solver
        yield "solver.dt", solver.dt, t_min / STEPS_PER_PERIOD
        if getattr(solver, "excitation_dt", None) is not None:
            yield "solver.excitation_dt", solver.excitation_dt, t_min / STEPS_PER_PERIOD
        yield "solver.output_dt", solver.output_dt, t_min / SAMPLES_PER_PERIOD
    elif kind == "linear_buoy" and config.spectrum.method == "realisation":
        t_min = 2.0 * math.pi / config.spectrum.omega_max
        yield "spectrum.time_step", config.spectrum.time_step, t_min / SAMPLES_PER_PERIOD


def _numbers(node: Any, prefix: str = "") -> Iterator[tuple[str, float]]:
    """(dotted path, value) of every float in a validated case (tuples and lists included)."""
    if isinstance(node, BaseModel):
        for name in type(node).model_fields:
            yield from _numbers(
                getattr(node, name), f"{prefix}{name}" if not prefix else f"{prefix}.{name}"
            )
    elif isinstance(node, list | tuple):
        for i, item in enumerate(node):
            yield from _numbers(item, f"{prefix}[{i}]")
    elif isinstance(node, float) and math.isfinite(node):
        yield prefix, node


@dataclass(frozen=True)
class Cost:
    """Estimated peak memory [bytes] and run time [s] of a case, and how they were counted."""

    memory_bytes: float
    seconds: float
    basis: str


def estimate_cost(
    kind: str, config: BaseModel, *, runs: int = 1, swept: bool = False
) -> Cost | None:
    """Memory and time of a case from its size; None for kinds without a cost model.

    Parameters
    ----------
    kind : str
        Case kind.
    config : pydantic model
        The validated case.
    runs : int
        Sea states run one after another (a sweep); memory is that of one run.
    swept : bool
        The runs are a sweep's sea states: each simulates ``[long_term] duration`` where the
        case sets one (``wec``, ``wec_bodies``).
    """
    if kind in {"wec", "wec_linear", "wec_bodies"}:
        sea = config.sea_state
        duration = sea.duration
        per_state = getattr(getattr(config, "long_term", None), "duration", None)
        if per_state is not None and (swept or runs > 1):
            duration = per_state
        steps = duration / config.solver.dt
        samples = duration / config.solver.output_dt
        synth = duration / (getattr(config.solver, "excitation_dt", None) or config.solver.dt)
        dofs = machine_dofs(config)
        parts = machine_parts(config)
        per_step = SECONDS_PER_DOF_STEP * (dofs + sum(c.cost.step for c in parts))
        columns = COLUMNS_PER_DOF * dofs + sum(c.cost.columns for c in parts)
        memory = samples * columns * BYTES_PER_COLUMN + synth * 8.0 * 4 + sea.n_harmonics * 8.0 * 8
        seconds = steps * per_step + synth * sea.n_harmonics * SECONDS_PER_HARMONIC_SAMPLE
        basis = (
            f"{steps:.3g} steps of {dofs} DOF(s) and {len(parts)} component(s), "
            f"{samples:.3g} output samples, {sea.n_harmonics} harmonics "
            f"x {synth:.3g} excitation samples"
        )
    elif kind == "diesel":
        steps = 4.0 * math.pi / config.simulation.crank_angle_step
        speeds = len(config.engine.speeds_rpm)
        wear = config.wear
        solutions = speeds * (1 + (wear.feedback_crown_steps + 1 if wear.feedback else 0))
        memory = steps * speeds * BYTES_PER_DIESEL_STEP
        seconds = steps * solutions * SECONDS_PER_DIESEL_STEP
        basis = f"{steps:.3g} crank-angle steps per cycle x {solutions} cycle solutions"
    elif kind == "linear_buoy" and config.spectrum.method == "realisation":
        spec = config.spectrum
        samples = spec.duration / spec.time_step
        memory = samples * BYTES_PER_LINEAR_SAMPLE + spec.n_omega * 8.0 * 8
        seconds = samples * spec.n_omega * SECONDS_PER_HARMONIC_SAMPLE
        basis = f"{samples:.3g} samples x {spec.n_omega} harmonics"
    else:
        return None
    return Cost(memory_bytes=memory, seconds=seconds * runs, basis=basis)


def machine_dofs(config: BaseModel) -> int:
    """Body DOFs of a WEC case: those of its ``[[bodies]]``, else its one buoy's heave."""
    bodies = getattr(config, "bodies", None)
    return 1 if not bodies else sum(len(b.dofs) for b in bodies)


def machine_parts(config: BaseModel) -> list[type]:
    """The component classes of the machine a WEC case file describes, before it is built.

    Its ``[[components]]`` (by ``type``, :data:`wearlife.wec.registry.COMPONENTS`), and the
    components its tables stand for: ``[pto]`` (a hydraulic PTO where it has a cylinder or
    ``kind = "hydraulic"``, else a linear one), a ``[buoy]`` drag, ``[end_stops]`` and the
    nonlinear hydrostatics of ``[buoy] hydrostatics = "nonlinear"``.
    """
    from wearlife.wec.end_stops import EndStopsComponent
    from wearlife.wec.forces import LinearPTO, QuadraticDrag
    from wearlife.wec.hydraulic_pto import HydraulicPTO
    from wearlife.wec.hydrostatics import SphereHydrostatics
    from wearlife.wec.registry import COMPONENTS

    parts: list[type] = []
    pto = getattr(config, "pto", None)
    if pto is not None:
        hydraulic = (
            getattr(pto, "cylinder", None) is not None or getattr(pto, "kind", "") == "hydraulic"
        )
        parts.append(HydraulicPTO if hydraulic else LinearPTO)
    buoy = getattr(config, "buoy", None)
    if hasattr(buoy, "drag_factor"):
        parts.append(QuadraticDrag)
    if getattr(buoy, "hydrostatics", None) == "nonlinear":
        parts.append(SphereHydrostatics)
    if getattr(config, "end_stops", None) is not None:
        parts.append(EndStopsComponent)
    for c in getattr(config, "components", None) or ():
        parts.append(COMPONENTS[c["type"] if isinstance(c, dict) else c.type])
    return parts


def machine_memory() -> float:
    """Physical memory of this machine [bytes] (``os.sysconf``), or inf where unknown."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return math.inf


def check_cost(
    kind: str,
    config: BaseModel,
    *,
    runs: int = 1,
    concurrent: int = 1,
    force: bool = False,
    swept: bool = False,
) -> None:
    """Refuse a case whose estimated memory or time is beyond the machine (unless ``force``).

    ``runs`` sea states run in total, ``concurrent`` of them at once (a sweep's workers): the
    memory is that of ``concurrent`` runs, the time that of ``runs / concurrent``.

    Raises
    ------
    InputError
        With the estimate, the limit and the override flag.
    """
    cost = estimate_cost(kind, config, runs=runs, swept=swept)
    if cost is None or force:
        return
    at_once = max(1, min(concurrent, runs))
    cost = Cost(cost.memory_bytes * at_once, cost.seconds / at_once, cost.basis)
    memory = machine_memory()
    if cost.memory_bytes > MEMORY_FRACTION * memory:
        raise InputError(
            "case size",
            cost.basis,
            f"needs about {cost.memory_bytes / 2**30:.3g} GiB, more than "
            f"{MEMORY_FRACTION:.0%} of this machine's {memory / 2**30:.3g} GiB; reduce it or "
            "pass --force",
        )
    if cost.seconds > TIME_LIMIT_S:
        raise InputError(
            "case size",
            cost.basis,
            f"needs about {cost.seconds / 3600:.3g} h of computing, more than "
            f"{TIME_LIMIT_S / 3600:g} h; reduce it or pass --force",
        )
