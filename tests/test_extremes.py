"""Extremes of a sea state over its duration from the peaks of a shorter record.

* the Weibull tail fit recovers Rayleigh peaks (k = 2, lambda = sqrt(2) sigma);
* on a long narrow-band Gaussian record the half-cycle peaks come at the zero-crossing rate
  and the tail fitted to a short part predicts the exceedances counted in the whole record;
* the largest of N Weibull peaks: its closed-form quantiles against sampled maxima;
* one impact on a stop: the undamped spring's peak force v sqrt(m k) and no loss, the linear
  law's closed-form restitution, Hunt & Crossley's e ~ 1 - 2/3 c v for small c v;
* the expected end-stop energy (Gauss-Laguerre) against a direct quadrature over Rice's
  Rayleigh impact speeds;
* the fit censored at a stop recovers the tail of peaks the stop caps;
* the climate's contacts per year are the closed-form sum q_i n_i (1 yr / D);
* (slow) a WEC state whose stops are close enough for contacts to be frequent: the contacts,
  end-stop energy and largest impact force of a 3 h state estimated from 1500 s records
  agree with those of a direct 11 000 s simulation;
* (slow) the top operating row of the climate (Hs 4.75 m): the largest heave of a 3 h state
  from 1500 s records against the maxima of direct 11 000 s simulations.
"""

import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases.wec import state_model
from wearlife.config import parse_case
from wearlife.constants import SECONDS_PER_YEAR
from wearlife.dynamics.end_stops import EndStops, restitution_linear, single_impact
from wearlife.errors import InputError
from wearlife.reliability.extremes import (
    PeakTail,
    climate_extremes,
    fit_tail,
    half_cycle_peaks,
    impacts,
    peak_extras,
    state_extremes,
    stop_extras,
)
from wearlife.reliability.long_term import NOT_OPERATING, StateResult
from wearlife.sweep.states import swept_config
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
    # a motion the stops bound: every peak at the stop, nothing left to fit
    t = np.arange(0.0, 300.0, 0.1)
    with pytest.raises(InputError, match="short of the stop"):
        fit_tail(np.ones(40), 300.0, limit=0.9)
    assert peak_extras(np.sin(t), 300.0, (-0.9, 0.9)) == {}
    assert peak_extras(np.sin(t) * (1.0 + 0.3 * np.sin(0.05 * t)), 300.0) != {}


def test_largest_peak_quantiles_match_sampled_maxima():
    tail = PeakTail(rate=0.1, scale=1.5, shape=1.7)
    duration = 10_000.0  # 1000 peaks
    rng = np.random.default_rng(11)
    maxima = np.max(1.5 * rng.weibull(1.7, (4000, 1000)), axis=1)
    for p in (0.1, 0.5, 0.9):
        assert tail.largest_quantile(duration, p) == pytest.approx(np.quantile(maxima, p), rel=0.01)
    assert tail.largest_quantile(duration, np.exp(-1.0)) == pytest.approx(
        tail.most_probable_largest(duration), rel=1e-12
    )


MASS = 4.0e5  # kg, M + A_inf of the bundled buoy's order
SPEEDS = np.array([0.2, 1.0, 3.0])  # m/s


def test_undamped_impact_keeps_its_energy_at_the_spring_peak_force():
    stops = EndStops(stiffness=4e7, damping=0.0, law="hunt_crossley")
    force, energy = single_impact(stops, MASS, SPEEDS)
    assert force == pytest.approx(SPEEDS * np.sqrt(MASS * 4e7), rel=1e-5)
    assert np.all(np.abs(energy) < 1e-6 * 0.5 * MASS * SPEEDS**2)


def test_impact_restitution_matches_the_closed_forms():
    kinetic = 0.5 * MASS * SPEEDS**2
    linear = EndStops(stiffness=4e7, damping=2e6, law="linear")
    e = np.sqrt(1.0 - single_impact(linear, MASS, SPEEDS)[1] / kinetic)
    assert e == pytest.approx(restitution_linear(MASS, 4e7, 2e6), rel=1e-4)
    soft = EndStops(stiffness=4e7, damping=0.01, law="hunt_crossley")
    e = np.sqrt(1.0 - single_impact(soft, MASS, SPEEDS)[1] / kinetic)
    assert e == pytest.approx(1.0 - 2.0 / 3.0 * 0.01 * SPEEDS, rel=2e-3)


def test_expected_end_stop_energy_is_the_integral_over_rayleigh_impact_speeds():
    stops = EndStops(lower=-3.0, upper=3.0, stiffness=4e7, damping=0.5, law="hunt_crossley")
    sv, n = 0.8, 40.0
    speed, force, energy = impacts(n, sv, stops, MASS)
    # direct quadrature of n int E(v) v / sv^2 exp(-v^2 / 2 sv^2) dv
    v = np.linspace(0.0, 8.0 * sv, 4001)
    density = v / sv**2 * np.exp(-(v**2) / (2 * sv**2))
    assert energy == pytest.approx(
        n * np.trapezoid(single_impact(stops, MASS, v)[1] * density, v), rel=1e-3
    )
    assert speed == pytest.approx(sv * np.sqrt(2 * np.log(n)), rel=1e-12)
    assert force == pytest.approx(single_impact(stops, MASS, speed)[0][0], rel=1e-12)
    # one contact or fewer: no most probable largest impact, the energy still expected
    speed, force, energy = impacts(0.5, sv, stops, MASS)
    assert (speed, force) == (0.0, 0.0) and energy > 0.0


def test_censored_fit_recovers_the_tail_of_capped_peaks():
    peaks = np.random.default_rng(4).rayleigh(1.0, 5000)
    capped = np.minimum(peaks, 2.5)  # a stop at 2.5 sigma caps 4 % of the peaks
    free = fit_tail(peaks, 1000.0)
    censored = fit_tail(capped, 1000.0, limit=2.5)
    naive = fit_tail(capped, 1000.0)
    assert censored.exceedances(2.5, 1e5) == pytest.approx(free.exceedances(2.5, 1e5), rel=0.1)
    assert naive.exceedances(2.5, 1e5) < 0.8 * free.exceedances(2.5, 1e5)


def test_contacts_per_year_are_the_probability_weighted_sum():
    tail = {"rate": 0.1, "scale": 1.4, "shape": 2.0}
    stops = EndStops(lower=-2.0, upper=2.0, stiffness=4e7, damping=0.5, law="hunt_crossley")
    extras = {"extremes.mean": 0.0, **stop_extras(stops, MASS, 0.7)}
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
    speed, force, energy = impacts(per_state, 0.7, stops, MASS)
    assert out["largest_impact_speed"] == speed
    assert out["largest_impact_force"] == pytest.approx(force, rel=1e-12)
    assert out["top_states"][0]["end_stop_energy_per_state"] == pytest.approx(energy)
    assert out["end_stop_energy_per_year"] == pytest.approx(
        0.6 * energy * SECONDS_PER_YEAR / 10_800
    )
    assert climate_extremes(d, [NOT_OPERATING, NOT_OPERATING], 10_800.0) is None


LEVEL = 2.0  # m: stops this close give tens of contacts in a 3 h Hs 3.25 m state
DIRECT = 11_000.0  # s: 3 h of statistics after the 200 s start
TOLERANCE = 0.15  # the Weibull tail of 1200 s of peaks over-predicts the 3 h largest heave


def _config(duration, level=None):
    """The bundled case as the sweep simulates it (random frequency spacing: no repeats)."""
    data = tomllib.loads(CASE.read_text())
    if level is not None:
        data["end_stops"].update(lower=-level, upper=level)
    data["long_term"].update(duration=duration, stats_window=[200.0, duration])
    cfg = parse_case(data, CASE).config
    return swept_config(cfg, cfg.long_term.random_spacing)


def _runs(sea, direct_seeds, level=None):
    """Extras of 3 records of 1500 s (seeds 0-2) and of direct 3 h runs of ``direct_seeds``."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        records = [state_model(sea, seed, _config(1500.0, level)).extras for seed in range(3)]
        direct = [state_model(sea, seed, _config(DIRECT, level)).extras for seed in direct_seeds]
    return records, direct


@pytest.mark.slow
def test_contacts_per_3_hours_from_1500_s_records_match_a_direct_3_hour_run():
    records, (direct,) = _runs(SeaState(hs=3.25, period=11.5, period_kind="Tp"), [99], LEVEL)
    estimates = [state_extremes(r, duration=DIRECT - 200.0) for r in records]
    counted = direct["end_stop_contacts"]
    assert counted > 50  # frequent enough to count
    mean = np.mean([e["contacts"] for e in estimates])
    assert mean == pytest.approx(counted, rel=0.25)
    # impacts from Rice's impact speeds: the stops' energy and the largest impact of the run
    energy = np.mean([e["end_stop_energy"] for e in estimates])
    assert energy == pytest.approx(direct["end_stop_dissipated_energy"], rel=0.25)
    force = np.mean([e["largest_impact_force"] for e in estimates])
    assert force == pytest.approx(direct["end_stop_peak_force"], rel=0.25)


def median_largest(extras, duration):
    """Median of the largest |heave - mean| in ``duration`` from both sides' tails [m].

    P(max <= y) = exp(-(N_upper(y) + N_lower(y))) = 1/2, N the expected peaks beyond y.
    """
    levels = np.linspace(2.0, 8.0, 1201)
    m = extras["extremes.mean"]
    upper, lower = (
        PeakTail(**{k: extras[f"extremes.{side}_{k}"] for k in ("rate", "scale", "shape")})
        for side in ("upper", "lower")
    )
    n = np.array(
        [upper.exceedances(y - m, duration) + lower.exceedances(y + m, duration) for y in levels]
    )
    return float(np.interp(np.log(2.0), n[::-1], levels[::-1]))


@pytest.mark.slow
def test_largest_heave_of_the_top_row_from_1500_s_records_bounds_direct_3_hour_runs():
    sea = SeaState(hs=4.75, period=10.5, period_kind="Tp")  # the row's most probable state
    records, direct = _runs(sea, [99, 100, 101, 102])
    statistics = np.mean([median_largest(r, DIRECT - 200.0) for r in records])
    counted = np.median([d["position_max_abs"] for d in direct])
    assert counted <= statistics <= (1.0 + TOLERANCE) * counted
