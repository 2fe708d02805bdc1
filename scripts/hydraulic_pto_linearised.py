"""Agreement of the hydraulic PTO with its linearisation (tests/test_hydraulic_pto_linearised.py).

Rig (prescribed X = a sin ωt): chamber force and dissipation against the Maxwell impedance;
buoy (hemisphere r = 5 m, regular wave a = 0.01 m): heave amplitude against the
frequency-domain RAO. Run: ``PYTHONPATH=src python scripts/hydraulic_pto_linearised.py``.
"""

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from test_hydraulic_pto_linearised import (
    CYLINDER,
    LINEAR_PTO,
    P0,
    _steady_harmonic,
    pto_impedance,
)
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.state_space import fit_radiation_state_space
from wearlife.wec.body import Body
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.model import Excitation, WecMachine, simulate


def rig(omega: float, amplitude: float = 0.01, dt: float = 0.005) -> None:
    """Force and dissipation errors on the test rig at ``omega`` [rad/s]."""
    period = 2 * math.pi / omega
    body = Body.heave(
        mass=1.0,
        added_mass_inf=0.0,
        stiffness=1.0,
        ar=np.zeros((0, 0)),
        br=np.zeros(0),
        cr=np.zeros(0),
    )
    machine = WecMachine(body=body, components=(HydraulicPTO(pto=LINEAR_PTO),))
    res = simulate(
        machine, duration=20 + 5 * period, dt=dt, output_dt=dt, prescribed=(amplitude, omega)
    )
    sel = res.time > res.time[-1] - 4 * period
    t = res.time[sel]
    x_hat = _steady_harmonic(t, res.position[sel], omega)
    force = _steady_harmonic(t, res.by_tag("oil_force")[sel], omega)
    expected = -pto_impedance(omega) * 1j * omega * x_hat
    n = round(4 * period / dt)
    loss = np.mean(sum(res.output(k)[-n:] for k in res.tagged("oil_flow_loss")))
    lin = 0.5 * pto_impedance(omega).real * (omega * amplitude) ** 2
    print(
        f"rig   omega={omega:3.1f}: |F|/|F_lin|-1 = {abs(force) / abs(expected) - 1:+.1e}, "
        f"phase {np.angle(force / expected):+.1e} rad, dissipation/linear-1 = {loss / lin - 1:+.1e}"
    )


def buoy(omega: float, wave: float = 0.01, dt: float = 0.01) -> None:
    """Heave amplitude of the hydraulic-PTO buoy against the frequency-domain RAO."""
    coeffs = hemisphere(5.0)
    rad = fit_radiation_state_space(coeffs, 5)
    body = Body.heave_from_fit(mass=displaced_mass(5.0), coeffs=coeffs, rad=rad)
    a_w, b_w, f_w = coeffs.at(np.array([omega]))
    mean_position = P0 * (CYLINDER.piston_area - CYLINDER.annulus_area) / coeffs.stiffness
    z_pto = pto_impedance(omega, mean_position)
    z = -(omega**2) * (body.mass[0, 0] + a_w[0]) + 1j * omega * (b_w[0] + z_pto) + coeffs.stiffness
    rao = f_w[0] / z
    period = 2 * math.pi / omega
    duration = max(25 * period, 150.0)
    grid = np.arange(round(duration / dt) + 2) * dt
    force = wave * np.abs(f_w[0]) * np.cos(omega * grid + np.angle(f_w[0]))
    machine = WecMachine(
        body=body,
        components=(HydraulicPTO(pto=LINEAR_PTO),),
        excitation=Excitation(dt=dt, force=force),
    )
    res = simulate(machine, duration=duration, dt=dt, output_dt=0.05)
    sel = res.time > res.time[-1] - 8 * period
    x = _steady_harmonic(res.time[sel], res.position[sel], omega) / wave
    free = f_w[0] / (z - 1j * omega * z_pto)
    print(
        f"buoy  omega={omega:3.1f}: |RAO| = {abs(rao):.4f} (no PTO {abs(free):.3f}), "
        f"time/frequency domain - 1 = {abs(x) / abs(rao) - 1:+.1e}, "
        f"phase {np.angle(x / rao):+.1e} rad"
    )


if __name__ == "__main__":
    for w in (0.5, 1.0, 2.0):
        rig(w)
    for w in (0.6, 1.0, 1.6):
        buoy(w)
