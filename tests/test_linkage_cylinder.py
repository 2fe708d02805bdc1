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

import numpy as np
import pytest

from flap_cases import BARRELS, FLAP, HINGE, ROD_END, flap_pto, oswec_dataset
from heave_rig import heave_rig
from wearlife.errors import InputError
from wearlife.reliability.life import time_to_wear_limit
from wearlife.waves.sea import regular_sea
from wearlife.wear.cycles import sliding_statistics
from wearlife.wec.hinged_body import hinged_body
from wearlife.wec.linkage_cylinder import Linkage, LinkageCylinder
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces

#: a one-DOF body for the component's own checks
RIG = heave_rig()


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
    body, _, one = hinged_body(FLAP, oswec_dataset())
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


def test_seal_sliding_from_the_stroke_agrees_with_the_stroke_rate(run):
    """The seal's sliding distance two ways over the steady part (80-160 s), within 1 %.

    Turning points of the stroke record s(t) (Yang, Hals & Moan eqs. 19-20, the wear chain's
    statistics) against the integral of |ṡ| of the kernel's ṡ = (ds/dθ) θ̇; then the
    Archard depth rate k p E[s] ν (eq. 24) of the piston seal at the mean normal force over
    the paper's contact area equals k p times that distance over the window.
    """
    t = run.time
    sel = t >= 80.0 - 1e-9
    stats = sliding_statistics(t, run.output("cylinder1.stroke"), window=(80.0, t[-1]))
    rate = np.abs(run.output("cylinder1.stroke_velocity")[sel])
    integral = float(np.sum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t[sel])))
    assert stats.sliding_distance == pytest.approx(integral, rel=0.01)
    k, area = 1e-17, 7.9e-4  # m^2/N; contact area of Yang, Hals & Moan's ring [m^2]
    pressure = float(np.mean(run.output("cylinder1.normal_force")[sel])) / area
    life = time_to_wear_limit(
        allowed_wear=1e-3,
        wear_coefficient=k,
        contact_pressure=pressure,
        sliding_speed=stats.mean_speed,
    )
    depth_rate = k * pressure * integral / (t[-1] - 80.0)
    assert life.wear_rate == pytest.approx(depth_rate, rel=0.01)


def test_one_cylinder_at_rest_holds_the_static_equilibrium():
    """One cylinder in still water: the flap stays where p_L A_rod ds/dθ balances C θ.

    Within 2 % of that angle (the equilibrium takes ds/dθ at θ = 0); both accumulators
    start at the LP pressure, so the motor does not move oil between them.
    """
    body, _, _ = hinged_body(FLAP, oswec_dataset())
    pto = flap_pto()
    pto = dataclasses.replace(pto, high_pressure=pto.low_pressure)
    link = Linkage(hinge=HINGE, rod_end=ROD_END, barrel=BARRELS[0])
    cylinder = LinkageCylinder(pto=pto, linkage=link, dof=FLAP.dof)
    machine = WecMachine(body=body, components=(cylinder,))
    rest = simulate(machine, duration=40.0, dt=0.01, output_dt=0.1)
    moment = pto.low_pressure.initial_pressure * pto.cylinder.rod_area * link.stroke(0.0)[1]
    theta0 = moment / float(body.stiffness[0, 0])
    assert rest.position[0] == pytest.approx(theta0, rel=1e-12)
    assert np.max(np.abs(rest.position - theta0)) < 0.02 * abs(theta0)
