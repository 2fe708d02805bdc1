"""Outputs found by tag are the physical quantities their tags name (the runners read them so).

The ``wec`` runner reads the hydraulic PTO's force, seal forces, sealed pressure and oil volume
by tag (:meth:`wearlife.wec.model.WecResult.by_tag`); here each tagged output of a driven
cylinder is checked against its closed form from the chamber pressures: the PTO force
F = p_A A_A - p_B A_B - F_f (Yang, Hals & Moan eq. 5), the sealed pressure p_A - p_B, the
seal normal force N = F_pre + k_p dp tanh(dp / delta_p) (after their eq. 10), and the oil of
the closed circuit conserved.
"""

import dataclasses

import numpy as np
import pytest

from heave_rig import heave_rig
from paper_pto import paper_pto
from wearlife.wec.forces import QuadraticDrag
from wearlife.wec.hydraulic_pto import HydraulicPTO, accumulator_check
from wearlife.wec.model import WecMachine, simulate

#: a test rig: the body is not integrated when the motion is prescribed
RIG = heave_rig()
PTO = paper_pto()


@pytest.fixture(scope="module")
def driven():
    """The PTO (and a drag, which has no tagged output) driven by X = 0.5 sin(0.6 t)."""
    machine = WecMachine(
        body=RIG, components=(HydraulicPTO(pto=PTO), QuadraticDrag(coefficient=100.0))
    )
    return simulate(machine, prescribed=(0.5, 0.6), duration=40.0, dt=0.01, output_dt=0.01)


def test_pto_force_is_oil_force_minus_seal_friction(driven):
    pa, pb = (driven.output(k) for k in driven.tagged("chamber_pressure"))
    cyl = PTO.cylinder
    expected = pa * cyl.piston_area - pb * cyl.annulus_area - driven.by_tag("seal_friction_force")
    assert np.max(np.abs(expected)) > 1e4  # the cylinder works
    assert np.allclose(driven.by_tag("pto_force"), expected, rtol=1e-12, atol=1e-9)


def test_sealed_pressure_and_normal_force_follow_the_chambers(driven):
    pa, pb = (driven.output(k) for k in driven.tagged("chamber_pressure", "pto"))
    dp = driven.by_tag("sealed_pressure")
    assert np.array_equal(dp, pa - pb)
    seal = PTO.seal
    normal = seal.preload + seal.pressure_coefficient * dp * np.tanh(
        dp / seal.pressure_regularisation
    )
    assert np.allclose(driven.by_tag("seal_normal_force", "pto"), normal, rtol=1e-12)


def test_tagged_oil_volume_is_conserved(driven):
    oil = driven.by_tag("oil_volume")
    assert np.max(np.abs(oil / oil[0] - 1.0)) < 1e-9


def test_a_tag_on_two_outputs_or_none_is_not_one_output(driven):
    with pytest.raises(KeyError, match="2 outputs tagged 'chamber_pressure'"):
        driven.by_tag("chamber_pressure")
    with pytest.raises(KeyError, match="0 outputs of 'drag' tagged 'pto_force'"):
        driven.by_tag("pto_force", "drag")


def test_tagged_gas_volumes_are_the_accumulators_of_their_pressures(driven):
    """The states tagged accumulator_gas_volume obey each accumulator's gas law.

    p = p0 (V0 / V_gas)^gamma (Yang, Hals & Moan eqs. 13-15), high pressure first.
    """
    names = driven.tagged("accumulator_gas_volume", "pto")
    assert names == ["pto.Vg_H", "pto.Vg_L"]
    for name, acc, pressure in zip(
        names,
        (PTO.high_pressure, PTO.low_pressure),
        driven.tagged("accumulator_pressure"),
        strict=True,
    ):
        gas = driven.output(name)
        expected = acc.precharge_pressure * (acc.gas_volume / gas) ** acc.gamma
        assert np.ptp(gas) > 1e-6 * acc.gas_volume  # the pump moves oil through it
        assert np.allclose(driven.output(pressure), expected, rtol=1e-12)


def test_accumulator_check_reads_the_gas_volumes_by_tag():
    """Least oil V0 - max(V_gas) of each accumulator, for the PTO named, with any name."""
    machine = WecMachine(
        body=RIG,
        components=(HydraulicPTO(pto=PTO, name="cylinder"), QuadraticDrag(coefficient=100.0)),
    )
    run = simulate(machine, prescribed=(0.5, 0.6), duration=20.0, dt=0.01, output_dt=0.01)
    least = accumulator_check(run, PTO, "cylinder")
    high = PTO.high_pressure.gas_volume - np.max(run.output("cylinder.Vg_H"))
    low = PTO.low_pressure.gas_volume - np.max(run.output("cylinder.Vg_L"))
    assert least == {"high_pressure_min_oil_volume": high, "low_pressure_min_oil_volume": low}
    assert high > 0.0 and low > 0.0  # oil left in both
    # an accumulator whose precharge volume the gas exceeds ran empty: a warning, a negative oil
    small = dataclasses.replace(
        PTO, low_pressure=dataclasses.replace(PTO.low_pressure, gas_volume=0.5 * low)
    )
    with pytest.warns(UserWarning, match="pto.low_pressure: the accumulator ran empty"):
        assert accumulator_check(run, small, "cylinder")["low_pressure_min_oil_volume"] < 0.0
    with pytest.raises(KeyError, match="0 accumulator gas volumes"):
        accumulator_check(run, PTO, "drag")
