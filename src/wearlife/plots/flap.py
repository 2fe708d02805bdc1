"""Plots of a hinged flap with cylinders on a linkage: angle, strokes, chamber pressures.

``matplotlib.figure.Figure`` only (no pyplot); every function returns a Figure.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from wearlife.wec.model import WecResult


def cylinder_names(sim: WecResult) -> list[str]:
    """The cylinders of ``sim``: a stroke (tag ``stroke``) and chamber pressures, in order."""
    names = [name.split(".", 1)[0] for name in sim.tagged("stroke")]
    return [n for n in names if f"{n}.pressure_a" in sim.dataset.data_vars]


def flap_and_cylinders(sim: WecResult, dof: str) -> Figure:
    """Flap angle [rad; deg on the right], each cylinder's stroke [m] and pressures [MPa].

    Against time; the pressures are each cylinder's chambers A and B.

    Parameters
    ----------
    sim : WecResult
        A run whose hinge DOF is ``dof`` (outputs ``<dof>.position``) and whose cylinders tag
        their stroke ``stroke`` and have ``pressure_a`` / ``pressure_b`` outputs.
    dof : str
        The flap's hinge DOF.
    """
    t = sim.time
    names = cylinder_names(sim)
    fig = Figure(figsize=(9, 7.5), layout="constrained")
    ax_angle, ax_stroke, ax_p = fig.subplots(3, 1, sharex=True)
    theta = sim.output(f"{dof}.position")
    ax_angle.plot(t, theta, lw=0.6, color="tab:blue")
    ax_angle.set(ylabel="flap angle θ [rad]", title="flap angle, cylinder strokes and pressures")
    deg = ax_angle.secondary_yaxis("right", functions=(np.degrees, np.radians))
    deg.set_ylabel("θ [deg]")
    for name in names:
        ax_stroke.plot(t, sim.output(f"{name}.stroke"), lw=0.6, label=name)
        for chamber, style in (("a", "-"), ("b", "--")):
            ax_p.plot(
                t,
                sim.output(f"{name}.pressure_{chamber}") / 1e6,
                style,
                lw=0.6,
                label=f"{name} chamber {chamber.upper()}",
            )
    ax_stroke.set(ylabel="stroke s [m]")
    ax_p.set(xlabel="time [s]", ylabel="chamber pressure [MPa]")
    for ax in (ax_stroke, ax_p):
        if names:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    for ax in (ax_angle, ax_stroke, ax_p):
        ax.grid(alpha=0.3)
    return fig


__all__ = ["cylinder_names", "flap_and_cylinders"]
