r"""A nearshore scatter diagram: an offshore joint model whose heights break on a shallow site.

In water of depth h no individual wave is higher than the breaking height
:math:`H_b = \gamma_b h` (:math:`\gamma_b \approx 0.78`, McCowan, "On the highest wave of
permanent type"), and the highest wave of a sea state of about 1000 Rayleigh-distributed waves
is :math:`H_{max} \approx 1.86\,H_s` (Longuet-Higgins, "On the statistical distribution of the
heights of sea waves"), so the largest significant height the site holds is

.. math:: H_{s,b} = \frac{\gamma_b\,h}{H_{max}/H_s}.

The nearshore diagram keeps the offshore model's :math:`H_s` bins below :math:`H_{s,b}`
unchanged and puts every offshore state above the last edge into one saturated row at
:math:`H_{s,b}`: a breaking sea loses its excess height in the surf, not its period (the wave
period is conserved as a wave shoals), so that row keeps the offshore :math:`T_p \mid H_s` of
those states. This is the depth-limited filtering of the energetic states that Folley and
Whittaker ("Analysis of the nearshore wave energy resource") describe for nearshore sites;
shoaling, refraction and bottom friction below :math:`H_{s,b}` are left out (no bathymetry is
given), which overstates the moderate states a little.
"""

from __future__ import annotations

import numpy as np

from wearlife.errors import InputError, check_positive
from wearlife.waves.scatter import JointModel, ScatterDiagram, discretise_joint_model

#: Breaking height over depth of the highest wave, McCowan [-].
BREAKER_INDEX = 0.78
#: Highest over significant wave height of ~1000 Rayleigh waves, Longuet-Higgins [-].
HMAX_OVER_HS = 1.86
#: Offshore Hs quantile up to which the saturated row integrates the model [-].
_TAIL_QUANTILE = 1.0 - 1e-12
#: Hs bins over the offshore tail that the saturated row sums (its Tp | Hs varies along it).
TAIL_BINS = 200


def breaking_hs(
    depth: float, *, breaker_index: float = BREAKER_INDEX, hmax_over_hs: float = HMAX_OVER_HS
) -> float:
    """Largest significant wave height :math:`H_{s,b} = \\gamma_b h / (H_{max}/H_s)` [m].

    Parameters
    ----------
    depth : float
        Water depth h [m].
    breaker_index : float, default :data:`BREAKER_INDEX`
        :math:`\\gamma_b` [-].
    hmax_over_hs : float, default :data:`HMAX_OVER_HS`
        :math:`H_{max}/H_s` [-].
    """
    check_positive("depth", depth, "m")
    check_positive("breaker_index", breaker_index)
    check_positive("hmax_over_hs", hmax_over_hs)
    return breaker_index * depth / hmax_over_hs


def depth_limited_diagram(
    model: JointModel,
    depth: float,
    hs_edges: np.ndarray,
    tp_edges: np.ndarray,
    *,
    breaker_index: float = BREAKER_INDEX,
    hmax_over_hs: float = HMAX_OVER_HS,
) -> ScatterDiagram:
    """The nearshore diagram of ``model`` at depth ``depth`` (module docstring).

    Parameters
    ----------
    model : JointModel
        The offshore :math:`(H_s, T_p)` model.
    depth : float
        Water depth of the site [m].
    hs_edges : numpy.ndarray
        Offshore :math:`H_s` bin edges [m], increasing, the last one at most :math:`H_{s,b}`;
        the states above it form the saturated row at :math:`H_{s,b}`.
    tp_edges : numpy.ndarray
        :math:`T_p` bin edges [s]; the probability outside them is reported as truncated.
    breaker_index, hmax_over_hs : float
        As for :func:`breaking_hs`.
    """
    cap = breaking_hs(depth, breaker_index=breaker_index, hmax_over_hs=hmax_over_hs)
    he = np.asarray(hs_edges, dtype=float)
    if he.size and not he[-1] <= cap:
        raise InputError(
            "hs_edges",
            float(he[-1]),
            f"the last edge must be <= the breaking Hs {cap:.4g} m of {depth:g} m water",
        )
    top = max(float(model.hs_ppf(_TAIL_QUANTILE)), 2.0 * cap)
    tail = np.linspace(he[-1], top, TAIL_BINS + 1)[1:]
    full = discretise_joint_model(model, np.append(he, tail), np.asarray(tp_edges, dtype=float))
    below = full.hs < he[-1]
    periods = np.unique(full.period[~below])
    saturated = np.array([full.probability[~below & (full.period == t)].sum() for t in periods])
    return ScatterDiagram(
        hs=np.concatenate([full.hs[below], np.full(periods.size, cap)]),
        period=np.concatenate([full.period[below], periods]),
        period_kind=full.period_kind,
        probability=np.concatenate([full.probability[below], saturated]),
        source=f"{full.source}, depth-limited at {depth:g} m (Hs <= {cap:.3g} m)",
        truncated_probability=full.truncated_probability,
    )


__all__ = ["BREAKER_INDEX", "HMAX_OVER_HS", "breaking_hs", "depth_limited_diagram"]
