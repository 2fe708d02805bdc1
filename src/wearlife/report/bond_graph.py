r"""The ``wec`` power take-off as a bond graph, with the mean power through each bond.

Yang, Hals & Moan model their WEC as a bond graph: the waves are an effort source (Se) on the
buoy's velocity junction (1), which holds the buoy mass and added mass (I), the hydrostatic
stiffness (C), the radiation and heave drag (R), the end stops (C:R, when the case has them)
and the seal friction (R); the piston area
transforms (TF) velocity into the oil flow of the chambers (0 junction: chamber compliances C,
check valves R), which feed the accumulators (0 junction: gas C, motor leakage R); the motor
displacement transforms (TF) pressure into shaft torque (1 junction: shaft friction R, shaft
inertia and compliance), and the generator gyrates (GY) shaft speed into the electric load (R).

The mean power on each bond comes from the run's energy budget over the statistics window
(``summary.json`` ``energy``): a side bond carries the mean power its element dissipates or
stores (``losses_mean_power_by_element``, ``stored_change`` / window), and each bond of the
main chain carries what the bond before it carried less the side bonds between them, so every
junction balances (power conservation at 0 and 1 junctions, and through TF and GY, which are
power-conserving). The chain ends in the generator's mean power; what is left over is the
budget's residual.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from html import escape
from typing import Any


@dataclass(frozen=True)
class Bond:
    """One bond: from node, to node, its mean power [W] (positive in the arrow's direction)."""

    source: str
    target: str
    power: float


@dataclass(frozen=True)
class Node:
    """One element or junction: its id, bond-graph symbol, label and position in the drawing."""

    key: str
    symbol: str
    label: str
    x: float
    y: float


#: Main chain, left to right: (key, symbol, label).
CHAIN = (
    ("waves", "Se", "waves (F_exc)"),
    ("buoy", "1", "buoy velocity"),
    ("piston", "TF", "piston area"),
    ("chambers", "0", "chamber pressures"),
    ("accumulators", "0", "HP / LP pressures"),
    ("motor", "TF", "motor displacement"),
    ("shaft", "1", "shaft speed"),
    ("generator", "GY", "generator"),
    ("load", "R", "electric load"),
)

#: Side elements: (key, junction, symbol, label, budget entries summed, above the chain).
SIDES = (
    (
        "mass",
        "buoy",
        "I:C",
        "mass, hydrostatics",
        ("stored:buoy", "stored:nonlinear_hydrostatic"),
        True,
    ),
    ("drag", "buoy", "R", "heave drag", ("loss:viscous_drag",), False),
    ("stops", "buoy", "C:R", "end stops", ("stored:end_stop", "loss:end_stop_loss"), False),
    ("seal", "buoy", "R", "seal friction", ("loss:seal_friction",), False),
    ("latch", "buoy", "R", "latching", ("loss:latching",), True),
    (
        "oil",
        "chambers",
        "C",
        "chamber compliance",
        ("stored:oil", "loss:compressibility_exchange"),
        True,
    ),
    ("valves", "chambers", "R", "check valves", ("loss:valves",), False),
    ("gas", "accumulators", "C", "accumulators (gas)", ("stored:gas",), True),
    ("leak", "accumulators", "R", "motor leakage", ("loss:motor_leakage",), False),
    ("friction", "shaft", "R", "motor friction", ("loss:motor_friction",), False),
    (
        "shaft_store",
        "shaft",
        "I:R",
        "shaft inertia, damping",
        ("stored:shaft", "loss:shaft_damping"),
        True,
    ),
)


def _budget_power(energy: dict[str, Any], entry: str) -> float:
    kind, name = entry.split(":")
    span = energy["window_s"][1] - energy["window_s"][0]
    if kind == "loss":
        return float(energy["losses_mean_power_by_element"].get(name, 0.0))
    return float(energy["stored_change"].get(name, 0.0)) / span


def bonds_from_energy(energy: dict[str, Any]) -> list[Bond]:
    """Bonds of the PTO with their mean powers [W] from a ``wec`` summary's ``energy`` table."""
    side_power = {
        key: sum(_budget_power(energy, e) for e in entries) for key, _, _, _, entries, _ in SIDES
    }
    return _chain_bonds(
        CHAIN,
        SIDES,
        side_power,
        float(energy["absorbed_mean_power"]),
        float(energy["generator_mean_power"]),
    )


def _chain_bonds(
    chain: tuple, sides: tuple, side_power: dict[str, float], absorbed: float, generator: float
) -> list[Bond]:
    """Bonds of ``chain``: each carries the one before it less the side bonds between them.

    The last one (into the load) carries the generator's power, so the residual shows at GY.
    """
    bonds: list[Bond] = []
    flow = absorbed
    keys = [key for key, _, _ in chain]
    for i in range(len(keys) - 1):
        here = keys[i]
        for key, junction, *_ in sides:
            if junction == here:
                bonds.append(Bond(here, key, side_power[key]))
                flow -= side_power[key]
        if keys[i + 1] == "load":
            flow = generator
        bonds.append(Bond(here, keys[i + 1], flow))
    return bonds


def layout(chain: tuple = CHAIN, sides: tuple = SIDES) -> list[Node]:
    """Positions of the chain and side nodes in the SVG's coordinates."""
    nodes = [Node(k, s, label, 60.0 + 118.0 * i, 200.0) for i, (k, s, label) in enumerate(chain)]
    where = {n.key: n for n in nodes}
    count: dict[tuple[str, bool], int] = {}
    for key, junction, symbol, label, _, above in sides:
        j = where[junction]
        n = count.get((junction, above), 0)
        count[(junction, above)] = n + 1
        dx = -42.0 + 84.0 * n if junction in _PAIRED else 0.0
        nodes.append(Node(key, symbol, label, j.x + dx, j.y + (-110.0 if above else 110.0)))
    return nodes


#: Junctions with two side elements on one side of the chain (drawn side by side).
_PAIRED = {"buoy", "flap"}

#: The chain of a hinged flap and one cylinder on its linkage: the flap's angular velocity
#: junction (rotational port: moment M, rate θ̇) and the cylinder's stroke-rate junction
#: (linear port: force F, rate ṡ) joined by the linkage, a transformer of modulus ds/dθ
#: (M = (ds/dθ) F, ṡ = (ds/dθ) θ̇, so M θ̇ = F ṡ), then the cylinder's circuit as for ``wec``.
FLAP_CHAIN = (
    ("waves", "Se", "waves (M_exc)"),
    ("flap", "1", "flap rate θ̇"),
    ("linkage", "TF", "linkage ds/dθ"),
    ("rod", "1", "stroke rate ṡ"),
    *CHAIN[2:],
)

#: Side elements of :data:`FLAP_CHAIN`, as :data:`SIDES`; ``{c}`` is the cylinder's name, ``*``
#: any component's, ``others`` the circuits of the other cylinders.
FLAP_SIDES = (
    ("mass", "flap", "I:C", "flap inertia, hydrostatics", ("stored:buoy",), True),
    ("others", "flap", "TF", "other cylinders", ("others",), True),
    ("stops", "flap", "C:R", "hinge stops", ("stored:*.end_stop", "loss:*.end_stop_loss"), False),
    ("seal", "rod", "R", "seal friction", ("loss:{c}.seal_friction",), False),
    (
        "oil",
        "chambers",
        "C",
        "chamber compliance",
        ("stored:{c}.oil", "loss:{c}.compressibility_exchange"),
        True,
    ),
    ("valves", "chambers", "R", "check valves", ("loss:{c}.valves",), False),
    ("gas", "accumulators", "C", "accumulators (gas)", ("stored:{c}.gas",), True),
    ("leak", "accumulators", "R", "motor leakage", ("loss:{c}.motor_leakage",), False),
    ("friction", "shaft", "R", "motor friction", ("loss:{c}.motor_friction",), False),
    (
        "shaft_store",
        "shaft",
        "I:R",
        "shaft inertia, damping",
        ("stored:{c}.shaft", "loss:{c}.shaft_damping"),
        True,
    ),
)


def _window_powers(energy: dict[str, Any]) -> dict[str, dict[str, float]]:
    """A ``wec_bodies`` summary's window mean powers by kind (loss, stored, useful) [W]."""
    return {
        "loss": energy["losses_mean_power_by_element"],
        "stored": energy["stored_mean_power_by_store"],
        "useful": energy["useful_mean_power_by_element"],
    }


def flap_bonds(energy: dict[str, Any], cylinder: str) -> list[Bond]:
    """Bonds of a hinged flap and its cylinder ``cylinder`` (:data:`FLAP_CHAIN`) [W].

    From a ``wec_bodies`` summary's ``energy_balance`` (window mean powers by element): the
    flap's junction hands the linkage what the waves give less its own storage, the hinge
    stops and the other cylinders' circuits (each the sum of its losses, storage and
    generator); the load gets this cylinder's generator power.
    """
    powers = _window_powers(energy)
    prefix = f"{cylinder}."
    generators = {k.split(".", 1)[0] for k in powers["useful"] if "." in k}

    def entry(spec: str) -> float:
        if spec == "others":
            return sum(
                v
                for table in powers.values()
                for k, v in table.items()
                if k.split(".", 1)[0] in generators - {cylinder}
            )
        kind, name = spec.split(":")
        name = name.format(c=cylinder)
        table = powers[kind]
        if name.startswith("*."):
            return sum(v for k, v in table.items() if k.split(".", 1)[-1] == name[2:])
        return float(table.get(name, 0.0))

    side_power = {key: sum(entry(e) for e in entries) for key, _, _, _, entries, _ in FLAP_SIDES}
    useful = sum(v for k, v in powers["useful"].items() if k.startswith(prefix))
    return _chain_bonds(
        FLAP_CHAIN, FLAP_SIDES, side_power, float(energy["absorbed_mean_power"]), useful
    )


def flap_labels(component: dict[str, Any], moment_arm: float) -> dict[str, str]:
    """Labels of the flap chain's TF and GY nodes, with their moduli.

    ``component`` is the cylinder's table in a ``wec_bodies`` summary's ``components``,
    ``moment_arm`` its ds/dθ with the flap upright [m/rad].
    """
    return {
        "linkage": f"linkage ds/dθ {moment_arm:.3g} m/rad",
        **parameter_labels(component),
    }


def _watts(power: float) -> str:
    return f"{power / 1e3:.3g} kW" if abs(power) >= 1e3 else f"{power:.3g} W"


def parameter_labels(pto: dict[str, Any]) -> dict[str, str]:
    """Labels of the TF and GY nodes with their moduli, from a ``wec`` summary's ``pto``."""
    area = math.pi * pto["cylinder"]["piston_diameter"] ** 2 / 4.0
    return {
        "piston": f"piston area {area:.3g} m²",
        "motor": f"motor {pto['motor']['displacement']:.3g} m³/rad",
        "load": f"load c_g {pto['generator']['damping']:.3g} N m s/rad",
    }


def svg(
    bonds: list[Bond],
    *,
    labels: dict[str, str] | None = None,
    title: str = "",
    chain: tuple = CHAIN,
    sides: tuple = SIDES,
) -> str:
    """Inline SVG of the bond graph: symbols, half-arrow bonds and their mean powers.

    ``labels`` replaces the label of some nodes (by key, e.g. :func:`parameter_labels`);
    ``chain`` and ``sides`` are :data:`CHAIN` / :data:`SIDES` or :data:`FLAP_CHAIN` /
    :data:`FLAP_SIDES`.
    """
    nodes = {
        n.key: Node(n.key, n.symbol, (labels or {}).get(n.key, n.label), n.x, n.y)
        for n in layout(chain, sides)
    }
    width = max(n.x for n in nodes.values()) + 80.0
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {width:.0f} 400" '
        f'width="{width:.0f}" height="400" role="img" aria-label="bond graph">',
        f"<title>{escape(title or 'bond graph of the power take-off')}</title>",
        "<style>text{font-family:sans-serif}.sym{font-size:18px;font-weight:bold}"
        ".lab{font-size:10px;fill:#444}.pw{font-size:11px;fill:#05a}</style>",
    ]
    for bond in bonds:
        a, b = nodes[bond.source], nodes[bond.target]
        parts.append(_bond(a, b, bond.power))
    for n in nodes.values():
        parts.append(
            f'<circle cx="{n.x:.0f}" cy="{n.y:.0f}" r="20" fill="white" stroke="#333"/>'
            f'<text class="sym" x="{n.x:.0f}" y="{n.y + 6:.0f}" text-anchor="middle">'
            f"{escape(n.symbol)}</text>"
            f'<text class="lab" x="{n.x:.0f}" y="{n.y + (34 if n.y >= 200 else -28):.0f}" '
            f'text-anchor="middle">{escape(n.label)}</text>'
        )
    parts.append("</svg>")
    return "".join(parts)


def _bond(a: Node, b: Node, power: float) -> str:
    """A bond from ``a`` to ``b`` with its half arrow at ``b`` and the power label."""
    dx, dy = b.x - a.x, b.y - a.y
    length = (dx * dx + dy * dy) ** 0.5
    ux, uy = dx / length, dy / length
    x0, y0 = a.x + 22 * ux, a.y + 22 * uy
    x1, y1 = b.x - 22 * ux, b.y - 22 * uy
    # half arrow: a barb on one side of the bond's end
    hx, hy = x1 - 10 * ux - 7 * uy, y1 - 10 * uy + 7 * ux
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    horizontal = abs(dy) < 1.0
    lx, ly = (mx, my - 7) if horizontal else (mx + 6 if dx >= 0 else mx - 6, my)
    anchor = "middle" if horizontal else ("start" if dx >= 0 else "end")
    return (
        f'<line x1="{x0:.1f}" y1="{y0:.1f}" x2="{x1:.1f}" y2="{y1:.1f}" stroke="#333"/>'
        f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{hx:.1f}" y2="{hy:.1f}" stroke="#333"/>'
        f'<text class="pw" x="{lx:.1f}" y="{ly:.1f}" text-anchor="{anchor}">'
        f"{escape(_watts(power))}</text>"
    )
