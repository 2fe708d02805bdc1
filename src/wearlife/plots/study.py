"""The figure of a design study: its designs in two objectives, the front, the current design."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from wearlife.plots import single_axes


def pareto_front(
    x: np.ndarray,
    y: np.ndarray,
    *,
    feasible: np.ndarray,
    front: np.ndarray,
    current: np.ndarray,
    x_label: str,
    y_label: str,
    title: str,
) -> Figure:
    """Designs at (``x``, ``y``): feasible filled, infeasible hollow, the front joined.

    ``front`` marks the non-dominated feasible designs, ``current`` the case's own design
    (ringed). Designs with a non-finite coordinate are left out.
    """
    fig, ax = single_axes(7.0, 5.0)
    x, y = np.asarray(x, float), np.asarray(y, float)
    shown = np.isfinite(x) & np.isfinite(y)
    ok = shown & feasible
    bad = shown & ~feasible
    ax.scatter(x[ok], y[ok], s=30, color="tab:blue", label="feasible design", zorder=3)
    ax.scatter(
        x[bad], y[bad], s=30, facecolors="none", edgecolors="tab:red", label="infeasible design"
    )
    on = shown & front
    if on.any():
        order = np.argsort(x[on])
        ax.plot(x[on][order], y[on][order], "-", color="tab:green", lw=1.5, zorder=2)
        ax.scatter(x[on], y[on], s=60, color="tab:green", label="non-dominated", zorder=4)
    mine = shown & current
    if mine.any():
        ax.scatter(
            x[mine],
            y[mine],
            s=180,
            facecolors="none",
            edgecolors="black",
            lw=2.0,
            label="current design",
            zorder=5,
        )
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return fig
