"""Fire-ring film options side by side on the bundled diesel case (numbers of docs/ring_film.md).

Run: PYTHONPATH=src .venv/bin/python scripts/ring_film_models.py
A steady sliding point of both film models; per Table 3 speed: the half-Sommerfeld (MSU thesis)
and mass-conserving films at mid-stroke of each of the four strokes and over the cycle; the
film-temperature sensitivity (ring at the Table 1 upper-groove temperature, liner +40 K);
and the oil-supply sweep of the mass-conserving film.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np

from wearlife.cases.diesel import engine_from_config
from wearlife.config import load_case
from wearlife.constants import P_ATM
from wearlife.engine.cycle import FilmTemperature, LinerTemperature, simulate_cycle
from wearlife.engine.cylinder_pressure import fit_wiebe
from wearlife.tribology.ring_film import solve_film

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
TARGETS = {
    1200: (8.5e6, 1.356e6),
    1500: (7.6e6, 1.165e6),
    1800: (5.53e6, 0.972e6),
    2100: (4.2e6, 0.834e6),
}
MID_STROKES = np.radians([90.0, 270.0, 450.0, 630.0])
RING_GROOVE = 483.15  # K, Table 1 upper ring groove 210 degC


def mid_stroke(r, name):
    """Mean of |r.<name>| over +-30 degrees around the four mid-strokes."""
    a = np.abs(getattr(r, name))
    sel = np.zeros(a.size, bool)
    for m in MID_STROKES:
        sel |= np.abs(r.crank_angle - m) <= math.radians(30.0)
    return float(np.mean(a[sel]))


def row(label, r, base=None):
    h, f = mid_stroke(r, "film_thickness"), mid_stroke(r, "hydrodynamic_friction")
    text = (
        f"  {label:<28} mid-stroke h {h * 1e6:6.3f} um  shear {f:6.2f} N  "
        f"min h {r.film_thickness.min() * 1e6:6.3f} um  "
        f"friction power {r.mean_friction_power:6.1f} W"
    )
    if base is not None:
        hb, fb = mid_stroke(base, "film_thickness"), mid_stroke(base, "hydrodynamic_friction")
        text += (
            f"  | h x{h / hb:5.3f}  shear x{f / fb:5.3f}  "
            f"power x{r.mean_friction_power / base.mean_friction_power:5.3f}"
        )
    print(text)


def steady_points(engine):
    """Steady sliding, both edges and the back at 1 atm, mu = 5 mPa s: HS vs JFO."""
    n = 400
    print("steady sliding (fire-ring face, 1 atm around, mu 5 mPa s, 400 steps of 0.1 ms)")
    for u in (2.0, 5.0, 10.0):
        out = {}
        for model in ("half_sommerfeld", "mass_conserving"):
            r = solve_film(
                face=engine.face,
                viscosity=np.full(n, 5e-3),
                velocity=np.full(n, u),
                p_top=np.full(n, P_ATM),
                p_bottom=np.full(n, P_ATM),
                p_back=np.full(n, P_ATM),
                dt=1e-4,
                cavitation_pressure=P_ATM,
                roughness=engine.friction.roughness,
                cycles=1,
                cavitation=model,
            )
            out[model] = (r.min_film_thickness[-1], abs(r.hydrodynamic_friction[-1]))
        (h_hs, f_hs), (h_mc, f_mc) = out["half_sommerfeld"], out["mass_conserving"]
        print(
            f"  U = {u:4.1f} m/s: h0 HS {h_hs * 1e6:6.3f} um, JFO {h_mc * 1e6:6.3f} um "
            f"(x{h_mc / h_hs:5.3f}); friction HS {f_hs:5.2f} N, JFO {f_mc:5.2f} N "
            f"(x{f_mc / f_hs:5.3f})"
        )


def main():
    engine = engine_from_config(load_case(CASE).config)
    steady_points(engine)
    mc = dataclasses.replace(engine, cavitation="mass_conserving")
    ring = dataclasses.replace(engine, film_temperature=FilmTemperature(ring=RING_GROOVE))
    t = engine.liner
    hot_liner = dataclasses.replace(
        engine,
        liner=LinerTemperature(
            depths=t.depths, temperatures=tuple(v + 40.0 for v in t.temperatures)
        ),
    )
    print("mid-stroke: mean of |h_0| and |hydrodynamic friction| within +-30 deg of 90/270/450/630")
    for rpm, (peak, imep) in TARGETS.items():
        comb = fit_wiebe(engine.crank, peak_pressure=peak, imep_target=imep).combustion
        runs = {
            k: simulate_cycle(e, rpm, combustion=comb)
            for k, e in (("hs", engine), ("mc", mc), ("ring", ring), ("liner", hot_liner))
        }
        print(f"{rpm} rpm")
        row("half-Sommerfeld (MSU thesis)", runs["hs"])
        row("mass-conserving (JFO)", runs["mc"], runs["hs"])
        row(f"ring {RING_GROOVE:.2f} K, w = 0.5", runs["ring"], runs["hs"])
        row("liner +40 K", runs["liner"], runs["hs"])
    rpm = 1800
    comb = fit_wiebe(engine.crank, peak_pressure=5.53e6, imep_target=0.972e6).combustion
    flooded = simulate_cycle(mc, rpm, combustion=comb)
    print(f"oil supply, mass-conserving film, {rpm} rpm (ratios to the flooded film)")
    row("flooded", flooded)
    for supply in (20e-6, 10e-6, 5e-6, 3e-6, 2e-6, 1e-6):
        r = simulate_cycle(dataclasses.replace(mc, oil_supply=supply), rpm, combustion=comb)
        row(f"supply {supply * 1e6:g} um", r, flooded)


if __name__ == "__main__":
    main()
