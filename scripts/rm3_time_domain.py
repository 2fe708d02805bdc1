"""Print the RM3 time-domain numbers of ``docs/two_body.md`` (the ``wec_bodies`` core).

1. ``examples/rm3_linear.toml`` (H = 2.5 m, T = 8 s, 100 s cosine ramp, 200 s): the steady
   float, spar and stroke amplitudes (first harmonic over the whole periods of 150-200 s)
   and the mean PTO power beside the frequency-domain prediction the case reports;
2. the steady amplitudes per unit wave amplitude at T = 5, 6.5, 8, 10, 12 s (10 periods of
   ramp, 4 whole periods analysed, dt = T/400) against the 2x2 frequency-domain solve, with
   and without the inter-body coupling terms in both.

Run: ``python scripts/rm3_time_domain.py`` (about a minute).
"""

from __future__ import annotations

import math
from importlib.resources import as_file, files
from pathlib import Path

import numpy as np

from wearlife.cases import run_case
from wearlife.config import load_case
from wearlife.hydro.frequency_response import LinearPTO as FrequencyPTO
from wearlife.hydro.frequency_response import frequency_response
from wearlife.hydro.load import load_hydrodynamics
from wearlife.waves.sea import regular_sea
from wearlife.wec.forces import LinearPTO
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces, multibody

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "rm3_linear.toml"
DOFS = ["float__Heave", "spar__Heave"]
DAMPING = 1.2e6  # N s/m
PERIODS = (5.0, 6.5, 8.0, 10.0, 12.0)


def example() -> None:
    """The example case over 150-200 s beside the frequency-domain prediction."""
    s = run_case(load_case(EXAMPLE)).summary
    steady, fd = s["motion"]["steady"], s["frequency_domain"]
    print(f"examples/rm3_linear.toml, steady window {steady['window_s']} s")
    rows = [
        ("float amplitude [m]", steady["amplitude"]["float"], fd["amplitude"]["float"]),
        ("spar amplitude [m]", steady["amplitude"]["spar"], fd["amplitude"]["spar"]),
        ("stroke amplitude [m]", steady["relative_amplitude"], fd["relative_amplitude"]),
        ("mean PTO power [kW]", s["motion"]["pto_power_mean"] / 1e3, fd["pto_power_mean"] / 1e3),
    ]
    for name, td, ref in rows:
        print(f"  {name:22s} time {td:8.4f}  frequency {ref:8.4f}  {100 * (td / ref - 1):+.2f} %")
    print(f"  energy budget residual {s['energy_balance']['relative_residual']:.1e}")


def periods() -> None:
    """Steady RAOs of the time domain vs the frequency domain, coupled and not."""
    with as_file(files("wearlife") / "data" / "rm3_wamit.out") as path:
        ds = load_hydrodynamics(path, rho=1000.0)
    masses = {b: float(ds["mass"].sel(body=b)) for b in ("float", "spar")}
    pto = FrequencyPTO("float", "spar", damping=DAMPING)
    for coupling in (True, False):
        body, _ = multibody(ds, masses=masses, dofs=DOFS, order=4, coupling=coupling)
        print(f"\ncoupling {'kept' if coupling else 'dropped'}: time / frequency [m/m] (error)")
        for period in PERIODS:
            dt, omega = period / 400, 2 * math.pi / period
            duration = 15 * period
            grid = np.arange(round(duration / dt) + 2) * dt
            force = excitation_forces(ds, DOFS, regular_sea(2.0, period), grid, 10 * period)
            machine = WecMachine(
                body=body,
                components=(LinearPTO(dof=DOFS[0], other=DOFS[1], damping=DAMPING),),
                excitation=Excitation(dt=dt, force=force),
            )
            r = simulate(machine, duration=duration, dt=dt, output_dt=dt)
            sel = r.time > duration - 4 * period - 0.5 * dt
            records = (r.output(f"{DOFS[0]}.position"), r.output(f"{DOFS[1]}.position"))
            td = [
                abs(2 * np.mean(x[sel] * np.exp(-1j * omega * r.time[sel])))
                for x in (*records, r.by_tag("stroke"))
            ]
            fr = frequency_response(
                ds, np.array([omega]), ptos=[pto], masses=masses, coupling=coupling
            )
            ref = [abs(fr.rao(d)[0]) for d in DOFS] + [abs(fr.relative(pto)[0])]
            cells = "  ".join(
                f"{n} {a:.4f}/{b:.4f} ({100 * (a / b - 1):+.2f} %)"
                for n, a, b in zip(("float", "spar", "stroke"), td, ref, strict=True)
            )
            print(f"  T = {period:4.1f} s  {cells}")


if __name__ == "__main__":
    example()
    periods()
