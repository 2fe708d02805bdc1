"""What the terminal shows: --verbose is wearlife's progress only, third-party warnings once,
the published column only for the paper's case (with verdicts), the stroke warning, units in
table headers, and the run outputs of issue 17 point 8."""

import json
import logging
import warnings

import numpy as np
import pytest
import xarray as xr

from short_cases import EXAMPLES, short_case
from wearlife import published
from wearlife.cli import main
from wearlife.cli.app import app
from wearlife.config import load_case


@app.command("_emit_test_records", hidden=True)
def _emit_test_records() -> None:
    """Test-only command: a matplotlib DEBUG record, a wearlife record, repeated warnings."""
    logging.getLogger("matplotlib.font_manager").debug("findfont: score(FontEntry(...)) = 10.05")
    logging.getLogger("wearlife.test").info("wearlife progress line")
    for n in range(5):
        logging.getLogger("capytaine.meshes").warning(
            f"{n + 3} panels above the free surface clipped"
        )
    for _ in range(3):
        warnings.warn_explicit("a library warning 1.5", UserWarning, "/x/site-packages/lib/m.py", 1)


def test_verbose_shows_wearlife_progress_not_library_debug(capsys):
    assert main(["--verbose", "_emit_test_records"]) == 0
    err = capsys.readouterr().err
    assert "wearlife progress line" in err
    assert "findfont" not in err
    # each third-party warning once, then one line counting its repeats
    assert err.count("panels above the free surface clipped") == 2  # first + summary
    assert "repeated 4 more times" in err
    assert err.count("a library warning") == 2 and "repeated 2 more times" in err


def test_a_library_with_its_own_handler_is_summarised_too(capsys, monkeypatch):
    """A library that installs its own stream handler (as capytaine does) is adopted."""
    import importlib.util

    from wearlife.cli import diagnostics
    from wearlife.cli.app import err_console

    noisy = logging.getLogger("json")  # an importable package standing in for capytaine
    own = logging.StreamHandler()
    noisy.addHandler(own)
    monkeypatch.setattr(noisy, "propagate", False)
    assert importlib.util.find_spec("json") is not None
    diagnostics.configure(err_console, verbose=False)
    diagnostics.adopt_logger("json")
    assert own not in noisy.handlers and noisy.propagate
    for n in range(4):
        noisy.warning(f"{n} panels above the free surface clipped")
    diagnostics.summarise()
    err = capsys.readouterr().err
    assert err.count("panels above") == 2 and "repeated 3 more times" in err


def test_quiet_run_hides_wearlife_info(capsys):
    assert main(["_emit_test_records"]) == 0
    assert "wearlife progress line" not in capsys.readouterr().err


def test_verbose_run_logs_progress(example_case, tmp_path, capsys):
    assert main(["--verbose", "run", str(example_case), "-o", str(tmp_path / "o")]) == 0
    err = capsys.readouterr().err
    assert "ran in" in err and "timeseries.nc" in err
    assert "findfont" not in err and "matplotlib" not in err


def test_published_case_is_recognised():
    bundled = load_case(EXAMPLES / "wec_sphere_published.toml")
    assert published.differences(bundled) == []
    climate = published.differences(load_case(EXAMPLES / "wec_sphere.toml"))
    assert {"buoy.drag_coefficient", "buoy.hydrostatics", "pto.cylinder"} <= set(climate)
    other = load_case(EXAMPLES / "wec_sphere_energy_x2.toml")
    assert "sea_state.Hs" in published.differences(other)
    assert published.differences(load_case(EXAMPLES / "wec_linear.toml")) == ["case.kind"]


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("life.hours", 3307 * 1.19, "ok ±20 %"),
        ("life.hours", 3307 * 1.21, "OUT ±20 %"),
        ("statistics.position.kurtosis", 3.4, "OUT > 3.5"),
        ("statistics.normal_force.cov", 0.01, "ok < 0.02"),
        ("statistics.position.skewness", 0.0, "no band"),
    ],
)
def test_band_verdicts(key, value, expected):
    from wearlife.cases.wec import PAPER_TABLE1

    assert published.verdict(key, value, PAPER_TABLE1[key]) == expected


def test_near_zero_quantities_are_compared_absolutely():
    assert published.difference("statistics.position.skewness", 0.0086, 0.101) == "-0.0924"
    assert published.difference("life.hours", 3637.7, 3307.0) == "+10.0%"


@pytest.fixture(scope="module")
def short_runs(tmp_path_factory):
    """A short run of the paper's case at Hs 1.5 m and one at Hs 3.5 m with seed 1's 6 m stroke,
    no end stops and no [control] (whose stroke rule would keep it inside): beyond the stroke."""
    tmp = tmp_path_factory.mktemp("runs")
    out = {}
    large = (("Hs = 1.5 ", "Hs = 3.5 "), ("stroke = 10.0", "stroke = 6.0"))
    for name, replace, drop in (
        ("paper", (), ()),
        ("large", large, ("end_stops", "control", "control.stroke_limit")),
    ):
        folder = tmp / name
        folder.mkdir()
        out[name] = short_case(EXAMPLES / "wec_sphere.toml", folder, replace, drop)
    return out


def test_other_sea_state_gets_no_published_column_and_a_stroke_warning(
    short_runs, tmp_path, capsys
):
    # the short case differs from the paper's in duration and window: no comparison
    assert main(["run", str(short_runs["large"]), "-o", str(tmp_path / "o")]) == 0
    captured = capsys.readouterr()
    assert "no comparison with Yang, Hals & Moan" in captured.out
    assert "sea_state.Hs" in captured.out and "paper" not in captured.out.split("\n")[2]
    heave = xr.open_dataset(tmp_path / "o" / "timeseries.nc", engine="h5netcdf")["position"]
    assert float(np.max(np.abs(heave))) > 3.0  # Hs 3.5 m takes the piston past its 3 m half-stroke
    assert "beyond the half-stroke" in captured.err


def test_wec_run_outputs_name_the_heave(short_runs, tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["run", str(short_runs["paper"]), "-o", str(out)]) == 0
    assert "half-stroke" not in capsys.readouterr().err
    with xr.open_dataset(out / "timeseries.nc", engine="h5netcdf") as ds:
        assert "heave of the buoy" in ds["position"].attrs["long_name"]
        assert ds["position"].attrs["units"] == "m"
    with xr.open_dataset(out / "wear.nc", engine="h5netcdf") as ds:
        assert "heave of the buoy" in ds["position"].attrs["long_name"]


def test_wear_record_summary_has_no_cov_of_the_motion(example_case, tmp_path):
    out = tmp_path / "o"
    assert main(["run", str(example_case), "-o", str(out)]) == 0
    stats = json.loads((out / "summary.json").read_text())["statistics"]
    assert "cov" not in stats["position"] and "cov" not in stats["velocity"]
    assert abs(stats["position"]["mean"]) < 0.1 * stats["position"]["std"]  # why: mean ~ 0


def test_table_headers_show_units(tmp_path, capsys):
    """Square-bracket units are text, not rich markup (they vanished as 'style tags')."""
    history = tmp_path / "h.csv"
    hours = np.linspace(0.0, 40.0, 41)
    rate = 3e-7 * np.exp(-0.1 * hours) + 6e-8
    np.savetxt(
        history,
        np.column_stack([hours, rate]),
        delimiter=",",
        header="hours,wear_rate_m_per_h",
        comments="",
    )
    code = main(
        ["calibrate", str(history), "--mean-wear-power-w", "197", "--mean-piston-speed", "6.4"]
    )
    assert code == 0
    out = capsys.readouterr().out
    assert "alpha [m^2/N]" in out and "gamma [m^2/N]" in out and "beta [1/m]" in out
