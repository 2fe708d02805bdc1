"""Case-file tables shared by every case kind that can be swept over a scatter diagram.

A case kind joins the long-term and probabilistic life by including

* ``long_term: LongTermSection`` — operating window, base seed, where the scatter diagram is;
* ``reliability: ReliabilitySection | None`` — the uncertain inputs (``wearlife reliability``);
* a ``wear`` table with ``allowed_wear`` [m] and ``running_in_hours`` [h];

and registering its per-state model in :data:`wearlife.sweep.registry.STATE_MODELS`.
"""

from __future__ import annotations

from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from wearlife.config.base import FiniteFloat, Model, NonNegativeFloat, PositiveFloat, Probability

#: Largest ``seeds_per_state`` accepted (each seed is a full simulation of the state).
MAX_SEEDS_PER_STATE = 100
#: Largest time at which a failure probability is asked for [h] (about 1100 years).
MAX_TIME_HOURS = 1.0e7
#: Hard ceiling of Monte Carlo samples, also with ``mc_until_target`` [-].
MC_SAMPLE_CEILING = 50_000_000
#: Largest sample of the R(t) curve and of the surface's climate (memory: ~50 bytes each) [-].
MAX_CURVE_SAMPLES = 10_000_000
#: Inputs that are physical quantities >= 0 and may be given a normal distribution.
NONNEGATIVE_INPUTS = ("preload_pressure", "pressure_coefficient")
#: A normal input of a quantity >= 0 needs mean >= this many std (P(X < 0) <= 1.35e-3); it is
#: then truncated at 0, so that no sample is negative.
NORMAL_MIN_MEAN_OVER_STD = 3.0


class LongTermSection(Model):
    """``[long_term]``: which sea states the machine works in, seeds, the scatter diagram."""

    cut_in_hs: NonNegativeFloat = Field(
        0.0, description="below this Hs the machine does not operate: no sliding [m]"
    )
    survival_hs: PositiveFloat | None = Field(
        None,
        description="above this Hs the machine is in survival mode (what the seal sees there: "
        "survival_motion) [m]",
    )
    survival_motion: Literal["locked", "sliding"] = Field(
        "locked",
        description='seal in survival: "locked" (no sliding) or "sliding" at '
        "survival_sliding_speed and survival_contact_pressure, whose wear enters the life [-]",
    )
    survival_sliding_speed: PositiveFloat | None = Field(
        None, description='mean sliding speed of the seal in survival ("sliding") [m/s]'
    )
    survival_contact_pressure: PositiveFloat | None = Field(
        None, description='mean contact pressure of the seal in survival ("sliding") [Pa]'
    )
    infeasible_policy: Literal["operate", "survival"] = Field(
        "operate",
        description="an operating state whose control cannot meet its limits or whose sealed "
        'pressure exceeds seal_pressure_rating: "operate" (counted as simulated, listed and '
        'warned) or "survival" (moved to survival_motion) [-]',
    )
    seal_pressure_rating: PositiveFloat | None = Field(
        None,
        description="pressure rating of the seal, checked against every operating state's mean "
        "sealed pressure [Pa]",
    )
    water_depth: PositiveFloat | None = Field(
        None,
        description="water depth of the site, for the finite-depth energy flux of each state "
        "[m]; none: deep water",
    )
    state_duration: PositiveFloat = Field(
        10800.0,
        description="duration of a sea state, over which its extremes (end-stop contacts, "
        "largest heave and impact, end-stop energy) are estimated from the peaks of its "
        "records [s]",
    )
    seed: int = Field(
        12345, ge=0, description="base seed; each state's seed derives from it and its index [-]"
    )
    top_contributors: int = Field(
        10, ge=1, description="number of sea states listed in the damage table [-]"
    )
    scatter: str | None = Field(
        None, description="scatter diagram CSV, relative to the case file (or --scatter)"
    )
    period_kind: Literal["Tp", "Tz", "T1", "Te"] | None = Field(
        None, description="period kind of a count table whose corner cell does not name it"
    )
    joint_model: str | None = Field(
        None, description='joint Hs-Tp model TOML to discretise, or "example" (bundled) [-]'
    )
    hs_edges: list[FiniteFloat] | None = Field(
        None, description="Hs bin edges for the joint model [m]"
    )
    tp_edges: list[FiniteFloat] | None = Field(
        None, description="Tp bin edges for the joint model [s]"
    )
    min_probability: float = Field(
        0.0,
        ge=0.0,
        lt=1.0,
        description="sea states of lower probability are dropped and the rest renormalised "
        "(the dropped probability is reported as truncated) [-]",
    )
    seeds_per_state: int = Field(
        1,
        ge=1,
        le=MAX_SEEDS_PER_STATE,
        description="independent random-phase records simulated per sea state; their scatter "
        "enters the life as the phase_seed input [-]",
    )
    replicated_states: int | None = Field(
        None,
        ge=1,
        description="states that get seeds_per_state records: the largest contributors to the "
        "wear after a first one-seed pass; all operating states when absent [-]",
    )
    random_spacing: bool = Field(
        True,
        description="draw each wave frequency inside its bin in every swept state, so that no "
        "record repeats itself (cases whose [sea_state] has random_spacing) [-]",
    )

    @model_validator(mode="after")
    def _consistent(self) -> Self:
        if self.survival_hs is not None and not self.survival_hs > self.cut_in_hs:
            raise ValueError("survival_hs must be > cut_in_hs [m]")
        stated = (self.survival_sliding_speed, self.survival_contact_pressure)
        if self.survival_motion == "sliding":
            if self.survival_hs is None:
                raise ValueError('survival_motion = "sliding" needs survival_hs [m]')
            if None in stated:
                raise ValueError(
                    'survival_motion = "sliding" needs survival_sliding_speed > 0 [m/s] and '
                    "survival_contact_pressure > 0 [Pa]"
                )
        elif stated != (None, None):
            raise ValueError(
                "survival_sliding_speed and survival_contact_pressure need survival_motion = "
                '"sliding"'
            )
        if self.scatter is not None and self.joint_model is not None:
            raise ValueError("give either scatter [CSV] or joint_model, not both")
        if self.joint_model is not None and (self.hs_edges is None or self.tp_edges is None):
            raise ValueError("joint_model needs hs_edges [m] and tp_edges [s]")
        return self


class RandomVariable(Model):
    """One uncertain input of the life.

    ``fixed`` (value), ``normal`` (mean, std), ``lognormal`` (mean, cov) or ``uniform``
    (low, high), all in the unit of the quantity.
    """

    distribution: Literal["fixed", "normal", "lognormal", "uniform"] = Field(
        description="distribution family [-]"
    )
    value: FiniteFloat | None = Field(None, description="value of a fixed input [unit of input]")
    mean: FiniteFloat | None = Field(None, description="mean [unit of input]")
    std: PositiveFloat | None = Field(None, description="standard deviation [unit of input]")
    cov: PositiveFloat | None = Field(None, description="coefficient of variation std/mean [-]")
    low: FiniteFloat | None = Field(None, description="lower bound of a uniform [unit of input]")
    high: FiniteFloat | None = Field(None, description="upper bound of a uniform [unit of input]")

    @model_validator(mode="after")
    def _parameters(self) -> Self:
        need = {
            "fixed": ("value",),
            "normal": ("mean", "std"),
            "lognormal": ("mean", "cov"),
            "uniform": ("low", "high"),
        }[self.distribution]
        given = {
            k
            for k in ("value", "mean", "std", "cov", "low", "high")
            if getattr(self, k) is not None
        }
        if given != set(need):
            raise ValueError(f"a {self.distribution} input takes exactly {', '.join(need)}")
        if self.distribution == "lognormal" and not self.mean > 0:
            raise ValueError("a lognormal input needs mean > 0")
        if self.distribution == "uniform" and not self.high > self.low:
            raise ValueError("a uniform input needs high > low")
        return self

    @property
    def nominal(self) -> float:
        """The mean (or fixed value, or mid-range of a uniform)."""
        if self.distribution == "fixed":
            return float(self.value)
        if self.distribution == "uniform":
            return 0.5 * (self.low + self.high)
        return float(self.mean)


class WearRegimeSection(Model):
    """``[reliability.wear_regime]``: wear coefficient by lubrication regime (film parameter).

    :math:`K(\\lambda) = K\\,[\\alpha(\\lambda) + r\\,(1 - \\alpha(\\lambda))]` with the
    asperity share :math:`\\alpha` falling linearly from 1 at :math:`\\lambda_b` to 0 at
    :math:`\\lambda_h`, :math:`\\lambda = h/\\sigma` and the inverse-hydrodynamic film
    :math:`h = \\sqrt{8\\eta u/(9 w)}` (:mod:`wearlife.reliability.wear_regime`).
    """

    roughness: PositiveFloat = Field(
        description="composite rms roughness sigma of seal and bore [m]"
    )
    contact_width: PositiveFloat = Field(description="axial width b of the seal contact [m]")
    viscosity: PositiveFloat = Field(description="dynamic viscosity eta of the oil [Pa s]")
    pressure_gradient_factor: PositiveFloat = Field(
        2.0, description="w = factor * p / b, largest contact-pressure gradient [-]"
    )
    lambda_boundary: PositiveFloat = Field(
        1.0, description="film parameter at and below which the contact is boundary [-]"
    )
    lambda_full_film: PositiveFloat = Field(
        3.0, description="film parameter at and above which the film carries the load [-]"
    )
    full_film_ratio: float = Field(
        0.0, ge=0.0, le=1.0, description="K in full film over the boundary K [-]"
    )
    apply: bool = Field(
        False,
        description="true: the life uses K by regime (budget: effect of one boundary K); "
        "false: one boundary K (budget: effect of K by regime) [-]",
    )

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if not self.lambda_full_film > self.lambda_boundary:
            raise ValueError("lambda_full_film must be > lambda_boundary [-]")
        return self


def _fixed(value: float) -> RandomVariable:
    return RandomVariable(distribution="fixed", value=value)


class ReliabilitySection(Model):
    """``[reliability]``: uncertain inputs of the life and the reliability analysis settings.

    The long-term wear rate of a sample is
    :math:`\\dot h = \\phi\\,K \\sum_i q_i (p_{pre} + c\\,P_i)\\,v_i` with sea-state
    probabilities :math:`q_i`, sliding speeds :math:`v_i` and sealed pressures :math:`P_i`
    from the sweep; the life is :math:`T = \\Delta h / \\dot h + t_0`.
    """

    wear_coefficient: RandomVariable = Field(description="Archard K [m^2/N]")
    allowed_wear: RandomVariable = Field(description="allowed wear depth Delta h [m]")
    preload_pressure: RandomVariable = Field(
        description="contact pressure from the seal squeeze (preload) p_pre [Pa]"
    )
    pressure_coefficient: RandomVariable = Field(
        default_factory=lambda: _fixed(0.0),
        description="contact pressure per sealed pressure c [-]",
    )
    model_factor: RandomVariable = Field(
        default_factory=lambda: _fixed(1.0),
        description="model-uncertainty factor phi on the wear rate [-]",
    )
    times_hours: list[Annotated[float, Field(gt=0, le=MAX_TIME_HOURS)]] = Field(
        min_length=1,
        max_length=100,
        description=f"times t at which P(T_life < t) is computed by Monte Carlo and FORM, "
        f"in (0, {MAX_TIME_HOURS:g}] [h]",
    )
    target_reliability: Probability = Field(
        0.9, description="R at which the life is reported, in (0, 1) [-]"
    )
    samples: int = Field(
        20000, ge=100, le=MAX_CURVE_SAMPLES, description="samples for the curve R(t) [-]"
    )
    confidence: Probability = Field(0.95, description="confidence level of the bands [-]")
    mc_target_cov: PositiveFloat = Field(
        0.05,
        description="Monte Carlo stops once the coefficient of variation of P_f is below this [-]",
    )
    mc_max_samples: int = Field(
        200_000,
        ge=100,
        le=MC_SAMPLE_CEILING,
        description="Monte Carlo stops after this many samples at the latest (reported as "
        "unconverged when it stops there) [-]",
    )
    mc_until_target: bool = Field(
        False,
        description=f"continue the Monte Carlo past mc_max_samples until mc_target_cov, up to "
        f"{MC_SAMPLE_CEILING:g} samples [-]",
    )
    mc_block_size: int = Field(
        1000, ge=1, le=1_000_000, description="samples per Monte Carlo block [-]"
    )
    seed: int = Field(2024, ge=0, description="seed of the sampling [-]")
    response_surface: bool = Field(
        False,
        description="continuous climate: sample a response surface of v and P*v over (Hs, T) "
        "fitted to the sweep instead of the sweep's own states (exact) [-]",
    )
    response_surface_max_loo_error: PositiveFloat = Field(
        0.05,
        description="refuse a surface whose leave-one-out rms relative error is above this [-]",
    )
    response_surface_degree: int = Field(
        3, ge=1, le=5, description="total degree of the surface in (ln Hs, ln T) [-]"
    )
    response_surface_samples: int = Field(
        100_000,
        ge=100,
        le=MAX_CURVE_SAMPLES,
        description="sea states drawn from the climate for the surface [-]",
    )
    wear_regime: WearRegimeSection | None = Field(
        None, description="wear coefficient by lubrication regime instead of one boundary K"
    )
    maintenance_failure_probability: Probability | None = Field(
        None,
        description="target P(failure before replacement) for the replacement interval [-]",
    )
    service_interval_hours: Annotated[float, Field(gt=0, le=MAX_TIME_HOURS)] | None = Field(
        None, description="service interval at which P(failure) is reported [h]"
    )

    @model_validator(mode="after")
    def _positive_inputs(self) -> Self:
        for name in ("wear_coefficient", "allowed_wear", "model_factor"):
            rv: RandomVariable = getattr(self, name)
            low = rv.value if rv.distribution == "fixed" else rv.low
            if rv.distribution in ("fixed", "uniform") and not (low is not None and low > 0):
                raise ValueError(f"{name} must be > 0")
            if rv.distribution == "normal":
                raise ValueError(f"{name} must stay > 0: use lognormal or uniform, not normal")
        for name in NONNEGATIVE_INPUTS:
            rv = getattr(self, name)
            if rv.distribution == "normal" and rv.mean < NORMAL_MIN_MEAN_OVER_STD * rv.std:
                raise ValueError(
                    f"{name}: a normal input of a quantity >= 0 needs mean >= "
                    f"{NORMAL_MIN_MEAN_OVER_STD:g} std (it is truncated at 0); use lognormal"
                )
            low = {"fixed": rv.value, "uniform": rv.low}.get(rv.distribution, 0.0)
            if low < 0:
                raise ValueError(f"{name} must be >= 0")
        return self


__all__ = ["LongTermSection", "RandomVariable", "ReliabilitySection", "WearRegimeSection"]
