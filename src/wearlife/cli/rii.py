"""``wearlife rii ...``: radioactive-ion-implantation measurement calculator (MSU thesis, app. A).

Activities are given in µCi at this boundary (option names end in ``-uci``) and converted to
becquerel once; everything else is SI (seconds, metres) or a fraction. The calculator is plain
Python; only ``--json`` loads the results module (and with it numpy), so ``--help`` stays light.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import typer

from wearlife.cli.app import Typer, app, console
from wearlife.constants import MICROCURIE
from wearlife.errors import InputError, check_positive
from wearlife.measurement import rii

rii_app = Typer(
    help="Radioactive-ion-implantation wear measurement: implant, count time, sensitivity.",
    no_args_is_help=True,
)
app.add_typer(rii_app, name="rii")

#: library argument name -> CLI option, so an error names what the user typed
_OPTION = {
    "activity": "--activity-uci",
    "half_life": "--half-life-s",
    "branching_ratio": "--branching-ratio",
    "efficiency": "--efficiency",
    "counts": "--counts",
    "implant_depth": "--depth-m",
    "count_time": "--count-time-s",
    "initial_counts": "--initial-counts",
    "final_counts": "--final-counts",
    "detector_counts": "--detector-counts",
    "true_counts": "--true-counts",
}

_ACTIVITY = typer.Option(..., "--activity-uci", help="Implanted activity [µCi], > 0.")
_BRANCHING = typer.Option(
    ..., "--branching-ratio", help="Gammas per decay y [-], a fraction in (0, 1] (not %)."
)
_EFFICIENCY = typer.Option(
    ..., "--efficiency", help="Detector efficiency epsilon [-], a fraction in (0, 1]."
)
_JSON = typer.Option(False, "--json", help="Print the result as JSON (SI units).")


def _call(func: Callable[..., Any], **kwargs: Any) -> Any:
    """Call the library, renaming its field in an InputError to the CLI option."""
    try:
        return func(**kwargs)
    except InputError as exc:
        raise InputError(_OPTION.get(exc.field, exc.field), exc.value, exc.allowed) from None


def _becquerel(activity_uci: float) -> float:
    return check_positive("--activity-uci", activity_uci, "µCi") * MICROCURIE


def _emit(data: dict[str, float], as_json: bool, text: str) -> None:
    if as_json:
        from wearlife.results import dumps_strict

        typer.echo(dumps_strict(data))
    else:
        console.print(text, highlight=False)


@rii_app.command()
def particles(
    activity_uci: float = _ACTIVITY,
    half_life_s: float = typer.Option(..., "--half-life-s", help="Half-life [s], > 0."),
    branching_ratio: float | None = typer.Option(
        None,
        "--branching-ratio",
        help="Gammas per decay y [-] in (0, 1]: only to show the thesis' printed eq. (A.4), "
        "which multiplies N by y; the nuclei count does not depend on it.",
    ),
    as_json: bool = _JSON,
) -> None:
    """Nuclei to implant for an activity limit: N = A t_half / ln 2 = 5.34e4 alpha t_half (A.4)."""
    activity = _becquerel(activity_uci)
    n = _call(rii.particles_to_implant, activity=activity, half_life=half_life_s)
    data = {"particles": n, "activity_bq": activity, "half_life_s": half_life_s}
    text = f"{n:.4g} particles"
    if branching_ratio is not None:
        printed = _call(
            rii.particles_as_printed,
            activity=activity,
            half_life=half_life_s,
            branching_ratio=branching_ratio,
        )
        data["particles_as_printed_a4"] = printed
        text += (
            f"  (the thesis' printed eq. A.4, N = 5.34e4 y alpha t_half: {printed:.4g}, "
            "y times fewer)"
        )
    _emit(data, as_json, text)


@rii_app.command("count-time")
def count_time(
    counts: float = typer.Option(..., "--counts", help="Detector counts wanted C_d [-], > 0."),
    activity_uci: float = _ACTIVITY,
    branching_ratio: float = _BRANCHING,
    efficiency: float = _EFFICIENCY,
    as_json: bool = _JSON,
) -> None:
    """Counting time for C_d counts: t_d = C_d / (3.7e4 * y * alpha[µCi] * eps) (A.6)."""
    t = _call(
        rii.counting_time,
        counts=counts,
        activity=_becquerel(activity_uci),
        branching_ratio=branching_ratio,
        efficiency=efficiency,
    )
    rate = counts / t
    _emit(
        {"count_time_s": t, "count_rate_per_s": rate},
        as_json,
        f"{t:.4g} s  ({rate:.4g} counts/s)",
    )


@rii_app.command()
def detectable(
    depth_m: float = typer.Option(
        ..., "--depth-m", help="Depth of the uniformly implanted layer d0 [m], > 0."
    ),
    activity_uci: float = _ACTIVITY,
    branching_ratio: float = _BRANCHING,
    efficiency: float = _EFFICIENCY,
    count_time_s: float = typer.Option(
        ..., "--count-time-s", help="Counting time of each measurement [s], > 0."
    ),
    as_json: bool = _JSON,
) -> None:
    """Minimum wear depth detectable at 95 % confidence (from A.9 and A.17)."""
    result = _call(
        rii.minimum_detectable_wear,
        implant_depth=depth_m,
        activity=_becquerel(activity_uci),
        branching_ratio=branching_ratio,
        efficiency=efficiency,
        count_time=count_time_s,
    )
    _emit(
        result.as_dict(),
        as_json,
        f"{result.depth:.4g} m  ({100 * result.depth_fraction:.3g} % of the implanted depth; "
        f"C_i = {result.initial_counts:.4g}, C_f <= {result.max_final_counts:.4g})",
    )


@rii_app.command()
def validity(
    initial_counts: float = typer.Option(..., "--initial-counts", help="Initial count C_i [-]."),
    final_counts: float = typer.Option(..., "--final-counts", help="Final count C_f [-]."),
    as_json: bool = _JSON,
) -> None:
    """Whether a count drop shows wear at 95 %: C_f <= (sqrt(C_i) - 2)^2 (A.17)."""
    removed, half = _call(
        rii.removed_counts, initial_counts=initial_counts, final_counts=final_counts
    )
    bound = _call(rii.max_final_count, initial_counts=initial_counts)
    ok = final_counts <= bound
    _emit(
        {"measurable": ok, "max_final_counts": bound, "removed": removed, "removed_95": half},
        as_json,
        f"{'measurable' if ok else 'not measurable'}: C_f <= {bound:.6g} needed; "
        f"removed {removed:.6g} +- {half:.4g} counts (95 %)",
    )


@rii_app.command()
def efficiency(
    detector_counts: float = typer.Option(
        ..., "--detector-counts", help="Counts seen by the detector C_d [-], > 0."
    ),
    true_counts: float = typer.Option(
        ..., "--true-counts", help="True counts into 4 pi C_t [-], >= C_d."
    ),
    as_json: bool = _JSON,
) -> None:
    """Detector efficiency and its 95 % error (A.18-A.21)."""
    eps, err = _call(
        rii.efficiency_with_error, detector_counts=detector_counts, true_counts=true_counts
    )
    _emit(
        {"efficiency": eps, "efficiency_95": err, "relative_95": err / eps},
        as_json,
        f"{eps:.4g} +- {err:.3g} (95 %)",
    )
