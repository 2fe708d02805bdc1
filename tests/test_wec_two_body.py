"""Two bodies in the time domain (RM3 float and spar) against the frequency-domain solver.

The time-domain core (one Cummins body over both heave DOFs with the MIMO radiation fit and
its coupling pairs, :mod:`wearlife.wec.multibody`; the
:class:`~wearlife.wec.forces.LinearPTO` mounted between them) is checked against the
independent 2x2 impedance solve of
:mod:`wearlife.hydro.frequency_response` (Falnes, *Ocean Waves and Oscillating Systems*,
ch. 5), with and without the inter-body coupling terms.
"""

from __future__ import annotations

import math
from importlib.resources import as_file, files

import numpy as np
import pytest

from wearlife.hydro.frequency_response import LinearPTO as FrequencyPTO
from wearlife.hydro.frequency_response import frequency_response
from wearlife.hydro.load import load_hydrodynamics
from wearlife.waves.sea import regular_sea
from wearlife.wec.forces import LinearPTO
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces, multibody

DOFS = ["float__Heave", "spar__Heave"]
DAMPING = 1.2e6  # N s/m, WEC-Sim RM3
PERIODS = (5.0, 6.5, 8.0, 10.0, 12.0)
RAMP_PERIODS, STEADY_PERIODS = 10, 5
STEPS_PER_PERIOD = 400  # dt = T / 400: test_step_convergence bounds its error


@pytest.fixture(scope="module")
def rm3():
    """The shipped WAMIT RM3 file at rho = 1000 and the displaced masses."""
    with as_file(files("wearlife") / "data" / "rm3_wamit.out") as path:
        ds = load_hydrodynamics(path, rho=1000.0)
    masses = {b: float(ds["mass"].sel(body=b)) for b in ("float", "spar")}
    return ds, masses


@pytest.fixture(scope="module")
def bodies(rm3):
    """The coupled and the coupling-dropped time-domain bodies."""
    ds, masses = rm3
    return {
        c: multibody(ds, masses=masses, dofs=DOFS, order=4, coupling=c)[0] for c in (True, False)
    }


def _harmonic(t: np.ndarray, x: np.ndarray, omega: float) -> complex:
    """First-harmonic complex amplitude of ``x`` over whole periods (x ~ Re[X e^{i omega t}])."""
    return complex(2.0 * np.mean(x * np.exp(-1j * omega * t)))


def _run(rm3, body, period, *, steps=STEPS_PER_PERIOD, height=2.0):
    """Steady first harmonics (float, spar, stroke) and mean PTO power, energy residual."""
    ds, _ = rm3
    dt = period / steps
    duration = (RAMP_PERIODS + STEADY_PERIODS) * period
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(ds, DOFS, regular_sea(height, period), grid, RAMP_PERIODS * period)
    machine = WecMachine(
        body=body,
        components=(LinearPTO(dof=DOFS[0], other=DOFS[1], damping=DAMPING),),
        excitation=Excitation(dt=dt, force=force),
    )
    r = simulate(machine, duration=duration, dt=dt, output_dt=dt)
    t = r.time
    sel = t > duration - (STEADY_PERIODS - 1) * period - 0.5 * dt  # 4 whole periods
    omega = 2.0 * math.pi / period
    amps = [
        abs(_harmonic(t[sel], r.output(name)[sel], omega)) / (0.5 * height)
        for name in (f"{DOFS[0]}.position", f"{DOFS[1]}.position", "pto.relative_position")
    ]
    i0 = int(np.flatnonzero(sel)[0])
    e = r.energies["pto"]
    power = (e[-1] - e[i0]) / (t[-1] - t[i0]) / (0.5 * height) ** 2
    return np.array(amps), power, r.energy_balance(i0, -1)


def _frequency(rm3, period, coupling=True):
    ds, masses = rm3
    pto = FrequencyPTO("float", "spar", damping=DAMPING)
    fr = frequency_response(
        ds, np.array([2 * math.pi / period]), ptos=[pto], masses=masses, coupling=coupling
    )
    amps = [abs(fr.rao(d)[0]) for d in DOFS] + [abs(fr.relative(pto)[0])]
    return np.array(amps), float(fr.pto_power(pto)[0])


@pytest.mark.parametrize("period", PERIODS)
def test_steady_amplitudes_match_frequency_domain(rm3, bodies, period):
    """Float, spar and stroke amplitudes and the mean PTO power within 1 % of Z X = F."""
    amps, power, budget = _run(rm3, bodies[True], period)
    ref, ref_power = _frequency(rm3, period)
    np.testing.assert_allclose(amps, ref, rtol=0.01)
    assert power == pytest.approx(ref_power, rel=0.01)
    assert abs(budget["relative_residual"]) < 0.01


@pytest.mark.parametrize("period", (8.0, 12.0))
def test_coupling_dropped_matches_frequency_domain_without_coupling(rm3, bodies, period):
    """Dropping the inter-body terms in both methods gives the same (wrong) motion, 1 %.

    And the coupling matters: the spar moves >= 10 % less without it (docs/two_body.md).
    """
    amps, _, _ = _run(rm3, bodies[False], period)
    ref, _ = _frequency(rm3, period, coupling=False)
    np.testing.assert_allclose(amps, ref, rtol=0.01)
    coupled, _ = _frequency(rm3, period)
    assert amps[1] < 0.9 * coupled[1]


def test_step_convergence(rm3, bodies):
    """Halving dt from T/200 to T/400 changes the steady amplitudes by < 0.1 %."""
    coarse, _, _ = _run(rm3, bodies[True], 8.0, steps=200)
    fine, _, _ = _run(rm3, bodies[True], 8.0, steps=400)
    np.testing.assert_allclose(coarse, fine, rtol=1e-3)
