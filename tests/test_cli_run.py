"""`wearlife run/demo/wear`: results layout, bad input (exit 2, field named, nothing written)."""

import json

import numpy as np
import pytest
import xarray as xr

from wearlife import results
from wearlife.cases.wec import PAPER_TABLE1
from wearlife.cli import main

EXPECTED_FILES = {
    "summary.json",
    "timeseries.nc",
    "position_turning_points.png",
    "sliding_distance_fit.png",
    "amplitude_histogram.png",
    "wear_depth.png",
}


def test_run_example_writes_results(example_case, tmp_path):
    out = tmp_path / "out"
    assert main(["run", str(example_case), "-o", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == EXPECTED_FILES
    summary = json.loads((out / "summary.json").read_text())
    s = summary["sliding"]
    # E[s]*nu, the fitted slope and mean |v| are three estimates of the same sliding speed
    assert s["mean_speed"] == pytest.approx(s["mean_abs_velocity"], rel=0.01)
    assert s["fit_speed"] == pytest.approx(s["mean_abs_velocity"], rel=0.01)
    assert s["fit_speed_ci"][0] < s["fit_speed"] < s["fit_speed_ci"][1]
    life = summary["life"]
    expected_s = 0.2e-3 / (1e-17 * 6e6 * s["mean_speed"])
    assert life["seconds"] == pytest.approx(expected_s, rel=1e-12)
    assert life["hours"] == pytest.approx(expected_s / 3600, rel=1e-12)
    ds = xr.open_dataset(out / "timeseries.nc", engine="h5netcdf")
    for name in ds.variables:
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert float(ds["time"][0]) == pytest.approx(200.0)
    assert float(ds["time"][-1]) == pytest.approx(1400.0)
    # the stored sliding distance ends at the summary's sliding distance
    assert float(ds["sliding_distance"][-1]) == pytest.approx(s["sliding_distance"], rel=1e-9)
    ds.close()


def test_demo_runs_the_published_machine_inside_table_1(tmp_path, capsys):
    """The demo is the paper's machine: its one record meets the heave-std and life bands."""
    out = tmp_path / "demo"
    assert main(["demo", "-o", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    std = summary["statistics"]["position"]["std"]
    assert abs(std / PAPER_TABLE1["statistics.position.std"] - 1.0) <= 0.15
    assert abs(summary["life"]["hours"] / 3307.0 - 1.0) <= 0.20
    printed = capsys.readouterr().out
    assert "Yang, Hals & Moan, Table 1" in printed and "the paper's machine as published" in printed
    assert all(f"OUT {label}:" in printed for label in ("max |v| [m/s]", "heave kurtosis [-]"))


def test_wear_command_on_csv_matches_closed_form(record_csv, tmp_path):
    out = tmp_path / "w"
    code = main(
        [
            "wear",
            str(record_csv),
            "-o",
            str(out),
            "--wear-coefficient",
            "1e-17",
            "--contact-pressure",
            "6e6",
            "--allowed-wear",
            "2e-4",
        ]
    )
    assert code == 0
    s = json.loads((out / "summary.json").read_text())["sliding"]
    assert s["sliding_distance"] == pytest.approx(4 * 0.5 * 0.1 * 100.0, rel=1e-3)
    assert s["mean_speed"] == pytest.approx(4 * 0.5 * 0.1, rel=1e-3)


def test_wear_command_reads_netcdf_and_window(record_csv, tmp_path):
    data = np.genfromtxt(record_csv, delimiter=",", names=True)
    nc = tmp_path / "rec.nc"
    xr.Dataset({"position": ("time", data["position"])}, coords={"time": data["time"]}).to_netcdf(
        nc, engine="h5netcdf"
    )
    out = tmp_path / "w"
    code = main(
        [
            "wear",
            str(nc),
            "-o",
            str(out),
            "--wear-coefficient",
            "1e-17",
            "--contact-pressure",
            "6e6",
            "--allowed-wear",
            "2e-4",
            "--window",
            "20",
            "80",
        ]
    )
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["record"]["window_s"] == [20.0, 80.0]
    assert summary["sliding"]["sliding_distance"] == pytest.approx(4 * 0.5 * 0.1 * 60.0, rel=2e-3)


def test_non_empty_output_refused_then_overwritten(example_case, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("x")
    assert main(["run", str(example_case), "-o", str(out)]) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert {p.name for p in out.iterdir()} == {"keep.txt"}
    assert main(["run", str(example_case), "-o", str(out), "--overwrite"]) == 0
    assert (out / "summary.json").is_file()


BAD_CASES = {
    "missing_field": (("wear_coefficient = 1e-17", ""), "wear.wear_coefficient"),
    "wrong_type": (
        ("contact_pressure = 6.0e6", 'contact_pressure = "high"'),
        "wear.contact_pressure",
    ),
    "negative_size": (("allowed_wear = 0.2e-3", "allowed_wear = -0.2e-3"), "wear.allowed_wear"),
    "zero_size": (("contact_pressure = 6.0e6", "contact_pressure = 0.0"), "wear.contact_pressure"),
    "probability_out_of_range": (
        ("fit_interval = 200.0", "fit_interval = 200.0\nfit_confidence = 1.5"),
        "analysis.fit_confidence",
    ),
    "unknown_key": (
        ("amplitude_threshold = 1e-4", "amplitude_treshold = 1e-4"),
        "wear.amplitude_treshold",
    ),
    "unparseable_toml": (("[wear]", "[wear"), "CASE"),
    "unknown_kind": (('kind = "wear_record"', 'kind = "rocket"'), "case.kind"),
    "missing_record_file": (('path = "example_record.csv"', 'path = "nope.csv"'), "record.path"),
    "missing_column": (
        ('path = "example_record.csv"', 'path = "example_record.csv"\nposition_column = "heave"'),
        "record.columns",
    ),
    "two_pressure_sources": (
        ("contact_pressure = 6.0e6", "contact_pressure = 6.0e6\ncontact_area = 7.9e-4"),
        "wear",
    ),
    "window_reversed": (("window = [200.0, 1400.0]", "window = [1400.0, 200.0]"), "analysis"),
    "negative_threshold": (
        ("amplitude_threshold = 1e-4", "amplitude_threshold = -1e-4"),
        "wear.amplitude_threshold",
    ),
}


@pytest.mark.parametrize("name", sorted(BAD_CASES))
def test_bad_case_exits_2_names_field_writes_nothing(name, example_case, tmp_path, capsys):
    (old, new), field = BAD_CASES[name]
    text = example_case.read_text()
    assert old in text
    example_case.write_text(text.replace(old, new, 1))
    out = tmp_path / "out"
    assert main(["run", str(example_case), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert field in err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_missing_case_file(tmp_path, capsys):
    assert main(["run", str(tmp_path / "none.toml"), "-o", str(tmp_path / "o")]) == 2
    assert "not found" in capsys.readouterr().err


def test_debug_shows_traceback(example_case, tmp_path):
    example_case.write_text(
        example_case.read_text().replace("allowed_wear = 0.2e-3", "allowed_wear = -1.0")
    )
    with pytest.raises(Exception, match="allowed_wear"):
        main(["--debug", "run", str(example_case), "-o", str(tmp_path / "o")])


def test_interrupted_write_leaves_no_summary(example_case, tmp_path, monkeypatch):
    def broken(path, make):
        raise KeyboardInterrupt

    monkeypatch.setattr(results, "write_figure", broken)
    out = tmp_path / "out"
    assert main(["run", str(example_case), "-o", str(out)]) == 130  # interrupted
    assert not out.exists()  # the run created the folder: nothing half-written stays
    out.mkdir()
    assert main(["run", str(example_case), "-o", str(out)]) == 130
    assert not any(out.iterdir())  # an existing folder is left as it was


def test_version_and_help(capsys):
    assert main(["--version"]) == 0
    assert "wearlife" in capsys.readouterr().out
    for command in ("run", "demo", "life", "wear"):
        assert main([command, "--help"]) == 0
    assert "[m^2/N]" in capsys.readouterr().out


def test_error_message_keeps_brackets(tmp_path, capsys):
    case = tmp_path / "c.toml"
    case.write_text('[record]\npath = "x.csv"\n')
    assert main(["run", str(case), "-o", str(tmp_path / "o")]) == 2
    assert "[case]" in capsys.readouterr().err


def test_result_files_are_readable_by_others(example_case, tmp_path):
    out = tmp_path / "out"
    assert main(["run", str(example_case), "-o", str(out)]) == 0
    assert (out / "summary.json").stat().st_mode & 0o044
