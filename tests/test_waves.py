"""Wave spectra, random-phase synthesis and record spectra."""

import math
import warnings

import numpy as np
import pytest

from wearlife.errors import InputError
from wearlife.waves.analysis import record_spectrum, spectral_peak
from wearlife.waves.spectra import (
    jonswap,
    modified_pierson_moskowitz,
    moment_period,
    pierson_moskowitz_peak,
    spectral_moment,
)
from wearlife.waves.synthesis import (
    RepeatPeriodWarning,
    discretise,
    harmonic_sum,
    warn_if_repeating,
)

WIDE = np.linspace(1e-3, 60.0, 400_000)


def _pm(definition, hs=1.5, period=9.0):
    return lambda w: modified_pierson_moskowitz(w, hs, period, period_definition=definition)


@pytest.mark.parametrize("definition", ["T01", "T02"])
@pytest.mark.parametrize(("hs", "period"), [(1.5, 9.0), (4.0, 6.0)])
def test_pm_moments_match_hs_and_period(definition, hs, period):
    s = modified_pierson_moskowitz(WIDE, hs, period, period_definition=definition)
    m = [spectral_moment(WIDE, s, n) for n in (0, 1, 2)]
    assert 4 * math.sqrt(m[0]) == pytest.approx(hs, rel=1e-3)
    assert moment_period(*m, definition) == pytest.approx(period, rel=2e-3)
    peak = WIDE[np.argmax(s)]
    assert peak == pytest.approx(pierson_moskowitz_peak(period, period_definition=definition), 1e-3)


def test_pm_peak_period_ratios():
    # Tp = 1.408 Tz = 1.296 T1 for the modified PM spectrum
    tp_z = 2 * math.pi / pierson_moskowitz_peak(9.0, period_definition="T02")
    tp_1 = 2 * math.pi / pierson_moskowitz_peak(9.0, period_definition="T01")
    assert tp_z / 9.0 == pytest.approx(1.408, abs=2e-3)
    assert tp_1 / 9.0 == pytest.approx(1.296, abs=2e-3)


@pytest.mark.parametrize("gamma", [1.0, 3.3, 7.0])
def test_jonswap_m0_and_peak(gamma):
    s = jonswap(WIDE, 2.0, 10.0, gamma)
    assert 4 * math.sqrt(spectral_moment(WIDE, s, 0)) == pytest.approx(2.0, rel=0.015)
    assert WIDE[np.argmax(s)] == pytest.approx(2 * math.pi / 10.0, rel=1e-3)


@pytest.mark.parametrize(
    ("definition", "omega_max", "n"),
    [("T01", 2.25, 200), ("T02", 4.0, 375)],  # seed 1 band; T02 needs the omega^-5 tail
)
def test_discretised_sea_reproduces_hs_and_period(definition, omega_max, n):
    sea = discretise(_pm(definition), n_harmonics=n, omega_min=0.25, omega_max=omega_max, seed=1)
    check = sea.check(1.5, 9.0, definition)
    assert abs(check["hs_rel_error"]) < 0.02
    assert abs(check["period_rel_error"]) < 0.02
    # the realised record has the variance of the discrete spectrum (equal spacing, exact)
    t = np.arange(0.0, sea.repeat_period, 0.05)
    assert np.var(sea.elevation(t)) == pytest.approx(check["m0"], rel=0.02)


def test_seed_band_truncates_t02():
    # the documented reason for the T01 reading: the seed band loses 3 % of T02
    sea = discretise(_pm("T02"), n_harmonics=200, omega_min=0.25, omega_max=2.25, seed=1)
    assert sea.check(1.5, 9.0, "T02")["period_rel_error"] == pytest.approx(0.031, abs=0.005)


def test_repeat_period_warning():
    sea = discretise(_pm("T01"), n_harmonics=200, omega_min=0.25, omega_max=2.25, seed=3)
    assert sea.repeat_period == pytest.approx(2 * math.pi / 0.01)
    with pytest.warns(RepeatPeriodWarning, match="repeat period"):
        warn_if_repeating(sea, 1500.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warn_if_repeating(sea, 600.0)
    t = np.array([10.0, 10.0 + sea.repeat_period])
    eta = sea.elevation(t)
    # midpoints omega_min + (i + 1/2) d_omega with omega_min/d_omega = 25: eta(t + T) = -eta(t)
    assert eta[1] == pytest.approx(-eta[0], abs=1e-9)


def test_random_spacing_stays_in_bins_and_does_not_repeat():
    sea = discretise(
        _pm("T01"), n_harmonics=200, omega_min=0.25, omega_max=2.25, seed=4, random_spacing=True
    )
    lower = 0.25 + 0.01 * np.arange(200)
    assert np.all((sea.omega >= lower) & (sea.omega <= lower + 0.01))
    assert math.isinf(sea.repeat_period)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warn_if_repeating(sea, 1e5)


def test_phases_reproducible_from_seed():
    a = discretise(_pm("T01"), n_harmonics=50, omega_min=0.3, omega_max=2.0, seed=7)
    b = discretise(_pm("T01"), n_harmonics=50, omega_min=0.3, omega_max=2.0, seed=7)
    c = discretise(_pm("T01"), n_harmonics=50, omega_min=0.3, omega_max=2.0, seed=8)
    assert np.array_equal(a.phase, b.phase)
    assert not np.allclose(a.phase, c.phase)
    assert np.all((a.phase >= 0) & (a.phase < 2 * math.pi))


@pytest.mark.parametrize("omega", [0.4, 0.55, 1.3])
def test_welch_peak_and_variance_of_a_harmonic(omega):
    t = np.arange(0.0, 1200.0, 0.1)
    x = 0.7 * np.cos(omega * t + 0.3)
    w, s = record_spectrum(t, x, segment=400.0)
    assert spectral_peak(w, s) == pytest.approx(omega, abs=2 * math.pi / 400.0)
    assert np.trapezoid(s, w) == pytest.approx(0.7**2 / 2, rel=0.03)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"n_harmonics": 0}, "sea_state.n_harmonics"),
        ({"omega_max": 0.25}, "sea_state.omega_max"),
        ({"omega_min": -1.0}, "sea_state.omega_min"),
        ({"d_omega": 0.02}, "sea_state.d_omega"),
        ({"omega_min": 0.0, "omega_max": 0.05}, "sea_state.spectrum"),  # no energy there
    ],
)
def test_discretise_rejects_bad_input(kwargs, field):
    args = {"n_harmonics": 200, "omega_min": 0.25, "omega_max": 2.25, "seed": 1, **kwargs}
    with pytest.raises(InputError) as err:
        discretise(_pm("T01"), **args)
    assert err.value.field == field


@pytest.mark.parametrize(("hs", "period", "field"), [(0.0, 9.0, "Hs"), (1.5, -1.0, "T2")])
def test_spectrum_rejects_bad_input(hs, period, field):
    with pytest.raises(InputError) as err:
        modified_pierson_moskowitz(WIDE[:10], hs, period)
    assert err.value.field == field


@pytest.mark.parametrize("random_spacing", [False, True])
def test_blockwise_sum_on_a_grid_is_the_direct_sum_to_rounding(random_spacing):
    # the addition theorem per block against a cos per sample and harmonic, over a 1500 s
    # record (omega t up to ~3400 rad) whose length is no multiple of the block
    sea = discretise(
        lambda w: jonswap(w, 2.0, 9.0),
        n_harmonics=200,
        omega_min=0.25,
        omega_max=2.25,
        seed=11,
        random_spacing=random_spacing,
    )
    t = np.arange(30_003) * 0.05
    direct = np.array(
        [np.sum(sea.amplitude * np.cos(sea.omega * tk + sea.phase)) for tk in t[::97]]
    )
    fast = harmonic_sum(t, sea.omega, sea.amplitude, sea.phase)
    scale = np.sum(sea.amplitude)
    assert np.max(np.abs(fast[::97] - direct)) < 1e-12 * scale
    # times off the grid t_k = k dt take the direct sum, which agrees with the grid's
    shifted = harmonic_sum(t + 1e-9, sea.omega, sea.amplitude, sea.phase)
    assert np.max(np.abs(shifted - fast)) < 1e-8 * scale
