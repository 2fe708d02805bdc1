"""Probabilistic long-term life with uncertain inputs: Monte Carlo, FORM and R(t) (openturns).

Yang, Hals & Moan's conclusions ask for the uncertain parameters (K, p, limits) to be treated
probabilistically. With the sweep's per-state sliding speeds :math:`v_i` and sealed pressures
:math:`P_i` (probabilities :math:`q_i`), the contact pressure of state :math:`i` is
:math:`p_i = p_{pre} + c P_i` and the long-term wear rate and life of one set of inputs
:math:`X = (K, \\Delta h, p_{pre}, c, \\phi)` are

.. math:: \\dot h(X) = \\phi K \\left(p_{pre} V_1 + c\\, V_2\\right), \\qquad
          V_1 = \\sum_i q_i v_i, \\quad V_2 = \\sum_i q_i P_i v_i ,

.. math:: T(X) = \\frac{\\Delta h}{\\dot h(X)} + t_0 .

With ``phase_seed`` (the sweep has several random-phase records per state,
:mod:`wearlife.reliability.aggregation`) the wear rate carries one more factor
:math:`\\psi \\sim N(1, \\mathrm{se}(W)/W)`, the estimation error of the sums.

Inputs of quantities that cannot be negative (``preload_pressure``, ``pressure_coefficient``,
``phase_seed``) given a normal distribution are truncated at 0; the case file refuses a normal
of mean < 3 std for them (:data:`wearlife.config.long_term.NORMAL_MIN_MEAN_OVER_STD`), so the
truncation removes at most 0.135 % of the mass.

For each user time :math:`t` the failure probability :math:`P_f(t) = P(T < t)` is estimated

* by crude Monte Carlo (``openturns.ProbabilitySimulationAlgorithm``) that stops once the
  estimate's coefficient of variation :math:`\\sqrt{(1-P_f)/(N P_f)}` falls below the target
  or after ``mc_max_samples`` (reported as not converged; with ``mc_until_target`` it goes
  on up to :data:`wearlife.config.long_term.MC_SAMPLE_CEILING`), and
* by FORM (``openturns.FORM``): design point :math:`u^*` in standard space, the signed index
  :math:`\\beta = \\pm|u^*|` (negative when the median inputs already fail, so that always
  :math:`P_f \\approx \\Phi(-\\beta)`) and importance factors
  :math:`\\alpha_i^2 = (u_i^*/|u^*|)^2`. The optimiser is bounded in calls and wall time and
  its design point is checked to lie on the limit state; a FORM that misses is reported as not
  converged, never as a number.

openturns is the optional extra ``reliability``; it is imported on first use.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import stats as sps
from scipy.optimize import brentq

from wearlife.config.long_term import (
    MC_SAMPLE_CEILING,
    NONNEGATIVE_INPUTS,
    RandomVariable,
    ReliabilitySection,
)
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_nonnegative

#: The uncertain inputs, in the order of the input vector X.
INPUTS: tuple[str, ...] = (
    "wear_coefficient",
    "allowed_wear",
    "preload_pressure",
    "pressure_coefficient",
    "model_factor",
)
#: All inputs of the life function: :data:`INPUTS` and the phase-seed factor on the wear rate.
ALL_INPUTS: tuple[str, ...] = (*INPUTS, "phase_seed")
#: FORM optimiser limits: calls, wall time [s], and the largest |ln T(x*) - ln t| accepted.
FORM_MAX_CALLS = 2000
FORM_MAX_SECONDS = 10.0
FORM_TOLERANCE = 1e-4


def import_openturns() -> Any:
    """``openturns``, or an ImportError naming the extra to install."""
    try:
        import openturns
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ImportError(
            "probabilistic life needs openturns: pip install 'wearlife[reliability]'"
        ) from exc
    return openturns


@dataclass(frozen=True, kw_only=True)
class LifeFunction:
    """The life :math:`T(X)` [h] of the module docstring for the sweep's aggregates.

    Attributes
    ----------
    sliding : float
        :math:`V_1 = \\sum_i q_i v_i` [m/s].
    sealed_sliding : float
        :math:`V_2 = \\sum_i q_i P_i v_i` [Pa m/s].
    running_in_time : float
        :math:`t_0` [s].
    phase_seed_cov : float
        c.o.v. of the phase-seed factor :math:`\\psi` (0: no scatter known).
    """

    sliding: float
    sealed_sliding: float
    running_in_time: float = 0.0
    phase_seed_cov: float = 0.0

    def __post_init__(self) -> None:
        check_nonnegative("phase_seed_cov", self.phase_seed_cov)
        check_nonnegative("sliding", self.sliding, "m/s")
        check_nonnegative("sealed_sliding", self.sealed_sliding, "Pa m/s")
        check_nonnegative("running_in_time", self.running_in_time, "s")
        if not (self.sliding > 0.0 or self.sealed_sliding > 0.0):
            raise InputError("sweep", "no sliding", "no sea state wears the seal")

    def wear_rate(self, x: np.ndarray) -> np.ndarray:
        """:math:`\\dot h(X)` [m/s] for rows ``x`` in the order of :data:`INPUTS`.

        A sixth column, when present, is the phase-seed factor :math:`\\psi`.
        """
        x = np.atleast_2d(np.asarray(x, dtype=float))
        k, _, p_pre, c, phi = x[:, :5].T
        psi = x[:, 5] if x.shape[1] > 5 else 1.0
        return psi * phi * k * (p_pre * self.sliding + c * self.sealed_sliding)

    def hours(self, x: np.ndarray) -> np.ndarray:
        """:math:`T(X)` [h] for rows ``x``; a non-positive wear rate gives an infinite life."""
        x = np.atleast_2d(np.asarray(x, dtype=float))
        rate = self.wear_rate(x)
        with np.errstate(divide="ignore"):
            seconds = np.where(rate > 0.0, x[:, 1] / rate, np.inf) + self.running_in_time
        return seconds / SECONDS_PER_HOUR


def ot_distribution(ot: Any, rv: RandomVariable, nonnegative: bool = False) -> Any:
    """The openturns distribution of a (non-fixed) random input.

    A normal is truncated at 0 when ``nonnegative``.
    """
    if rv.distribution == "normal":
        normal = ot.Normal(rv.mean, rv.std)
        if nonnegative:
            return ot.TruncatedDistribution(normal, 0.0, ot.TruncatedDistribution.LOWER)
        return normal
    if rv.distribution == "lognormal":
        return ot.LogNormalMuSigma(rv.mean, rv.mean * rv.cov, 0.0).getDistribution()
    if rv.distribution == "uniform":
        return ot.Uniform(rv.low, rv.high)
    raise InputError("distribution", rv.distribution, "a fixed input has no distribution")


@dataclass(frozen=True)
class _Problem:
    ot: Any
    names: list[str]  # random inputs
    distribution: Any  # their joint (independent) distribution
    function: Any  # ot function of the random inputs -> ln(life [h])
    vector: Any  # ot random vector of ln(life [h])
    full: Any  # random-input rows -> full rows in the order of ALL_INPUTS
    log_life: Any  # one random-input point -> [ln(life [h])]


def input_variables(life: LifeFunction, spec: ReliabilitySection) -> dict[str, RandomVariable]:
    """The random inputs of :data:`ALL_INPUTS`: the spec's and the phase-seed factor."""
    rvs = {name: getattr(spec, name) for name in INPUTS}
    rvs["phase_seed"] = (
        RandomVariable(distribution="normal", mean=1.0, std=life.phase_seed_cov)
        if life.phase_seed_cov > 0.0
        else RandomVariable(distribution="fixed", value=1.0)
    )
    return rvs


def _problem(life: LifeFunction, spec: ReliabilitySection) -> _Problem:
    ot = import_openturns()
    rvs = input_variables(life, spec)
    names = [n for n in ALL_INPUTS if rvs[n].distribution != "fixed"]
    if not names:
        raise InputError("reliability", "all inputs fixed", "make at least one input random")
    fixed = np.array([rvs[n].nominal for n in ALL_INPUTS])
    where = [ALL_INPUTS.index(n) for n in names]

    def full(sample: np.ndarray) -> np.ndarray:
        x = np.tile(fixed, (sample.shape[0], 1))
        x[:, where] = sample
        return x

    # the limit state is written in ln T so that its values are O(1) for the optimiser
    def log_life_sample(sample: Any) -> Any:
        return np.log(life.hours(full(np.asarray(sample, dtype=float))))[:, None]

    def log_life_point(point: Any) -> list[float]:
        return [float(np.log(life.hours(full(np.asarray(point, dtype=float)[None, :]))[0]))]

    function = ot.PythonFunction(len(names), 1, func=log_life_point, func_sample=log_life_sample)
    function.setInputDescription(names)
    function.setOutputDescription(["ln_life_hours"])
    nonnegative = (*NONNEGATIVE_INPUTS, "phase_seed")
    distribution = ot.JointDistribution(
        [ot_distribution(ot, rvs[n], n in nonnegative) for n in names]
    )
    distribution.setDescription(names)
    vector = ot.CompositeRandomVector(function, ot.RandomVector(distribution))
    return _Problem(
        ot=ot,
        names=names,
        distribution=distribution,
        function=function,
        vector=vector,
        full=full,
        log_life=log_life_point,
    )


def monte_carlo(problem: _Problem, t_hours: float, spec: ReliabilitySection) -> dict:
    """Crude Monte Carlo estimate of :math:`P(T < t)` with the stopping rule of the spec."""
    ot = problem.ot
    ot.RandomGenerator.SetSeed(int(spec.seed))
    event = ot.ThresholdEvent(problem.vector, ot.Less(), float(np.log(t_hours)))
    algo = ot.ProbabilitySimulationAlgorithm(event, ot.MonteCarloExperiment())
    cap = MC_SAMPLE_CEILING if spec.mc_until_target else spec.mc_max_samples
    block = int(spec.mc_block_size)
    if spec.mc_until_target:  # fewer, larger blocks past the usual cap
        block = max(block, 10_000)
    algo.setBlockSize(block)
    algo.setMaximumOuterSampling(max(1, cap // block))
    algo.setMaximumCoefficientOfVariation(float(spec.mc_target_cov))
    algo.run()
    res = algo.getResult()
    p = float(res.getProbabilityEstimate())
    cov = float(res.getCoefficientOfVariation()) if p > 0.0 else float("inf")
    half = float(sps.norm.ppf(0.5 + spec.confidence / 2.0)) * float(res.getStandardDeviation())
    samples = int(res.getOuterSampling() * res.getBlockSize())
    converged = bool(cov <= spec.mc_target_cov)
    return {
        "probability": p,
        "coefficient_of_variation": cov if np.isfinite(cov) else None,
        "confidence_interval": [max(0.0, p - half), min(1.0, p + half)],
        "samples": samples,
        "converged": converged,
        "cap_reached": bool(not converged and samples >= (cap // block) * block),
        "sample_cap": int((cap // block) * block),
    }


def form(problem: _Problem, t_hours: float) -> dict:
    """FORM estimate of :math:`P(T < t)`: signed :math:`\\beta`, design point, importances.

    ``converged`` is False (and the numbers None) when the bounded optimiser's design point is
    not on the limit state :math:`\\ln T(x) = \\ln t` within :data:`FORM_TOLERANCE`.
    """
    ot = problem.ot
    level = float(np.log(t_hours))
    event = ot.ThresholdEvent(problem.vector, ot.Less(), level)
    solver = ot.Cobyla()
    solver.setMaximumCallsNumber(FORM_MAX_CALLS)
    solver.setMaximumTimeDuration(FORM_MAX_SECONDS)
    solver.setMaximumAbsoluteError(1e-8)
    solver.setMaximumConstraintError(1e-7)
    solver.setStartingPoint(problem.distribution.getMean())  # physical space
    algo = ot.FORM(solver, event)
    failed = {
        "probability": None,
        "beta": None,
        "converged": False,
        "design_point": None,
        "design_point_standard": None,
        "importance_factors": None,
    }
    try:
        algo.run()
    except (RuntimeError, TypeError):  # a failed optimisation: RuntimeError, or TypeError for
        return failed  # openturns' InvalidArgumentException ("No feasible point found")
    res = algo.getResult()
    x_star = np.asarray(res.getPhysicalSpaceDesignPoint(), dtype=float)
    residual = abs(problem.log_life(x_star)[0] - level)
    if not (np.all(np.isfinite(x_star)) and residual <= FORM_TOLERANCE):
        return failed
    beta = float(res.getHasoferReliabilityIndex())
    if res.getIsStandardPointOriginInFailureSpace():
        beta = -beta
    factors = list(res.getImportanceFactors())
    return {
        "probability": float(res.getEventProbability()),
        "beta": beta,
        "converged": True,
        "design_point": dict(zip(problem.names, map(float, x_star), strict=True)),
        "design_point_standard": dict(
            zip(problem.names, map(float, res.getStandardSpaceDesignPoint()), strict=True)
        ),
        "importance_factors": dict(zip(problem.names, map(float, factors), strict=True)),
    }


def wilson_band(successes: np.ndarray, n: int, confidence: float) -> tuple[np.ndarray, np.ndarray]:
    """Wilson score interval of a binomial proportion ``successes / n``."""
    z = float(sps.norm.ppf(0.5 + confidence / 2.0))
    p = np.asarray(successes, dtype=float) / n
    centre = (p + z**2 / (2 * n)) / (1 + z**2 / n)
    half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / (1 + z**2 / n)
    return np.clip(centre - half, 0.0, 1.0), np.clip(centre + half, 0.0, 1.0)


def life_quantile(
    sorted_lives: np.ndarray, probability: float, confidence: float
) -> tuple[float, tuple[float, float]]:
    """The ``probability`` sample quantile of the lives and its order-statistic interval.

    The interval's ranks are the binomial :math:`(1 \\mp \\text{confidence})/2` quantiles of
    :math:`B(n, p)` (distribution-free).
    """
    n = sorted_lives.size
    alpha = 1.0 - confidence
    rank_lo = int(sps.binom.ppf(alpha / 2.0, n, probability))
    rank_hi = int(min(n - 1, sps.binom.ppf(1.0 - alpha / 2.0, n, probability)))
    return float(np.quantile(sorted_lives, probability)), (
        float(sorted_lives[max(0, rank_lo - 1)]),
        float(sorted_lives[rank_hi]),
    )


def form_time(problem: _Problem, probability: float, guess_hours: float) -> float | None:
    """Time [h] at which FORM's :math:`P(T < t)` equals ``probability`` (None if FORM fails).

    Root of :math:`\\beta(t) + \\Phi^{-1}(p)` in :math:`\\ln t` (Brent), bracketed around
    ``guess_hours`` (the Monte Carlo quantile).
    """
    target = -float(sps.norm.ppf(probability))
    cache: dict[float, float | None] = {}

    def g(log_t: float) -> float:
        if log_t not in cache:
            cache[log_t] = form(problem, float(np.exp(log_t)))["beta"]
        beta = cache[log_t]
        if beta is None:
            raise _FormFailedError
        return beta - target

    lo, hi = np.log(guess_hours) - 0.5, np.log(guess_hours) + 0.5
    try:
        for _ in range(10):
            if g(lo) < 0.0:  # beta falls with t: need a smaller lower end
                lo -= 1.0
            elif g(hi) > 0.0:
                hi += 1.0
            else:
                break
        if g(lo) < 0.0 or g(hi) > 0.0:
            return None
        return float(np.exp(brentq(g, lo, hi, xtol=1e-7, maxiter=40)))
    except (_FormFailedError, RuntimeError):  # brentq: RuntimeError after maxiter
        return None


class _FormFailedError(Exception):
    pass


@dataclass(frozen=True, kw_only=True)
class ReliabilityResult:
    """R(t), the life at the target reliability, MC/FORM at the user's times, maintenance.

    ``inputs`` holds the sampled input rows (order of :data:`ALL_INPUTS`) behind ``lives``
    (same order), so that the uncertainty budget can re-evaluate the same samples.
    """

    hours: np.ndarray
    reliability: np.ndarray
    band: tuple[np.ndarray, np.ndarray]
    lives: np.ndarray
    inputs: np.ndarray
    target_life: float
    target_life_ci: tuple[float, float]
    target_form: dict
    points: list[dict]
    random_inputs: list[str]
    maintenance: dict | None

    def summary(self, spec: ReliabilitySection) -> dict:
        """Numbers for ``summary.json`` (keys in docs/reliability.md)."""
        finite = self.lives[np.isfinite(self.lives)]
        return {
            "random_inputs": self.random_inputs,
            "samples": int(self.lives.size),
            "life_hours_mean": float(np.mean(finite)) if finite.size == self.lives.size else None,
            "life_hours_median": float(np.median(self.lives)),
            "life_hours_cov": float(np.std(finite) / np.mean(finite))
            if finite.size == self.lives.size
            else None,
            "target_reliability": spec.target_reliability,
            "life_at_target_hours": self.target_life,
            "life_at_target_hours_ci": list(self.target_life_ci),
            "form_at_target_life": self.target_form,
            "confidence": spec.confidence,
            "failure_probability": self.points,
            "maintenance": self.maintenance,
        }


def _maintenance(problem: _Problem, lives: np.ndarray, spec: ReliabilitySection) -> dict | None:
    out: dict = {}
    if spec.maintenance_failure_probability is not None:
        p = spec.maintenance_failure_probability
        t, ci = life_quantile(lives, p, spec.confidence)
        out["replacement"] = {
            "failure_probability": p,
            "interval_hours": t,
            "interval_hours_ci": list(ci),
            "interval_hours_form": form_time(problem, p, t) if t > 0 else None,
        }
    if spec.service_interval_hours is not None:
        t = spec.service_interval_hours
        out["service"] = {
            "interval_hours": t,
            "monte_carlo": monte_carlo(problem, t, spec),
            "form": form(problem, t),
        }
    return out or None


def analyse(life: LifeFunction, spec: ReliabilitySection) -> ReliabilityResult:
    """Monte Carlo and FORM at ``spec.times_hours``, R(t) with band, life at target R.

    Also the replacement interval and the service-interval failure probability when the spec
    asks for them.
    """
    problem = _problem(life, spec)
    ot = problem.ot
    ot.RandomGenerator.SetSeed(int(spec.seed))
    sample = np.asarray(problem.distribution.getSample(spec.samples), dtype=float)
    inputs = problem.full(sample)
    raw = life.hours(inputs)
    order = np.argsort(raw, kind="stable")
    lives, inputs = raw[order], inputs[order]
    n = lives.size
    finite = lives[np.isfinite(lives)]
    lo, hi = np.quantile(finite, [0.001, 0.999])
    grid = np.linspace(0.0, hi * 1.2, 300) if lo > 0 else np.linspace(0.0, hi, 300)
    survivors = n - np.searchsorted(lives, grid, side="right")
    band = wilson_band(survivors, n, spec.confidence)
    target, target_ci = life_quantile(lives, 1.0 - spec.target_reliability, spec.confidence)
    points = []
    for t in spec.times_hours:
        mc = monte_carlo(problem, t, spec)
        fm = form(problem, t)
        points.append({"t_hours": float(t), "monte_carlo": mc, "form": fm})
    return ReliabilityResult(
        hours=grid,
        reliability=survivors / n,
        band=band,
        lives=lives,
        inputs=inputs,
        target_life=target,
        target_life_ci=target_ci,
        target_form=form(problem, target) if target > 0 else {"converged": False},
        points=points,
        random_inputs=problem.names,
        maintenance=_maintenance(problem, lives, spec),
    )
