"""The hydraulic PTO mounted between the RM3 float and spar (wearlife.wec.hydraulic_pto)."""

from __future__ import annotations

from importlib.resources import as_file, files

import numpy as np
import pytest

from paper_pto import paper_pto
from wearlife.hydro.load import load_hydrodynamics
from wearlife.waves.sea import regular_sea
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces, multibody

DOFS = ["float__Heave", "spar__Heave"]


@pytest.fixture(scope="module")
def rm3():
    with as_file(files("wearlife") / "data" / "rm3_wamit.out") as path:
        ds = load_hydrodynamics(path, rho=1000.0)
    return ds, {b: float(ds["mass"].sel(body=b)) for b in ("float", "spar")}


def _run(rm3, dofs, pto, *, height=0.3, period=8.0, duration=64.0, dt=0.01):
    ds, masses = rm3
    body, _ = multibody(ds, masses=masses, dofs=dofs, order=4)
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(ds, dofs, regular_sea(height, period), grid, 16.0)
    machine = WecMachine(body=body, components=(pto,), excitation=Excitation(dt=dt, force=force))
    return simulate(machine, duration=duration, dt=dt, output_dt=0.05)


def test_between_bodies_energy_and_oil(rm3):
    """Float and spar with the cylinder between them: energy budget < 1 %, oil volume 1e-9.

    The spar takes the reaction: its force is minus the float's (Newton's third law), and
    the seal slides at the relative velocity.
    """
    r = _run(rm3, DOFS, HydraulicPTO(pto=paper_pto(), dof=DOFS[0], other=DOFS[1]))
    budget = r.energy_balance()
    assert abs(budget["relative_residual"]) < 0.01
    assert budget["generator"] > 0.0
    oil = r.output("pto.oil_volume")
    np.testing.assert_allclose(oil, oil[0], rtol=1e-9)
    f_float = r.output(f"{DOFS[0]}.component_force")
    f_spar = r.output(f"{DOFS[1]}.component_force")
    np.testing.assert_allclose(f_spar, -f_float, rtol=0, atol=1e-9 * np.max(np.abs(f_float)))
    stroke = r.output(f"{DOFS[0]}.position") - r.output(f"{DOFS[1]}.position")
    assert np.ptp(stroke) > 0.0
