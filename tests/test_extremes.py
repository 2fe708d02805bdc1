"""Extremes of a sea state over its duration from the peaks of a shorter record.

* the Weibull tail fit recovers Rayleigh peaks (k = 2, lambda = sqrt(2) sigma);
* on a long narrow-band Gaussian record the half-cycle peaks come at the zero-crossing rate
  and the tail fitted to a short part predicts the exceedances counted in the whole record;
* the climate's contacts per year are the closed-form sum q_i n_i (1 yr / D);
* (slow) a WEC state whose stops are close enough for contacts to be frequent: the contacts
  of a 3 h state estimated from 1500 s records agree with those counted in a direct
  11 000 s simulation.
"""

import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases.wec import state_model
from wearlife.config import parse_case
from wearlife.constants import SECONDS_PER_YEAR
from wearlife.errors import InputError
from wearlife.reliability.extremes import (
    PeakTail,
    climate_extremes,
    fit_tail,
    half_cycle_peaks,
    peak_extras,
    state_extremes,
)
from wearlife.reliability.long_term import NOT_OPERATING, StateResult
from wearlife.waves.scatter import ScatterDiagram, SeaState

CASE = Path(__file__).resolve().parents[1] / "src" / "wearlife" / "data" / "wec_sphere.toml"


def test_fit_recovers_rayleigh_peaks():
    sigma = 0.8
    peaks = np.random.default_rng(3).rayleigh(sigma, 20_000)
    tail = fit_tail(peaks, 1000.0)
    assert tail.shape == pytest.approx(2.0, rel=0.03)
    assert tail.scale == pytest.approx(np.sqrt(2.0) * sigma, rel=0.02)
    assert tail.rate == 20.0
    # P(Y > a) of a Rayleigh: exp(-a^2 / (2 sigma^2))
    a = 2.5
    expected = 20.0 * 1000.0 * np.exp(-(a**2) / (2 * sigma**2))
    assert tail.exceedances(a, 1000.0) == pytest.approx(expected, rel=0.1)


def _narrow_band(rng, duration, n=300, centre=0.6, width=0.1, dt=0.2):
    t = np.arange(0.0, duration, dt)
    omega = rng.uniform(centre - width / 2, centre + width / 2, n)
    phase = rng.uniform(0.0, 2 * np.pi, n)
    x = np.zeros_like(t)
    for w, p in zip(omega, phase, strict=True):
        x += np.sqrt(2.0 / n) * np.cos(w * t + p)  # unit variance
    return t, x, omega


def test_short_record_tail_predicts_the_exceedances_of_a_long_gaussian_record():
    t, x, omega = _narrow_band(np.random.default_rng(5), 60_000.0)
    upper, lower, m = half_cycle_peaks(x)
    # one peak per half cycle: the zero up-crossing rate sqrt(m2/m0)/2pi
    rate = np.sqrt(np.mean(omega**2)) / (2 * np.pi)
    assert upper.size / t[-1] == pytest.approx(rate, rel=0.02)
    assert abs(upper.size - lower.size) <= 1
    short = t <= 3000.0
    su, _, sm = half_cycle_peaks(x[short])
    tail = fit_tail(su, 3000.0)
    level = 2.5 * np.std(x)
    counted = np.sum(upper > level - m)
    predicted = tail.exceedances(level - sm, t[-1])
    assert predicted == pytest.approx(counted, rel=0.3)
    # the largest of the long record against the most probable largest of its length
    assert np.max(upper) == pytest.approx(tail.most_probable_largest(t[-1]), rel=0.15)


def test_too_few_peaks_is_an_input_error_and_a_short_record_has_no_tails():
    with pytest.raises(InputError, match="peaks"):
        fit_tail(np.ones(5), 10.0)
    t = np.arange(0.0, 30.0, 0.1)
    assert peak_extras(np.sin(t), 30.0) == {}  # 4-5 half cycles a side


def test_contacts_per_year_are_the_probability_weighted_sum():
    tail = {"rate": 0.1, "scale": 1.4, "shape": 2.0}
    extras = {"extremes.mean": 0.0, "extremes.stop_lower": -2.0, "extremes.stop_upper": 2.0}
    for side in ("upper", "lower"):
        extras.update({f"extremes.{side}_{k}": v for k, v in tail.items()})
    state = StateResult(
        mean_sliding_speed=0.2, mean_contact_pressure=6e6, wear_rate=1e-11, extras=extras
    )
    d = ScatterDiagram(
        hs=np.array([0.3, 3.0]),
        period=np.array([8.0, 10.0]),
        period_kind="Tp",
        probability=np.array([0.4, 0.6]),
    )
    out = climate_extremes(d, [NOT_OPERATING, state], 10_800.0)
    per_state = 2 * PeakTail(**tail).exceedances(2.0, 10_800.0)
    assert out["reporting"] == 1
    assert out["contacts_per_year"] == pytest.approx(0.6 * per_state * SECONDS_PER_YEAR / 10_800)
    assert out["top_states"][0]["index"] == 1 and out["top_states"][0]["share"] == 1.0
    mp = 1.4 * np.log(0.1 * 10_800.0) ** 0.5
    assert out["largest_heave"] == pytest.approx(mp, rel=1e-12)
    assert climate_extremes(d, [NOT_OPERATING, NOT_OPERATING], 10_800.0) is None


LEVEL = 2.0  # m: stops this close give tens of contacts in a 3 h Hs 3.25 m state


def _config(duration):
    data = tomllib.loads(CASE.read_text())
    data["end_stops"].update(lower=-LEVEL, upper=LEVEL)
    data["long_term"].update(duration=duration, stats_window=[200.0, duration])
    return parse_case(data, CASE).config


@pytest.mark.slow
def test_contacts_per_3_hours_from_1500_s_records_match_a_direct_3_hour_run():
    sea = SeaState(hs=3.25, period=11.5, period_kind="Tp")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        direct = state_model(sea, 99, _config(11_000.0)).extras
        estimates = [
            state_extremes(
                state_model(sea, seed, _config(1500.0)).extras,
                lower=-LEVEL,
                upper=LEVEL,
                duration=11_000.0,
            )
            for seed in range(3)
        ]
    counted = direct["end_stop_contacts"]
    assert counted > 50  # frequent enough to count
    mean = np.mean([e["contacts"] for e in estimates])
    assert mean == pytest.approx(counted, rel=0.25)
