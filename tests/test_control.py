"""Sea-state control rules: latching hold, (Hs, Tp) table, stroke-limiting damping."""

import math

import numpy as np
import pytest
from scipy import integrate

from wearlife.control.latching_hold import calibrate_latching_scale, latching_hold
from wearlife.control.settings_table import SettingsTable
from wearlife.control.stroke_limit import (
    heave_rao,
    stroke_estimate,
    stroke_limited_damping,
)
from wearlife.errors import InputError
from wearlife.hydro.coefficients import hemisphere
from wearlife.waves.spectra import jonswap

R, MASS = 5.0, 2.7e5
COEFFS = hemisphere(R)
OMEGA = np.linspace(0.25, 2.25, 401)


def test_latching_hold_rule_regular_wave_value_and_monotonic():
    tn = 4.37
    assert latching_hold(10.0, tn) == pytest.approx((10.0 - tn) / 2)
    assert latching_hold(3.0, tn) == 0.0  # wave shorter than the natural period: no latch
    holds = [latching_hold(t, tn, scale=0.3, maximum=2.0) for t in np.linspace(3, 20, 40)]
    assert np.all(np.diff(holds) >= 0.0)
    assert max(holds) == 2.0


def test_latching_scale_calibration_reproduces_the_tuned_hold():
    kappa = calibrate_latching_scale(1.1, 11.66, 4.37)
    assert latching_hold(11.66, 4.37, scale=kappa) == pytest.approx(1.1)
    with pytest.raises(InputError, match="natural period"):
        calibrate_latching_scale(1.1, 4.0, 4.37)


def _table():
    hs = np.array([0.5, 1.5, 3.0, 5.0])
    tp = np.array([5.0, 8.0, 12.0])
    rng = np.random.default_rng(3)
    return SettingsTable(
        hs=hs,
        tp=tp,
        settings={
            "pto_damping": rng.uniform(1e5, 1e6, (4, 3)),
            "affine": 2.0
            + 3.0 * hs[:, None]
            - 0.5 * tp[None, :]
            + 0.25 * hs[:, None] * tp[None, :],
        },
    )


def test_table_exact_at_nodes():
    table = _table()
    for i, hs in enumerate(table.hs):
        for j, tp in enumerate(table.tp):
            got = table.lookup(hs, tp)
            assert got["pto_damping"] == table.settings["pto_damping"][i, j]
            assert got["affine"] == pytest.approx(table.settings["affine"][i, j], rel=1e-14)


def test_table_bilinear_is_exact_for_bilinear_settings():
    table = _table()
    for hs, tp in ((0.7, 5.3), (2.2, 9.9), (4.99, 11.5)):
        assert table.lookup(hs, tp)["affine"] == pytest.approx(
            2.0 + 3.0 * hs - 0.5 * tp + 0.25 * hs * tp, rel=1e-13
        )


@pytest.mark.parametrize(("hs", "tp", "field"), [(0.4, 6.0, "Hs"), (2.0, 12.5, "Tp")])
def test_table_outside_is_a_clear_error(hs, tp, field):
    with pytest.raises(InputError, match=f"^{field} = .*inside the control table"):
        _table().lookup(hs, tp)


def test_table_rejects_bad_shapes():
    with pytest.raises(InputError, match="increasing"):
        SettingsTable(hs=[1.0, 1.0], tp=[5.0, 6.0], settings={"x": np.zeros((2, 2))})
    with pytest.raises(InputError, match="shape"):
        SettingsTable(hs=[1.0, 2.0], tp=[5.0, 6.0], settings={"x": np.zeros((2, 3))})


def test_stroke_estimate_matches_adaptive_quadrature():
    """Trapezoid on the state's grid vs adaptive quad of |X/a|^2 S on the interpolated table."""
    hs, tp, b = 3.0, 9.0, 2e5
    density = jonswap(OMEGA, hs, tp)

    def integrand(w):
        return (
            abs(heave_rao(COEFFS, MASS, b, np.array([w]))[0]) ** 2
            * jonswap(np.array([w]), hs, tp)[0]
        )

    nodes = COEFFS.omega[(COEFFS.omega > OMEGA[0]) & (COEFFS.omega < OMEGA[-1])]
    # the table is interpolated linearly: integrate piecewise between its nodes
    var = integrate.quad(integrand, OMEGA[0], OMEGA[-1], points=nodes, limit=1000, epsrel=1e-9)[0]
    assert stroke_estimate(COEFFS, MASS, b, OMEGA, density) == pytest.approx(
        2 * math.sqrt(var), rel=2e-3
    )


@pytest.mark.slow
def test_stroke_estimate_matches_random_phase_time_series():
    """Std of a synthesised linear response (sum of harmonics) vs the spectral sigma."""
    hs, tp, b = 2.0, 10.0, 3e5
    w = np.linspace(0.25, 2.25, 2001)
    dw = w[1] - w[0]
    density = jonswap(w, hs, tp)
    rao = heave_rao(COEFFS, MASS, b, w)
    rng = np.random.default_rng(14)
    phase = rng.uniform(0, 2 * np.pi, w.size)
    amp = np.sqrt(2 * density * dw)
    t = np.arange(0.0, 2 * np.pi / dw, 0.25)
    x = np.real(np.exp(1j * np.outer(t, w)) @ (amp * rao * np.exp(1j * phase)))
    sigma = stroke_estimate(COEFFS, MASS, b, w, density, peak_factor=1.0)
    assert np.std(x) == pytest.approx(sigma, rel=0.02)


def test_stroke_decreases_with_damping():
    density = jonswap(OMEGA, 4.0, 10.0)
    strokes = [stroke_estimate(COEFFS, MASS, b, OMEGA, density) for b in np.geomspace(1e4, 1e7, 12)]
    assert np.all(np.diff(strokes) < 0.0)


def test_stroke_rule_keeps_small_states_and_raises_large_ones_monotonically():
    b0 = 1e5
    damping = []
    for hs in (0.5, 1.5, 3.0, 4.5, 6.0):
        density = jonswap(OMEGA, hs, 10.0)
        res = stroke_limited_damping(COEFFS, MASS, b0, OMEGA, density, half_stroke=3.0, margin=0.8)
        assert res.feasible
        assert res.stroke <= res.target * (1 + 1e-8)
        if res.raised:
            assert res.stroke == pytest.approx(res.target, rel=1e-6)
        else:
            assert res.damping == b0
        damping.append(res.damping)
    assert damping[0] == b0 and damping[-1] > b0
    assert np.all(np.diff(damping) >= 0.0)


def test_stroke_rule_reports_infeasible_cap():
    density = jonswap(OMEGA, 8.0, 10.0)
    res = stroke_limited_damping(
        COEFFS, MASS, 1e5, OMEGA, density, half_stroke=0.5, max_damping=2e5
    )
    assert not res.feasible and res.damping == 2e5 and res.stroke > res.target
