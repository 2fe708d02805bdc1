"""Numbers of the hinged flap (WEC-Sim's OSWEC) quoted in docs/flap.md and checked by the tests.

Prints the hinge-coordinate coefficients, the frequency-domain natural period against the
time-domain free decay, the regular-wave (H 2.5 m, T 8 s) flap angle amplitude and mean
power of the rotary damper in both domains, and the cost of one 1500 s irregular state with
the rotary damper and with two linkage cylinders (tests/test_linkage_cylinder.py's circuit).
Run from the repository root: ``python scripts/oswec_flap.py``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from flap_cases import BARRELS, DAMPING, FLAP, HINGE, ROD_END, flap_pto, oswec_dataset
from wearlife.hydro.dataset import heave_coefficients
from wearlife.hydro.frequency_response import LinearPTO, frequency_response
from wearlife.hydro.resonance import heave_natural_period
from wearlife.waves.sea import regular_sea
from wearlife.waves.spectra import jonswap
from wearlife.waves.synthesis import discretise
from wearlife.wec.hinged_body import hinged_body
from wearlife.wec.linkage_cylinder import Linkage, LinkageCylinder
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces
from wearlife.wec.rotary_pto import RotaryPTO

H, T = 2.5, 8.0


def main() -> None:
    """Print the numbers."""
    ds = oswec_dataset()
    body, fit, one = hinged_body(FLAP, ds)
    c = heave_coefficients(one, FLAP.dof)
    tn = heave_natural_period(c, FLAP.moment_of_inertia)
    print(
        f"I_theta {FLAP.moment_of_inertia:.4g} kg m^2, C_theta {c.stiffness:.4g} N m/rad, "
        f"A_inf {c.added_mass_inf:.4g} kg m^2, V {FLAP.volume(ds):.4g} m^3"
    )
    print(
        f"radiation fit order {fit.order}: frequency error {fit.frequency_error:.4f}, "
        f"time error {fit.time_error:.4f}"
    )
    decay = simulate(
        WecMachine(body=body),
        duration=3.2 * tn,
        dt=tn / 800,
        output_dt=tn / 800,
        initial_position=0.05,
    )
    x, t = decay.position, decay.time
    up = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    cross = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    print(f"natural period: frequency domain {tn:.4f} s, free decay {np.diff(cross)[1]:.4f} s")
    omega = 2 * math.pi / T
    dt = T / 400
    duration = 15 * T
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(one, [FLAP.dof], regular_sea(H, T), grid, 10 * T)
    r = simulate(
        WecMachine(
            body=body,
            components=(RotaryPTO(damping=DAMPING, dof=FLAP.dof),),
            excitation=Excitation(dt=dt, force=force),
        ),
        duration=duration,
        dt=dt,
        output_dt=dt,
    )
    sel = r.time > duration - 4 * T - 1e-9
    amp = abs(2 * np.mean(r.position[sel] * np.exp(-1j * omega * r.time[sel])))
    i0 = int(np.flatnonzero(sel)[0])
    e = r.energies["pto"]
    power = (e[-1] - e[i0]) / (r.time[-1] - r.time[i0])
    pto = LinearPTO("oswec_flap", damping=DAMPING, mode="Pitch")
    fr = frequency_response(one, np.array([omega]), dofs=[FLAP.dof], ptos=[pto])
    print(
        f"H {H} m T {T} s: angle amplitude TD {amp:.5f} rad, FD "
        f"{abs(fr.rao(FLAP.dof)[0]) * H / 2:.5f} rad; mean power TD {power / 1e3:.2f} kW, FD "
        f"{float(fr.pto_power(pto)[0]) * (H / 2) ** 2 / 1e3:.2f} kW; energy residual "
        f"{r.energy_balance(i0, -1)['relative_residual']:.2e}"
    )
    sea = discretise(
        lambda w: jonswap(w, H, T), n_harmonics=300, omega_min=0.2, omega_max=3.0, seed=1
    )
    duration, dt = 1500.0, 0.01
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(one, [FLAP.dof], sea, grid, 20.0)
    cylinders = tuple(
        LinkageCylinder(
            pto=flap_pto(),
            linkage=Linkage(hinge=HINGE, rod_end=ROD_END, barrel=b),
            dof=FLAP.dof,
            name=f"cylinder{i + 1}",
        )
        for i, b in enumerate(BARRELS)
    )
    for label, comps in (
        ("rotary damper", (RotaryPTO(damping=DAMPING, dof=FLAP.dof),)),
        ("two cylinders", cylinders),
    ):
        machine = WecMachine(body=body, components=comps, excitation=Excitation(dt=dt, force=force))
        simulate(machine, duration=10.0, dt=dt, output_dt=0.05)  # compile
        start = time.perf_counter()
        run = simulate(machine, duration=duration, dt=dt, output_dt=0.05)
        wall = time.perf_counter() - start
        b = run.energy_balance()
        print(
            f"1500 s JONSWAP Hs {H} m Tp {T} s, dt {dt} s, {label}: {wall:.2f} s wall, "
            f"mean useful power {b['generator'] / duration / 1e3:.1f} kW, energy residual "
            f"{b['relative_residual']:.2e}"
        )
        if label == "two cylinders":
            s = run.by_tag("stroke", "cylinder1")
            print(
                f"  cylinder1 stroke range [{s.min():.3f}, {s.max():.3f}] m, std {s.std():.3f} m,"
                f" oil drift {np.ptp(run.by_tag('oil_volume', 'cylinder1')):.2e} m^3"
            )


if __name__ == "__main__":
    main()
