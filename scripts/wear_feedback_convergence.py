"""Convergence of the wear-geometry feedback in its re-solve interval, and its cost.

Runs the bundled Diesel case's wear with profile feedback at the case's depth steps and at half
of them (``feedback_crown_steps`` doubled, ``feedback_flat_step`` halved) for each friction
model, and prints per speed the 500 h worn width with and without feedback, the relative change
on halving, the cycles re-solved and the wall time. Usage::

    PYTHONPATH=src python scripts/wear_feedback_convergence.py [case.toml]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from wearlife.cases.diesel import simulate, worn_engine
from wearlife.config import load_case
from wearlife.engine.cycle import simulate_cycle, with_friction_model
from wearlife.wear.fire_ring import wear_from_case
from wearlife.wear.fire_ring_feedback import wear_feedback
from wearlife.wear.mixed_regime_wear import wear_integrals

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"


def feedback_widths(loaded, model: str, halve: bool) -> tuple[dict, dict, float]:
    """Per speed (worn width with feedback, without) after the hours [m], nodes, seconds."""
    cfg = loaded.config
    w = cfg.wear
    if halve:
        w = w.model_copy(
            update={
                "feedback_crown_steps": 2 * w.feedback_crown_steps,
                "feedback_flat_step": w.feedback_flat_step / 2,
            }
        )
    lub = cfg.lubrication.model_copy(update={"friction_model": model})
    cfg = cfg.model_copy(update={"wear": w, "lubrication": lub})
    loaded = loaded.__class__(**{**vars(loaded), "config": cfg})
    start = time.perf_counter()
    engine, inputs, results = simulate(loaded)
    lam_h = cfg.lubrication.lambda_hydrodynamic
    thesis = {
        r.speed_rpm: wear_integrals(
            with_friction_model(r, engine, "thesis"),
            wear_law=cfg.wear.wear_law,
            lambda_hydrodynamic=lam_h,
        )
        for r in results
    }
    wear = wear_from_case(
        cfg,
        results,
        loaded.resolve,
        calibrated_on=None if model == "thesis" else thesis,
        uncertainty=False,
    )

    def simulate_worn(i: int, depth: float):
        e = worn_engine(engine, depth, w.gap_flow_depth)
        return simulate_cycle(
            e, cfg.engine.speeds_rpm[i], step=cfg.simulation.crank_angle_step, **inputs[i]
        )

    fb = wear_feedback(cfg, results, wear, simulate_worn)
    seconds = time.perf_counter() - start
    widths = {
        s.speed_rpm: (float(s.history.worn_width[-1]), float(s.worn_width_without_feedback[-1]))
        for s in fb.speeds
    }
    nodes = {s.speed_rpm: len(s.history.nodes) for s in fb.speeds}
    return widths, nodes, seconds


def main() -> None:
    case = Path(sys.argv[1]) if len(sys.argv) > 1 else CASE
    loaded = load_case(case)
    hours = loaded.config.wear.hours
    for model in ("thesis", "load_sharing"):
        base, n_base, t_base = feedback_widths(loaded, model, halve=False)
        half, n_half, t_half = feedback_widths(loaded, model, halve=True)
        print(f"friction_model = {model}: worn width after {hours:g} h [um]")
        print("  rpm   no feedback   feedback   feedback, half step   change   re-solves")
        for n, (w, w0) in base.items():
            change = half[n][0] / w - 1.0
            print(
                f"  {n:4.0f}  {w0 * 1e6:11.3f}  {w * 1e6:9.4f}  {half[n][0] * 1e6:19.4f}"
                f"  {change:+7.2%}   {n_base[n]} / {n_half[n]}"
            )
        print(f"  wear + feedback wall time: {t_base:.1f} s (half step {t_half:.1f} s)")


if __name__ == "__main__":
    main()
