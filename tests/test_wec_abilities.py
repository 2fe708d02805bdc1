"""New abilities of the WEC cases: BEM-file bodies, regular waves, still water, free decay.

* free decay from 1 m in still water, no PTO: the period is 2 pi / omega_n with
  omega_n^2 (M + A(omega_n)) = C (within 1 %), for the shipped hemisphere table and for the
  WAMIT sphere file (``tests/data/sphere_wamit.out``, the IEA OES Task 10 sphere, r = 5 m);
* a regular wave on the file-defined body reaches the frequency-domain RAO amplitude
  |X(omega) H/2| / |C - omega^2 (M + A) + i omega (B + c)| within 1 %;
* the same body from the file in the ``wec`` kind (hydraulic PTO) runs with a closed budget.
"""

import copy
import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case
from wearlife.config import parse_case
from wearlife.errors import InputError
from wearlife.hydro.dataset import heave_coefficients
from wearlife.hydro.load import load_hydrodynamics

ROOT = Path(__file__).resolve().parents[1]
SPHERE = ROOT / "tests" / "data" / "sphere_wamit.out"
LINEAR = tomllib.loads((ROOT / "examples" / "wec_linear.toml").read_text())
WEC = tomllib.loads((ROOT / "src" / "wearlife" / "data" / "wec_sphere.toml").read_text())


def _case(base, tmp_path, *, sea, buoy=None, pto=None, solver=None, drop=("wear",)):
    data = copy.deepcopy(base)
    for name in drop:
        data.pop(name, None)
    data["sea_state"] = sea
    if "hydrodynamics" in (buoy or {}):  # a file body declares no hemisphere radius
        data["buoy"].pop("radius", None)
    data["buoy"].update(buoy or {})
    if pto is not None:
        data["pto"].update(pto)
    data["solver"].update(solver or {})
    data.pop("long_term", None)
    data.pop("reliability", None)
    return parse_case(data, tmp_path / "case.toml")


def _run(loaded):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return run_case(loaded)


def _coefficients(source):
    if source == "table":
        from wearlife.hydro.coefficients import hemisphere

        return hemisphere(5.0), 2.0 / 3.0 * math.pi * 125.0 * 1025.0
    ds = load_hydrodynamics(SPHERE)
    return heave_coefficients(ds, "Heave"), float(ds["mass"].values[0])


@pytest.mark.parametrize("source", ["table", "file"])
def test_free_decay_period_from_added_mass_at_natural_frequency(tmp_path, source):
    coeffs, mass = _coefficients(source)
    omega_n = 1.0
    for _ in range(60):  # omega_n^2 (M + A(omega_n)) = C by fixed point
        a, _, _ = coeffs.at(np.array([omega_n]))
        omega_n = math.sqrt(coeffs.stiffness / (mass + a[0]))
    buoy = {"initial_position": 1.0}
    if source == "file":
        buoy["hydrodynamics"] = "sphere_wamit.out"
        (tmp_path / "sphere_wamit.out").write_bytes(SPHERE.read_bytes())
    loaded = _case(
        LINEAR,
        tmp_path,
        sea={"kind": "still_water", "duration": 40.0},
        buoy=buoy,
        pto={"damping": 0.0},
        solver={"dt": 0.005, "output_dt": 0.005},
    )
    res = _run(loaded)
    assert res.summary["hydro"]["mass"] == pytest.approx(mass)
    ts = res.datasets["timeseries"]
    t, x = ts["time"].values, ts["position"].values
    assert x[0] == 1.0
    idx = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0][:4]  # upward zero crossings
    t_cross = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    assert float(np.mean(np.diff(t_cross))) == pytest.approx(2 * math.pi / omega_n, rel=0.01)


def test_regular_wave_on_file_body_reaches_frequency_domain_rao(tmp_path):
    coeffs, mass = _coefficients("file")
    height, period, damping = 1.0, 8.0, 2e5
    omega = 2 * math.pi / period
    a, b, f = coeffs.at(np.array([omega]))
    impedance = coeffs.stiffness - omega**2 * (mass + a[0]) + 1j * omega * (b[0] + damping)
    rao = abs(f[0]) * height / 2 / abs(impedance)
    sea = {"kind": "regular", "height": height, "period": period, "ramp": 20.0, "duration": 200.0}
    loaded = _case(
        LINEAR, tmp_path, sea=sea, buoy={"hydrodynamics": str(SPHERE)}, pto={"damping": damping}
    )
    ts = _run(loaded).datasets["timeseries"]
    t, x = ts["time"].values, ts["position"].values
    sel = t > t[-1] - 8 * period
    design = np.column_stack([np.cos(omega * t[sel]), np.sin(omega * t[sel]), np.ones(sel.sum())])
    c, s, _ = np.linalg.lstsq(design, x[sel], rcond=None)[0]
    assert math.hypot(c, s) == pytest.approx(rao, rel=0.01)
    # the ramp: the excitation grows from zero
    assert abs(ts["excitation_force"].values[0]) < 1e-9


def test_wec_kind_runs_a_file_body_with_closed_budget(tmp_path):
    sea = {
        "kind": "regular",
        "height": 1.0,
        "period": 8.0,
        "ramp": 20.0,
        "duration": 100.0,
        "stats_window": [40.0, 100.0],
    }
    data = copy.deepcopy(WEC)
    data["sea_state"] = sea
    data["buoy"] = {"hydrodynamics": str(SPHERE)}
    data["analysis"] = {"fit_interval": 20.0}
    data.pop("long_term")
    data.pop("reliability")
    data.pop("control")  # its rules are for irregular seas
    res = _run(parse_case(data, tmp_path / "case.toml"))
    assert abs(res.summary["energy"]["balance_residual"]) < 0.01
    assert res.summary["hydro"]["mass"] == pytest.approx(268267.1, rel=1e-6)
    assert res.summary["hydro"]["radius"] is None


@pytest.mark.parametrize(
    ("sea", "buoy", "field"),
    [
        ({"kind": "regular", "period": 8.0}, {}, "sea_state"),
        ({"kind": "irregular"}, {}, "sea_state"),
        ({"kind": "still_water"}, {"body": "sphere"}, "buoy"),
        ({"kind": "still_water"}, {"hydrodynamics": "missing.out"}, "buoy.hydrodynamics"),
    ],
)
def test_bad_sea_or_body_names_the_field(tmp_path, sea, buoy, field):
    with pytest.raises(InputError) as err:
        loaded = _case(LINEAR, tmp_path, sea=sea, buoy=buoy)
        _run(loaded)
    assert str(err.value.field).startswith(field)
