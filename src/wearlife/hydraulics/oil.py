"""Hydraulic oil properties (SI)."""

from __future__ import annotations

from dataclasses import dataclass

from wearlife.errors import check_positive


@dataclass(frozen=True, kw_only=True)
class Oil:
    """Hydraulic oil.

    Defaults: ISO VG 46 mineral hydraulic oil at its 40 °C rating temperature — kinematic
    viscosity 46 cSt = 4.6e-5 m²/s (the ISO 3448 grade definition), density 870 kg/m³ (typical
    data-sheet value at 15 °C; 860 at 40 °C, the 1 % difference is immaterial), and an
    *effective* bulk modulus of 1.5 GPa (pure mineral oil 1.6–1.9 GPa, lowered by hoses and
    entrained air; Merritt 1967 ch. 2; WEC-Sim's PTO-Sim example uses 1.86 GPa).

    Attributes
    ----------
    density : float
        Reference density ρ [kg/m³].
    kinematic_viscosity : float
        ν [m²/s] (the η of Yang, Hals & Moan eq. 12).
    bulk_modulus : float
        Effective bulk modulus β [Pa] (Yang, Hals & Moan eq. 5).
    """

    density: float = 870.0
    kinematic_viscosity: float = 4.6e-5
    bulk_modulus: float = 1.5e9

    def __post_init__(self) -> None:
        check_positive("oil.density", self.density, "kg/m^3")
        check_positive("oil.kinematic_viscosity", self.kinematic_viscosity, "m^2/s")
        check_positive("oil.bulk_modulus", self.bulk_modulus, "Pa")

    @property
    def dynamic_viscosity(self) -> float:
        """μ = ρ ν [Pa s]."""
        return self.density * self.kinematic_viscosity
