"""The ``wec`` case kind end to end (shortened bundled case) and its input errors."""

import json
from pathlib import Path

import pytest

from short_cases import short_case
from wearlife.cli import main

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "wec_sphere.toml"


def _short_case(tmp_path, replace=(), drop=()):
    return short_case(EXAMPLE, tmp_path, replace, drop)


def test_wec_case_writes_the_issue_summary_keys(tmp_path):
    out = tmp_path / "out"
    assert main(["run", str(_short_case(tmp_path)), "-o", str(out)]) == 0
    names = {p.name for p in out.iterdir()}
    assert {
        "summary.json",
        "timeseries.nc",
        "spectra.nc",
        "normal_force.png",
        "velocity_position.png",
        "pressures.png",
        "sliding_distance_fit.png",
        "amplitude_histogram.png",
        "spectra.png",
        "wave_elevation.png",
        "valve_characteristic.png",
    } <= names
    s = json.loads((out / "summary.json").read_text())
    for key in ("mean", "std", "cov", "max"):
        assert key in s["statistics"]["normal_force"]
    for key in ("mean", "std", "max", "mean_abs"):
        assert key in s["statistics"]["velocity"]
    for key in ("mean", "std", "skewness", "kurtosis"):
        assert key in s["statistics"]["position"]
    # speed |v|: std^2 = E[v^2] - E|v|^2, i.e. velocity std^2 + mean^2 - mean_abs^2
    v, spd = s["statistics"]["velocity"], s["statistics"]["speed"]
    assert spd["mean"] == pytest.approx(v["mean_abs"], rel=1e-12)
    assert spd["std"] ** 2 == pytest.approx(
        v["std"] ** 2 + v["mean"] ** 2 - v["mean_abs"] ** 2, rel=1e-9
    )
    assert spd["max"] == pytest.approx(v["max_abs"], rel=1e-12)
    for key in ("mean_speed", "turning_points", "mean_amplitude", "mean_frequency"):
        assert key in s["sliding"]
    assert set(s["spectral_peaks"]) == {"wave", "motion"}
    e = s["energy"]
    assert e["absorbed_mean_power"] > e["generator_mean_power"] > 0.0
    assert abs(e["balance_residual"]) < 0.01
    assert s["oil_conservation"]["relative_change"] < 1e-3
    assert s["life"]["hours"] > 0 and s["life"]["wear_rate_m_per_h"] > 0
    # independent of the solver's trapezoidal energy integrals: the absorbed power from the
    # written time series, mean of (F_exc - F_rad) v over the window (sampled every 0.05 s)
    import xarray as xr

    with xr.open_dataset(out / "timeseries.nc") as ts:
        w0, w1 = e["window_s"]
        sel = ts.sel(time=slice(w0, w1))
        power = (sel["excitation_force"] - sel["radiation_force"]) * sel["velocity"]
        assert float(power.mean()) == pytest.approx(e["absorbed_mean_power"], rel=0.02)
        assert float(sel["position"].std()) == pytest.approx(
            s["statistics"]["position"]["std"], rel=1e-9
        )
    # the normal force feeds the wear model: p = N / A
    assert s["wear"]["contact_pressure"] == pytest.approx(
        s["statistics"]["normal_force"]["mean"] / 7.9e-4, rel=1e-6
    )


@pytest.mark.slow  # two more 1500 s runs of the sphere; the bundled one's budget is checked fast
@pytest.mark.parametrize("name", ["wec_sphere_excitation_latch.toml", "wec_sphere_energy_x2.toml"])
def test_variant_examples_run_with_closed_budgets(tmp_path, name):
    """The shipped sensitivity/alternative-latching variants run and keep their budgets."""
    out = tmp_path / "out"
    assert main(["run", str(short_case(EXAMPLE.parent / name, tmp_path)), "-o", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert abs(s["energy"]["balance_residual"]) < 0.01
    assert s["oil_conservation"]["relative_change"] < 1e-3
    assert s["latching"]["latched_fraction"] > 0.0


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ("piston_diameter = 0.072", "piston_diameter = -0.072", "pto.cylinder.piston_diameter"),
        ('rule = "duration"', 'rule = "sometimes"', "latching.rule"),
        ("drag_coefficient = 0.2", "drag_coefficient = -1.0", "buoy.drag_coefficient"),
        (
            "initial_pressure = 18.0e6",
            "initial_pressure = 1.0e6",
            "pto.high_pressure.initial_pressure = 1000000.0: below its precharge "
            "pto.high_pressure.precharge_pressure",
        ),
    ],
)
def test_wec_case_bad_input_exits_2_naming_field(tmp_path, capsys, old, new, field):
    out = tmp_path / "out"
    assert main(["run", str(_short_case(tmp_path, [(old, new)])), "-o", str(out)]) == 2
    assert field in capsys.readouterr().err
    assert not out.exists()


def test_wec_case_blow_up_writes_nothing(tmp_path, capsys):
    # a 0.4 m stroke without end stops: the piston leaves it
    case = _short_case(tmp_path, [("stroke = 10.0", "stroke = 0.4")], drop=("end_stops",))
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "t = " in err and "position=" in err
    assert not out.exists()
