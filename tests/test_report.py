"""`wearlife report`: the bond graph balances at every junction; the page is self-contained and
renders in a real browser (headless Chromium) without console errors and not blank."""

import json
import re
import shutil
import subprocess

import numpy as np
import pytest
from matplotlib.image import imread

from short_cases import EXAMPLES, short_case
from wearlife.cli import main
from wearlife.report import bond_graph
from wearlife.report.page import build_report


@pytest.fixture(scope="module")
def wec_run(tmp_path_factory):
    """A short bundled `wec` run written to a folder (150 s of statistics)."""
    tmp = tmp_path_factory.mktemp("wec")
    out = tmp / "run"
    assert main(["run", str(short_case(EXAMPLES / "wec_sphere.toml", tmp)), "-o", str(out)]) == 0
    return out


def _junction_balance(bonds, key):
    """Power into junction ``key`` minus power out of it [W]."""
    inflow = sum(b.power for b in bonds if b.target == key)
    outflow = sum(b.power for b in bonds if b.source == key)
    return inflow - outflow


def test_bond_powers_balance_and_end_in_the_generator(wec_run):
    energy = json.loads((wec_run / "summary.json").read_text())["energy"]
    bonds = bond_graph.bonds_from_energy(energy)
    absorbed = energy["absorbed_mean_power"]
    # every junction and the power-conserving TF elements balance exactly; GY hands on what the
    # budget says the generator received, so the budget's residual shows up at GY only
    for key in ("buoy", "piston", "chambers", "accumulators", "motor", "shaft"):
        assert abs(_junction_balance(bonds, key)) <= 1e-9 * absorbed, key
    residual = _junction_balance(bonds, "generator")
    assert abs(residual) <= 2e-3 * absorbed
    assert residual == pytest.approx(energy["balance_residual"] * absorbed, abs=1e-6 * absorbed)
    # the first bond is the absorbed wave power, the last the generator's
    into_buoy = next(b for b in bonds if b.source == "waves")
    assert into_buoy.power == absorbed
    into_load = next(b for b in bonds if b.target == "load")
    assert into_load.power == energy["generator_mean_power"]
    # one side bond per element of the budget
    sides = {k for k, *_ in bond_graph.SIDES}
    assert len([b for b in bonds if b.target in sides]) == len(sides)


def test_report_page_is_self_contained(wec_run, tmp_path):
    target = tmp_path / "report.html"
    assert main(["report", str(wec_run), "-o", str(target)]) == 0
    html = target.read_text()
    pngs = sorted(p.stem for p in wec_run.glob("*.png"))
    # every figure of the folder plus the energy budget, all embedded
    assert html.count("data:image/png;base64,") == len(pngs) + 1
    assert not re.search(r"(src|href)=\"(https?:|//|file:)", html)
    for symbol in (">Se<", ">I:C<", ">TF<", ">GY<", ">0<", ">1<", ">R<", ">C<"):
        assert symbol in html
    assert "seal friction" in html and "check valves" in html
    # refuses to overwrite without --overwrite, and a folder that is no result folder
    assert main(["report", str(wec_run), "-o", str(target)]) == 2
    assert main(["report", str(tmp_path / "nothing"), "-o", str(tmp_path / "x.html")]) == 2
    assert not (tmp_path / "x.html").exists()


def test_report_of_a_sweep_folder(tmp_path):
    """A sweep folder gets its figures and summary tables (no bond graph: not a run)."""
    out = tmp_path / "sweep"
    (out / "states").mkdir(parents=True)
    (out / "summary.json").write_text(
        json.dumps({"case": {"kind": "wec", "name": "s"}, "sweep": {}, "long_term": {"x": 1.0}})
    )
    html = build_report(out)
    assert "wearlife sweep" in html and "long_term.x" in html and "<svg" not in html


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-logging=stderr",
    "--v=0",
)


@pytest.mark.slow  # a browser start (about 10 s); the page's content is checked fast above
@pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (.ci/run installs it)")
def test_report_renders_in_chromium(wec_run, tmp_path):
    page = tmp_path / "report.html"
    page.write_text(build_report(wec_run))
    shot = tmp_path / "shot.png"
    common = [CHROMIUM, *FLAGS, f"--user-data-dir={tmp_path / 'profile'}"]
    run = subprocess.run(
        [*common, "--window-size=1200,1600", f"--screenshot={shot}", page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert shot.is_file(), run.stderr[-2000:]
    pixels = imread(shot)[..., :3]
    # not blank: many distinct colours (text, figures, the bond graph), not one background
    assert np.std(pixels) > 0.05
    assert len(np.unique(pixels.reshape(-1, 3).round(2), axis=0)) > 50
    dom = subprocess.run(
        [*common, "--virtual-time-budget=5000", "--dump-dom", page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
    )
    console = [line for line in dom.stderr.splitlines() if "CONSOLE" in line]
    assert not console, console
    # the page's own check found every image decoded
    match = re.search(r'data-images-ok="(\d+)"', dom.stdout)
    assert match, dom.stderr[-2000:]
    assert int(match.group(1)) == len(list(wec_run.glob("*.png"))) + 1


def test_report_tables_carry_units_and_no_empty_rows_and_captions_say_what_is_shown(wec_run):
    html = build_report(wec_run)
    rows = re.findall(r"<tr><td>([^<]+)</td><td>([^<]*)</td><td>([^<]*)</td></tr>", html)
    assert rows and all(value != "None" for _, value, _ in rows)
    units = dict((key, unit) for key, _, unit in rows)
    assert units["life.hours"] == "h" and units["life.allowed_wear"] == "m"
    assert units["statistics.normal_force.mean"] == "N"
    captions = re.findall(r"<figcaption>([^<]+)</figcaption>", html)
    stems = {p.stem.replace("_", " ") for p in wec_run.glob("*.png")}
    assert len(captions) == len(stems) + 1 and not stems & set(captions)


def test_energy_budget_bars_carry_their_numbers(wec_run):
    from wearlife.report.page import energy_figure

    energy = json.loads((wec_run / "summary.json").read_text())["energy"]
    ax = energy_figure(energy).axes[0]
    labels = [t.get_text() for t in ax.texts]
    assert len(labels) == len(ax.patches) and all(label.endswith(" W") for label in labels)
    generator = float(labels[0].removesuffix(" W").replace(",", ""))
    assert generator == pytest.approx(energy["generator_mean_power"], abs=0.5)
