"""Finite-depth dispersion, group velocity and energy flux against their closed forms.

* the wave number solves omega^2 = g k tanh(kh) (Airy) and inverts omega(k) exactly;
* deep and shallow limits: k = omega^2/g, c_g = g/(2 omega); c_g -> sqrt(g h);
* the energy flux of a Pierson-Moskowitz sea is rho g^2 Hs^2 Te / (64 pi) in deep water and
  rho g sqrt(g h) Hs^2 / 16 in the shallow limit; a finite depth moves the operating window's
  energy shares, deep water is the default.
"""

import numpy as np
import pytest

from wearlife.config.long_term import LongTermSection
from wearlife.constants import RHO_SEAWATER, G
from wearlife.errors import InputError
from wearlife.reliability.long_term import StateResult, long_term_life
from wearlife.reliability.operating_window import FLUX_OMEGA, operating_window, state_energy_flux
from wearlife.waves.dispersion import energy_flux, group_velocity, wavenumber
from wearlife.waves.periods import convert_period, pierson_moskowitz
from wearlife.waves.scatter import ScatterDiagram


@pytest.mark.parametrize("depth", [0.5, 10.9, 100.0, 3000.0])
def test_wavenumber_inverts_the_dispersion_relation(depth):
    k = np.geomspace(1e-4, 10.0, 200)
    omega = np.sqrt(G * k * np.tanh(k * depth))
    assert np.allclose(wavenumber(omega, depth), k, rtol=1e-10, atol=0.0)


def test_deep_and_shallow_limits():
    omega = np.linspace(0.2, 3.0, 50)
    assert np.array_equal(wavenumber(omega), omega**2 / G)
    assert np.allclose(group_velocity(omega), G / (2 * omega), rtol=1e-15)
    assert np.allclose(group_velocity(omega, 5000.0), G / (2 * omega), rtol=1e-12)
    h = 1.0
    slow = np.array([0.01, 0.02, 0.05])  # kh < 0.02
    assert np.allclose(group_velocity(slow, h), np.sqrt(G * h), rtol=2e-4)


def test_group_velocity_at_100_m_and_16_s():
    # kh from omega^2 h / g = kh tanh(kh); c_g = omega/(2k) (1 + 2kh / sinh 2kh)
    omega = 2 * np.pi / 16.0
    k = wavenumber(omega, 100.0)
    kh = float(k * 100.0)
    assert omega**2 * 100.0 / G == pytest.approx(kh * np.tanh(kh), rel=1e-12)
    ratio = float(group_velocity(omega, 100.0) / group_velocity(omega))
    assert ratio == pytest.approx(
        float(omega / k) * (1 + 2 * kh / np.sinh(2 * kh)) / (G / omega), rel=1e-12
    )
    assert 1.14 < ratio < 1.16  # the deep-water c_g is 15 % too low there


def test_energy_flux_closed_forms():
    hs, tp = 2.5, 10.0
    te = float(convert_period(tp, "Tp", "Te"))
    s = pierson_moskowitz(FLUX_OMEGA, hs, tp)
    deep = RHO_SEAWATER * G**2 * hs**2 * te / (64 * np.pi)
    assert energy_flux(FLUX_OMEGA, s) == pytest.approx(deep, rel=2e-3)
    # shallow: every component travels at sqrt(g h), J = rho g sqrt(g h) m0
    h, tp_long = 0.5, 25.0
    s_long = pierson_moskowitz(FLUX_OMEGA, hs, tp_long)
    shallow = RHO_SEAWATER * G * np.sqrt(G * h) * hs**2 / 16
    assert energy_flux(FLUX_OMEGA, s_long, h) == pytest.approx(shallow, rel=0.03)


def test_water_depth_moves_the_energy_shares_and_deep_is_the_default():
    d = ScatterDiagram(
        hs=np.array([1.0, 3.0, 7.0]),
        period=np.array([6.0, 10.0, 16.0]),
        period_kind="Tp",
        probability=np.array([0.5, 0.4, 0.1]),
    )
    deep = state_energy_flux(d)
    assert np.allclose(state_energy_flux(d, 5000.0), deep, rtol=3e-3)
    shallow = state_energy_flux(d, 10.9)
    assert np.all(shallow != deep)
    results = [StateResult(mean_sliding_speed=0.1, mean_contact_pressure=6e6, wear_rate=1e-12)] * 3
    lt = long_term_life(d, results, allowed_wear=2e-4)
    window = operating_window(lt, LongTermSection(survival_hs=5.0, water_depth=10.9))
    q = d.probability
    assert window.energy_share["survival"] == pytest.approx(
        q[2] * shallow[2] / np.sum(q * shallow), rel=1e-12
    )
    with pytest.raises(InputError, match="water_depth"):
        wavenumber(1.0, -2.0)
