"""Numbers of docs/large_motion.md: hydrostatics checks, free decay, latching hold, stroke rule.

Run: ``PYTHONPATH=src python scripts/free_decay_nonlinear.py`` (about a minute). Prints
markdown tables:

1. the r = 5 m sphere's hydrostatic force at 10 heave positions, closed form vs the
   quadrature path and the 2048-panel mesh path, and the mesh convergence with panel count;
2. free decay from 1, 3 and 5 m (IEA OES Task 10), linear vs nonlinear hydrostatics;
3. an end-stop case (release from 3 m, lower stop at -1.5 m);
4. the latching hold rule at the bundled state (tuned 1.1 s at T01 = 9 s);
5. the stroke-limiting damping over Hs at the bundled period.
"""

import math

import numpy as np

from wearlife.control.latching_hold import calibrate_latching_scale, latching_hold
from wearlife.control.stroke_limit import stroke_estimate, stroke_limited_damping
from wearlife.dynamics.end_stops import EndStops, count_contacts
from wearlife.dynamics.free_decay import sphere_free_decay
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.froude_krylov import mesh_pressure_force, sphere_pressure_force, still_water
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.nonlinear_hydrostatics import sphere_submerged_volume
from wearlife.hydro.panel_mesh import sphere_mesh
from wearlife.hydro.resonance import heave_natural_period
from wearlife.waves.spectra import modified_pierson_moskowitz, spectral_moment

R = 5.0
RHO, G = 1025.0, 9.81
POSITIONS = np.linspace(-5.0, 5.0, 10)
PAPER_MASS = 2.7e5
T01 = 9.0
TUNED_HOLD = 1.1


def hydrostatics_tables() -> None:
    exact = RHO * G * sphere_submerged_volume(R, POSITIONS)
    quad = np.array([sphere_pressure_force(R, z, 0.0, still_water()) for z in POSITIONS])
    tri = sphere_mesh(R, 32, 64).triangles()
    mesh = np.array([mesh_pressure_force(tri, z, 0.0, still_water())[2] for z in POSITIONS])
    print(
        "| z [m] | rho g V closed form [MN] | quadrature rel. error | 2048-panel mesh rel. error |"
    )
    print("|---:|---:|---:|---:|")
    for z, e, q, m in zip(POSITIONS, exact, quad, mesh, strict=True):
        rq = abs(q - e) / e if e > 0 else abs(q)
        rm = abs(m - e) / e if e > 0 else abs(m)
        print(f"| {z:+.3f} | {e / 1e6:.4f} | {rq:.1e} | {rm:.2e} |")
    print()
    print("| panels | max rel. error over the 10 positions | volume error |")
    print("|---:|---:|---:|")
    for n in (8, 16, 24, 32, 45, 64):
        m = sphere_mesh(R, n, 2 * n)
        t = m.triangles()
        f = np.array([mesh_pressure_force(t, z, 0.0, still_water())[2] for z in POSITIONS])
        err = np.abs(f - exact) / np.where(exact > 0, exact, 1.0)
        vol = m.volume() / (4 / 3 * math.pi * R**3) - 1
        print(f"| {m.n_panels} | {err.max():.2e} | {vol:+.2e} |")
    print()


def free_decay_table() -> None:
    coeffs = hemisphere(R)
    tn = heave_natural_period(coeffs, displaced_mass(R))
    print(
        f"Undamped natural period from omega_n^2 (M + A(omega_n)) = C: T_n = {tn:.3f} s "
        f"(M = displaced mass {displaced_mass(R):.4g} kg)"
    )
    print()
    print(
        "| release | hydrostatics | 1st period [s] | 2nd period [s] | x1/x0 | x2/x1 | "
        "1st trough [m] | nonlinear/linear 1st period |"
    )
    print("|---:|---|---:|---:|---:|---:|---:|---:|")
    for x0 in (1.0, 3.0, 5.0):
        runs = {
            law: sphere_free_decay(R, x0, hydrostatics=law, duration=30.0)
            for law in ("linear", "nonlinear")
        }
        for law, r in runs.items():
            ratio = r.periods[0] / runs["linear"].periods[0]
            print(
                f"| {x0:.0f} m | {law} | {r.periods[0]:.4f} | {r.periods[1]:.4f} | "
                f"{r.peaks[1] / r.peaks[0]:.4f} | {r.peaks[2] / r.peaks[1]:.4f} | "
                f"{r.position.min():+.3f} | {ratio:.4f} |"
            )
    print()


def end_stop_case() -> None:
    stops = EndStops(lower=-1.5, upper=3.5)
    free = sphere_free_decay(R, 3.0, hydrostatics="nonlinear", duration=15.0)
    held = sphere_free_decay(R, 3.0, hydrostatics="nonlinear", duration=15.0, end_stops=stops)
    c = count_contacts(held.time, held.position, held.velocity, stops)
    print(
        f"End stops (linear law k = {stops.stiffness:.3g} N/m, c = {stops.damping:.3g} N s/m, "
        f"lower stop {stops.lower} m), release from 3 m, nonlinear hydrostatics: without stops "
        f"the trough is {free.position.min():+.3f} m; with them {held.position.min():+.3f} m, "
        f"{c.count} contact(s), impact speed {c.impact_speed.max():.3f} m/s, peak force "
        f"{c.peak_force.max() / 1e6:.3f} MN, stop loss {held.end_stop_energy / 1e6:.3f} MJ "
        f"(record's contact integral {c.dissipated_energy.sum() / 1e6:.3f} MJ), radiated "
        f"{held.radiated_energy / 1e6:.3f} MJ, energy balance error "
        f"{held.energy_error:.1e}."
    )
    print()


def latching_table() -> None:
    coeffs = hemisphere(R)
    tn = heave_natural_period(coeffs, PAPER_MASS)
    w = np.linspace(0.01, 20.0, 200001)
    s = modified_pierson_moskowitz(w, 1.0, T01)
    m = {n: spectral_moment(w[1:], s[1:], n) for n in (-1, 0, 1, 2)}
    periods = {
        "T01 (the case's T2)": T01,
        "Tz = T02": 2 * math.pi * math.sqrt(m[0] / m[2]),
        "Te = T-10": 2 * math.pi * m[-1] / m[0],
        "Tp": 2 * math.pi / w[np.argmax(s)],
    }
    print(
        f"Buoy of Yang, Hals & Moan (M = {PAPER_MASS:.3g} kg): T_n = {tn:.3f} s. Bundled hold "
        f"{TUNED_HOLD} s at T01 = {T01} s."
    )
    print()
    print(
        "| period used | value [s] | regular-wave rule (T - T_n)/2 [s] | kappa implied by 1.1 s |"
    )
    print("|---|---:|---:|---:|")
    for name, t in periods.items():
        print(
            f"| {name} | {t:.3f} | {latching_hold(t, tn):.3f} | "
            f"{calibrate_latching_scale(TUNED_HOLD, t, tn):.3f} |"
        )
    kappa = calibrate_latching_scale(TUNED_HOLD, periods["Tp"], tn)
    print()
    print("Hold from the Tp rule with that kappa over the bundled site's periods:")
    print()
    print("| Tp [s] | " + " | ".join(f"{tp:.0f}" for tp in (6, 8, 10, 12, 14, 16)) + " |")
    print("|---|" + "---:|" * 6)
    print(
        "| hold [s] | "
        + " | ".join(f"{latching_hold(tp, tn, scale=kappa):.2f}" for tp in (6, 8, 10, 12, 14, 16))
        + " |"
    )
    print()


def stroke_table() -> None:
    coeffs = hemisphere(R)
    w = np.linspace(0.25, 2.25, 401)
    base, half, margin, kp = 2.0e5, 3.0, 0.8, 3.7
    print(
        f"Stroke rule at T01 = {T01} s (modified PM, 0.25-2.25 rad/s), base damping "
        f"{base:.0e} N s/m, half-stroke {half} m, margin {margin}, peak factor {kp} "
        "(most probable largest of ~1000 amplitudes):"
    )
    print()
    print("| Hs [m] | 2 sigma_x at base [m] | k_p sigma_x at base [m] | damping [N s/m] | raised |")
    print("|---:|---:|---:|---:|---|")
    for hs in (1.0, 1.5, 2.0, 3.0, 4.0, 4.5, 5.0, 6.0):
        s = modified_pierson_moskowitz(w, hs, T01)
        sig = stroke_estimate(coeffs, PAPER_MASS, base, w, s)
        res = stroke_limited_damping(
            coeffs, PAPER_MASS, base, w, s, half_stroke=half, margin=margin, peak_factor=kp
        )
        kps = stroke_estimate(coeffs, PAPER_MASS, base, w, s, peak_factor=kp)
        print(
            f"| {hs:.1f} | {sig:.3f} | {kps:.3f} | {res.damping:.3e} | "
            f"{'yes' if res.raised else 'no'} |"
        )
    print()


def main() -> None:
    hydrostatics_tables()
    free_decay_table()
    end_stop_case()
    latching_table()
    stroke_table()


if __name__ == "__main__":
    main()
