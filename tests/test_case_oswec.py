"""The flap's case files (examples/oswec_*.toml): frequency domain, budget, oil, seal, errors.

``oswec_linear.toml`` (WEC-Sim's OSWEC with its rotary damper, H 2.5 m, T 8 s): the time
domain's steady flap angle amplitude and mean power within 1 % of the frequency domain of the
same hinge-angle coefficients, the energy budget within 1 %. ``oswec_hydraulic.toml`` (two
cylinders on a linkage, irregular sea), shortened to 300 s: the stroke is the linkage's s(θ)
of the flap angle, the budget closes within 1 %, each circuit's oil is conserved, the seal's
wear and life come from the first cylinder's stroke and normal force. Bad input is one line
naming the TOML path, exit status 2.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case
from wearlife.cli import main
from wearlife.config import parse_case
from wearlife.config.bodies import HydroBodiesSection, bodies_dataset
from wearlife.config.paths import case_file_path
from wearlife.errors import InputError
from wearlife.hydro.load import load_hydrodynamics
from wearlife.report import bond_graph
from wearlife.report.page import _flap_bond_graphs
from wearlife.wec.linkage_cylinder import Linkage

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
LINEAR = EXAMPLES / "oswec_linear.toml"
HYDRAULIC = EXAMPLES / "oswec_hydraulic.toml"
SHORT = {"duration": 300.0, "stats_window": [150.0, 300.0]}


def _data(path: Path, sea: dict | None = None) -> dict:
    data = tomllib.loads(path.read_text())
    data["sea_state"].update(sea or {})
    return data


@pytest.fixture(scope="module")
def linear():
    return run_case(parse_case(_data(LINEAR), LINEAR))


@pytest.fixture(scope="module")
def hydraulic():
    return run_case(parse_case(_data(HYDRAULIC, SHORT), HYDRAULIC))


def test_linear_flap_matches_the_frequency_domain(linear):
    """Steady angle amplitude [rad] and mean damper power within 1 %; budget within 1 %."""
    s = linear.summary
    fd = s["frequency_domain"]
    assert s["hydro"]["dofs"] == ["flap__Pitch"]
    td_angle = s["motion"]["steady"]["amplitude"]["flap"]
    assert td_angle == pytest.approx(fd["amplitude"]["flap"], rel=0.01)
    assert s["motion"]["pto_power_mean"] == pytest.approx(fd["pto_power_mean"], rel=0.01)
    e = s["energy_balance"]
    assert abs(e["relative_residual"]) < 0.01
    assert abs(e["window_relative_residual"]) < 0.01
    # the damper's absorbed power is c θ̇²: the useful power of the budget
    assert e["generator_mean_power"] == pytest.approx(e["absorbed_mean_power"], rel=0.01)


def test_hydraulic_flap_stroke_budget_oil_and_seal(hydraulic):
    """Stroke = s(θ) of the first cylinder's linkage; budget < 1 %; oil of both circuits."""
    ts = hydraulic.datasets["timeseries"]
    cfg = tomllib.loads(HYDRAULIC.read_text())
    pins = cfg["components"][0]
    linkage = Linkage(
        hinge=tuple(pins["hinge"]), rod_end=tuple(pins["rod_end"]), barrel=tuple(pins["barrel"])
    )
    theta = ts["position"].sel(body="flap").values
    stroke = np.array([linkage.stroke(x)[0] for x in theta])
    np.testing.assert_allclose(ts["relative_position"].values, stroke, rtol=0, atol=1e-12)
    s = hydraulic.summary
    e = s["energy_balance"]
    assert e["input_J"] > 0.0 and e["pto_J"] > 0.0
    assert abs(e["relative_residual"]) < 0.01
    assert abs(e["window_relative_residual"]) < 0.01
    oil = s["oil_conservation"]["by_component"]
    assert set(oil) == {"cylinder_fore", "cylinder_aft"}
    assert max(oil.values()) < 1e-6
    assert s["motion"]["stroke"]["beyond_half_stroke_fraction"] == 0.0
    # seal wear on the cylinder: its |ṡ| (not the flap's θ̇), p = mean N / A_con, life
    wear = cfg["wear"]
    sel = (ts["time"] >= SHORT["stats_window"][0]) & (ts["time"] <= SHORT["stats_window"][1])
    n_mean = float(ts["normal_force"].values[sel.values].mean())
    assert s["wear"]["contact_pressure"] == pytest.approx(n_mean / wear["contact_area"], rel=1e-9)
    speed = np.abs(ts["relative_velocity"].values[sel.values]).mean()
    assert s["sliding"]["mean_abs_velocity"] == pytest.approx(speed, rel=1e-3)
    assert s["life"]["hours"] == pytest.approx(
        wear["allowed_wear"] / s["wear"]["wear_rate_m_per_s"] / 3600.0, rel=1e-9
    )


def _bodies(**change) -> dict:
    data = _data(LINEAR)
    data["bodies"][0].update(change)
    return data


@pytest.mark.parametrize(
    ("data", "match"),
    [
        (_bodies(hinge=[1.0, 0.0, -8.9]), r"^bodies\.0\.hinge = \[1\.0, 0\.0, -8\.9\]: must lie "),
        (_bodies(axis="Roll"), r"^bodies\.0\.axis = 'Roll': .*must be 'Pitch'"),
        (_bodies(dofs=["Heave"]), r"^bodies\.0\.dofs = \['Heave'\]: a hinged body moves"),
        (
            _bodies(inertia=None),
            r"^bodies\.0\.inertia = '<missing>': is required for a hinged body",
        ),
    ],
)
def test_bad_hinge_is_one_input_error(data, match):
    if data["bodies"][0].get("inertia", 0) is None:
        del data["bodies"][0]["inertia"]
    with pytest.raises(InputError, match=match):
        parse_case(data, LINEAR)


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"rod_pin": [0.0, -5.9]}, r"^components\.0\.rod_pin = "),
        ({"hinge": [0.0, -8.0]}, r"^components\.0\.hinge = \[0\.0, -8\.0\]: must be the hinge"),
        ({"barrel": [0.0, -5.9]}, r"^components\.0\.barrel = .*must differ from the rod end"),
    ],
)
def test_bad_linkage_is_one_input_error(change, match):
    data = _data(HYDRAULIC)
    for key, value in change.items():
        if value is None:
            del data["components"][0][key]
        else:
            data["components"][0][key] = value
    with pytest.raises(InputError, match=match):
        parse_case(data, HYDRAULIC)


def test_cylinder_between_two_bodies_is_refused():
    """A cylinder on a linkage acts between a flap and the fixed base, not between two bodies."""
    rm3 = EXAMPLES / "rm3_linear.toml"
    data = tomllib.loads(rm3.read_text())
    cylinder = _data(HYDRAULIC)["components"][0]
    del cylinder["on"]
    data["components"] = [{**cylinder, "between": ["float", "spar"], "mode": "Heave"}]
    del data["pto"]
    with pytest.raises(InputError, match=r"^components\.0\.between = .*use on = 'body'"):
        parse_case(data, rm3)


def test_cli_hinge_off_the_vertical_exits_2(tmp_path, capsys):
    """``wearlife run`` of a hinge off the vertical through r: one line, exit 2, no output."""
    case = tmp_path / "case.toml"
    case.write_text(
        LINEAR.read_text().replace("hinge = [0.0, 0.0, -8.9]", "hinge = [0.5, 0, -8.9]")
    )
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: bodies.0.hinge = [0.5, 0.0, -8.9]: must")
    assert not out.exists()


def _flap_restoring(**change) -> float:
    data = _bodies(**change)
    section = HydroBodiesSection.model_validate({"bodies": data["bodies"]})
    ds, _ = bodies_dataset(section, LINEAR.parent)
    return float(ds["hydrostatic_stiffness"].values[0, 0])


def test_displaced_volume_moves_the_restoring_by_its_buoyancy_moment():
    """C_θθ grows by ρ g ΔV (z_r - z_H) when the displaced volume grows by ΔV."""
    ds = _flap_file()
    rho, g = float(ds.attrs["rho"]), float(ds.attrs["g"])
    volume = float(ds["mass"].sel(body="oswec_flap")) / rho
    base = _flap_restoring()
    assert _flap_restoring(displaced_volume=volume) == pytest.approx(base, rel=1e-12)
    more = _flap_restoring(displaced_volume=1.1 * volume)
    assert more - base == pytest.approx(rho * g * 0.1 * volume * (-3.9 + 8.9), rel=1e-9)


def test_top_heavy_flap_is_refused():
    """A weight whose moment about the hinge outweighs the buoyancy's: one error, no run."""
    with pytest.raises(
        InputError, match=r"^bodies\.0\.mass = 10000000\.0: leaves the body unstable"
    ):
        _flap_restoring(mass=1.0e7)


def _flap_file():
    path = case_file_path("wearlife:oswec_flap_capytaine.nc", LINEAR.parent, "hydrodynamics")
    return load_hydrodynamics(path)


def test_every_cylinder_wears_its_own_seal_and_the_machine_the_first_to_go(hydraulic):
    """Each seal on its own cylinder's |ṡ| = |ds/dθ(θ)| |θ̇|; the first keeps the run's keys."""
    ts = hydraulic.datasets["timeseries"]
    s = hydraulic.summary
    cfg = tomllib.loads(HYDRAULIC.read_text())
    seals = s["seals"]["by_component"]
    assert set(seals) == {"cylinder_fore", "cylinder_aft"}
    fore = seals["cylinder_fore"]
    assert fore["life_hours"] == s["life"]["hours"]
    assert fore["mean_sliding_speed"] == s["sliding"]["mean_speed"]
    sel = (
        (ts["time"] >= SHORT["stats_window"][0]) & (ts["time"] <= SHORT["stats_window"][1])
    ).values
    theta = ts["position"].sel(body="flap").values[sel]
    rate = ts["velocity"].sel(body="flap").values[sel]
    wear = cfg["wear"]
    for pins in cfg["components"][:2]:
        linkage = Linkage(
            hinge=tuple(pins["hinge"]), rod_end=tuple(pins["rod_end"]), barrel=tuple(pins["barrel"])
        )
        arm = np.array([linkage.stroke(x)[1] for x in theta])
        seal = seals[pins["name"]]
        assert seal["mean_abs_velocity"] == pytest.approx(np.mean(np.abs(arm * rate)), rel=1e-3)
        assert seal["contact_pressure"] == pytest.approx(
            seal["normal_force"]["mean"] / wear["contact_area"], rel=1e-9
        )
        k_p_v = wear["wear_coefficient"] * seal["contact_pressure"] * seal["mean_sliding_speed"]
        assert seal["life_hours"] == pytest.approx(wear["allowed_wear"] / k_p_v / 3600, rel=1e-9)
    # the two cylinders mirror each other: their seals wear alike, not identically
    assert seals["cylinder_aft"]["life_hours"] == pytest.approx(fore["life_hours"], rel=0.05)
    assert seals["cylinder_aft"]["life_hours"] != fore["life_hours"]
    limiting = min(seals, key=lambda n: seals[n]["life_hours"])
    assert s["seals"]["limiting_component"] == limiting
    assert s["seals"]["machine_life_hours"] == seals[limiting]["life_hours"]
    # the hinge stops engage short of the angle where the shortening cylinder reaches its half
    # stroke, |P(θ) - P_b| - 5 m = -1.5 m at sin θ = (5² - 3.5²) / (2 · 3 · 4), and not at all
    # in the example sea
    assert s["end_stops"]["upper"] == -s["end_stops"]["lower"] < np.arcsin((25 - 3.5**2) / 24)
    assert s["end_stops"]["end_stop_contacts"] == 0
    assert np.max(np.abs(ts["position"].values)) < s["end_stops"]["upper"]


def test_units_of_the_hinge_dof(hydraulic, linear):
    """θ in rad, θ̇ in rad s-1, the excitation a moment; a cylinder's stroke and force m, N."""
    for case in (hydraulic, linear):
        ts = case.datasets["timeseries"]
        assert ts["position"].attrs["units"] == "rad"
        assert ts["velocity"].attrs["units"] == "rad s-1"
        assert ts["excitation_force"].attrs["units"] == "N m"
    ts = hydraulic.datasets["timeseries"]
    assert (ts["relative_position"].attrs["units"], ts["pto_force"].attrs["units"]) == ("m", "N")
    ts = linear.datasets["timeseries"]  # the rotary damper: its stroke is the angle
    assert (ts["relative_position"].attrs["units"], ts["pto_force"].attrs["units"]) == (
        "rad",
        "N m",
    )
    bodies, stroke = hydraulic.figures["bodies_motion"]().axes
    assert (bodies.get_ylabel(), stroke.get_ylabel()) == ("position [rad]", "stroke [m]")


def test_flap_figure_shows_angle_strokes_and_pressures(hydraulic, linear):
    assert "flap_cylinders" not in linear.figures  # no cylinder on a linkage
    fig = hydraulic.figures["flap_cylinders"]()
    angle, stroke, pressure = fig.axes[:3]
    assert "rad" in angle.get_ylabel() and "[m]" in stroke.get_ylabel()
    assert "MPa" in pressure.get_ylabel()
    assert len(stroke.get_lines()) == 2 and len(pressure.get_lines()) == 4
    ts = hydraulic.datasets["timeseries"]
    np.testing.assert_array_equal(stroke.get_lines()[0].get_ydata(), ts["relative_position"])
    np.testing.assert_array_equal(
        pressure.get_lines()[0].get_ydata(), ts["pressure_a"].values / 1e6
    )


def test_bond_graph_of_each_cylinder_balances_through_the_linkage(hydraulic):
    """Every junction and TF balances; the budget's residual shows at GY alone."""
    e = hydraulic.summary["energy_balance"]
    absorbed = e["absorbed_mean_power"]
    residual = e["window_relative_residual"] * absorbed
    for name in ("cylinder_fore", "cylinder_aft"):
        bonds = bond_graph.flap_bonds(e, name)

        def balance(key, bonds=bonds):
            return sum(b.power for b in bonds if b.target == key) - sum(
                b.power for b in bonds if b.source == key
            )

        for key in ("flap", "linkage", "rod", "piston", "chambers", "accumulators", "motor"):
            assert abs(balance(key)) <= 1e-9 * absorbed, (name, key)
        assert balance("generator") == pytest.approx(residual, abs=1e-6 * absorbed)
        load = next(b for b in bonds if b.target == "load")
        assert load.power == pytest.approx(e["useful_mean_power_by_element"][f"{name}.generator"])
        into = next(b for b in bonds if b.target == "linkage").power
        assert 0.3 * absorbed < into < 0.7 * absorbed  # each of the two takes about half
    labels = bond_graph.flap_labels(hydraulic.summary["components"][0], -2.4)
    assert labels["linkage"] == "linkage ds/dθ -2.4 m/rad"
    page = "".join(_flap_bond_graphs(hydraulic.summary))
    assert page.count("<svg") == 2 and "linkage ds/dθ -2.4 m/rad" in page
    assert "linkage ds/dθ 2.4 m/rad" in page
