"""Terminal tables of ``wearlife reliability``: probabilities, budget, maintenance."""

from __future__ import annotations

from rich.markup import escape
from rich.table import Table

from wearlife.cli.app import console, print_table
from wearlife.config.long_term import ReliabilitySection
from wearlife.formatting import format_number
from wearlife.reliability.study import ReliabilityStudy


def _num(value: float | None, fmt: str | None = None) -> str:
    """``value`` in ``fmt``, by default :func:`format_number`'s figures; ``n/a`` for None."""
    if value is None:
        return "n/a"
    return format_number(value) if fmt is None else format(value, fmt)


def _probabilities(study: ReliabilityStudy, spec: ReliabilitySection) -> None:
    res = study.result
    lo, hi = res.target_life_ci
    table = Table(
        title=f"P(T_life < t) (FORM: P = Phi(-beta)); life at R = {spec.target_reliability:g}: "
        f"{format_number(res.target_life)} h ({spec.confidence:.0%} interval "
        f"{format_number(lo)}-{format_number(hi)} h)"
    )
    for name in (
        "t [h]",
        "Monte Carlo",
        "MC c.o.v.",
        "MC samples",
        "MC converged",
        "FORM",
        "beta",
    ):
        table.add_column(escape(name), justify="right")
    capped = []
    for p in res.points:
        mc, fm = p["monte_carlo"], p["form"]
        if mc["converged"]:
            status = "yes"
        else:
            status = "[red]NO: cap reached[/red]" if mc["cap_reached"] else "[red]NO[/red]"
            capped.append(p["t_hours"])
        table.add_row(
            f"{p['t_hours']:.5g}",
            f"{mc['probability']:.4g}",
            _num(mc["coefficient_of_variation"], ".3g"),
            f"{mc['samples']}",
            status,
            _num(fm["probability"], ".4g") if fm["converged"] else "[red]not converged[/red]",
            _num(fm["beta"], ".4g"),
        )
    print_table(console, table)
    if capped:
        console.print(
            f"[bold red]warning: the Monte Carlo at t = {', '.join(f'{t:g}' for t in capped)} h "
            f"stopped at its sample cap above mc_target_cov = {spec.mc_target_cov:g}; raise "
            "reliability.mc_max_samples or set mc_until_target = true[/bold red]"
        )


def _budget(study: ReliabilityStudy, spec: ReliabilitySection) -> None:
    table = Table(
        title=f"uncertainty budget of the life at R = {spec.target_reliability:g} "
        f"({format_number(study.result.target_life)} h)"
    )
    for name in ("source", "kind", "effect [h]", "FORM alpha^2", "how"):
        table.add_column(escape(name), justify="left" if name in ("source", "how") else "right")
    for row in study.budget:
        effect = row["effect_hours"]
        shown = (
            "n/a"
            if effect is None
            else (f"±{effect:.4g}" if row["kind"] == "interval" else f"{effect:+.4g}")
        )
        table.add_row(
            escape(row["source"]),
            row["kind"],
            shown,
            _num(row.get("importance"), ".3f"),
            escape(row["note"]),
        )
    print_table(console, table)


def _maintenance(study: ReliabilityStudy) -> None:
    m = study.result.maintenance
    if not m:
        return
    if "replacement" in m:
        r = m["replacement"]
        lo, hi = r["interval_hours_ci"]
        console.print(
            f"replacement interval for P(failure before replacement) <= "
            f"{r['failure_probability']:g}: {format_number(r['interval_hours'])} h (MC, interval "
            f"{format_number(lo)}-{format_number(hi)} h; FORM "
            f"{_num(r['interval_hours_form'])} h)"
        )
    if "service" in m:
        s = m["service"]
        mc, fm = s["monte_carlo"], s["form"]
        console.print(
            f"P(failure within the service interval {s['interval_hours']:g} h): "
            f"{mc['probability']:.4g} (MC, c.o.v. {_num(mc['coefficient_of_variation'], '.3g')}"
            f"{'' if mc['converged'] else ', NOT converged'}); FORM "
            f"{_num(fm['probability'], '.4g')}"
        )


def _seals(study: ReliabilityStudy, spec: ReliabilitySection) -> None:
    """Each seal's and the machine's P(T < t) and life at the target (several seals)."""
    seals = study.seals
    if seals is None:
        return
    machine, by = seals["machine"], seals["by_component"]
    table = Table(
        title=f"machine of {len(by)} seals (fails with its first seal; {seals['samples']} joint "
        f"samples): life at R = {spec.target_reliability:g}: "
        f"{format_number(machine['life_at_target_hours'])} h (bounds: independent "
        f"{format_number(machine['life_at_target_hours_independent'])} h, correlated "
        f"{format_number(machine['life_at_target_hours_correlated'])} h)"
    )
    for name in ("t [h]", *by, "machine", "independent", "correlated"):
        table.add_column(escape(name), justify="right")
    for i, row in enumerate(machine["failure_probability"]):
        table.add_row(
            f"{row['t_hours']:.5g}",
            *(f"{seal['failure_probability'][i]['probability']:.4g}" for seal in by.values()),
            f"{row['joint']:.4g}",
            f"{row['independent']:.4g}",
            f"{row['correlated']:.4g}",
        )
    table.add_row(
        f"life at R = {spec.target_reliability:g} [h]",
        *(format_number(seal["life_at_target_hours"]) for seal in by.values()),
        format_number(machine["life_at_target_hours"]),
        format_number(machine["life_at_target_hours_independent"]),
        format_number(machine["life_at_target_hours_correlated"]),
    )
    print_table(console, table)


def print_reliability(study: ReliabilityStudy, spec: ReliabilitySection) -> None:
    """Print the probabilities with convergence, the budget and the maintenance answers.

    In a machine of several seals, also each seal's and the machine's (series system).
    """
    _probabilities(study, spec)
    _seals(study, spec)
    _budget(study, spec)
    _maintenance(study)
    info = study.aggregates
    if "surface_loo_rms_relative_error" in info:
        console.print(
            f"response surface: leave-one-out rms error "
            f"{info['surface_loo_rms_relative_error']:.3g} (max "
            f"{info['surface_loo_max_relative_error']:.3g}; limit "
            f"{spec.response_surface_max_loo_error:g})"
        )
