import json
from pathlib import Path

import pytest

from wearlife.cli import main

EXAMPLE = Path(__file__).parents[1] / "examples" / "long_term_linear_buoy.toml"


def small_case(tmp_path: Path, *, response_surface: bool = False, reliability: bool = True) -> Path:
    text = EXAMPLE.read_text()
    text = text.replace('method = "realisation"', 'method = "spectral"')
    text = text.replace(
        "hs_edges = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 12.0, 14.0]",
        "hs_edges = [0.0, 1.0, 2.0, 3.0, 5.0, 8.0]",
    )
    text = text.replace(
        "response_surface = false",
        f"response_surface = {str(response_surface).lower()}\nresponse_surface_max_loo_error = 0.1",
    )
    text = text.replace("samples = 20000", "samples = 2000")
    if not reliability:
        text = text[: text.index("\n[reliability]\n")]
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


def read(path: Path) -> dict:
    return json.loads((path / "summary.json").read_text())


@pytest.mark.parametrize("surface", [False, True])
def test_sweep_then_reliability_end_to_end(tmp_path, surface):
    pytest.importorskip("openturns")
    case = small_case(tmp_path, response_surface=surface)
    out, rel = tmp_path / "sweep", tmp_path / "rel"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    for name in (
        "summary.json",
        "scatter.csv",
        "states.nc",
        "scatter_diagram.png",
        "damage_contribution.png",
    ):
        assert (out / name).is_file()
    s = read(out)
    n = s["scatter"]["states"]
    assert len(list((out / "states").glob("state_*.json"))) == n
    assert s["sweep"]["computed_states"] == n
    top = s["long_term"]["top_contributors"]
    assert len(top) == 10 and top[0]["contribution"] >= top[-1]["contribution"]
    assert main(["reliability", str(case), "--from", str(out), "-o", str(rel)]) == 0
    r = read(rel)
    assert (rel / "reliability_curve.png").is_file() and (rel / "reliability.nc").is_file()
    if surface:
        assert r["aggregates"]["source"].startswith("response surface")
        # the surface sampled over the continuous climate is close to the bins' sum
        assert r["aggregates"]["sliding"] == pytest.approx(
            r["aggregates"]["sweep_sliding"], rel=0.1
        )
    else:
        assert r["aggregates"]["source"] == "sweep states"
        assert r["nominal_life_hours"] == pytest.approx(s["long_term"]["life"]["hours"], rel=1e-12)
    rr = r["reliability"]
    assert rr["life_at_target_hours_ci"][0] <= rr["life_at_target_hours"]
    assert rr["life_at_target_hours"] <= rr["life_at_target_hours_ci"][1]
    for p in rr["failure_probability"]:
        assert abs(p["form"]["probability"] - p["monte_carlo"]["probability"]) < 0.05


def test_resume_of_a_finished_sweep_computes_nothing(tmp_path):
    case = small_case(tmp_path, reliability=False)
    out = tmp_path / "sweep"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    first = read(out)
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 2  # not empty
    assert main(["sweep", str(case), "-o", str(out), "--resume", "--no-progress"]) == 0
    again = read(out)
    assert again["sweep"]["computed_states"] == 0
    assert again["long_term"] == first["long_term"]
    other = tmp_path / "other.csv"
    other.write_text("Hs/Tz,6,8\n1.5,3,1\n2.5,0,4\n")
    before = (out / "scatter.csv").read_text()
    args = ["sweep", str(case), "--scatter", str(other), "-o", str(out), "--resume"]
    assert main(args) == 2  # another diagram: refused, folder untouched
    assert (out / "scatter.csv").read_text() == before


@pytest.mark.parametrize(
    ("csv", "field"),
    [
        (
            "Hs,period,period_kind,probability\n1,8,Tp,0.6\n2,9,Tp,0.6\n",
            "scatter.probability (sum)",
        ),
        ("Hs,period,period_kind,probability\n1,8,Tp,1.2\n2,9,Tp,-0.2\n", "scatter.probability[1]"),
    ],
)
def test_bad_scatter_rejected_and_nothing_written(tmp_path, capsys, csv, field):
    case = small_case(tmp_path)
    bad = tmp_path / "bad.csv"
    bad.write_text(csv)
    out = tmp_path / "never"
    assert main(["sweep", str(case), "--scatter", str(bad), "-o", str(out)]) == 2
    assert field in capsys.readouterr().err
    assert not out.exists()


def test_scatter_file_overrides_case_source(tmp_path):
    case = small_case(tmp_path, reliability=False)
    table = tmp_path / "table.csv"
    table.write_text("Hs/Tz,6,8\n1.5,3,1\n2.5,0,4\n")
    out = tmp_path / "s"
    assert main(["sweep", str(case), "--scatter", str(table), "-o", str(out), "--no-progress"]) == 0
    s = read(out)
    assert s["scatter"]["states"] == 3 and s["scatter"]["period_kind"] == "Tz"


def test_kind_without_state_model_and_missing_reliability_rejected(tmp_path, capsys):
    record = Path(__file__).parents[1] / "examples" / "wear_record.toml"
    assert main(["sweep", str(record), "-o", str(tmp_path / "x")]) == 2
    assert "case.kind" in capsys.readouterr().err
    case = small_case(tmp_path, reliability=False)
    out = tmp_path / "s"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    assert main(["reliability", str(case), "--from", str(out), "-o", str(tmp_path / "r")]) == 2
    assert "reliability" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()
    assert main(["reliability", str(case), "--from", str(tmp_path), "-o", str(tmp_path / "r")]) == 2


@pytest.mark.parametrize(
    ("module", "args"),
    [("dask", ["--workers", "2"]), ("openturns", None)],
)
def test_missing_optional_dependency_is_a_one_line_error(
    tmp_path, capsys, monkeypatch, module, args
):
    import sys

    case = small_case(tmp_path)
    for name in [m for m in sys.modules if m == module or m.startswith(module + ".")]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(sys.modules, module, None)
    if args is None:
        cmd = ["reliability", str(case), "--from", str(tmp_path), "-o", str(tmp_path / "r")]
    else:
        cmd = ["sweep", str(case), "-o", str(tmp_path / "s"), *args]
    assert main(cmd) == 2
    assert "extra of wearlife" in capsys.readouterr().err


def test_case_scatter_path_is_relative_to_the_case_file(tmp_path):
    case = small_case(tmp_path, reliability=False)
    text = case.read_text().replace('joint_model = "example"', 'scatter = "diagram.csv"')
    text = "\n".join(
        line for line in text.splitlines() if not line.startswith(("hs_edges", "tp_edges"))
    )
    case.write_text(text)
    (tmp_path / "diagram.csv").write_text(
        "Hs,period,period_kind,probability\n1.5,9.0,Tz,0.5\n3.0,10.0,Tz,0.5\n"
    )
    out = tmp_path / "s"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
    s = read(out)
    assert s["scatter"]["states"] == 2 and s["scatter"]["source"] == str(tmp_path / "diagram.csv")


def test_sweep_of_a_regular_wave_case_is_refused(tmp_path, capsys):
    """A regular sea cannot take each state's Hs and period: exit 2, one line, no folder."""
    bundled = Path(__file__).parents[1] / "src" / "wearlife" / "data" / "wec_sphere.toml"
    text = bundled.read_text().replace(
        'spectrum = "modified_pierson_moskowitz"',
        'kind = "regular"\nheight = 1.0\nperiod = 8.0\nspectrum = "modified_pierson_moskowitz"',
        1,
    )
    case = tmp_path / "regular.toml"
    case.write_text(text)
    out = tmp_path / "sweep"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert "sea_state" in err and len(err.splitlines()) == 1, err
    assert not out.exists()


def test_reliability_from_a_run_folder_says_it_is_no_sweep(tmp_path, capsys):
    case = small_case(tmp_path)
    run = tmp_path / "run"
    run.mkdir()
    (run / "summary.json").write_text(json.dumps({"case": {"kind": "wec"}, "life": {}}))
    assert main(["reliability", str(case), "--from", str(run), "-o", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "the output of a 'wec' run, not a sweep" in " ".join(err.split())
    assert "scatter.csv" not in err and not (tmp_path / "r").exists()


def test_end_stop_caption_counts_the_states_that_report_none():
    from wearlife.cli.sweep import _end_stops_caption
    from wearlife.reliability.operating_window import OperatingWindow

    class Window:  # the two members the caption reads, with the window's own counting
        end_stops = (False, True, None, None, False)
        end_stop_states = OperatingWindow.end_stop_states

    caption = _end_stops_caption(Window())
    assert caption.startswith("end stops engaged in 1 of the 3 operating states")
    assert "the other 2 states (idle or survival: PTO held) report none" in caption
