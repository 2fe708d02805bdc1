"""The published comparison of a ``wec`` run: Yang, Hals & Moan, Table 1, and its bands.

Yang, Hals & Moan ("A wear model for assessing the reliability of wave energy converter in
heave with hydraulic power take-off") give, for one sea state (modified Pierson-Moskowitz,
Hs = 1.5 m, T2 = 9 s, 200 harmonics on 0.25-2.25 rad/s, statistics over 200-1400 s of a
1500 s record) and their PTO, the statistics of Table 1 and a seal life of 3307 h. A run is
compared with them only when it is that case: the same sea state (any phase seed) and the same
buoy and PTO as the bundled published case (``data/wec_sphere_published.toml``, what
``wearlife demo`` runs: no drag, linear hydrostatics, the 6 m stroke).

Each compared quantity has an acceptance band: relative (``|value/published - 1| <= band``),
an upper bound (the normal-force CoV is < 0.02) or a lower bound (the paper's heave is
leptokurtic: kurtosis > 3.5); quantities without a band are shown without a verdict.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib.resources import as_file, files
from typing import Any

from pydantic import BaseModel

from wearlife.config import LoadedCase, load_case

#: Sea-state fields that define the published sea (the phase seed may differ).
SEA_FIELDS = (
    "spectrum",
    "Hs",
    "T2",
    "period_definition",
    "n_harmonics",
    "d_omega",
    "omega_min",
    "omega_max",
    "random_spacing",
    "duration",
    "stats_window",
)


@dataclass(frozen=True)
class Band:
    """Acceptance band of one published figure: ``kind`` is relative, below or above."""

    kind: str
    limit: float

    def holds(self, value: float, published: float) -> bool:
        """Whether ``value`` is inside the band around ``published``."""
        if self.kind == "relative":
            return abs(value / published - 1.0) <= self.limit
        if self.kind == "below":
            return value < self.limit
        return value > self.limit

    def describe(self) -> str:
        """The band in words for a table cell (``±10 %``, ``< 0.02``, ``> 3.5``)."""
        if self.kind == "relative":
            return f"±{100 * self.limit:g} %"
        return f"{'<' if self.kind == 'below' else '>'} {self.limit:g}"


#: Summary path -> band (the acceptance bands of the bundled case, docs/validation.md).
BANDS: dict[str, Band] = {
    "statistics.normal_force.mean": Band("relative", 0.10),
    "statistics.normal_force.cov": Band("below", 0.02),
    "statistics.velocity.mean_abs": Band("relative", 0.15),
    "statistics.velocity.std": Band("relative", 0.15),
    "statistics.speed.std": Band("relative", 0.15),
    "statistics.velocity.max_abs": Band("relative", 0.25),
    "statistics.position.std": Band("relative", 0.15),
    "statistics.position.kurtosis": Band("above", 3.5),
    "life.hours": Band("relative", 0.20),
}


def _sections(config: BaseModel) -> dict[str, dict[str, Any]]:
    return {
        name: getattr(config, name).model_dump(mode="json") for name in ("sea_state", "buoy", "pto")
    }


def differences(loaded: LoadedCase) -> list[str]:
    """Fields in which a case differs from the published case (empty: it is that case)."""
    if loaded.kind != "wec":
        return ["case.kind"]
    with as_file(files("wearlife") / "data" / "wec_sphere_published.toml") as path:
        ref = _sections(load_case(path).config)
    own = _sections(loaded.config)
    out = [
        f"sea_state.{name}"
        for name in SEA_FIELDS
        if own["sea_state"].get(name) != ref["sea_state"].get(name)
    ]
    for section in ("buoy", "pto"):
        out += [f"{section}.{k}" for k, v in ref[section].items() if own[section].get(k) != v]
    return out


#: Summary path -> label with unit, for the terminal table.
LABELS: dict[str, str] = {
    "statistics.normal_force.mean": "normal force mean [N]",
    "statistics.normal_force.std": "normal force std [N]",
    "statistics.normal_force.cov": "normal force CoV [-]",
    "statistics.velocity.mean_abs": "mean |v| [m/s]",
    "statistics.velocity.std": "velocity std [m/s]",
    "statistics.speed.std": "speed |v| std [m/s]",
    "statistics.velocity.max_abs": "max |v| [m/s]",
    "statistics.position.mean": "heave mean [m]",
    "statistics.position.std": "heave std [m]",
    "statistics.position.skewness": "heave skewness [-]",
    "statistics.position.kurtosis": "heave kurtosis [-]",
    "spectral_peaks.wave": "wave spectral peak [rad/s]",
    "spectral_peaks.motion": "heave spectral peak [rad/s]",
    "sliding.mean_speed": "sliding speed E[s]nu [m/s]",
    "life.hours": "life [h]",
}

#: Quantities near zero in the paper, compared by their absolute difference (a relative one
#: of a number near zero says nothing: a heave skewness of 0.009 against 0.101 is "-91 %").
ABSOLUTE = frozenset({"statistics.position.mean", "statistics.position.skewness"})


def difference(key: str, value: float, published: float) -> str:
    """Relative difference, or the absolute one for the near-zero quantities of ABSOLUTE."""
    if key in ABSOLUTE or published == 0.0:
        return f"{value - published:+.3g}"
    return f"{(value - published) / abs(published):+.1%}"


#: Why the published machine misses a band, printed under the table for each ``OUT`` row.
OUT_REASONS: dict[str, str] = {
    "statistics.speed.std": (
        "one 1200 s record; Table 1's velocity std read as that of |v| (docs/validation.md), "
        "the ten-seed mean of the published machine is inside the band"
    ),
    "statistics.velocity.max_abs": (
        "the largest speed of one 1200 s window is one sample of an extreme; the hold of the "
        "latch is the only tuned input, and no hold met max|v| and the heave std together "
        "(docs/exploration.md)"
    ),
    "statistics.position.kurtosis": (
        "a fixed-hold latch on a linear buoy in a Gaussian sea gives a near-Gaussian heave "
        "(kurtosis ~3); the paper's 4.16 needs a rule the paper does not state "
        "(docs/exploration.md)"
    ),
}


def out_reasons(rows: list[tuple[str, float, float | None]]) -> list[tuple[str, str]]:
    """``(label, reason)`` of every row outside its band that has a known reason."""
    return [
        (LABELS.get(key, key), OUT_REASONS[key])
        for key, value, ref in rows
        if ref is not None
        and key in BANDS
        and key in OUT_REASONS
        and not BANDS[key].holds(value, ref)
    ]


def verdict(key: str, value: float, published: float) -> str:
    """``ok ±10 %`` / ``OUT > 3.5`` for a quantity with a band; ``no band`` without one."""
    band = BANDS.get(key)
    if band is None:
        return "no band"
    return f"{'ok' if band.holds(value, published) else 'OUT'} {band.describe()}"
