"""Design studies (``wearlife study``): designs, the front, and one design against the sweep."""

import json
from pathlib import Path

import numpy as np
import pytest

from wearlife.cli import main
from wearlife.config import load_case
from wearlife.constants import SECONDS_PER_YEAR
from wearlife.errors import InputError
from wearlife.study.designs import design_points
from wearlife.study.front import feasible, non_dominated
from wearlife.study.spec import parse_constraint, study_section
from wearlife.sweep.states import read_sweep

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

#: The bundled climate case cut to 3 sea states (2 operating), 200 s records, 2 records for the
#: largest contributor, and a small Monte Carlo.
SHORT = [
    ("duration = 1500.0", "duration = 200.0"),
    ("stats_window = [200.0, 1400.0]", "stats_window = [50.0, 200.0]"),
    ("fit_interval = 200.0", "fit_interval = 50.0"),
    ("hs_edges = [", "hs_edges = [0.0, 0.5, 1.5, 2.5]\nold_hs = ["),
    ("tp_edges = [", "tp_edges = [7.0, 11.0]\nold_tp = ["),
    ("min_probability = 1e-4", "min_probability = 0.0"),
    ("seeds_per_state = 5", "seeds_per_state = 2"),
    ("replicated_states = 10", "replicated_states = 1"),
    ("\nsamples = 20000", "\nsamples = 2000"),
    ("mc_max_samples = 200000", "mc_max_samples = 20000"),
]
STUDY = """
[study]
design = "grid"
constraints = ["life_r90_hours >= 100", "max_pressure <= 35e6"]
screening = true

[study.variables]
"pto.generator.damping" = { values = [0.73, 1.2] }
"""


def short_text(study: str = STUDY) -> str:
    text = (EXAMPLES / "wec_sphere.toml").read_text()
    for old, new in SHORT:
        assert old in text
        text = text.replace(old, new)
    text = "\n".join(line for line in text.splitlines() if not line.startswith("old_"))
    return text + "\n" + study


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory):
    pytest.importorskip("openturns")
    root = tmp_path_factory.mktemp("study")
    case = root / "case.toml"
    case.write_text(short_text())
    out = root / "out"
    assert main(["study", str(case), "-o", str(out), "--no-progress"]) == 0
    return case, out


def read(path: Path) -> dict:
    return json.loads((path / "summary.json").read_text())


def test_a_design_gives_what_sweep_and_reliability_give_on_its_case(study_dir, tmp_path):
    case, out = study_dir
    summary = read(out)
    assert summary["study"]["designs"] == 2  # the case's own 0.73 is one of the values
    design = next(d for d in summary["designs"] if d["values"]["pto.generator.damping"] == 1.2)
    text = case.read_text()
    own = tmp_path / "design.toml"
    own.write_text(text.replace("\ndamping = 0.73 ", "\ndamping = 1.2 ", 1))
    assert own.read_text() != text
    sweep, rel = tmp_path / "sweep", tmp_path / "rel"
    assert main(["sweep", str(own), "-o", str(sweep), "--no-progress"]) == 0
    assert main(["reliability", str(own), "--from", str(sweep), "-o", str(rel)]) == 0
    swept, reliability = read(sweep), read(rel)
    m = design["metrics"]
    assert m["life_hours"] == pytest.approx(swept["long_term"]["life"]["hours"], rel=5e-3)
    assert m["life_r90_hours"] == pytest.approx(
        reliability["reliability"]["life_at_target_hours"], rel=5e-3
    )  # the case's target reliability is 0.9
    service = reliability["reliability"]["maintenance"]["service"]["monte_carlo"]["probability"]
    assert m["failure_probability_service"] == pytest.approx(service, rel=5e-3, abs=1e-12)
    contacts = swept["long_term"]["extremes"]["contacts_per_year"]
    assert m["end_stop_contacts_per_year"] == pytest.approx(contacts, rel=5e-3, abs=1e-9)
    _, diagram, results = read_sweep(sweep)
    q = diagram.probability
    powers = [r.extras.get("generator_mean_power", 0.0) for r in results]
    generator = float(np.dot(q, powers))
    assert m["annual_energy"] == pytest.approx(generator * SECONDS_PER_YEAR, rel=5e-3)
    assert m["max_pressure"] == pytest.approx(
        max(r.mean_sealed_pressure for r in results if r.operating), rel=5e-3
    )


def test_energy_is_below_the_absorbed_power_and_damping_moves_it(study_dir):
    _, out = study_dir
    designs = read(out)["designs"]
    for d in designs:
        m = d["metrics"]
        # the generator gets what the waves give less the PTO's losses (all > 0)
        assert 0.0 < m["generator_power"] < m["absorbed_power"]
        assert m["annual_energy"] == pytest.approx(m["generator_power"] * SECONDS_PER_YEAR)
        assert m["life_r90_hours"] < m["life_hours"]  # R = 0.9 lies below the median life
    a, b = (d["metrics"] for d in designs)
    assert a["annual_energy"] != b["annual_energy"] and a["life_hours"] != b["life_hours"]


def test_screening_orders_the_designs_as_the_time_domain_does(study_dir):
    _, out = study_dir
    summary = read(out)
    screening, designs = summary["screening"], summary["designs"]
    for name, target, bound in [
        # the unlatched linear estimate misses the power latching adds (23 % on this case)
        ("screening_absorbed_power", "absorbed_power", 0.4),
        ("screening_life_hours", "life_hours", 0.25),
    ]:
        est = np.array(screening["estimates"][name])
        ref = np.array([d["metrics"][target] for d in designs])
        assert np.argsort(est).tolist() == np.argsort(ref).tolist()
        error = screening["error"][name]
        assert error["relative_error_max_abs"] == pytest.approx(np.max(np.abs(est / ref - 1)))
        assert error["relative_error_max_abs"] < bound


def test_screen_top_runs_only_the_current_and_the_best_screened_designs(tmp_path):
    pytest.importorskip("openturns")
    study = STUDY.replace("values = [0.73, 1.2]", "values = [0.5, 0.73, 1.2]")
    study = study.replace("screening = true", "screening = true\nscreen_top = 1")
    case = tmp_path / "case.toml"
    case.write_text(short_text(study))
    out = tmp_path / "out"
    assert main(["study", str(case), "-o", str(out), "--no-progress"]) == 0
    summary = read(out)
    power = summary["screening"]["estimates"]["screening_absorbed_power"]
    best = int(np.argmax(power))
    current = next(d["design"] for d in summary["designs"] if d["current"])
    assert summary["study"]["time_domain_designs"] == sorted({best, current})
    skipped = [d for d in summary["designs"] if not d["time_domain"]]
    assert skipped and all(d["metrics"]["annual_energy"] is None for d in skipped)
    assert not any(
        p.name.startswith(f"design_{skipped[0]['design']:03d}") for p in (out / "states").iterdir()
    )
    assert summary["screening"]["error"]["screening_life_hours"]["designs"] == 2


def test_outputs_list_every_design_with_its_flags(study_dir):
    import xarray as xr

    _, out = study_dir
    summary = read(out)
    with xr.open_dataset(out / "study.nc") as ds:
        assert ds.sizes["design"] == 2
        assert list(ds["pto.generator.damping"].values) == [0.73, 1.2]
        assert ds["current"].values.tolist() == [1, 0]
        energy = ds["annual_energy"].values
        assert ds["annual_energy"].attrs["units"] == "J"
    rows = (out / "study.csv").read_text().splitlines()
    assert len(rows) == 3 and rows[0].startswith("design,pto.generator.damping,")
    assert rows[0].endswith(
        "screening_absorbed_power,screening_life_hours,feasible,non_dominated,current,time_domain"
    )
    front = summary["study"]["non_dominated"]
    assert front and all(0 <= i < 2 for i in front)
    best = summary["best"]
    assert best["metrics"]["annual_energy"] == pytest.approx(max(energy))
    assert (out / "pareto.png").stat().st_size > 0
    assert set(summary["output"]["files"]) >= {"study.nc", "study.csv", "pareto.png"}


def test_report_of_a_study_lists_its_designs_and_the_best(study_dir):
    from wearlife.report.page import build_report, folder_kind

    _, out = study_dir
    summary = read(out)
    assert folder_kind(summary) == "study"
    page = build_report(out)
    assert "Design study: 2 designs" in page and "data:image/png;base64," in page
    assert f"design {summary['best']['design']}" in page and "(current)" in page


def test_a_killed_study_resumes_computing_only_the_lost_state(study_dir, tmp_path):
    import shutil

    case, out = study_dir
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    lost = copy / "states" / "design_001_state_00001.json"
    lost.unlink()  # as if killed while that state ran
    (copy / "summary.json").unlink()
    stamps = {p.name: p.stat().st_mtime_ns for p in (copy / "states").glob("*.json")}
    assert main(["study", str(case), "-o", str(copy), "--resume", "--no-progress"]) == 0
    again, first = read(copy), read(out)
    assert again["study"]["records_computed"] == 1
    assert again["designs"] == first["designs"]
    for name, stamp in stamps.items():
        assert (copy / "states" / name).stat().st_mtime_ns == stamp
    # another study in the same folder: its states' inputs differ, the resume is refused
    other = tmp_path / "other.toml"
    other.write_text(case.read_text().replace("values = [0.73, 1.2]", "values = [0.73, 1.4]"))
    assert main(["study", str(other), "-o", str(copy), "--resume", "--no-progress"]) == 2


def test_non_dominated_set_of_known_points():
    # maximise energy and life: (3, 1) and (1, 3) and (2, 2) trade off; (1, 1) is dominated
    # by all of them, (2, 2) also dominates (2, 1.5); (4, 4) is infeasible
    metrics = {
        "annual_energy": np.array([3.0, 1.0, 2.0, 1.0, 2.0, 4.0]),
        "life_r90_hours": np.array([1.0, 3.0, 2.0, 1.0, 1.5, 4.0]),
        "max_pressure": np.array([1.0, 1.0, 1.0, 1.0, 1.0, 9.0]),
    }
    ok = feasible(metrics, [parse_constraint("max_pressure <= 5")])
    assert ok.tolist() == [True] * 5 + [False]
    front = non_dominated(metrics, ["annual_energy", "life_r90_hours"], ok)
    assert front.tolist() == [True, True, True, False, False, False]
    # a minimised objective reverses the sense: (3, 1 Pa) beats every other low-pressure
    # design, (4, 9 Pa) has the most energy
    front = non_dominated(metrics, ["annual_energy", "max_pressure"], np.ones(6, dtype=bool))
    assert front.tolist() == [True, False, False, False, False, True]


def _spec(**study):
    return study_section({"variables": {"a.x": {"low": 0.0, "high": 1.0, "count": 3}}} | study)


def test_grid_is_the_full_factorial():
    spec = study_section(
        {
            "variables": {
                "a.x": {"low": 1.0, "high": 2.0, "count": 3},
                "b.y": {"values": [10.0, 20.0]},
            }
        }
    )
    points = design_points(spec)
    assert len(points) == 6
    assert sorted({p["a.x"] for p in points}) == [1.0, 1.5, 2.0]
    assert sorted({p["b.y"] for p in points}) == [10.0, 20.0]


@pytest.mark.parametrize("design", ["lhs", "sobol"])
def test_space_filling_designs_fill_every_stratum(design):
    n = 16
    spec = study_section(
        {
            "design": design,
            "samples": n,
            "seed": 3,
            "variables": {"a.x": {"low": 0.0, "high": 1.0}, "b.y": {"low": -2.0, "high": 2.0}},
        }
    )
    points = design_points(spec)
    assert len(points) == n
    # a Latin hypercube, and a scrambled Sobol' net in base 2, put one point in each of the n
    # equal strata of every variable (Owen, "Scrambling Sobol' and Niederreiter-Xing points")
    for key, (low, high) in {"a.x": (0.0, 1.0), "b.y": (-2.0, 2.0)}.items():
        u = (np.array([p[key] for p in points]) - low) / (high - low)
        assert sorted(np.floor(u * n).astype(int)) == list(range(n))


@pytest.mark.parametrize(
    ("table", "field", "words"),
    [
        ({"desing": "grid"}, "study.desing", "unknown key"),
        ({"design": "sobol", "samples": 12}, "study", "power of 2"),
        ({"samples": 8}, "study", "lhs"),
        ({"constraints": ["life >= 3"]}, "study.constraints", "unknown metric"),
        ({"constraints": ["life_hours > 3"]}, "study.constraints", "metric >= number"),
        ({"objectives": ["annual_energy"]}, "study.objectives", "at least 2"),
        ({"variables": {"x": {"values": [1.0]}}}, "study.variables", "dotted"),
        ({"variables": {"a.x": {"low": 2.0, "high": 1.0, "count": 2}}}, "study.variables", "low"),
    ],
)
def test_bad_study_tables_are_one_line_errors(table, field, words):
    with pytest.raises(InputError) as info:
        _spec(**table)
    assert info.value.field.startswith(field)
    assert words in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize(
    ("variables", "words"),
    [
        ('"pto.generator.dampin" = { values = [1.0] }', "no key 'dampin'"),
        ('"pto.generator.damping" = { values = [-1.0, 1.0] }', "design 1"),
        ('"pto.generator" = { values = [1.0] }', "single number"),
    ],
)
def test_bad_designs_are_refused_before_any_work(tmp_path, capsys, variables, words):
    case = tmp_path / "case.toml"
    case.write_text(short_text(f"[study]\n[study.variables]\n{variables}\n"))
    out = tmp_path / "out"
    assert main(["study", str(case), "-o", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert words in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_linked_keys_follow_their_variable_into_each_design(tmp_path):
    from wearlife.study.run import load_study

    case = tmp_path / "case.toml"
    case.write_text(
        short_text(
            "[study]\n[study.variables]\n"
            '"pto.seal.preload" = { values = [4000.0, 5000.0], linked = '
            '{ "reliability.preload_pressure.mean" = [5.063e6, 6.329e6] } }\n'
        )
    )
    designs = load_study(case).designs
    assert [d.current for d in designs] == [True, False, False]  # own 4630 N is not a value
    for d in designs:
        cfg = d.case.config
        assert cfg.pto.seal.preload == d.values["pto.seal.preload"]
        assert (
            cfg.reliability.preload_pressure.mean == d.values["reliability.preload_pressure.mean"]
        )
    assert designs[2].case.config.reliability.preload_pressure.mean == 6.329e6
    with pytest.raises(InputError, match="one value per value"):
        _spec(variables={"a.x": {"values": [1.0, 2.0], "linked": {"b.y": [1.0]}}})


def test_other_commands_read_the_case_without_its_study(tmp_path):
    case = tmp_path / "case.toml"
    case.write_text(short_text())
    plain = tmp_path / "plain.toml"
    plain.write_text(short_text(""))
    assert load_case(case).config == load_case(plain).config


def test_form_without_a_feasible_point_is_not_converged_rather_than_a_crash():
    # a design of the bundled study (preload pressure 2.911 MPa): openturns' optimiser finds no
    # feasible point at this time and raises InvalidArgumentException (a TypeError in Python)
    pytest.importorskip("openturns")
    from wearlife.reliability.probabilistic import LifeFunction, _problem, form
    from wearlife.study.run import load_study

    design = load_study(EXAMPLES / "wec_sphere_study.toml").designs[8]
    spec = design.case.config.reliability
    assert spec.preload_pressure.mean == 2.911e6
    life = LifeFunction(
        sliding=0.34144932139184053,
        sealed_sliding=8739884.430546038,
        running_in_time=0.0,
        phase_seed_cov=0.0,
    )
    result = form(_problem(life, spec), 2483.0001036649)
    assert result["converged"] is False and result["probability"] is None


def test_integer_and_switch_variables_keep_their_types(tmp_path):
    from wearlife.study.run import load_study

    case = tmp_path / "case.toml"
    case.write_text(
        short_text(
            '[study]\n[study.variables]\n"sea_state.n_harmonics" = { values = [100, 200] }\n'
            '"latching.enabled" = { values = [true, false] }\n'
        )
    )
    designs = load_study(case).designs
    assert len(designs) == 4  # the case's own (200, true) is one of the points
    assert [d.current for d in designs] == [False, False, True, False]
    for d in designs:
        assert d.case.config.sea_state.n_harmonics == d.values["sea_state.n_harmonics"]
        assert d.case.config.latching.enabled is d.values["latching.enabled"]


def test_a_study_without_workers_fails_after_its_worker_timeout(tmp_path, capsys):
    """``study --worker-timeout`` reaches dask as sweep's does: no worker, a clear end."""
    import time

    distributed = pytest.importorskip("dask.distributed")
    case = tmp_path / "case.toml"
    case.write_text(short_text(STUDY.replace("screening = true", "screening = false")))
    out = tmp_path / "out"
    with distributed.LocalCluster(
        n_workers=0, processes=False, protocol="tcp", host="127.0.0.1", dashboard_address=":0"
    ) as cluster:
        start = time.perf_counter()
        args = ["study", str(case), "-o", str(out), "--no-progress"]
        args += ["--scheduler", cluster.scheduler_address, "--worker-timeout", "1"]
        status = main(args)
        elapsed = time.perf_counter() - start
    err = capsys.readouterr().err
    assert status == 2
    assert "no worker" in err and "Traceback" not in err
    assert elapsed < 30.0  # the 1 s timeout, not dask's default 60 s
