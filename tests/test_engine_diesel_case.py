import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from shared_reference import reference
from wearlife.cases.diesel import engine_from_config
from wearlife.cli import main
from wearlife.config import load_case
from wearlife.constants import SECONDS_PER_HOUR
from wearlife.engine.cylinder_pressure import fit_wiebe, synthetic_pressure
from wearlife.wear.running_in import worn_width_closed_form

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
KEYS = {
    "peak_pressure_kPa",
    "imep_kPa",
    "bmep_kPa",
    "brake_power_kW",
    "blowby_g_per_s",
    "min_film_thickness_um",
    "mean_friction_force_N",
    "friction_power_W",
    "gasflow_residual",
}


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("diesel") / "out"
    assert main(["run", str(CASE), "-o", str(out)]) == 0
    return out


@pytest.mark.slow
def test_summary_per_speed(run_dir):
    summary = json.loads((run_dir / "summary.json").read_text())
    table3 = {
        "1200": (8500, 1356, 244),
        "1500": (7600, 1165, 262),
        "1800": (5530, 972, 262),
        "2100": (4200, 834, 263),
    }
    assert set(summary["speeds"]) == set(table3)
    for speed, (peak, imep, power) in table3.items():
        s = summary["speeds"][speed]
        assert KEYS <= set(s)
        assert s["peak_pressure_kPa"] == pytest.approx(peak, rel=0.02)
        assert s["imep_kPa"] == pytest.approx(imep, rel=0.02)
        assert s["bmep_kPa"] == pytest.approx(0.9 * s["imep_kPa"])
        assert s["brake_power_table3_convention_kW"] == pytest.approx(power, rel=0.01)
        assert s["brake_power_kW"] == pytest.approx(power * 2 / math.pi, rel=0.01)
        assert s["gasflow_residual"] < 1e-6


@pytest.mark.slow
def test_wear_rates_fall_with_speed_at_the_same_power(run_dir):
    # seed 2 Figs. 5.7-5.8 and ch. 6: at the same power the higher the speed, the lower the
    # ring wear rate (average Table 4 coefficients at every speed, the seed's evaluation)
    summary = json.loads((run_dir / "summary.json").read_text())
    speeds = sorted(summary["speeds"], key=float)
    for key in ("steady", "mean_at_0h"):
        rates = [summary["speeds"][n]["worn_width_rate_m_per_h"][key] for n in speeds]
        assert all(b < a for a, b in itertools.pairwise(rates)), (key, rates)


@pytest.mark.slow
def test_profile_feedback_outputs(run_dir):
    """Crown height, blow-by and worn width over the hours with the worn profile fed back."""
    summary = json.loads((run_dir / "summary.json").read_text())
    with xr.open_dataset(run_dir / "wear.nc", engine="h5netcdf") as ds:
        for speed in ds["speed"].values:
            sel = ds.sel(speed=speed)
            fb = summary["speeds"][f"{speed:g}"]["feedback"]
            crown = sel["crown_height"].values
            assert crown[0] == pytest.approx(14e-6) and np.all(np.diff(crown) <= 0.0)
            assert crown[-1] < crown[0]
            width = sel["worn_width_feedback"].values
            assert width[0] == 0.0 and np.all(np.diff(width) >= 0.0)
            assert width[-1] == pytest.approx(fb["worn_width_after_hours"])
            assert fb["worn_width_after_hours_without_feedback"] == pytest.approx(
                sel["worn_width"].values[-1]
            )
            # the gap only opens: blow-by never falls as the ring wears
            assert np.all(np.diff(sel["blowby"].values) >= -1e-12)
            assert fb["blowby_g_per_s"]["after_hours"] >= fb["blowby_g_per_s"]["0h"]
            # the flattened crown carries a thicker minimum film than the new ring
            assert fb["min_film_thickness_um"]["after_hours"] > fb["min_film_thickness_um"]["0h"]
    with xr.open_dataset(run_dir / "worn_ring.nc", engine="h5netcdf") as ds:
        assert ds["film_thickness_worn"].dims == ("speed", "crank_angle")
        assert ds["film_thickness_worn"].attrs["units"] == "m"
        assert float(ds["friction_force_new"].isel(speed=0).max()) > 0.0
    for stem in ("wear_feedback", "worn_ring_cycle"):
        assert (run_dir / f"{stem}.png").stat().st_size > 1000


@pytest.mark.slow
def test_bundled_case_has_a_finite_life_at_every_speed(run_dir):
    """Continuous law with the worn face fed back: a life at every speed, and a steady rate
    after the hours no lower than the floor share of the thesis's steady rate c."""
    summary = json.loads((run_dir / "summary.json").read_text())
    for block in summary["speeds"].values():
        fb = block["feedback"]
        assert fb["wear_law"] == "continuous"
        assert fb["life_hours"] is not None and 0.0 < fb["life_hours"] < 1e6
        assert "life_not_reached" not in fb
        rates = fb["steady_rate_m_per_h"]
        assert rates["new_face"] == pytest.approx(block["worn_width_rate_m_per_h"]["steady"])
        assert rates["after_hours"] >= 0.5 * rates["new_face"]
        # bound: the running-in term is the new face's and the steady term at least phi = 0.5
        # of its new-face value, so the worn width is at least phi x the new-face one
        assert fb["worn_width_after_hours"] > 0.5 * fb["worn_width_after_hours_without_feedback"]


@pytest.mark.slow
def test_per_speed_rows_need_a_friction_work_that_falls_faster_than_gamma_rises(run_dir):
    """docs/diesel.md 3.3: Table 4's gamma rises x4 from 1200 to 2100 rpm while the measured
    steady rates fall, so the work it was fitted on falls > x4. The thesis rule's work here falls
    less (per-speed steady rates rise); the asperity-contact work of the same films falls more."""
    summary = json.loads((run_dir / "summary.json").read_text())
    fm = summary["friction_models"]
    gamma_rise = 5.2e-16 / 1.3e-16
    thesis_fall = fm["thesis"]["1200"]["wear_power_W"] / fm["thesis"]["2100"]["wear_power_W"]
    contact = fm["load_sharing"]
    contact_fall = (
        contact["1200"]["boundary_friction_power_W"] / contact["2100"]["boundary_friction_power_W"]
    )
    assert thesis_fall < gamma_rise < contact_fall


@pytest.mark.slow
def test_per_speed_trend_of_the_bundled_case(run_dir):
    """The per-speed rows on this friction work: the steady rate does not fall from 1200 to
    1500 rpm nor from 1800 to 2100 rpm (work ratio below the gamma ratio each needs)."""
    trend = json.loads((run_dir / "summary.json").read_text())["wear"]["per_speed_trend"]
    for step in trend["steps"]:
        assert step["falls"] == (step["wear_power_ratio"] > step["needed_ratio"])
    assert [s["falls"] for s in trend["steps"]] == [False, True, False]
    assert trend["falls_with_speed"] is False


@pytest.mark.slow
def test_life_interval_brackets_the_life_and_scales_the_whole_history(run_dir):
    """speeds.<rpm>.life_interval: the wear factor range covers both coefficient modes; at the
    ends the new face's closed-form history scaled by the factor reaches the limit."""
    summary = json.loads((run_dir / "summary.json").read_text())
    limit = summary["wear"]["worn_width_limit"]
    area = math.pi * summary["wear"]["ring"]["diameter"] * summary["wear"]["ring"]["thickness"]
    for block in summary["speeds"].values():
        iv = block["life_interval"]
        lo_f, hi_f = iv["factor"]
        assert lo_f < 1.0 < hi_f
        own = block["wear_after_hours"]["worn_width"]
        for width in block["model_form"]["coefficients"].values():
            assert lo_f * own <= width * (1.0 + 1e-12) and width <= hi_f * own * (1.0 + 1e-12)
        life = block["feedback"]["life_hours"]
        lo, hi = iv["hours"]
        assert lo < life < hi
        width = block["feedback"]["worn_width_after_hours"]
        assert iv["worn_width_after_hours"] == pytest.approx([lo_f * width, hi_f * width])
        for end, factor in ((lo, hi_f), (hi, lo_f)):
            t_new = end / life * block["life_hours"] * SECONDS_PER_HOUR
            history = worn_width_closed_form(
                t_new,
                alpha=block["alpha"],
                beta=block["beta"],
                gamma=block["gamma"],
                mean_wear_power=block["cycle"]["mean_wear_power"],
                mean_sliding_speed=block["cycle"]["mean_piston_speed"],
                face_area=area,
            )
            assert factor * history == pytest.approx(limit, rel=1e-6)


@pytest.mark.slow
def test_timeseries_and_figures(run_dir):
    with xr.open_dataset(run_dir / "timeseries.nc", engine="h5netcdf") as ds:
        assert ds["crank_angle"].attrs["units"] == "rad"
        assert ds["film_thickness"].dims == ("speed", "crank_angle")
        assert ds.sizes == {"speed": 4, "crank_angle": 1440}
        assert float(ds["crank_angle"].max()) < 4 * math.pi
    for stem in ("pressures", "ring_position", "film_thickness", "friction_force"):
        assert (run_dir / f"{stem}.png").stat().st_size > 1000


def test_bad_case_names_the_field_and_writes_nothing(tmp_path, capsys):
    text = CASE.read_text().replace(
        "imep = [1.356e6, 1.165e6, 0.972e6, 0.834e6]", "imep = [1.356e6, 1.165e6]"
    )
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(bad), "-o", str(out)]) == 2
    assert "pressure" in capsys.readouterr().err
    assert not out.exists()


def test_pressure_sources_are_exclusive(tmp_path, capsys):
    text = CASE.read_text().replace(
        "[pressure]", '[pressure]\ntraces = ["a.csv", "b.csv", "c.csv", "d.csv"]'
    )
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    assert main(["run", str(bad), "-o", str(tmp_path / "o")]) == 2
    assert "pressure" in capsys.readouterr().err


def test_measured_traces_drive_the_case(tmp_path):
    engine = engine_from_config(load_case(CASE).config)
    comb = fit_wiebe(engine.crank, peak_pressure=7.6e6, imep_target=1.165e6).combustion
    deg = np.arange(0.0, 720.0, 0.5)
    p = synthetic_pressure(np.radians(deg), engine.crank, comb)
    rows = "\n".join(f"{d},{q / 1e5:.8f}" for d, q in zip(deg, p, strict=True))
    (tmp_path / "p1500.csv").write_text("crank_angle_deg,pressure_bar\n" + rows + "\n")
    text = CASE.read_text()
    start, end = text.index("[pressure]"), text.index("[temperatures]")
    text = text[:start] + '[pressure]\ntraces = ["p1500.csv"]\n\n' + text[end:]
    text = text.replace("speeds_rpm = [1200, 1500, 1800, 2100]", "speeds_rpm = [1500]")
    text = text.replace("power = [244e3, 262e3, 262e3, 263e3]", "power = [262e3]")
    case = tmp_path / "traced.toml"
    case.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())["speeds"]["1500"]
    assert s["imep_kPa"] == pytest.approx(1165, rel=0.01)
    assert s["peak_pressure_kPa"] == pytest.approx(7600, rel=0.01)


# -- every tabulated constant converted to SI once, and physically plausible ---------------
# Seed 2 Table 1 as printed (non-SI units), for the conversion check.
TABLE1 = {
    "gap_areas_mm2": (0.277, 0.245, 0.865),
    "volumes_mm3": (4180 + 952, 689 + 721),
    "temperatures_C": {
        "cylinder_gas": 326,
        "second_land": 191,
        "third_land": 149,
        "crankcase": 121,
    },
    "liner_C": (159, 124, 113),
}


def test_example_constants_are_table1_in_si():
    cfg = load_case(CASE).config
    assert cfg.ring_pack.gap_areas == pytest.approx([a * 1e-6 for a in TABLE1["gap_areas_mm2"]])
    assert cfg.ring_pack.volumes == pytest.approx([v * 1e-9 for v in TABLE1["volumes_mm3"]])
    for key, celsius in TABLE1["temperatures_C"].items():
        assert getattr(cfg.temperatures, key) == pytest.approx(celsius + 273.15)
    assert cfg.temperatures.liner == pytest.approx([t + 273.15 for t in TABLE1["liner_C"]])


def test_example_constants_are_physically_plausible():
    cfg = load_case(CASE).config
    e, r, rp = cfg.engine, cfg.fire_ring, cfg.ring_pack
    # ring lies on the piston, below the crown, above the skirt; the "29.8 m" of the OCR is mm
    assert 5e-3 < r.location_below_crown < 0.157 / 2
    # ring mass ~ its volume x cast-iron density 7200 kg/m^3 (within a factor 1.5)
    volume = math.pi * e.bore * r.radial_width * r.height
    assert 1 / 1.5 < r.mass / (7200 * volume) < 1.5
    # side clearance a few percent of the ring height; crown drop micrometres
    assert 0.01 < r.side_clearance / r.height < 0.2
    assert 1e-6 < r.crown_height < 50e-6
    assert 0.05e-6 < r.roughness < 1e-6 and 0.05e-6 < cfg.lubrication.bore_roughness < 1e-6
    # gap areas: a fraction of a mm^2; land volume = circumference x land height x clearance
    assert all(0.01e-6 < a < 5e-6 for a in rp.gap_areas)
    land_height = 47.4e-3 - 29.8e-3 - r.height
    clearance = 4180e-9 / (math.pi * e.bore * land_height)
    assert 0.1e-3 < clearance < 1.5e-3
    # temperatures of a warm Diesel piston, 330-700 K, lands cooler down the piston
    t = cfg.temperatures
    assert 330 < t.crankcase < t.third_land < t.second_land < 700
    # displacement 12.7 L, mean piston speed of a heavy-duty Diesel at 2100 rpm below 13 m/s
    assert e.cylinders * math.pi / 4 * e.bore**2 * e.stroke == pytest.approx(12.7e-3, rel=5e-3)
    assert 2 * e.stroke * max(e.speeds_rpm) / 60 < 13.0
    # peak pressures of 4-9 MPa and IMEP of 0.8-1.4 MPa are Diesel values (Table 3 in kPa)
    assert all(3e6 < p < 2e7 for p in cfg.pressure.peak_pressure)
    assert all(5e5 < p < 3e6 for p in cfg.pressure.imep)


def test_reference_file_agrees_with_the_example_when_present():
    data = reference("diesel_12l.toml")
    cfg = load_case(CASE).config
    assert cfg.fire_ring.location_below_crown == data["rings"]["upper"]["location_below_crown"]
    assert [p / 1e3 for p in cfg.pressure.peak_pressure] == pytest.approx(
        data["published_results"]["table3"]["peak_pressure_kPa"]
    )
