"""Radiation fits of real BEM files, and a free decay against a direct convolution solution.

* every fit of the shipped files (the WAMIT sphere, the WAMIT RM3 float, every heave pair of
  the WAMIT RM3) is, with the automatic order, within 3 % in the frequency domain and 5 % in
  the time domain (:func:`wearlife.hydro.state_space.fit_kernel`);
* the IEA OES Task 10 sphere of ``tests/data/sphere_wamit.out`` released from 1 m in still
  water with no PTO (``wec_linear``, dt 0.005 s) follows, within 3 % at every extremum up to
  20 s, the solution of Cummins' equation
  (M + A_inf) x'' + int_0^t K(t - tau) x'(tau) dtau + C x = 0 integrated directly with the
  kernel K(t) = (2 / pi) int B cos(omega t) d omega of the file's whole B(omega) table (Yang,
  Hals & Moan eq. 2): no state space;
* fits beyond the bounds are warned about and refused (one line naming the setting).
"""

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from wearlife.cases import run_case
from wearlife.cli import main
from wearlife.config import parse_case
from wearlife.errors import InputError
from wearlife.hydro.buoy import file_fit
from wearlife.hydro.dataset import heave_coefficients, select_dofs, with_ogilvie_added_mass_inf
from wearlife.hydro.fit_quality import RadiationFitWarning, check_fits
from wearlife.hydro.load import load_hydrodynamics
from wearlife.hydro.retardation import retardation_function
from wearlife.hydro.state_space import fit_radiation_mimo

DATA = Path(__file__).resolve().parent / "data"
SPHERE = DATA / "sphere_wamit.out"
RM3 = DATA / "rm3_wamit.out"


@pytest.mark.parametrize(("path", "body"), [(SPHERE, None), (RM3, "float")])
def test_file_fit_within_targets(path, body):
    ds = load_hydrodynamics(path, body=body)
    fit = file_fit(heave_coefficients(ds, "Heave"))
    assert fit.frequency_error <= 0.03
    assert fit.time_error <= 0.05


def test_rm3_pairs_within_targets_auto_order():
    ds = select_dofs(load_hydrodynamics(RM3), ["float__Heave", "spar__Heave"])
    fit = fit_radiation_mimo(ds, "auto")
    assert len(fit.pairs) == 4
    for one in fit.fits:
        assert one.frequency_error <= 0.03
        assert one.time_error <= 0.05


def _convolution_decay(mass, a_inf, stiffness, omega, damping, x0, dt, duration):
    """Cummins' equation by the trapezoidal rule, the memory integral summed directly."""
    n = round(duration / dt)
    t = np.arange(n + 1) * dt
    kernel = retardation_function(omega, damping, t)
    inertia = mass + a_inf
    x, v = np.zeros(n + 1), np.zeros(n + 1)
    x[0] = x0
    force = np.zeros(n + 1)  # memory force at each step
    for k in range(n):
        # trapezoid: F_{k+1} = dt (0.5 K_{k+1} v_0 + sum_{1..k} K_{k+1-m} v_m + 0.5 K_0 v_{k+1})
        known = dt * (0.5 * kernel[k + 1] * v[0] + kernel[k:0:-1] @ v[1 : k + 1])
        # inertia (v' - v) / dt = -0.5 (C x + F + C x' + F'), x' = x + dt / 2 (v + v')
        lhs = inertia / dt + 0.5 * (0.5 * stiffness * dt + 0.5 * dt * kernel[0])
        rhs = (
            inertia / dt * v[k]
            - 0.5 * (stiffness * x[k] + force[k])
            - 0.5 * (stiffness * (x[k] + 0.5 * dt * v[k]) + known)
        )
        v[k + 1] = rhs / lhs
        x[k + 1] = x[k] + 0.5 * dt * (v[k] + v[k + 1])
        force[k + 1] = known + dt * 0.5 * kernel[0] * v[k + 1]
    return t, x


def _extrema(t, x):
    """Times and values of the local extrema (parabola through the three nearest samples)."""
    k = np.nonzero((np.diff(np.sign(np.diff(x)))) != 0)[0] + 1
    y0, y1, y2 = x[k - 1], x[k], x[k + 1]
    shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    return t[k] + shift * (t[1] - t[0]), y1 - 0.25 * (y0 - y2) * shift


def test_free_decay_of_the_wamit_sphere_follows_the_convolution_solution(tmp_path):
    ds = load_hydrodynamics(SPHERE)
    coeffs = heave_coefficients(ds, "Heave")
    mass = float(ds["mass"].values[0])
    dt, duration = 0.005, 20.0
    case = {
        "case": {"kind": "wec_linear", "name": "sphere free decay"},
        "buoy": {"hydrodynamics": str(SPHERE), "initial_position": 1.0},
        "pto": {"damping": 0.0},
        "sea_state": {"kind": "still_water", "duration": duration},
        "solver": {"dt": dt, "output_dt": dt},
    }
    with warnings.catch_warnings():
        warnings.simplefilter("error", RadiationFitWarning)
        res = run_case(parse_case(case, tmp_path / "case.toml"))
    ts = res.datasets["timeseries"]
    t_ss, x_ss = _extrema(ts["time"].values, ts["position"].values)
    t_ref, x_ref = _extrema(
        *_convolution_decay(
            mass,
            coeffs.added_mass_inf,
            coeffs.stiffness,
            coeffs.omega,
            coeffs.damping,
            1.0,
            dt,
            duration,
        )
    )
    n = min(t_ss.size, t_ref.size)
    assert n >= 8
    assert np.max(np.abs(t_ss[:n] - t_ref[:n])) < 0.02
    assert np.max(np.abs(x_ss[:n] / x_ref[:n] - 1.0)) < 0.03
    print("extrema", np.round(t_ref[:n], 3), np.round(100 * (x_ss[:n] / x_ref[:n] - 1), 2))


def test_poor_fit_is_warned_then_refused():
    ds = load_hydrodynamics(RM3, body="float")
    coeffs = heave_coefficients(ds, "Heave")
    good = file_fit(coeffs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_fits([("float", good)], accept=False)
    poor = file_fit(coeffs, order=2)  # about 15 % / 20 %
    assert poor.frequency_error > 0.10
    with pytest.raises(InputError, match=r"hydrodynamics.accept_poor_fit = False: .*order 2"):
        check_fits([("float", poor)], accept=False)
    with pytest.warns(RadiationFitWarning, match="order 2"):
        check_fits([("float", poor)], accept=True)
    assert math.isfinite(poor.time_error)


ROOT = Path(__file__).resolve().parents[1]
SPHERE_CASE = f"""
[case]
kind = "wec_linear"
name = "WAMIT sphere"

[buoy]
hydrodynamics = "{SPHERE}"

[sea_state]
kind = "still_water"
duration = 1.0
"""
RM3_CASE = (ROOT / "examples" / "rm3_linear.toml").read_text()
RM3_CASE = RM3_CASE.replace("../src/wearlife", str(ROOT / "src" / "wearlife"))
ONE_BODY = RM3_CASE[: RM3_CASE.index('[[bodies]]\nname = "spar"')] + RM3_CASE[
    RM3_CASE.index("[water]") :
].replace('between = ["float", "spar"]', 'between = ["float", "fixed"]')


@pytest.mark.parametrize(
    ("text", "field"),
    [
        (SPHERE_CASE + "[solver]\nradiation_order = 1\n", "solver.radiation_order"),
        (SPHERE_CASE + '[solver]\nradiation_order = "best"\n', "solver.radiation_order"),
        (SPHERE_CASE + "[hydrodynamics]\nfit_omega_max = -1.0\n", "hydrodynamics.fit_omega_max"),
        (SPHERE_CASE + "[hydrodynamics]\nfit_omega_max = 0.3\n", "omega_max"),
        (SPHERE_CASE + "[hydrodynamics]\ncoupling = false\n", "hydrodynamics.coupling"),
        (SPHERE_CASE.replace("[buoy]\n", "[buoy]\nradius = 5.0\n"), "buoy"),
        (
            SPHERE_CASE.replace('hydrodynamics = "', '# "').replace("[buoy]\n", "[buoy]\n")
            + "[hydrodynamics]\nfit_omega_max = 2.0\n",
            "hydrodynamics.fit_omega_max",
        ),
        (SPHERE_CASE + "[solver]\nradiation_order = 2\n", "hydrodynamics.accept_poor_fit"),
        (ONE_BODY + "\n[hydrodynamics]\ncoupling = false\n", "hydrodynamics.coupling"),
    ],
)
def test_bad_fit_settings_exit_2_with_one_line(tmp_path, capsys, text, field):
    case = tmp_path / "case.toml"
    case.write_text(text)
    out = tmp_path / "out"
    assert main(["run", str(case), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert field in err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_ogilvie_added_mass_inf_makes_the_spar_surge_kernel_fittable():
    """The file's A(inf) of the RM3 spar in surge is not consistent with its A(omega) and
    B(omega): no stable causal fit reaches it (errors near 100 %); Ogilvie's A(inf) from the
    same data is, and the fit meets the 5 % / 5 % bounds."""
    ds = select_dofs(load_hydrodynamics(RM3, rho=1000.0), ["spar__Surge"])
    consistent = with_ogilvie_added_mass_inf(ds)
    assert "Ogilvie" in consistent["added_mass_inf"].attrs["source"]
    (file_fit_,) = fit_radiation_mimo(ds, "auto").fits
    (ogilvie_fit,) = fit_radiation_mimo(consistent, "auto").fits
    assert file_fit_.frequency_error > 0.5
    assert ogilvie_fit.frequency_error < 0.05
    assert ogilvie_fit.time_error < 0.05
