"""Schema of the ``[wear]`` table of the ``diesel`` case: fire-ring running-in (MSU thesis ch. 5).

Coefficients per speed default to the MSU thesis Table 4 (for the speeds it lists); give ``alpha``,
``beta``, ``gamma`` (one per speed) or ``histories`` (one wear-rate CSV per speed, header
``hours,wear_rate_m_per_h``) to use others. With ``histories`` the coefficients are fitted
(eqs. 5.18, 5.21-5.23) on the simulated cycle of each speed. ``coefficients = "average"``
(default, as the thesis evaluates Figs. 5.6-5.7) applies one set, the average over the speeds, at
every speed; ``"per_speed"`` each speed's own set.

``wear_law`` picks how the worn profile enters the rate (:mod:`wearlife.wear.worn_profile`):
``"continuous"`` (default) the asperity-contact power of the worn face scales the steady term,
with a film-independent floor share of it; ``"thesis"`` the thesis's law as printed (no wear at
lambda >= lambda_h, the whole law on the worn face's friction work).
"""

from __future__ import annotations

from typing import Literal, Self

from pydantic import Field, model_validator

from wearlife.config.base import Model, NonNegativeFloat, PositiveFloat, Probability


class RunningInWearSection(Model):
    """``[wear]``: running-in wear law, hours, worn-width limit and uncertainty."""

    wear_law: Literal["continuous", "thesis"] = Field(
        "continuous",
        description="continuous: steady wear on the asperity-contact power with a floor; "
        "thesis: the thesis's law, zero wear at lambda >= lambda_h",
    )
    floor_share: float = Field(
        0.5,
        ge=0.0,
        le=1.0,
        description="share of the steady rate that does not depend on the film "
        "(abrasive/corrosive), continuous law [-]",
    )
    hours: PositiveFloat = Field(500.0, description="engine hours for wear_after_hours [h]")
    worn_width_limit: PositiveFloat = Field(
        0.1e-3,
        description="worn width W_w at which the ring is worn out, for life_hours [m]",
    )
    coefficients: Literal["average", "per_speed"] = Field(
        "average",
        description="one average set at every speed (the thesis' evaluation) or each speed's own",
    )
    alpha: list[NonNegativeFloat] | None = Field(
        None, description="running-in specific wear rate per speed [m^2/N]"
    )
    beta: list[NonNegativeFloat] | None = Field(
        None, description="running-in decay per sliding distance, per speed [1/m]"
    )
    gamma: list[NonNegativeFloat] | None = Field(
        None, description="steady specific wear rate per speed [m^2/N]"
    )
    histories: list[str] | None = Field(
        None,
        description="wear-rate history CSV per speed (hours, m/h), relative to the case file",
    )
    confidence: Probability = Field(0.95, description="level of the fitted intervals [-]")
    relative_uncertainty: NonNegativeFloat = Field(
        0.1, description="relative error of every calibration input (seed: 10 %) [-]"
    )
    monte_carlo_samples: int = Field(20_000, ge=100, description="Monte Carlo samples [-]")
    seed: int = Field(0, ge=0, description="numpy seed of the Monte Carlo [-]")
    max_hours: PositiveFloat = Field(1.0e6, description="horizon of the life search [h]")
    # -- wear-geometry feedback (wearlife.wear.worn_profile) --
    feedback: bool = Field(
        False, description="re-solve the cycle on the worn crown and the opened end gap"
    )
    feedback_crown_steps: int = Field(
        16, ge=1, le=1000, description="re-solves over the crown height (node spacing) [-]"
    )
    feedback_flat_step: PositiveFloat = Field(
        10e-6, description="re-solve spacing in worn depth once the crown is gone [m]"
    )
    gap_flow_depth: PositiveFloat = Field(
        50e-6,
        description="radial depth c of the top-ring gap's leakage path: area grows 2 pi d c; "
        "default the piston-to-bore clearance (130 - 129.9 mm)/2 of Table 1 [m]",
    )

    @model_validator(mode="after")
    def _one_source(self) -> Self:
        given = [self.alpha is not None, self.beta is not None, self.gamma is not None]
        if any(given) and not all(given):
            raise ValueError("give alpha, beta and gamma together [m^2/N, 1/m, m^2/N]")
        if all(given) and self.histories is not None:
            raise ValueError("give either alpha/beta/gamma or histories, not both")
        if all(given) and not (len(self.alpha) == len(self.beta) == len(self.gamma)):
            raise ValueError("alpha, beta and gamma need the same length (one per speed)")
        return self

    def per_speed_lengths(self) -> dict[str, int]:
        """Lengths of the per-speed lists that are given (for the case's speed check)."""
        out = {}
        for name in ("alpha", "histories"):
            value = getattr(self, name)
            if value is not None:
                out[name] = len(value)
        return out
