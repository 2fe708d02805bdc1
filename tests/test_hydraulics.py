"""PTO components: valve characteristic (seed 1 Fig. 4), accumulator gas law, seal friction,
motor losses, the closed chambers as an oil spring (Merritt)."""

import dataclasses
import math

import numpy as np
import pytest
from matplotlib.figure import Figure

from heave_rig import heave_rig
from paper_pto import paper_pto
from wearlife.errors import InputError, SimulationError
from wearlife.hydraulics.accumulator import (
    Accumulator,
    gas_pressure,
    pressure_after_inflow,
)
from wearlife.hydraulics.check_valve import (
    BORUTZKY,
    ORIFICE,
    CheckValve,
    borutzky_flow,
    check_valve_flow,
    laminar_slope,
    valve_characteristic,
)
from wearlife.hydraulics.oil import Oil
from wearlife.plots.pto import valve_characteristic_figure
from wearlife.tribology.seal_friction import seal_friction_force, seal_normal_force
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.model import WecMachine, simulate

OIL = Oil()
FIG4 = CheckValve(
    discharge_coefficient=0.6, transition_reynolds=10.0, diameter=0.02, cracking_pressure=0.0
)


def test_borutzky_laminar_slope_at_zero_drop():
    rho, nu = OIL.density, OIL.kinematic_viscosity
    slope = laminar_slope(FIG4, rho, nu)
    dp = 1e-4  # Pa, far inside the laminar range (transition ~0.16 Pa)
    q = borutzky_flow(dp, 0.6, FIG4.area, 0.02, nu, 10.0, rho)
    assert q / dp == pytest.approx(slope, rel=1e-3)
    # closed form 2 c^2 A D / (rho nu Rt)
    assert slope == pytest.approx(2 * 0.36 * math.pi * 1e-4 * 0.02 / (rho * nu * 10.0))


@pytest.mark.parametrize("dp", [1e4, 1e5, 1e6, 1e7])
def test_borutzky_converges_to_orifice_law(dp):
    c = valve_characteristic(FIG4, np.array([dp, -dp]), rho=OIL.density, nu=OIL.kinematic_viscosity)
    # offset A nu Rt / (2 D) relative to the orifice flow shrinks like 1/sqrt(dp)
    offset = FIG4.area * OIL.kinematic_viscosity * 10.0 / (2 * 0.02)
    assert c["orifice"][0] - c["borutzky"][0] == pytest.approx(offset, rel=5e-3)
    assert c["borutzky"][1] == pytest.approx(-c["borutzky"][0])
    assert abs(c["borutzky"][0] / c["orifice"][0] - 1.0) < 0.02 * math.sqrt(1e4 / dp)


def test_valve_characteristic_figure():
    fig = valve_characteristic_figure(FIG4, rho=OIL.density, nu=OIL.kinematic_viscosity)
    assert isinstance(fig, Figure)
    assert len(fig.axes) == 2


@pytest.mark.parametrize("model", [ORIFICE, BORUTZKY])
def test_check_valve_never_generates_power_and_blocks_reverse_flow(model):
    dp = np.linspace(-2e7, 2e7, 4001)
    args = (
        model,
        0.6,
        FIG4.area,
        0.02,
        OIL.kinematic_viscosity,
        10.0,
        OIL.density,
        1e2,
        5e4,
        2e5,
        1e4,
    )
    q = np.array([check_valve_flow(x, *args) for x in dp])
    assert np.all(q * dp >= 0.0)
    forward = check_valve_flow(1e6, *args)
    assert abs(check_valve_flow(-1e5, *args)) < 1e-6 * forward
    assert abs(check_valve_flow(-1e6, *args)) < 1e-30 * forward
    # fully open well above cracking: equals the two-way law
    assert forward == pytest.approx(
        borutzky_flow(1e6, 0.6, FIG4.area, 0.02, OIL.kinematic_viscosity, 10.0, OIL.density)
        if model == BORUTZKY
        else 0.6 * FIG4.area * math.sqrt(2e6 / OIL.density),
        rel=1e-3,
    )


def test_accumulator_isentropic_closed_form():
    acc = Accumulator(precharge_pressure=15e6, gas_volume=0.1, initial_pressure=18e6)
    v0 = acc.initial_gas_volume
    assert 18e6 * v0**1.4 == pytest.approx(15e6 * 0.1**1.4)
    for inflow in (0.0, 0.005, 0.02):
        p = pressure_after_inflow(acc, inflow)
        assert p * (v0 - inflow) ** 1.4 == pytest.approx(18e6 * v0**1.4)
    assert gas_pressure(0.05, 1e6, 0.1, 1.4) == pytest.approx(1e6 * 2**1.4)
    with pytest.raises(SimulationError, match="gas volume"):
        pressure_after_inflow(acc, v0 * 1.01)
    with pytest.raises(InputError, match="initial_pressure"):
        Accumulator(precharge_pressure=15e6, gas_volume=0.1, initial_pressure=14e6)


def test_seal_friction_limits_and_dissipation():
    fn = seal_normal_force(0.0, 4700.0, 7e-6, 1e4)
    assert fn == pytest.approx(4700.0)
    assert seal_normal_force(1e7, 4700.0, 7e-6, 1e4) == pytest.approx(4770.0)
    assert seal_normal_force(-1e7, 4700.0, 7e-6, 1e4) == pytest.approx(4770.0)
    args = (0.10, 0.15, 0.02, 0.01, 1e3, 1e-3)
    v = np.linspace(-2, 2, 2001)
    f = np.array([seal_friction_force(x, fn, *args) for x in v])
    assert np.all(f * v >= 0.0)  # always dissipative
    # well above the Stribeck velocity: Coulomb + viscous
    assert seal_friction_force(1.0, fn, *args) == pytest.approx(fn * (0.10 + 0.02 * 1.0))
    # near zero speed (v >> 1/k, v << v_st): static level
    assert seal_friction_force(1e-2 / 5, fn, *args) == pytest.approx(fn * 0.15, rel=0.06)


def test_motor_efficiencies_at_rated_point():
    pto = paper_pto()
    eta_v, eta_m = pto.motor.efficiencies(16e6, 150.0, OIL.dynamic_viscosity)
    assert 0.9 < eta_v < 1.0
    assert 0.9 < eta_m < 1.0


def test_closed_chambers_are_the_oil_spring_of_merritt():
    """Valves shut (cracking pressure out of reach), piston driven by X = a sin(omega t): the
    chamber pressures swing by the hydraulic stiffness of a compressible volume,
    dP = -beta dV / V0 (Merritt, Hydraulic Control Systems, 1967, sec. 3.7), within 1 % for
    a stroke that changes the volume by 1e-4, and the oil force is the oil spring
    -(beta A_A^2 / V_A0 + beta A_B^2 / V_B0) X."""
    base = paper_pto()
    pto = dataclasses.replace(base, valve=dataclasses.replace(base.valve, cracking_pressure=1e9))
    rig = heave_rig()
    cyl, beta = pto.cylinder, pto.oil.bulk_modulus
    va0 = cyl.dead_volume + cyl.piston_area * cyl.stroke / 2.0
    vb0 = cyl.dead_volume + cyl.annulus_area * cyl.stroke / 2.0
    amp = 1e-4 * va0 / cyl.piston_area
    r = simulate(
        WecMachine(body=rig, components=(HydraulicPTO(pto=pto),)),
        prescribed=(amp, 0.6),
        duration=20.0,
        dt=0.01,
        output_dt=0.01,
    )
    x = r.position
    pa, pb = r.output("pto.pressure_a"), r.output("pto.pressure_b")
    ka = beta * cyl.piston_area / va0  # dP_A/dX [Pa/m]
    kb = beta * cyl.annulus_area / vb0
    assert np.ptp(pa) == pytest.approx(ka * np.ptp(x), rel=0.01)
    assert np.ptp(pb) == pytest.approx(kb * np.ptp(x), rel=0.01)
    spring = -(ka * cyl.piston_area + kb * cyl.annulus_area)
    f = r.output("pto.oil_force")
    assert np.polyfit(x, f, 1)[0] == pytest.approx(spring, rel=0.01)
