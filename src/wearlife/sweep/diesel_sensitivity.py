"""Sensitivity of the fire-ring wear to its uncertain inputs and to the model form.

Each variant changes one input of a ``diesel`` case (the bundled one by default) and re-runs
the cycles and the wear (no Monte Carlo, no files): the worn width after ``[wear] hours`` and
the life to the worn-width limit at every speed, and the ratio of the worn width to the
case's own. The variants are the inputs the review of the thesis's model found uncertain:
the lambda bounds of the mixed regime (+-1), bore and ring roughness (+-25 %), the film
temperature weighted toward the top groove, a starved inlet (mass-conserving film with a
finite oil layer), the ring tension read as a diametral force, the coefficient mode and, for
the continuous law, its floor share.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass

from wearlife.cases.diesel import ring_wear, simulate
from wearlife.config import LoadedCase, parse_case

__all__ = ["VARIANTS", "Variant", "sensitivity"]

#: Upper-groove temperature of the thesis's Table 1 (210 degC) [K].
TOP_GROOVE_TEMPERATURE = 483.15
#: Ring elastic pressure when Table 1's 51.59 N is a diametral force rather than the
#: tangential force of P = 2 F_t/(D T_r) (203 kPa): about 99 kPa, i.e. F_t = 0.488 F_d.
DIAMETRAL_READING_FACTOR = 99.0 / 203.0


@dataclass(frozen=True)
class Variant:
    """One change of the case table: a name and what it does to the raw case dictionary."""

    name: str
    change: Callable[[dict], None]


def _set(section: str, key: str, value) -> Callable[[dict], None]:
    def change(data: dict) -> None:
        data.setdefault(section, {})[key] = value

    return change


def _scale(section: str, key: str, factor: float) -> Callable[[dict], None]:
    def change(data: dict) -> None:
        data[section][key] = data[section][key] * factor

    return change


def _both(*changes: Callable[[dict], None]) -> Callable[[dict], None]:
    def change(data: dict) -> None:
        for c in changes:
            c(data)

    return change


def _lambda_h(delta: float) -> Callable[[dict], None]:
    def change(data: dict) -> None:
        data["lubrication"]["lambda_hydrodynamic"] = (
            data["lubrication"].get("lambda_hydrodynamic", 5.0) + delta
        )

    return change


def _supply(thickness: float) -> Callable[[dict], None]:
    return _both(
        _set("film", "cavitation", "mass_conserving"), _set("film", "oil_supply", thickness)
    )


#: The variants of the sensitivity table, in its order.
VARIANTS: tuple[Variant, ...] = (
    Variant("lambda_h - 1", _lambda_h(-1.0)),
    Variant("lambda_h + 1", _lambda_h(+1.0)),
    Variant("lambda_b 0.5", _set("lubrication", "lambda_boundary", 0.5)),
    Variant("lambda_b 2", _set("lubrication", "lambda_boundary", 2.0)),
    Variant("bore roughness x0.75", _scale("lubrication", "bore_roughness", 0.75)),
    Variant("bore roughness x1.25", _scale("lubrication", "bore_roughness", 1.25)),
    Variant("ring roughness x0.75", _scale("fire_ring", "roughness", 0.75)),
    Variant("ring roughness x1.25", _scale("fire_ring", "roughness", 1.25)),
    Variant(
        "film temperature w 0.5 to the 210 degC groove",
        _both(
            _set("film", "ring_temperature", TOP_GROOVE_TEMPERATURE),
            _set("film", "ring_temperature_weight", 0.5),
        ),
    ),
    Variant("mass-conserving film, 1 um oil supply", _supply(1e-6)),
    Variant("mass-conserving film, 0.5 um oil supply", _supply(0.5e-6)),
    Variant(
        "ring tension read as diametral (99 kPa)",
        _scale("fire_ring", "diametral_tension", DIAMETRAL_READING_FACTOR),
    ),
    Variant("per-speed coefficients", _set("wear", "coefficients", "per_speed")),
    Variant("floor share 0.25", _set("wear", "floor_share", 0.25)),
    Variant("floor share 0.75", _set("wear", "floor_share", 0.75)),
)


def _outcome(loaded: LoadedCase) -> dict[str, dict]:
    engine, inputs, results = simulate(loaded)
    wear, feedback, _ = ring_wear(loaded, engine, inputs, results, uncertainty=False)
    out = {}
    fb = feedback.summary() if feedback is not None else {}
    for key, block in wear.summary["speeds"].items():
        if key in fb:
            width, life = fb[key]["worn_width_after_hours"], fb[key]["life_hours"]
        else:
            width, life = block["wear_after_hours"]["worn_width"], block["life_hours"]
        out[key] = {"worn_width": width, "life_hours": life}
    return out


def sensitivity(
    loaded: LoadedCase,
    variants: tuple[Variant, ...] = VARIANTS,
    data: dict | None = None,
) -> dict:
    """Worn width and life per speed for the case and each variant, with the width ratios.

    ``data`` is the case's raw table (as read from its TOML); the variants change a copy of
    it, which is validated as any case file. Variants that do not apply (the floor share under
    ``wear_law = "thesis"``) are skipped. Returns ``{"case": {rpm: {...}}, "variants":
    {name: {rpm: {worn_width, life_hours, width_ratio}}}, "max_width_ratio": float}`` where
    ``max_width_ratio`` is the largest factor (>= 1, either way) between a variant's worn width
    and the case's at any speed.
    """
    if data is None:
        data = loaded.config.model_dump(mode="json", exclude_none=True)
    base = _outcome(loaded)
    table: dict[str, dict] = {}
    worst = 1.0
    law = loaded.config.wear.wear_law
    for v in variants:
        if v.name.startswith("floor share") and law != "continuous":
            continue
        changed = copy.deepcopy(data)
        v.change(changed)
        outcome = _outcome(parse_case(changed, loaded.path))
        for key, row in outcome.items():
            ratio = row["worn_width"] / base[key]["worn_width"]
            row["width_ratio"] = ratio
            worst = max(worst, ratio, 1.0 / ratio if ratio > 0 else float("inf"))
        table[v.name] = outcome
    return {"case": base, "variants": table, "max_width_ratio": worst}
