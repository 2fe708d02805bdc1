"""Hydraulic cylinders on the linkage of a hinged flap (WEC-Sim's OSWEC geometry).

* the stroke s(θ) of a rod end pinned 3 m above the hinge and a barrel pinned 4 m ahead of
  it, against the cosine law of the triangle hinge-rod end-barrel, and ds/dθ against central
  finite differences;
* two cylinders (barrels fore and aft), each with its own circuit of the hydraulic PTO of
  Yang, Hals & Moan (sized up for the flap), on the flap in a regular wave H 2.5 m, T 8 s:
  the oil of each circuit is conserved, the energy budget closes, the linkage conserves power
  (piston power F ṡ = moment power M θ̇) and the flap feels the sum of the cylinders'
  moments.
"""

from __future__ import annotations

import dataclasses
import math
from importlib.resources import as_file, files

import numpy as np
import pytest

from paper_pto import paper_pto
from wearlife.errors import InputError
from wearlife.hydraulics.accumulator import Accumulator
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.motor import Generator, Shaft
from wearlife.hydro.hinge import HingedBody
from wearlife.hydro.load import load_hydrodynamics
from wearlife.waves.sea import regular_sea
from wearlife.wec.body import Body
from wearlife.wec.hinged_body import hinged_body
from wearlife.wec.linkage_cylinder import Linkage, LinkageCylinder
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces

FLAP = HingedBody(
    body="oswec_flap",
    hinge=(0.0, 0.0, -8.9),
    reference_point=(0.0, 0.0, -3.9),
    mass=127_000.0,
    center_of_mass=(0.0, 0.0, -3.9),
    inertia=1.85e6,
)
HINGE = (0.0, -8.9)
ROD_END = (0.0, -5.9)  # 3 m above the hinge on the flap
BARRELS = ((4.0, -8.9), (-4.0, -8.9))  # on the base, 4 m fore and aft of the hinge
#: a one-DOF body for the component's own checks
RIG = Body.heave(
    mass=1.0, added_mass_inf=0.0, stiffness=1.0, ar=np.zeros((0, 0)), br=np.zeros(0), cr=np.zeros(0)
)


def flap_pto():
    """The paper's circuit scaled for a flap: a 250 mm bore, 3 m stroke cylinder.

    Forces ~0.7 MN at ~15 MPa (moments ~2 MN m per cylinder at a 2.4 m arm), a 300 cm^3/rad
    motor, 2 m^3 accumulators, and a generator damping holding the working pressure near
    13-18 MPa; the seal preload and pressure coefficient scale with the circumference.
    """
    base = paper_pto()
    bore, rod = 0.25, 0.125
    scale = bore / 0.072
    return dataclasses.replace(
        base,
        cylinder=Cylinder(
            piston_area=math.pi * bore**2 / 4,
            rod_area=math.pi * rod**2 / 4,
            stroke=3.0,
            dead_volume=0.01,
        ),
        valve=dataclasses.replace(base.valve, diameter=0.1),
        high_pressure=Accumulator(precharge_pressure=12e6, gas_volume=2.0, initial_pressure=18e6),
        low_pressure=Accumulator(precharge_pressure=1e6, gas_volume=2.0, initial_pressure=2e6),
        motor=dataclasses.replace(base.motor, displacement=3e-4, inertia=1.0),
        shaft=Shaft(stiffness=1e5, damping=20.0),
        generator=Generator(damping=55.0, inertia=5.0),
        seal=dataclasses.replace(
            base.seal,
            preload=base.seal.preload * scale,
            pressure_coefficient=base.seal.pressure_coefficient * scale,
        ),
    )


def test_stroke_follows_the_cosine_law():
    """L^2 = a^2 + b^2 - 2ab cos(phi0 - θ) for arms a = 3 m, b = 4 m at phi0 = 90 deg."""
    link = Linkage(hinge=HINGE, rod_end=ROD_END, barrel=BARRELS[0])
    for theta in np.linspace(-0.6, 0.6, 13):
        length = math.sqrt(9.0 + 16.0 - 24.0 * math.cos(math.pi / 2 - theta))
        s, arm = link.stroke(theta)
        assert s == pytest.approx(length - 5.0, abs=1e-12)
        assert arm == pytest.approx(-12.0 * math.sin(math.pi / 2 - theta) / length, rel=1e-12)


@pytest.mark.parametrize("barrel", [BARRELS[0], (2.5, -7.0), (-3.0, -9.5)])
def test_moment_arm_is_the_derivative_of_the_stroke(barrel):
    """ds/dθ against central differences (h = 1e-5 rad) over ±0.6 rad, any pin layout."""
    link = Linkage(hinge=HINGE, rod_end=(0.4, -5.0), barrel=barrel, mid_length=4.0)
    h = 1e-5
    for theta in np.linspace(-0.6, 0.6, 7):
        fd = (link.stroke(theta + h)[0] - link.stroke(theta - h)[0]) / (2 * h)
        assert link.stroke(theta)[1] == pytest.approx(fd, rel=1e-7, abs=1e-9)


@pytest.fixture(scope="module")
def run():
    with as_file(files("wearlife") / "data" / "oswec_flap_capytaine.nc") as path:
        ds = load_hydrodynamics(path)
    body, _, one = hinged_body(FLAP, ds)
    pto = flap_pto()
    cylinders = tuple(
        LinkageCylinder(
            pto=pto,
            linkage=Linkage(hinge=HINGE, rod_end=ROD_END, barrel=barrel),
            dof=FLAP.dof,
            name=f"cylinder{i + 1}",
        )
        for i, barrel in enumerate(BARRELS)
    )
    period, dt = 8.0, 0.01
    duration = 20 * period
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(one, [FLAP.dof], regular_sea(2.5, period), grid, 10 * period)
    machine = WecMachine(body=body, components=cylinders, excitation=Excitation(dt=dt, force=force))
    return simulate(machine, duration=duration, dt=dt, output_dt=0.05)


def test_oil_is_conserved_in_each_circuit(run):
    for name in ("cylinder1", "cylinder2"):
        oil = run.output(f"{name}.oil_volume")
        assert np.ptp(oil) < 1e-9 * oil[0]


def test_energy_budget_closes(run):
    budget = run.energy_balance()
    assert budget["generator"] > 0.5 * budget["input"]
    assert abs(budget["relative_residual"]) < 0.01


def test_linkage_conserves_power_and_sums_the_moments(run):
    """F ṡ = M θ̇ per cylinder (a transformer of modulus ds/dθ); the flap feels ΣM."""
    rate = run.velocity
    total = np.zeros_like(rate)
    for name in ("cylinder1", "cylinder2"):
        moment = run.output(f"{name}.moment")
        piston = run.output(f"{name}.piston")  # power into the cylinder, -F ṡ
        scale = np.max(np.abs(moment * rate))
        np.testing.assert_allclose(-piston, moment * rate, atol=1e-9 * scale)
        total += moment
    np.testing.assert_allclose(run.output(f"{FLAP.dof}.component_force"), total, rtol=1e-12)
    stroke = run.output("cylinder1.stroke")
    assert 0.3 < np.ptp(stroke) < 3.0  # the flap strokes the cylinder, within its 3 m


def test_piston_outside_the_stroke_is_refused():
    link = Linkage(hinge=HINGE, rod_end=ROD_END, barrel=BARRELS[0], mid_length=3.0)
    cylinder = LinkageCylinder(pto=flap_pto(), linkage=link)
    with pytest.raises(InputError, match="outside the stroke"):
        cylinder.initial_state(RIG, np.zeros(1))
