"""Diesel fire-ring wear: Table 4 comparison, the wear block, the [wear] section of the case."""

import dataclasses
import json
import math
import warnings
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from synthetic_cycle import synthetic_fire_ring_cycle
from wearlife.cli import main
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.formatting import format_number
from wearlife.plots.running_in import fire_ring_figures
from wearlife.wear.fire_ring import (
    FIRE_RING,
    TABLE4,
    TABLE4_AVERAGE,
    PerSpeedTrendWarning,
    coefficient_table,
    diesel_wear,
    per_speed_trend,
)
from wearlife.wear.running_in import RunningInCoefficients, mean_worn_width_rate

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
PEAKS = {1200: 8.5e6, 1500: 7.6e6, 1800: 5.53e6, 2100: 4.2e6}
WEAR_STEMS = {"wear_rate_cycle", "worn_width_hours", "wear_rate_hours", "wear_coefficients"}


@pytest.fixture(scope="module")
def cycles():
    return [synthetic_fire_ring_cycle(n, peak_pressure=p) for n, p in PEAKS.items()]


def test_table4_averages_and_the_seeds_band_statements():
    table = coefficient_table()
    avg = table["average"]
    # the seed's average row is the mean of the four speeds (to its printed digits)
    assert avg["alpha"]["mean"] == pytest.approx(11.3e-16, rel=0.01)
    assert avg["beta"]["mean"] == pytest.approx(4.9e-7, rel=0.01)
    assert avg["gamma"]["mean"] == pytest.approx(2.71e-16, rel=0.01)
    # its errors lie between 0.9 and 1 population standard deviation
    for name in ("alpha", "beta", "gamma"):
        ratio = avg[name]["thesis_error"] / avg[name]["std_population"]
        assert 0.85 < ratio < 1.0
    # "all alpha and gamma within the error band except at 2100 rpm; beta out at 1500, 1800"
    assert avg["alpha"]["inside_thesis_band"] == {
        "1200": True,
        "1500": True,
        "1800": True,
        "2100": False,
    }
    assert avg["beta"]["inside_thesis_band"] == {
        "1200": True,
        "1500": False,
        "1800": False,
        "2100": True,
    }
    assert avg["gamma"]["inside_thesis_band"]["2100"] is False
    # gamma at 1200 rpm (1.3) sits on the band's edge 2.71 - 1.4 = 1.31: inside to rounding
    assert abs(TABLE4[1200].gamma - (2.71e-16 - 1.4e-16)) < 0.02e-16


def test_wear_block_with_synthetic_cycles(cycles):
    wear = diesel_wear(cycles, hours=400.0, limit=0.1e-3, samples=2000)
    s = wear.summary
    assert s["coefficient_source"] == "Table 4 of the thesis"
    assert s["coefficient_mode"] == "average"
    for n in PEAKS:
        block = s["speeds"][f"{n}"]
        assert {"alpha", "beta", "gamma", "wear_after_hours", "life_hours"} <= set(block)
        assert block["wear_after_hours"]["hours"] == 400.0
        # the seed evaluates every speed with Table 4's average row
        for name in ("alpha", "beta", "gamma"):
            assert block[name] == TABLE4_AVERAGE[name][0]
        # life and wear after hours are consistent: limit reached after the stated hours
        # exactly when the wear then exceeds it
        w = block["wear_after_hours"]["worn_width"]
        assert (block["life_hours"] < 400.0) == (w > 0.1e-3)
        assert block["uncertainty"]["alpha"]["linear_worst_case"] == pytest.approx(0.5)
    hours = wear.hours_dataset()
    assert np.all(np.diff(hours["worn_width"].values, axis=1) > 0.0)
    cyc = wear.cycle_dataset()
    assert cyc["worn_width_rate_new"].dims == ("speed", "crank_angle")
    # the new-ring rate is (alpha + gamma) / gamma times the run-in rate, sample by sample
    for i in range(len(PEAKS)):
        c = wear.speeds[i].coefficients
        new, steady = cyc["worn_width_rate_new"].values[i], cyc["worn_width_rate_steady"].values[i]
        assert new == pytest.approx(steady * (c.alpha + c.gamma) / c.gamma, rel=1e-12)
    for stem, make in fire_ring_figures(wear).items():
        assert stem in WEAR_STEMS
        assert make().axes


def test_per_speed_mode_uses_each_speeds_table4_row(cycles):
    wear = diesel_wear(cycles, mode="per_speed", samples=200)
    for w in wear.speeds:
        assert w.coefficients == TABLE4[int(w.speed_rpm)]
    with pytest.raises(InputError, match=r"wear\.coefficients"):
        diesel_wear(cycles, mode="median")


def test_average_is_table4s_row_whatever_speeds_are_run(cycles):
    # one speed alone still gets the seed's average row, not its own row
    wear = diesel_wear(cycles[1:2], samples=200)
    expected = {k: v[0] for k, v in TABLE4_AVERAGE.items()}
    assert wear.speeds[0].coefficients.as_dict() == expected
    assert expected != TABLE4[1500].as_dict()


def test_recalibrated_coefficients_reproduce_the_same_measured_history(cycles):
    """Another friction model on the same cycles: Table 4 moved onto its friction work gives
    back the wear-rate history (a, b, c) that Table 4 gives on the seed's friction work."""
    scaled = [
        dataclasses.replace(c, friction_force=c.friction_force * f)
        for c, f in zip(cycles, (0.2, 0.35, 0.5, 0.9), strict=True)
    ]
    thesis = diesel_wear(cycles, mode="per_speed", samples=200)
    calibrated_on = {w.speed_rpm: w.integrals for w in thesis.speeds}
    other = diesel_wear(scaled, mode="per_speed", calibrated_on=calibrated_on, samples=200)
    h = np.linspace(0.0, 500.0, 11)
    for a, b in zip(thesis.speeds, other.speeds, strict=True):
        assert b.integrals.mean_wear_power < a.integrals.mean_wear_power
        kw = dict(geometry=thesis.geometry)
        ra = mean_worn_width_rate(h, integrals=a.integrals, coefficients=a.coefficients, **kw)
        rb = mean_worn_width_rate(h, integrals=b.integrals, coefficients=b.coefficients, **kw)
        np.testing.assert_allclose(rb, ra, rtol=1e-12)
    rec = other.summary["recalibration"]["1200"]
    assert rec["measured_fit"]["c_m_per_h"] == pytest.approx(
        thesis.summary["speeds"]["1200"]["worn_width_rate_m_per_h"]["steady"], rel=1e-12
    )
    # averaged after recalibration: one set, the mean of the recalibrated ones
    avg = diesel_wear(scaled, calibrated_on=calibrated_on, samples=200)
    alphas = [w.coefficients.alpha for w in other.speeds]
    assert all(w.coefficients.alpha == pytest.approx(np.mean(alphas)) for w in avg.speeds)


def test_speed_without_coefficients_is_an_input_error(cycles):
    other = synthetic_fire_ring_cycle(1650)
    with pytest.raises(InputError) as exc:
        diesel_wear([other])
    assert exc.value.field == "wear.alpha"


def test_coefficients_from_histories(cycles):
    """Histories generated on each speed's own cycle give back Table 4 inside the intervals."""
    hist = {}
    probe = diesel_wear(cycles, mode="per_speed", samples=200)
    rng = np.random.default_rng(8)
    h = np.linspace(0.0, 500.0, 41)
    for w in probe.speeds:
        r = mean_worn_width_rate(
            h, integrals=w.integrals, coefficients=w.coefficients, geometry=probe.geometry
        )
        hist[w.speed_rpm] = (h * SECONDS_PER_HOUR, r + rng.normal(0, 0.03 * r[-1], r.size))
    fitted = diesel_wear(cycles, histories=hist, mode="per_speed", samples=200, confidence=0.999)
    assert fitted.summary["coefficient_source"] == "fitted to wear-rate histories"
    for n in PEAKS:
        cal = fitted.summary["speeds"][f"{n}"]["calibration"]
        for name in ("alpha", "beta", "gamma"):
            lo, hi = cal["intervals"][name]
            assert lo < getattr(TABLE4[n], name) < hi


# --- the diesel case with the engine model -------------------------------------------------


@pytest.fixture(scope="module")
def coarse_case(tmp_path_factory):
    """The bundled case at a 2 degree crank step (the wear step does not need 0.5 degree),
    without the profile feedback."""
    text = CASE.read_text()
    step = math.radians(2.0)
    lines = [
        f"crank_angle_step = {step!r}" if line.startswith("crank_angle_step") else line
        for line in text.splitlines()
        if not line.startswith("feedback")  # the profile feedback is tested on the bundled run
    ]
    path = tmp_path_factory.mktemp("case") / "diesel.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_case_run_has_the_wear_outputs(coarse_case, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(coarse_case), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    for n in PEAKS:  # at the coarsest step allowed (2 deg) the pressure fit still holds
        s = summary["speeds"][f"{n}"]
        assert abs(s["peak_pressure_error_pct"]) < 0.5 and abs(s["imep_error_pct"]) < 0.5
    for n in PEAKS:  # the terminal table shows each speed's wear and life
        s = summary["speeds"][f"{n}"]
        assert f"{n} rpm worn width after 500 h, new face [um]" in printed
        assert f"{n} rpm life to 0.1 mm worn width, new face [h]" in printed
        assert format_number(s["wear_after_hours"]["worn_width"] * 1e6) in printed
        assert format_number(s["life_hours"]) in printed
    assert "Yang" not in printed and "seed" not in printed.lower()
    for n in PEAKS:  # model form: the other coefficient mode beside the calibration interval
        s = summary["speeds"][f"{n}"]
        mf = s["model_form"]
        widths = mf["coefficients"]
        assert widths["average"] == s["wear_after_hours"]["worn_width"]
        assert mf["factor"] == pytest.approx(max(widths.values()) / min(widths.values()))
        lo, hi = mf["worn_width_range"]
        assert lo < min(widths.values()) and hi > max(widths.values())
    assert summary["wear"]["hours"] == 500.0
    assert summary["wear"]["coefficient_table"]["average"]["alpha"]["thesis_error"] == 5.7e-16
    for n in PEAKS:
        s = summary["speeds"][f"{n}"]
        assert s["alpha"] == TABLE4_AVERAGE["alpha"][0] and s["gamma"] == 2.71e-16
        assert s["life_hours"] > 0.0
        # seed figs. 5.2-5.6: run-in cycle peaks ~1-2e-6 m/h, ~1-2e-12 m per cycle
        rate = s["worn_width_rate_m_per_h"]
        assert 3e-7 < rate["cycle_peak_steady"] < 6e-6
        assert 3e-13 < s["cycle"]["worn_width_per_cycle_steady"] < 6e-12
        assert rate["mean_at_0h"] > rate["mean_at_hours"] > rate["steady"] * 0.999
    with xr.open_dataset(out / "wear.nc", engine="h5netcdf") as ds:
        assert ds["worn_width"].attrs["units"] == "m"
        assert ds["worn_width"].dims == ("speed", "engine_hours")
    with xr.open_dataset(out / "timeseries.nc", engine="h5netcdf") as ds:
        assert ds["worn_width_rate_steady"].dims == ("speed", "crank_angle")
    for stem in WEAR_STEMS:
        assert (out / f"{stem}.png").stat().st_size > 1000


@pytest.mark.parametrize(
    ("table", "field"),
    [
        ("[wear]\nalpha = [1e-16, 1e-16, 1e-16, 1e-16]\n", "wear"),
        ("[wear]\nworn_width_limit = -1e-4\n", "wear.worn_width_limit"),
        (
            "[wear]\nalpha = [1e-16]\nbeta = [1e-7]\ngamma = [1e-16]\n",
            "wear.alpha needs one entry per speed",
        ),
        ("[wear]\nhistories = ['missing.csv', 'a', 'b', 'c']\n", "history"),
        ("[wear]\nlife = 3\n", "wear.life"),
    ],
)
def test_bad_wear_section_exits_2(coarse_case, tmp_path, capsys, table, field):
    bad = tmp_path / "bad.toml"
    text = coarse_case.read_text()
    bad.write_text(text[: text.index("[wear]")] + table)  # [wear] is the last table
    out = tmp_path / "out"
    assert main(["run", str(bad), "-o", str(out)]) == 2
    assert field in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.slow
def test_both_friction_models_side_by_side_reproduce_the_same_measured_history(
    coarse_case, tmp_path
):
    text = coarse_case.read_text().replace(
        "lambda_hydrodynamic = 5.0", 'lambda_hydrodynamic = 5.0\nfriction_model = "load_sharing"'
    )
    text = text.replace('coefficients = "average"', 'coefficients = "per_speed"')
    case = tmp_path / "ls.toml"
    case.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    models = summary["friction_models"]
    assert models["case_model"] == "load_sharing"
    assert set(summary["wear"]["recalibration"]) == {f"{n}" for n in PEAKS}
    for n in PEAKS:
        th, ls = models["thesis"][f"{n}"], models["load_sharing"][f"{n}"]
        # f_b on the asperity load (hundreds of N) instead of the radial load (~10 kN)
        assert ls["boundary_friction_power_W"] < 0.1 * th["boundary_friction_power_W"]
        # Table 4 recalibrated onto the new friction work: the same wear-rate history
        for key in ("mean_at_0h", "steady"):
            assert ls["worn_width_rate_m_per_h"][key] == pytest.approx(
                th["worn_width_rate_m_per_h"][key], rel=1e-9
            )
        assert ls["alpha"] / th["alpha"] == pytest.approx(
            th["wear_power_W"] / ls["wear_power_W"], rel=1e-9
        )
        assert summary["speeds"][f"{n}"]["gamma"] == ls["gamma"]


@pytest.mark.slow
def test_thesis_law_with_feedback_gives_the_reason_not_inf(tmp_path, capsys):
    """wear_law = "thesis" fed back: the flattened crown lifts the film to lambda_h and the wear
    stops; the run says where and why, with numbers, instead of an infinite life."""
    text = CASE.read_text().replace('wear_law = "continuous"', 'wear_law = "thesis"')
    lines = [
        f"crank_angle_step = {math.radians(2.0)!r}" if line.startswith("crank_angle_step") else line
        for line in text.splitlines()
    ]
    path = tmp_path / "thesis.toml"
    path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "out"
    assert main(["run", str(path), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    assert "inf" not in printed.split()
    for n in PEAKS:
        fb = summary["speeds"][f"{n}"]["feedback"]
        assert fb["life_hours"] is None and fb["wear_law"] == "thesis"
        why = fb["life_not_reached"]
        # the wear stalls where the worn face's minimum film reaches lambda_h sigma
        assert 1.0 <= why["film_margin"] < 1.01
        assert 0.0 < why["saturation_depth"] < 14e-6  # inside the crown
        assert why["floor_rate_life_hours"] is None  # the thesis's law has no floor
        assert f"{n} rpm no life: wear stalls at depth [um]" in printed


def test_per_speed_trend_falls_only_where_the_work_falls_faster_than_gamma_rises():
    """Steady rate c_i = gamma_i P_i / (pi D T): it falls from one speed to the next exactly
    when P_i / P_{i+1} > gamma_{i+1} / gamma_i."""
    coef = {
        n: RunningInCoefficients(alpha=1e-16, beta=1e-7, gamma=g)
        for n, g in ((1200.0, 1.0e-16), (1500.0, 2.0e-16), (1800.0, 3.0e-16))
    }
    power = {1200.0: 100.0, 1500.0: 40.0, 1800.0: 30.0}  # falls x2.5 (> x2), then x1.33 (< x1.5)
    work = {n: SimpleNamespace(mean_wear_power=p) for n, p in power.items()}
    trend = per_speed_trend(coef, work, FIRE_RING)
    for n, rate in trend["steady_rate_m_per_h"].items():
        c = coef[float(n)].gamma * power[float(n)] / FIRE_RING.face_area * SECONDS_PER_HOUR
        assert rate == pytest.approx(c)
    assert [s["falls"] for s in trend["steps"]] == [True, False]
    assert [s["wear_power_ratio"] for s in trend["steps"]] == pytest.approx([2.5, 4.0 / 3.0])
    assert [s["needed_ratio"] for s in trend["steps"]] == pytest.approx([2.0, 1.5])
    assert trend["falls_with_speed"] is False


def test_per_speed_mode_warns_when_its_steady_rate_does_not_fall(cycles):
    with pytest.warns(PerSpeedTrendWarning, match="does not fall with speed"):
        wear = diesel_wear(cycles, mode="per_speed", samples=200)
    assert wear.summary["per_speed_trend"]["falls_with_speed"] is False
    with warnings.catch_warnings():
        warnings.simplefilter("error", PerSpeedTrendWarning)
        average = diesel_wear(cycles, mode="average", samples=200)  # the thesis's evaluation
    assert average.summary["per_speed_trend"] == wear.summary["per_speed_trend"]
