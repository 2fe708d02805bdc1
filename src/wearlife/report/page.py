"""One self-contained HTML page for a result folder: a run, sweep, reliability or design study.

Everything is inside the file: the folder's PNG figures as base64 ``data:`` images, the
summary as tables, for a ``wec`` run the energy budget per component as a figure and the PTO
as an inline SVG bond graph (:mod:`wearlife.report.bond_graph`). No external script, style
sheet or font; a short inline script only checks that every image decoded and writes an error
to the console otherwise (the browser test reads the console).
"""

from __future__ import annotations

import base64
import io
import json
from datetime import UTC, datetime
from html import escape
from pathlib import Path
from typing import Any

from matplotlib.figure import Figure

from wearlife import __version__
from wearlife.errors import InputError
from wearlife.formatting import format_number
from wearlife.report import bond_graph
from wearlife.results import summary_unit
from wearlife.wec.linkage_cylinder import Linkage

_STYLE = """
body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}
td,th{border:1px solid #ddd;padding:.2em .6em;text-align:right}
td:first-child,th:first-child{text-align:left;font-family:monospace}
figure{display:inline-block;margin:.5em;vertical-align:top}
figure img{max-width:520px;border:1px solid #eee}figcaption{font-size:.8em;color:#555}
.note{color:#555;font-size:.9em}
"""

_CHECK = """
window.addEventListener('load', function () {
  var bad = Array.prototype.filter.call(document.images, function (im) {
    return !(im.complete && im.naturalWidth > 0);
  });
  if (bad.length) { console.error('report: ' + bad.length + ' images did not decode'); }
  else { document.body.setAttribute('data-images-ok', String(document.images.length)); }
});
"""


def folder_kind(summary: dict[str, Any]) -> str:
    """``run``, ``sweep``, ``reliability`` or ``study`` from a folder's ``summary.json``."""
    if "long_term" in summary and "sweep" in summary:
        return "sweep"
    if "study" in summary and "designs" in summary:
        return "study"
    if "reliability" in summary and "aggregates" in summary:
        return "reliability"
    return "run"


def _png(data: bytes, caption: str) -> str:
    encoded = base64.b64encode(data).decode("ascii")
    return (
        f'<figure><img alt="{escape(caption)}" src="data:image/png;base64,{encoded}">'
        f"<figcaption>{escape(caption)}</figcaption></figure>"
    )


def _figure_png(fig: Figure) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    return buffer.getvalue()


def _flatten(tree: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(tree, dict):
        rows: list[tuple[str, Any]] = []
        for key, value in tree.items():
            rows += _flatten(value, f"{prefix}.{key}" if prefix else str(key))
        return rows
    return [(prefix, tree)]


def _cell(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        return escape(str(value))
    if isinstance(value, float):
        return format_number(value)
    if isinstance(value, list) and len(value) > 8:
        return escape(f"[{len(value)} values]")
    if isinstance(value, list):
        return escape(", ".join(_cell(v) if not isinstance(v, dict) else "{...}" for v in value))
    return escape(str(value))


def _table(rows: list[tuple[str, Any]]) -> str:
    """Rows ``quantity | value | unit`` (units from the summary-unit registry), no empty rows."""
    body = "".join(
        f"<tr><td>{escape(k)}</td><td>{_cell(v)}</td><td>{escape(_unit(k))}</td></tr>"
        for k, v in rows
        if v is not None
    )
    return f"<table><tr><th>quantity</th><th>value</th><th>unit</th></tr>{body}</table>"


def _unit(key: str) -> str:
    unit = summary_unit(key)
    return "" if unit is None else ("-" if unit == "1" else unit)


#: What each figure of a run folder shows (its caption; others are named by their file).
CAPTIONS = {
    "position_turning_points": "Position of the seal over time with the turning points of its "
    "motion (the ends of each sliding stroke).",
    "sliding_distance_fit": "Cumulative sliding distance over time and its linear fit, whose "
    "slope is the mean sliding speed of the life.",
    "amplitude_histogram": "Distribution of the motion amplitudes between turning points.",
    "wear_depth": "Archard wear depth over time, extrapolated to the allowed wear.",
    "velocity_position": "Sliding velocity and position of the piston ring; the bottom row "
    "marks the spans when the latch holds the buoy.",
    "pressures": "Pressures of the cylinder chambers and of the accumulators.",
    "normal_force": "Normal force between the seal and the cylinder.",
    "spectra": "Spectra of the wave elevation and of the heave, with their peaks.",
    "valve_characteristic": "Check-valve flow against pressure drop: the orifice law and its "
    "regularised form.",
    "heave_motion": "Heave of the buoy over time.",
    "wave_elevation": "Wave elevation at the buoy over time.",
    "pareto": "The designs of the study in its first two objectives: feasible (filled), "
    "infeasible (hollow), the non-dominated set joined, the current design ringed.",
}


def _caption(stem: str) -> str:
    return CAPTIONS.get(stem, stem.replace("_", " "))


def energy_figure(energy: dict[str, Any]) -> Figure:
    """Mean power per component over the statistics window [W]: generator, losses, storage."""
    span = energy["window_s"][1] - energy["window_s"][0]
    items = [("generator (electric)", energy["generator_mean_power"])]
    items += [(k.replace("_", " "), v) for k, v in energy["losses_mean_power_by_element"].items()]
    items += [(f"stored: {k}", v / span) for k, v in energy["stored_change"].items()]
    items.append(("absorbed from the waves", energy["absorbed_mean_power"]))
    fig = Figure(figsize=(7.0, 0.32 * len(items) + 1.2))
    ax = fig.add_subplot()
    names = [n for n, _ in items]
    values = [v for _, v in items]
    colours = ["#2a7"] + ["#c44"] * (len(items) - 2) + ["#36c"]
    bars = ax.barh(range(len(items)), values, color=colours)
    labels = [f"{v:,.0f} W" if abs(v) >= 10 else f"{v:.2g} W" for v in values]
    ax.bar_label(bars, labels=labels, padding=3, fontsize=8)
    ax.set_yticks(range(len(items)), names)
    ax.invert_yaxis()
    ax.set_xscale("symlog", linthresh=1.0)
    left, right = ax.get_xlim()
    ax.set_xlim(left * 30 if left < -1 else left, right * 30)  # room for the labels
    ax.set_xlabel("mean power over the statistics window [W] (symmetric log scale)")
    ax.set_title("energy budget per component")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return fig


def _run_sections(summary: dict[str, Any]) -> list[str]:
    out = []
    life = summary.get("life", {})
    if life:
        out.append("<h2>Life</h2>" + _table(_flatten(life, "life")))
    energy = summary.get("energy")
    if summary.get("case", {}).get("kind") == "wec" and energy:
        bonds = bond_graph.bonds_from_energy(energy)
        out.append(
            "<h2>Energy budget</h2>"
            + _png(
                _figure_png(energy_figure(energy)),
                "Mean power of each component over the statistics window: the generator (green), "
                "the losses (red), storage and the power absorbed from the waves (blue).",
            )
            + f'<p class="note">balance residual {energy["balance_residual"]:.2g} of the '
            "absorbed energy.</p>"
        )
        out.append(
            "<h2>The power take-off as a bond graph</h2>"
            '<p class="note">Se effort source, I inertia, C compliance, R resistance, TF '
            "transformer, GY gyrator, 0 / 1 common-effort / common-flow junctions (the bond graph "
            "of Yang, Hals &amp; Moan). Each bond carries its mean power over the statistics "
            "window, from the energy budget; a negative side power is energy the element "
            "released.</p>"
            + bond_graph.svg(bonds, labels=bond_graph.parameter_labels(summary["pto"]))
        )
    out += _flap_bond_graphs(summary)
    return out


def _flap_bond_graphs(summary: dict[str, Any]) -> list[str]:
    """A bond graph per cylinder on a hinged flap's linkage (``wec_bodies`` runs with them)."""
    energy = summary.get("energy_balance")
    cylinders = [c for c in summary.get("components", []) if c.get("type") == "linkage_cylinder"]
    if not cylinders or not energy or "useful_mean_power_by_element" not in energy:
        return []
    out = [
        "<h2>The flap and its cylinders as bond graphs</h2>"
        '<p class="note">The flap\'s rotational port (moment M, angular velocity θ̇) drives '
        "each cylinder's linear port (force F, stroke rate ṡ) through the linkage, a "
        "transformer TF of modulus ds/dθ (M = (ds/dθ) F, ṡ = (ds/dθ) θ̇); each bond carries its "
        "mean power over the statistics window, from the energy budget.</p>"
    ]
    for c in cylinders:
        arm = Linkage(
            hinge=tuple(c["hinge"]), rod_end=tuple(c["rod_end"]), barrel=tuple(c["barrel"])
        ).stroke(0.0)[1]
        out.append(
            f"<h3>{escape(c['name'])}</h3>"
            + bond_graph.svg(
                bond_graph.flap_bonds(energy, c["name"]),
                labels=bond_graph.flap_labels(c, arm),
                title=f"bond graph of the flap and {c['name']}",
                chain=bond_graph.FLAP_CHAIN,
                sides=bond_graph.FLAP_SIDES,
            )
        )
    return out


def _sweep_sections(summary: dict[str, Any]) -> list[str]:
    lt = summary["long_term"]
    life = lt.get("life", {}).get("hours")
    rows = "".join(
        f"<tr><td>{r['index']}</td><td>{r['hs']:.3g}</td><td>{r['period']:.3g}</td>"
        f"<td>{r['probability']:.3g}</td><td>{r['mean_sliding_speed']:.3g}</td>"
        f"<td>{100 * r['contribution']:.1f}</td></tr>"
        for r in lt.get("top_contributors", [])
    )
    kind = escape(str((lt.get("top_contributors") or [{}])[0].get("period_kind", "T")))
    return [
        f"<h2>Long-term life: {format_number(life)} h</h2>"
        if life is not None
        else "<h2>Long-term life</h2>",
        "<table><tr><th>state</th><th>Hs [m]</th>"
        f"<th>{kind} [s]</th><th>probability [-]</th><th>v [m/s]</th><th>share [%]</th></tr>"
        f"{rows}</table>",
    ]


def _study_sections(summary: dict[str, Any]) -> list[str]:
    """The designs of a study folder: values, objectives, feasibility; the best design."""
    study = summary["study"]
    designs = summary["designs"]
    objectives = study["objectives"]
    keys = list(designs[0]["values"]) if designs else []
    front = set(study["non_dominated"])
    head = "".join(f"<th>{escape(k)}</th>" for k in ["design", *keys, *objectives])
    rows = "".join(
        "<tr>"
        + f"<td>{d['design']}{' (current)' if d['current'] else ''}</td>"
        + "".join(f"<td>{_cell(d['values'][k])}</td>" for k in keys)
        + "".join(f"<td>{_cell(d['metrics'][o])}</td>" for o in objectives)
        + f"<td>{'yes' if d['design'] in front else ''}</td></tr>"
        for d in designs
    )
    best = summary.get("best")
    line = (
        "no design meets the constraints"
        if best is None
        else f"best feasible design by {best['objective']}: design {best['design']}"
        + (
            ""
            if best["gain_over_current"] is None
            else f", {100 * best['gain_over_current']:+.1f} % over the current design"
        )
    )
    constraints = "; ".join(study["constraints"]) or "none"
    return [
        f"<h2>Design study: {study['designs']} designs, {study['feasible_designs']} feasible</h2>",
        f'<p class="note">constraints: {escape(constraints)}; {escape(line)}.</p>',
        f"<table><tr>{head}<th>non-dominated</th></tr>{rows}</table>",
    ]


def build_report(folder: str | Path) -> str:
    """The HTML page of the result folder ``folder`` (which holds a ``summary.json``)."""
    root = Path(folder)
    summary_path = root / "summary.json"
    if not summary_path.is_file():
        raise InputError("DIR", str(root), "is not a wearlife result folder (no summary.json)")
    try:
        summary = json.loads(summary_path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise InputError("DIR", str(summary_path), "cannot be read (not UTF-8 text)") from None
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError("DIR", str(summary_path), f"cannot be read ({exc})") from None
    if not isinstance(summary, dict) or not isinstance(summary.get("case", {}), dict):
        raise InputError(
            "DIR",
            str(summary_path),
            "is not a summary wearlife wrote (a JSON object with a case table)",
        )
    try:
        return _page(root, summary)
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
        raise InputError(
            "DIR",
            str(summary_path),
            f"is not a summary wearlife wrote ({type(exc).__name__}: {exc} in its tables)",
        ) from None


def _page(root: Path, summary: dict[str, Any]) -> str:
    """The HTML page of ``summary`` (a result folder's summary.json) and the folder's figures."""
    kind = folder_kind(summary)
    case = summary.get("case", {})
    title = f"wearlife {kind}: {case.get('name', root.name)}"
    sections = [
        f"<h1>{escape(title)}</h1>",
        f'<p class="note">case kind {escape(str(case.get("kind")))}, file '
        f"{escape(str(case.get('file')))}; results of wearlife "
        f"{escape(str(summary.get('wearlife_version')))} from "
        f"{escape(str(summary.get('created_utc')))}; page made by wearlife {__version__} at "
        f"{datetime.now(UTC).isoformat(timespec='seconds')}.</p>",
    ]
    if kind == "run":
        sections += _run_sections(summary)
    elif kind == "sweep":
        sections += _sweep_sections(summary)
    elif kind == "study":
        sections += _study_sections(summary)
    figures = sorted(root.glob("*.png"))
    if figures:
        sections.append(
            "<h2>Figures</h2>" + "".join(_png(p.read_bytes(), _caption(p.stem)) for p in figures)
        )
    sections.append("<h2>Summary</h2>")
    for name, value in summary.items():
        if isinstance(value, dict):
            sections.append(f"<h3>{escape(name)}</h3>" + _table(_flatten(value, name)))
    return (
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>{escape(title)}</title><style>{_STYLE}</style></head><body>"
        + "".join(sections)
        + f"<script>{_CHECK}</script></body></html>\n"
    )
