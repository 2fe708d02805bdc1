"""Oil viscosity vs temperature: the Vogel equation (MSU thesis eq. 4.21, Table 2).

Unit correction: the MSU thesis states the viscosity unit as N s/m^2, but with Table 2's constants
that gives 3.4 Pa s for SAE 30 at 150 degC, a thousand times a warm engine oil (SAE 30 is
about 10 mPa s at 100 degC, a few mPa s at 150 degC). The constant ``a`` is therefore in
centipoise (mPa s) and is converted to Pa s once here (:data:`A_UNIT_TO_PA_S`). Check: SAE 30
gives 99 mPa s at 40 degC and 10.5 mPa s at 100 degC, matching the SAE J300 band.

Notes on Table 2 as printed (kept unchanged, only the fire ring's SAE 30 is used): SAE 20W
and SAE 30 have identical constants (probably a copying error in the thesis), and the SAE 40
row gives 39 mPa s at 100 degC, above SAE 50 and three times the SAE J300 band for SAE 40
(12.5-16.3 cSt), so that row is suspect.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wearlife.errors import InputError, check_positive

#: Table 2's ``a`` is in mPa s (cP); multiply by this to get Pa s.
A_UNIT_TO_PA_S = 1.0e-3

#: The MSU thesis Table 2 as printed: SAE grade -> (a [mPa s], b [degC], c [degC]).
VOGEL_TABLE: dict[str, tuple[float, float, float]] = {
    "5W": (0.05567, 900.0, 110.8),
    "10W": (0.04082, 1066.0, 116.5),
    "15W": (0.06681, 902.0, 100.2),
    "20W": (0.02370, 1361.0, 123.3),
    "20": (0.04987, 1028.0, 108.0),
    "30": (0.02370, 1361.0, 123.3),
    "40": (0.07227, 1396.0, 121.7),
    "50": (0.01963, 1518.0, 122.6),
}


@dataclass(frozen=True, kw_only=True)
class VogelOil:
    r"""Vogel constants in SI: :math:`\mu = a\,\exp[b/(T + c)]`, T in degC.

    Attributes
    ----------
    a : float
        Viscosity scale [Pa s].
    b : float
        Vogel temperature constant [degC].
    c : float
        Temperature shift [degC].
    """

    a: float
    b: float
    c: float

    def __post_init__(self) -> None:
        check_positive("a", self.a, "Pa s")
        check_positive("b", self.b, "degC")

    def viscosity(self, temperature_c: np.ndarray | float) -> np.ndarray | float:
        """Dynamic viscosity [Pa s] at ``temperature_c`` [degC] (eq. 4.21)."""
        t = np.asarray(temperature_c, dtype=float)
        if np.any(t + self.c <= 0.0):
            raise InputError("temperature", float(np.min(t)), f"must be > {-self.c} degC")
        mu = self.a * np.exp(self.b / (t + self.c))
        return float(mu) if mu.ndim == 0 else mu


def vogel_oil(grade: str) -> VogelOil:
    """Oil of SAE ``grade`` from Table 2, with ``a`` converted from mPa s to Pa s."""
    key = grade.upper().removeprefix("SAE").strip()
    if key not in VOGEL_TABLE:
        raise InputError("oil", grade, "must be one of SAE " + ", ".join(VOGEL_TABLE))
    a, b, c = VOGEL_TABLE[key]
    return VogelOil(a=a * A_UNIT_TO_PA_S, b=b, c=c)
