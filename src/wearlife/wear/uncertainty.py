"""Uncertainty of the running-in coefficients and of the wear they predict (MSU thesis, 5.24-5.32).

The coefficients come from Schneider's (a, b, c) and the modelled cycle through eqs.
(5.21)-(5.23), :math:`\\alpha = a\\pi D_r T_r/(F_f U_p)`, :math:`\\beta = b/U_p`,
:math:`\\gamma = c\\pi D_r T_r/(F_f U_p)`. The thesis propagates the input errors linearly with
absolute values (eqs. 5.24-5.26, worst case); since every input enters as a power of +-1 the
relative form is a plain sum, eqs. (5.27)-(5.29):

.. math::

    \\frac{d\\alpha}{\\alpha} = \\frac{da}{a} + \\frac{dF_f}{F_f} + \\frac{dU_p}{U_p}
        + \\frac{dD_r}{D_r} + \\frac{dT_r}{T_r}, \\qquad
    \\frac{d\\beta}{\\beta} = \\frac{db}{b} + \\frac{dU_p}{U_p}, \\qquad
    \\frac{d\\gamma}{\\gamma} = \\frac{dc}{c} + \\frac{dF_f}{F_f} + \\frac{dU_p}{U_p}
        + \\frac{dD_r}{D_r} + \\frac{dT_r}{T_r},

so +-10 % on every input gives +-0.5, +-0.2, +-0.5 (eqs. 5.30-5.32). (The OCR prints the
denominator of eq. 5.28 as "Up" and loses the signs; the dimensions fix them.)

Here the same propagation is done generally (:func:`linearised`: log-sensitivities by central
differences, worst-case sum as in the thesis and root-sum-square for independent errors) and by
Monte Carlo (:func:`monte_carlo`, seeded numpy generator, normal or uniform relative errors),
for the coefficients and for the worn width they predict after a number of hours. For small
input errors the Monte Carlo standard deviation equals the root-sum-square of the linearised
terms to first order.

For the wear prediction the modelled cycle (its friction power and mean speed) is held at its
nominal value; the perturbed calibration inputs stand for the error of transferring
Schneider's measured engine onto the model (with a perturbed *prediction* friction equal to
the calibration friction the errors in :math:`F_f, U_p, D_r, T_r` would cancel exactly).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError, check_nonnegative, check_positive
from wearlife.wear.running_in import (
    CycleWearIntegrals,
    RingGeometry,
    RunningInCoefficients,
    worn_width_closed_form,
)

__all__ = [
    "CALIBRATION_INPUTS",
    "Linearised",
    "MonteCarlo",
    "calibration_inputs",
    "coefficients_from_inputs",
    "linearised",
    "monte_carlo",
    "propagate",
    "seed_relative_errors",
    "worn_width_from_inputs",
]

#: The inputs of eqs. (5.21)-(5.23), SI: a, c [m/s]; b [1/s]; friction_force [N];
#: piston_speed [m/s]; ring_diameter, ring_thickness [m].
CALIBRATION_INPUTS = (
    "a",
    "b",
    "c",
    "friction_force",
    "piston_speed",
    "ring_diameter",
    "ring_thickness",
)

#: Model = function of a mapping of named inputs (scalars or arrays) -> array of outputs
#: stacked on the last axis.
ModelFunction = Callable[[Mapping[str, np.ndarray]], np.ndarray]


def seed_relative_errors(relative: Mapping[str, float] | float = 0.1) -> dict[str, float]:
    """Eqs. (5.27)-(5.29): worst-case relative errors of alpha, beta and gamma.

    Parameters
    ----------
    relative : float or mapping
        Relative error of every input (one number) or per name of :data:`CALIBRATION_INPUTS`.
    """
    r = _relative(relative)
    common = r["friction_force"] + r["piston_speed"] + r["ring_diameter"] + r["ring_thickness"]
    return {
        "alpha": r["a"] + common,
        "beta": r["b"] + r["piston_speed"],
        "gamma": r["c"] + common,
    }


def coefficients_from_inputs(x: Mapping[str, np.ndarray]) -> np.ndarray:
    """Eqs. (5.21)-(5.23) on arrays: ``[..., (alpha, beta, gamma)]``."""
    area = math.pi * x["ring_diameter"] * x["ring_thickness"]
    k = area / (x["friction_force"] * x["piston_speed"])
    return np.stack(
        np.broadcast_arrays(x["a"] * k, x["b"] / x["piston_speed"], x["c"] * k), axis=-1
    )


def calibration_inputs(
    coefficients: RunningInCoefficients, *, integrals: CycleWearIntegrals, geometry: RingGeometry
) -> dict[str, float]:
    """Nominal inputs of eqs. (5.21)-(5.23) that reproduce ``coefficients`` on this cycle.

    :math:`F_f = \\bar P_w / \\bar U_p`, :math:`U_p = \\bar U_p`, and (a, b, c) by inverting
    the mapping, so :func:`coefficients_from_inputs` returns ``coefficients`` exactly.
    """
    power = integrals.mean_wear_power
    if power <= 0.0:
        raise InputError("cycle", 0.0, "has no mixed/boundary friction work")
    area = geometry.face_area
    return {
        "a": coefficients.alpha * power / area,
        "b": coefficients.beta * integrals.mean_sliding_speed,
        "c": coefficients.gamma * power / area,
        "friction_force": integrals.mean_wear_friction,
        "piston_speed": integrals.mean_sliding_speed,
        "ring_diameter": geometry.diameter,
        "ring_thickness": geometry.thickness,
    }


def worn_width_from_inputs(
    hours: float, *, integrals: CycleWearIntegrals, geometry: RingGeometry
) -> ModelFunction:
    """Model: calibration inputs -> ``[alpha, beta, gamma, worn width after hours]`` (SI).

    The prediction uses the nominal cycle (``integrals``) and ``geometry``.
    """
    seconds = check_nonnegative("hours", hours, "h") * SECONDS_PER_HOUR

    def model(x: Mapping[str, np.ndarray]) -> np.ndarray:
        coef = coefficients_from_inputs(x)
        width = worn_width_closed_form(
            seconds,
            alpha=coef[..., 0],
            beta=coef[..., 1],
            gamma=coef[..., 2],
            mean_wear_power=integrals.mean_wear_power,
            mean_sliding_speed=integrals.mean_sliding_speed,
            face_area=geometry.face_area,
        )
        return np.concatenate([coef, width[..., None]], axis=-1)

    return model


@dataclass(frozen=True, kw_only=True)
class Linearised:
    """First-order propagation of relative input errors.

    Attributes
    ----------
    value : numpy.ndarray
        Outputs at the nominal inputs.
    sensitivity : dict
        Input name -> :math:`\\partial \\ln f / \\partial \\ln x` for every output.
    worst_case : numpy.ndarray
        :math:`\\sum_i |S_i|\\,r_i`, the thesis' linear (absolute-value) sum [relative].
    rss : numpy.ndarray
        :math:`\\sqrt{\\sum_i (S_i r_i)^2}`, the standard deviation for independent errors of
        standard deviation :math:`r_i` [relative].
    """

    value: np.ndarray
    sensitivity: dict[str, np.ndarray]
    worst_case: np.ndarray
    rss: np.ndarray


@dataclass(frozen=True, kw_only=True)
class MonteCarlo:
    """Monte Carlo propagation of relative input errors.

    Attributes
    ----------
    samples : numpy.ndarray
        Outputs, one row per sample.
    nominal : numpy.ndarray
        Outputs at the nominal inputs.
    distribution : str
        ``"normal"`` (relative standard deviation r) or ``"uniform"`` (bounds +-r).
    """

    samples: np.ndarray
    nominal: np.ndarray
    distribution: str

    @property
    def relative_std(self) -> np.ndarray:
        """Sample standard deviation over the nominal output [relative]."""
        return np.std(self.samples, axis=0, ddof=1) / np.abs(self.nominal)

    def relative_interval(self, coverage: float = 0.95) -> np.ndarray:
        """Central interval of the outputs, relative to nominal: rows (low - 1, high - 1)."""
        q = np.quantile(self.samples, [0.5 - coverage / 2.0, 0.5 + coverage / 2.0], axis=0)
        return q / self.nominal - 1.0

    def relative_extremes(self) -> np.ndarray:
        """Smallest and largest sampled output, relative to nominal: (min - 1, max - 1)."""
        return np.stack([self.samples.min(axis=0), self.samples.max(axis=0)]) / self.nominal - 1


def linearised(
    model: ModelFunction,
    nominal: Mapping[str, float],
    relative: Mapping[str, float] | float,
    *,
    step: float = 1e-6,
) -> Linearised:
    """Log-sensitivities of ``model`` by central differences and the propagated errors."""
    x0 = {k: float(v) for k, v in nominal.items()}
    r = _relative(relative, names=tuple(x0))
    value = np.asarray(model(x0), dtype=float)
    if np.any(value == 0.0):
        raise InputError("nominal", value.tolist(), "outputs must be non-zero for relative errors")
    sens: dict[str, np.ndarray] = {}
    for name in x0:
        up = dict(x0, **{name: x0[name] * math.exp(step)})
        down = dict(x0, **{name: x0[name] * math.exp(-step)})
        sens[name] = (np.log(np.abs(model(up))) - np.log(np.abs(model(down)))) / (2.0 * step)
    terms = np.array([sens[n] * r[n] for n in x0])
    return Linearised(
        value=value,
        sensitivity=sens,
        worst_case=np.sum(np.abs(terms), axis=0),
        rss=np.sqrt(np.sum(terms**2, axis=0)),
    )


def monte_carlo(
    model: ModelFunction,
    nominal: Mapping[str, float],
    relative: Mapping[str, float] | float,
    *,
    samples: int = 20_000,
    seed: int = 0,
    distribution: str = "normal",
) -> MonteCarlo:
    """Sample every input as :math:`x_0 (1 + r\\,\\xi)` and evaluate ``model`` on all at once.

    ``distribution="normal"``: :math:`\\xi \\sim N(0, 1)` (r is a standard deviation);
    ``"uniform"``: :math:`\\xi \\sim U(-1, 1)` (r is a bound, as the thesis' +-10 %).
    """
    x0 = {k: float(v) for k, v in nominal.items()}
    r = _relative(relative, names=tuple(x0))
    n = int(check_positive("samples", samples))
    if distribution not in ("normal", "uniform"):
        raise InputError("distribution", distribution, "must be 'normal' or 'uniform'")
    rng = np.random.default_rng(seed)
    draws = {}
    for name, value in x0.items():
        xi = rng.standard_normal(n) if distribution == "normal" else rng.uniform(-1.0, 1.0, n)
        factor = 1.0 + r[name] * xi
        if np.any(factor <= 0.0):
            raise InputError(f"relative.{name}", r[name], "too large: sampled a non-positive input")
        draws[name] = value * factor
    return MonteCarlo(
        samples=np.asarray(model(draws), dtype=float),
        nominal=np.asarray(model(x0), dtype=float),
        distribution=distribution,
    )


def propagate(
    coefficients: RunningInCoefficients,
    *,
    integrals: CycleWearIntegrals,
    geometry: RingGeometry,
    hours: float,
    relative: float = 0.1,
    samples: int = 20_000,
    seed: int = 0,
) -> dict:
    """Linearised (seed) and Monte Carlo uncertainty of alpha, beta, gamma and the worn width.

    Every calibration input gets the relative error ``relative``: as a bound for the thesis'
    worst case and the uniform Monte Carlo, as a standard deviation for the root-sum-square and
    the normal Monte Carlo. Returns a JSON-ready dict keyed by output
    (``alpha, beta, gamma, worn_width``).
    """
    model = worn_width_from_inputs(hours, integrals=integrals, geometry=geometry)
    x0 = calibration_inputs(coefficients, integrals=integrals, geometry=geometry)
    lin = linearised(model, x0, relative)
    normal = monte_carlo(model, x0, relative, samples=samples, seed=seed)
    uniform = monte_carlo(
        model, x0, relative, samples=samples, seed=seed + 1, distribution="uniform"
    )
    out: dict = {"relative_input_error": relative, "hours": hours, "samples": samples}
    band = uniform.relative_extremes()
    interval = normal.relative_interval(0.95)
    for i, name in enumerate(("alpha", "beta", "gamma", "worn_width")):
        out[name] = {
            "nominal": float(lin.value[i]),
            "linear_worst_case": float(lin.worst_case[i]),
            "linear_rss": float(lin.rss[i]),
            "mc_normal_std": float(normal.relative_std[i]),
            "mc_normal_95": [float(interval[0, i]), float(interval[1, i])],
            "mc_uniform_range": [float(band[0, i]), float(band[1, i])],
        }
    return out


def _relative(
    relative: Mapping[str, float] | float, *, names: tuple[str, ...] = CALIBRATION_INPUTS
) -> dict[str, float]:
    if isinstance(relative, Mapping):
        missing = [n for n in names if n not in relative]
        if missing:
            raise InputError("relative", sorted(relative), f"missing {', '.join(missing)}")
        return {n: check_nonnegative(f"relative.{n}", relative[n]) for n in names}
    r = check_nonnegative("relative", relative)
    return dict.fromkeys(names, r)
