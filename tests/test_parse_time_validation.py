"""Checks across fields of the WEC case files fire when the case is read, naming TOML paths.

Each check that once fired late (in the model building after the radiation fit, or in the
solver) now fails :func:`~wearlife.config.parse_case` with one line that names the offending
field by its full TOML path, its value and the field it is compared with; ``wearlife run``
exits 2 with that line before any radiation fit starts. The radiation fit of a multi-body
case is cached on the bodies, water and fit settings only: a PTO change does not refit.
"""

import copy
import tomllib
from pathlib import Path

import pytest

from wearlife.cases import wec_bodies
from wearlife.cli import main
from wearlife.config import parse_case
from wearlife.errors import InputError
from wearlife.hydro import buoy

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _table(data, path):
    for key in path.split("."):
        data = data[key]
    return data


def _set(**values):
    """An edit of the case data: dotted path -> value (a table given as a dict is set whole)."""

    def edit(data):
        for path, value in values.items():
            head, _, key = path.replace("__", ".").rpartition(".")
            (_table(data, head) if head else data)[key] = value

    return edit


#: an (Hs, Tp) grid of a [control.table]
GRID = {"hs": [1.0, 3.0], "tp": [6.0, 10.0]}

#: (example, edit, the message's start: path = value: what is allowed, naming the other field)
CASES = [
    (
        "wec_sphere.toml",
        _set(pto__high_pressure__initial_pressure=1.0e6),
        "pto.high_pressure.initial_pressure = 1000000.0: below its precharge "
        "pto.high_pressure.precharge_pressure = 1.2e+07 Pa",
    ),
    (
        "wec_sphere.toml",
        _set(pto__low_pressure__initial_pressure=5.0e5),
        "pto.low_pressure.initial_pressure = 500000.0: below its precharge "
        "pto.low_pressure.precharge_pressure = 1e+06 Pa",
    ),
    (
        "wec_sphere.toml",
        _set(
            pto__high_pressure__precharge_pressure=1.0e6,
            pto__high_pressure__initial_pressure=1.5e6,
        ),
        "pto.high_pressure.initial_pressure = 1500000.0: must be >= "
        "pto.low_pressure.initial_pressure = 2e+06 Pa",
    ),
    (
        "wec_sphere.toml",
        _set(pto__low_pressure__gamma=1.3),
        "pto.low_pressure.gamma = 1.3: must equal pto.high_pressure.gamma = 1.4",
    ),
    (
        "wec_sphere.toml",
        _set(pto__cylinder__rod_diameter=0.08),
        "pto.cylinder.rod_diameter = 0.08: must be < pto.cylinder.piston_diameter = 0.072 m",
    ),
    (
        "wec_sphere.toml",
        _set(solver__output_dt=0.0123),
        "solver.output_dt = 0.0123: must be a whole multiple of solver.dt = 0.005 s",
    ),
    (
        "wec_sphere.toml",
        _set(end_stops={"lower": 4.8}),
        "end_stops.lower = 4.8: must be < end_stops.upper = 4.5 m (the default "
        "pto.cylinder.stroke / 2",
    ),
    (
        "wec_sphere.toml",
        _set(end_stops={"lower": 1.0, "upper": 0.5}),
        "end_stops.lower = 1.0: must be < end_stops.upper = 0.5 m",
    ),
    (
        "wec_sphere.toml",
        _set(end_stops={"law": "linear", "exponent": 1.5}),
        "end_stops.exponent = 1.5: must be 1 for law 'linear'",
    ),
    (
        "wec_sphere.toml",
        _set(sea_state__stats_window=[200.0, 2000.0]),
        "sea_state.stats_window = (200.0, 2000.0): must satisfy 0 <= start < stop <= "
        "sea_state.duration = 1500 s",
    ),
    (
        "wec_sphere.toml",
        _set(long_term__stats_window=[0.0, 2000.0]),
        "long_term.stats_window = (0.0, 2000.0): must satisfy 0 <= start < stop <= the "
        "per-state duration 1500 s",
    ),
    (
        "wec_sphere.toml",
        _set(buoy__drag_area=3.0),
        "buoy.drag_area = 3.0: is for a body from a buoy.hydrodynamics file",
    ),
    (
        "wec_sphere.toml",
        _set(latching__rule="excitation", control={"latching_hold": "period_rule"}),
        "control.latching_hold = 'period_rule': sets the hold of latching.rule = 'duration'",
    ),
    (
        "wec_sphere.toml",
        _set(control={"table": {**GRID, "high_pressure_initial": [[18e6, 18e6], [18e6, 1e7]]}}),
        "control.table.high_pressure_initial = 10000000.0: at the node hs = 3 m, tp = 10 s: "
        "below its precharge pto.high_pressure.precharge_pressure = 1.2e+07 Pa there",
    ),
    (
        "wec_sphere.toml",
        _set(control={"table": {**GRID, "low_pressure_precharge": [[1e6, 1e6], [3e6, 1e6]]}}),
        "control.table.low_pressure_precharge = 3000000.0: at the node hs = 3 m, tp = 6 s: "
        "above pto.low_pressure.initial_pressure = 2e+06 Pa",
    ),
    (
        "wec_linear.toml",
        _set(sea_state__Tp=9.0),
        "sea_state.Tp = 9.0: is not a period of sea_state.spectrum = "
        "'modified_pierson_moskowitz': give T2 [s]",
    ),
    (
        "wec_linear.toml",
        _set(end_stops={"upper": -2.8}),
        "end_stops.upper = -2.8: must be > end_stops.lower = -2.5 m",
    ),
    (
        "wec_linear.toml",
        _set(solver__output_dt=0.015),
        "solver.output_dt = 0.015: must be a whole multiple of solver.dt = 0.01 s",
    ),
    (
        "rm3_hydraulic.toml",
        _set(pto__high_pressure__initial_pressure=1.0e7),
        "pto.high_pressure.initial_pressure = 10000000.0: below its precharge "
        "pto.high_pressure.precharge_pressure = 1.92e+07 Pa",
    ),
    (
        "rm3_hydraulic.toml",
        _set(pto__low_pressure__gamma=1.3),
        "pto.low_pressure.gamma = 1.3: must equal pto.high_pressure.gamma = 1.4",
    ),
    (
        "rm3_hydraulic.toml",
        _set(pto__cylinder__rod_diameter=0.5),
        "pto.cylinder.rod_diameter = 0.5: must be < pto.cylinder.piston_diameter",
    ),
    (
        "rm3_linear.toml",
        _set(solver__output_dt=0.015),
        "solver.output_dt = 0.015: must be a whole multiple of solver.dt = 0.01 s",
    ),
]


def _data(example):
    return tomllib.loads((EXAMPLES / example).read_text())


@pytest.mark.parametrize(("example", "edit", "start"), CASES)
def test_parse_fails_naming_the_toml_path(example, edit, start):
    data = _data(example)
    parse_case(copy.deepcopy(data), EXAMPLES / example)  # the example itself is valid
    edit(data)
    with pytest.raises(InputError) as err:
        parse_case(data, EXAMPLES / example)
    message = str(err.value)
    assert message.startswith(start), message
    assert "\n" not in message
    assert err.value.field == start.split(" = ", 1)[0]


@pytest.fixture
def no_fit(monkeypatch):
    """Any radiation fit (hemisphere table, BEM file, multi-body) fails the test."""

    def fit(*args, **kwargs):
        raise AssertionError("a radiation fit started")

    monkeypatch.setattr(buoy, "_fitted_hemisphere", fit)
    monkeypatch.setattr(buoy, "_fitted_file", fit)
    monkeypatch.setattr(wec_bodies, "_hydrodynamics", fit)


@pytest.mark.parametrize(
    ("example", "old", "new", "start"),
    [
        (
            "wec_sphere.toml",
            "initial_pressure = 18.0e6",
            "initial_pressure = 1.0e6",
            "error: pto.high_pressure.initial_pressure = 1000000.0: below its precharge "
            "pto.high_pressure.precharge_pressure",
        ),
        (
            "rm3_hydraulic.toml",
            "initial_pressure = 23.0e6",
            "initial_pressure = 1.0e7",
            "error: pto.high_pressure.initial_pressure = 10000000.0: below its precharge "
            "pto.high_pressure.precharge_pressure",
        ),
    ],
)
def test_run_exits_2_before_any_fit(example, old, new, start, tmp_path, capsys, no_fit):
    text = (EXAMPLES / example).read_text()
    assert text.count(old) == 1
    case = tmp_path / example
    case.write_text(text.replace(old, new))
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith(start), lines[0]
    assert not out.exists()


def test_control_table_file_is_checked_when_read(tmp_path):
    table = tmp_path / "settings.csv"
    table.write_text("hs,tp,high_pressure_initial\n1,6,1.8e7\n1,10,1.8e7\n3,6,1.1e7\n3,10,1.8e7\n")
    data = _data("wec_sphere.toml")
    data["control"] = {"table": {"file": str(table)}}
    with pytest.raises(InputError) as err:
        parse_case(data, EXAMPLES / "wec_sphere.toml")
    assert str(err.value).startswith(
        "control.table.high_pressure_initial = 11000000.0: at the node hs = 3 m, tp = 6 s: "
        "below its precharge pto.high_pressure.precharge_pressure = 1.2e+07 Pa there"
    )
    table.write_text(table.read_text().replace("1.1e7", "1.3e7"))
    parse_case(data, EXAMPLES / "wec_sphere.toml")  # every node at or above the precharge


def test_pto_change_does_not_refit(monkeypatch):
    fits = []
    real = wec_bodies.multibody

    def counted(*args, **kwargs):
        fits.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(wec_bodies, "multibody", counted)
    wec_bodies._hydrodynamics.cache_clear()
    example = EXAMPLES / "rm3_hydraulic.toml"
    data = _data("rm3_hydraulic.toml")
    data["sea_state"]["duration"] = 20.0
    data["sea_state"].pop("stats_window", None)
    first = wec_bodies.model_from_config(parse_case(copy.deepcopy(data), example).config)
    assert len(fits) == 1
    for path, value in (
        ("pto.generator.damping", 2 * data["pto"]["generator"]["damping"]),
        ("pto.high_pressure.initial_pressure", 2.5e7),
        ("pto.seal.preload", 2 * data["pto"]["seal"]["preload"]),
    ):
        changed = copy.deepcopy(data)
        _set(**{path.replace(".", "__"): value})(changed)
        model = wec_bodies.model_from_config(parse_case(changed, example).config)
        assert len(fits) == 1, path
        assert model.radiation is first.radiation
    # a change of a body does refit
    changed = copy.deepcopy(data)
    changed["bodies"][0]["mass"] = (
        1.1
        * wec_bodies.model_from_config(parse_case(copy.deepcopy(data), example).config).masses[
            data["bodies"][0]["name"]
        ]
    )
    wec_bodies.model_from_config(parse_case(changed, example).config)
    assert len(fits) == 2
