"""Calibration of alpha, beta, gamma (seed 2, eqs. 5.18, 5.21-5.23) from noisy wear histories."""

import numpy as np
import pytest

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.wear.calibration import (
    calibrate,
    coefficients_from_schneider,
    fit_schneider,
    point_schneider,
    read_wear_rate_history,
    schneider_rate,
)
from wearlife.wear.fire_ring import FIRE_RING, TABLE4
from wearlife.wear.running_in import (
    CycleWearIntegrals,
    mean_worn_width_rate,
)

NAMES = ("alpha", "beta", "gamma")
HOURS = np.linspace(0.0, 500.0, 51)
# a cycle like the 1200 rpm one: 20 J of wear-active friction work per 0.1 s cycle, 6.4 m/s
CYCLE = CycleWearIntegrals(period=0.1, wear_work=19.7, sliding_distance=0.64)


def history(coef, seed, noise=0.05):
    """Worn-width rate [m/s] at HOURS with Gaussian noise of `noise` x the steady rate."""
    rate = mean_worn_width_rate(HOURS, integrals=CYCLE, coefficients=coef, geometry=FIRE_RING)
    rng = np.random.default_rng(seed)
    return HOURS * SECONDS_PER_HOUR, rate + rng.normal(0.0, noise * rate[-1], rate.size)


def test_mapping_inverts_the_cycle_average():
    """(a, b, c) from Table 4 through the cycle, then eqs. 5.21-5.23 back: identity."""
    coef = TABLE4[1200]
    area, power, speed = FIRE_RING.face_area, CYCLE.mean_wear_power, CYCLE.mean_sliding_speed
    t = HOURS * SECONDS_PER_HOUR
    rate = mean_worn_width_rate(HOURS, integrals=CYCLE, coefficients=coef, geometry=FIRE_RING)
    a, b, c = coef.alpha * power / area, coef.beta * speed, coef.gamma * power / area
    assert rate == pytest.approx(schneider_rate(t, a, b, c), rel=1e-12)
    fit = fit_schneider(t, rate)
    back = coefficients_from_schneider(fit, integrals=CYCLE, geometry=FIRE_RING)
    for n in NAMES:
        assert getattr(back, n) == pytest.approx(getattr(coef, n), rel=1e-6)


@pytest.mark.parametrize("speed", sorted(TABLE4))
@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_fit_recovers_coefficients_within_its_intervals(speed, seed):
    """20 histories x 3 coefficients = 60 checks: at 99.9 % each, all pass with p = 0.94
    (the coverage of the 95 % interval is tested on its own below)."""
    coef = TABLE4[speed]
    t, y = history(coef, seed)
    cal = calibrate(t, y, integrals=CYCLE, geometry=FIRE_RING, confidence=0.999)
    for n in NAMES:
        lo, hi = cal.intervals[n]
        assert lo < getattr(coef, n) < hi, (n, lo, getattr(coef, n), hi)
        # and the interval is informative (5 % noise on 51 points: a few % wide)
        assert (hi - lo) / getattr(coef, n) < 0.3


def test_interval_coverage_is_nominal():
    """Over 400 noise realisations the 95 % intervals cover the truth 95 % of the time."""
    coef = TABLE4[1500]
    hits = np.zeros(3)
    trials = 400
    for seed in range(trials):
        t, y = history(coef, 1000 + seed)
        cal = calibrate(t, y, integrals=CYCLE, geometry=FIRE_RING, confidence=0.95)
        hits += [cal.intervals[n][0] <= getattr(coef, n) <= cal.intervals[n][1] for n in NAMES]
    coverage = hits / trials
    # binomial sd at 0.95 over 400 trials: 1.1 %; allow ~3.5 sd either way
    assert np.all(coverage > 0.91) and np.all(coverage < 0.99), coverage


def test_known_sigma_gives_absolute_covariance():
    coef = TABLE4[1200]
    t, y = history(coef, 7)
    sigma = 0.05 * float(y[-1])
    a = fit_schneider(t, y, sigma=sigma)
    b = fit_schneider(t, y)
    assert a.values == pytest.approx(b.values, rel=1e-6)  # same estimate
    assert np.all(a.std() > 0) and np.all(b.std() > 0)


def test_seed_point_mapping_on_clean_data():
    """The seed-style point estimate is exact up to the truncation of the tail and the area."""
    coef = TABLE4[1200]
    t, y = history(coef, 0, noise=0.0)
    point = point_schneider(t, y)
    a_true = coef.alpha * CYCLE.mean_wear_power / FIRE_RING.face_area
    c_true = coef.gamma * CYCLE.mean_wear_power / FIRE_RING.face_area
    # 500 h is 6 running-in time constants: the tail mean carries ~1 % of excess
    assert point.c == pytest.approx(c_true, rel=0.05)
    assert point.a == pytest.approx(a_true, rel=0.05)
    assert point.b == pytest.approx(coef.beta * CYCLE.mean_sliding_speed, rel=0.1)
    cal = calibrate(t, y, integrals=CYCLE, geometry=FIRE_RING)
    # both estimates are reported; on clean data the fit is exact, the point mapping close
    assert cal.fitted.gamma == pytest.approx(coef.gamma, rel=1e-6)
    assert cal.point.gamma == pytest.approx(coef.gamma, rel=0.05)
    d = cal.as_dict()
    assert set(d) >= {"fitted", "intervals", "point_mapping", "schneider_fit"}


def test_bundled_synthetic_history_reads_and_calibrates():
    from importlib.resources import files

    path = files("wearlife") / "data" / "synthetic_wear_rate_1200rpm.csv"
    t, y = read_wear_rate_history(path)
    assert t[0] == 0.0 and t[-1] == pytest.approx(500 * 3600)
    assert 1e-12 < y.mean() < 1e-9  # m/s: 4e-9 .. 4e-6 m/h
    cal = calibrate(t, y, integrals=CYCLE, geometry=FIRE_RING)
    for n in NAMES:
        lo, hi = cal.intervals[n]
        assert lo < getattr(TABLE4[1200], n) * 1.3 and hi > getattr(TABLE4[1200], n) * 0.7


def test_bad_histories(tmp_path):
    with pytest.raises(InputError, match="time"):
        fit_schneider(np.array([0.0, 1.0, 2.0]), np.array([3.0, 2.0, 1.0]))
    with pytest.raises(InputError, match="time"):
        fit_schneider(np.array([0.0, 2.0, 1.0, 3.0, 4.0]), np.ones(5))
    with pytest.raises(InputError, match="running-in"):
        point_schneider(np.arange(6.0), np.arange(6.0))
    bad = tmp_path / "h.csv"
    bad.write_text("time,rate\n0,1\n")
    with pytest.raises(InputError, match="header"):
        read_wear_rate_history(bad)
    flat = CycleWearIntegrals(period=0.1, wear_work=0.0, sliding_distance=0.64)
    t, y = history(TABLE4[1200], 0)
    with pytest.raises(InputError, match="friction work"):
        calibrate(t, y, integrals=flat, geometry=FIRE_RING)


# --- CLI ------------------------------------------------------------------------------------


def test_cli_calibrate_json(capsys):
    import json
    from importlib.resources import files

    from wearlife.cli import main

    path = str(files("wearlife") / "data" / "synthetic_wear_rate_1200rpm.csv")
    args = ["calibrate", path, "--mean-wear-power-w", "197", "--mean-piston-speed", "6.4"]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["thesis_linear_relative_error"] == pytest.approx(
        {"alpha": 0.5, "beta": 0.2, "gamma": 0.5}
    )
    for n in NAMES:
        lo, hi = out["intervals"][n]
        assert lo < out["fitted"][n] < hi
        # the history was made from Table 4 at 1200 rpm on a 197 W / 6.4 m/s cycle
        assert getattr(TABLE4[1200], n) == pytest.approx(out["fitted"][n], rel=0.1)
    assert main(args) == 0
    assert "point mapping" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("extra", "option"),
    [
        (["--mean-wear-power-w", "-1", "--mean-piston-speed", "6.4"], "--mean-wear-power-w"),
        (["--mean-wear-power-w", "197", "--mean-piston-speed", "0"], "--mean-piston-speed"),
        (
            ["--mean-wear-power-w", "197", "--mean-piston-speed", "6", "--ring-thickness", "0"],
            "--ring-thickness",
        ),
        (
            ["--mean-wear-power-w", "197", "--mean-piston-speed", "6", "--confidence", "1.5"],
            "--confidence",
        ),
    ],
)
def test_cli_calibrate_bad_input(tmp_path, capsys, extra, option):
    from wearlife.cli import main

    hist = tmp_path / "h.csv"
    hist.write_text("hours,wear_rate_m_per_h\n0,3e-7\n10,2e-7\n20,1.5e-7\n30,1e-7\n40,9e-8\n")
    assert main(["calibrate", str(hist), *extra]) == 2
    assert option in capsys.readouterr().err
    assert (
        main(
            [
                "calibrate",
                str(tmp_path / "none.csv"),
                "--mean-wear-power-w",
                "1",
                "--mean-piston-speed",
                "1",
            ]
        )
        == 2
    )
    assert "HISTORY" in capsys.readouterr().err
