"""The controller protocol of the WEC model: a null controller, latching, and a new controller.

The solver knows no particular controller: a machine without one runs free and books no
controller energy; latching is one implementation; a controller written here (a brake that
holds the body over a time interval) runs on the same solver with no edit of it, and the
energy its clamp removes closes the budget.
"""

import numpy as np
import pytest
from numba import njit

from surrogate_buoy import hemisphere_surrogate, surrogate_excitation
from wearlife.hydraulics.latching import Latching
from wearlife.wec import solver
from wearlife.wec.controller import NullController
from wearlife.wec.forces import LinearPTO
from wearlife.wec.latching import LatchController
from wearlife.wec.model import WecMachine, simulate

DT = 0.01
DURATION = 200.0
PTO = LinearPTO(damping=2.0e5)


def _run(controller, excitation=None, **kw):
    machine = WecMachine(
        body=hemisphere_surrogate(), components=(PTO,), excitation=excitation, controller=controller
    )
    return simulate(machine, duration=kw.pop("duration", DURATION), dt=DT, output_dt=DT, **kw)


@pytest.fixture(scope="module")
def sea():
    return surrogate_excitation(duration=DURATION + 1.0, dt=0.05, seed=3)[0]


def test_machine_without_controller_books_no_controller_energy(sea):
    free = _run(None, sea)
    assert set(free.energies) == {"absorbed", "drive", "pto"}
    budget = free.energy_balance()
    assert budget["losses"] == {}
    assert abs(budget["relative_residual"]) < 1e-3
    assert not free.clamped.any()
    # a latch that never engages leaves the free run unchanged, to the last bit
    off = _run(LatchController(latching=Latching(enabled=False)), sea)
    assert np.array_equal(off.position, free.position)
    assert np.array_equal(off.output("pto.force"), free.output("pto.force"))
    assert set(off.energies) == {"absorbed", "drive", "pto", "latching"}
    assert np.all(off.energies["latching"] == 0.0)
    # and so does the null controller named explicitly
    assert np.array_equal(_run(NullController(), sea).position, free.position)


def test_latching_books_its_loss_and_closes_the_budget(sea):
    latched = _run(
        LatchController(latching=Latching(enabled=True, rule="duration", duration=1.5)), sea
    )
    budget = latched.energy_balance()
    assert latched.clamped.any()
    assert budget["losses"]["latching"] > 0.0
    assert abs(budget["relative_residual"]) < 1e-3


#: brake parameters: velocity state index, clamped mass, engage and release times [s]
_V, _MASS, _ON, _OFF = range(4)


@njit(solver.EVENT_SIGNATURE)
def brake_event(t, h, y, ynew, aux, clamped, cs, cp):
    """Clamp at the first step end at or after ``cp[_ON]``; release at ``cp[_OFF]``."""
    if clamped:
        return 0.0 if t >= cp[_OFF] else -1.0
    if t + h < cp[_ON] or t + h >= cp[_OFF]:
        return -1.0
    iv = int(cp[_V])
    removed = 0.5 * cp[_MASS] * ynew[iv] ** 2
    cs[0] = ynew[iv]
    ynew[iv] = 0.0
    return removed


class Brake:
    """A controller defined outside the package: holds the body from ``on`` to ``off``."""

    name = "brake"
    dof = None
    loss = "brake"

    def __init__(self, on: float, off: float) -> None:
        self.on, self.off = on, off

    @property
    def event(self):
        return brake_event

    def parameters(self, body, *, outputs, prescribed):
        return np.array([body.n_dof, body.total_mass[0, 0], self.on, self.off])

    def initial_state(self):
        return np.zeros(1)


def test_new_controller_runs_on_the_unchanged_solver():
    # free decay from 1 m, braked over [on, off]: the body holds still there and the energy
    # the clamp removes, 1/2 (M + A_inf) V^2, is the one that closes the budget
    on, off = 3.0, 8.0
    brake = Brake(on, off)
    run = _run(brake, duration=20.0, initial_position=1.0)
    t = run.time
    held = (t > on + DT / 2) & (t < off - DT / 2)
    assert np.array_equal(run.clamped[held], np.ones(held.sum(), bool))
    assert not run.clamped[(t < on - DT / 2) | (t > off + DT / 2)].any()
    assert np.ptp(run.position[held]) == 0.0
    assert np.all(run.velocity[held] == 0.0)
    # the energy booked is the kinetic energy the clamp took: that of the free run (the
    # same steps up to the clamp) at the first held sample
    free = _run(None, duration=20.0, initial_position=1.0)
    k_clamp = int(np.argmax(run.clamped))
    assert np.array_equal(run.position[:k_clamp], free.position[:k_clamp])
    body = hemisphere_surrogate()
    budget = run.energy_balance()
    removed = budget["losses"]["brake"]
    assert removed == pytest.approx(
        0.5 * body.total_mass[0, 0] * free.velocity[k_clamp] ** 2, rel=1e-12
    )
    assert removed > 0.0
    e0 = 0.5 * body.stiffness[0, 0] * 1.0**2
    assert abs(budget["residual"]) < 1e-3 * e0
    # without booking the clamp's energy the budget would miss it
    assert removed > 100 * abs(budget["residual"])
    # after the release the decay resumes from rest at the held position
    after = t > off + DT / 2
    assert np.ptp(run.position[after]) > 0.0
