"""Sample statistics of response records (Table 1 of Yang, Hals & Moan uses these moments)."""

from __future__ import annotations

import numpy as np
from scipy import stats as sps


def moments(values: np.ndarray, *, with_cov: bool = True) -> dict[str, float]:
    """Mean, standard deviation, coefficient of variation, skewness, Pearson kurtosis, extremes.

    Kurtosis is Pearson's (3 for a Gaussian), as in Yang, Hals & Moan's Table 1. The coefficient
    of variation is ``std / |mean|`` and is reported only where the mean is not zero and
    ``with_cov``: it means nothing for a signal that oscillates about zero (a position or a
    velocity, whose mean is ~0 and arbitrary in sign), only for one of fixed sign (a force).
    """
    x = np.asarray(values, dtype=float)
    mean = float(np.mean(x))
    std = float(np.std(x))
    out = {
        "mean": mean,
        "std": std,
        "skewness": float(sps.skew(x)) if std > 0 else 0.0,
        "kurtosis": float(sps.kurtosis(x, fisher=False)) if std > 0 else 0.0,
        "min": float(np.min(x)),
        "max": float(np.max(x)),
        "mean_abs": float(np.mean(np.abs(x))),
    }
    if with_cov and mean != 0.0:
        out["cov"] = std / abs(mean)
    return out
