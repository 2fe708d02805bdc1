"""RII measurement (seed 2, appendix A) against independent physics and hand computations.

Decay law from the half-life, the activity-nuclei relation against known specific activities
(226Ra: the curie's own origin; 7Be), the corrected eq. (A.4) (nuclei count independent of the
branching ratio), counting time and the detectable wear solved here from eq. (A.14) directly.
"""

import json
import math

import pytest
from scipy import optimize

from wearlife.cli import main
from wearlife.constants import MICROCURIE
from wearlife.errors import InputError
from wearlife.measurement import rii

YEAR = 365.25 * 86400.0  # Julian year [s]
AVOGADRO = 6.02214076e23  # [1/mol], exact (SI 2019)
NA22_HALF_LIFE = 2.6019 * YEAR  # 22Na [s]
NA22_GAMMA = 0.99940  # 1274.5 keV gammas per decay
BE7_HALF_LIFE = 53.22 * 86400.0  # 7Be [s]
BE7_GAMMA = 0.1044  # 477.6 keV gammas per decay


@pytest.mark.parametrize("half_life", [60.0, BE7_HALF_LIFE, NA22_HALF_LIFE])
def test_decay_law_halves_in_one_half_life(half_life):
    # N(t) = N0 exp(-lambda t) (A.1): one half-life leaves 1/2, three leave 1/8, and the mean
    # life 1/lambda is t_half / ln 2 = 1.4427 t_half
    lam = rii.decay_constant(half_life)
    assert math.exp(-lam * half_life) == pytest.approx(0.5, rel=1e-12)
    assert math.exp(-lam * 3.0 * half_life) == pytest.approx(0.125, rel=1e-12)
    assert 1.0 / lam == pytest.approx(1.4426950 * half_life, rel=1e-7)


def test_nuclei_of_one_curie_of_radium_weigh_one_gram():
    # 226Ra (t_half 1600 y, 226.0254 g/mol) has a specific activity of 0.988 Ci/g (the curie
    # was defined as the activity of 1 g of radium): the nuclei for that activity are 1 g's worth
    n = rii.particles_to_implant(0.988 * 3.7e10, 1600.0 * YEAR)
    assert n == pytest.approx(AVOGADRO / 226.0254, rel=1e-3)


def test_nuclei_of_beryllium_7_against_its_specific_activity():
    # 7Be (7.01693 g/mol): specific activity lambda N_A / M = 1.29e16 Bq/g (3.5e5 Ci/g); 1 uCi
    # is therefore 3.7e4 / 1.294e16 g = 2.86e-12 g = 2.45e11 nuclei (issue 16: not 2.56e10)
    lam = math.log(2.0) / BE7_HALF_LIFE
    specific = lam * AVOGADRO / 7.01693  # [Bq/g], from the atomic mass
    assert specific == pytest.approx(3.5e5 * 3.7e10, rel=0.02)
    n = rii.particles_to_implant(MICROCURIE, BE7_HALF_LIFE)
    assert n == pytest.approx(MICROCURIE / specific * AVOGADRO / 7.01693, rel=1e-9)
    assert n == pytest.approx(2.455e11, rel=1e-3)


@pytest.mark.parametrize("y", [1.0, NA22_GAMMA, BE7_GAMMA, 0.01])
def test_nuclei_count_is_independent_of_the_branching_ratio(y, capsys):
    # the activity of N nuclei is lambda N whatever share y of decays gives the counted gamma
    hl = BE7_HALF_LIFE
    args = ["rii", "particles", "--activity-uci", "1", "--half-life-s", str(hl), "--json"]
    assert main([*args, "--branching-ratio", str(y)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["particles"] == pytest.approx(MICROCURIE * hl / math.log(2.0), rel=1e-12)
    # the seed's printed eq. (A.4) is reported beside it: y times fewer nuclei
    assert out["particles_as_printed_a4"] == pytest.approx(y * out["particles"], rel=1e-12)
    # the count rate of those nuclei is y times the activity (A.3, A.5 with eps = 1)
    rate = rii.mean_count_rate(out["particles"] * rii.decay_constant(hl), y, 1.0)
    assert rate == pytest.approx(y * MICROCURIE, rel=1e-12)


def test_cli_beryllium_7_gives_2_45e11(capsys):
    args = ["rii", "particles", "--activity-uci", "1", "--half-life-s", str(BE7_HALF_LIFE)]
    assert main([*args, "--branching-ratio", str(BE7_GAMMA)]) == 0
    text = capsys.readouterr().out
    assert "2.455e+11 particles" in text
    assert "2.563e+10" in text  # the printed formula, named as such


def test_count_time_constant_is_2_70_with_exponent_minus_5():
    # eq. (A.6): t_d = C_d / C_m with C_m = eps y A; by hand, 1e4 counts at 1 uCi (3.7e4 Bq),
    # y = 1, eps = 1 %: 1e4 / 370 = 27.03 s. The seed's printed constant 2.70e5 gives
    # 2.70e5 * 1e4 / 0.01 s = 8600 years: the exponent's sign is lost.
    t = rii.counting_time(1e4, 3.7e4, 1.0, 0.01)
    assert t == pytest.approx(1e4 / 370.0, rel=1e-12)
    assert t * 0.01 / 1e4 == pytest.approx(2.70e-5, rel=2e-3)  # the constant, 3 digits
    assert 2.70e5 * 1e4 / 0.01 / YEAR > 8000.0


@pytest.mark.parametrize(
    ("cd", "alpha_uci", "y", "eps"), [(1e4, 1.0, 1.0, 0.01), (1e6, 0.5, 0.9994, 0.004)]
)
def test_counting_time_against_hand_formula(cd, alpha_uci, y, eps):
    hand = 2.7027e-5 * cd / (y * alpha_uci * eps)
    assert rii.counting_time(cd, alpha_uci * MICROCURIE, y, eps) == pytest.approx(hand, rel=1e-4)


@pytest.mark.parametrize("ci", [4.0, 100.0, 1e4, 1.331e6])
def test_validity_bound_a17(ci):
    cf = rii.max_final_count(ci)
    assert cf == pytest.approx((math.sqrt(ci) - 2.0) ** 2)
    # (A.14) holds with equality at the bound and fails just above it
    removed, half = rii.removed_counts(ci, cf)
    assert removed == pytest.approx(half, rel=1e-9)
    assert rii.removal_is_measurable(ci, max(cf * (1 - 1e-9) - 1e-9, 0.0))
    assert not rii.removal_is_measurable(ci, cf + 1e-6 * ci + 1e-6)


def test_validity_needs_four_counts():
    with pytest.raises(InputError, match="initial_counts"):
        rii.max_final_count(3.9)


@pytest.mark.parametrize(("cd", "ct"), [(1e4, 1e6), (400.0, 2500.0)])
def test_efficiency_error_a20_a21(cd, ct):
    eps, err = rii.efficiency_with_error(cd, ct)
    assert eps == pytest.approx(cd / ct)
    assert err / eps == pytest.approx(2.0 * (math.sqrt(1 / cd) + math.sqrt(1 / ct)))


def test_efficiency_error_example():
    # 1e4 detector counts of 1e6: 2 (0.01 + 0.001) = 2.2 % -> 0.01 +- 0.00022
    eps, err = rii.efficiency_with_error(1e4, 1e6)
    assert (eps, err) == (pytest.approx(0.01), pytest.approx(2.2e-4))


@pytest.mark.parametrize(("t", "y"), [(3600.0, NA22_GAMMA), (100.0, 1.0), (1e5, BE7_GAMMA)])
def test_minimum_detectable_wear_solves_a14_by_hand(t, y):
    # independent: the smallest removed share f where the drop C_i f equals its 95 % error
    # 2 (sqrt(C_i) + sqrt(C_i (1 - f))) (A.13-A.14), found by root finding, times d0 (A.9)
    d0, a, eps = 20e-6, MICROCURIE, 0.01
    ci = eps * y * a * t  # counts in t at rate eps y A (A.5)
    f = optimize.brentq(
        lambda f: ci * f - 2.0 * (math.sqrt(ci) + math.sqrt(ci * (1.0 - f))), 0.0, 1.0, xtol=1e-15
    )
    res = rii.minimum_detectable_wear(
        implant_depth=d0, activity=a, branching_ratio=y, efficiency=eps, count_time=t
    )
    assert res.initial_counts == pytest.approx(ci, rel=1e-12)
    assert res.depth == pytest.approx(d0 * f, rel=1e-9)
    # and a removal of that depth reads back through A.8-A.9
    assert rii.removed_depth(ci, ci * (1.0 - f), d0) == pytest.approx(res.depth, rel=1e-9)


def test_detectable_depth_falls_as_one_over_sqrt_counting_time():
    kw = dict(implant_depth=20e-6, activity=MICROCURIE, branching_ratio=1.0, efficiency=0.01)
    d1 = rii.minimum_detectable_wear(count_time=1e3, **kw).depth
    d100 = rii.minimum_detectable_wear(count_time=1e5, **kw).depth
    assert d1 / d100 == pytest.approx(10.0, rel=0.01)


# --- CLI ------------------------------------------------------------------------------------


def test_cli_count_time_and_detectable_json(capsys):
    assert (
        main(
            [
                "rii",
                "count-time",
                "--counts",
                "1e4",
                "--activity-uci",
                "1",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0.01",
                "--json",
            ]
        )
        == 0
    )
    assert json.loads(capsys.readouterr().out)["count_time_s"] == pytest.approx(27.027, rel=1e-4)
    assert (
        main(
            [
                "rii",
                "detectable",
                "--depth-m",
                "2e-5",
                "--activity-uci",
                "1",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0.01",
                "--count-time-s",
                "100",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    ci = 0.01 * 3.7e4 * 100
    assert out["depth_m"] == pytest.approx(2e-5 * 4 * (math.sqrt(ci) - 1) / ci)


def test_cli_validity_and_efficiency(capsys):
    assert (
        main(["rii", "validity", "--initial-counts", "10000", "--final-counts", "9604", "--json"])
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert out["measurable"] is True and out["max_final_counts"] == pytest.approx(9604.0)
    assert (
        main(["rii", "efficiency", "--detector-counts", "1e4", "--true-counts", "1e6", "--json"])
        == 0
    )
    assert json.loads(capsys.readouterr().out)["relative_95"] == pytest.approx(0.022)


@pytest.mark.parametrize(
    ("args", "option"),
    [
        (
            ["particles", "--activity-uci", "1", "--half-life-s", "0", "--branching-ratio", "1"],
            "--half-life-s",
        ),
        (
            ["particles", "--activity-uci", "-1", "--half-life-s", "10", "--branching-ratio", "1"],
            "--activity-uci",
        ),
        (
            ["particles", "--activity-uci", "1", "--half-life-s", "10", "--branching-ratio", "50"],
            "--branching-ratio",
        ),
        (["particles", "--activity-uci", "1", "--half-life-s", "-3"], "--half-life-s"),
        (
            [
                "count-time",
                "--counts",
                "-10",
                "--activity-uci",
                "1",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0.01",
            ],
            "--counts",
        ),
        (
            [
                "count-time",
                "--counts",
                "10",
                "--activity-uci",
                "1",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0",
            ],
            "--efficiency",
        ),
        (
            [
                "detectable",
                "--depth-m",
                "0",
                "--activity-uci",
                "1",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0.01",
                "--count-time-s",
                "10",
            ],
            "--depth-m",
        ),
        (
            [
                "detectable",
                "--depth-m",
                "1e-5",
                "--activity-uci",
                "1e-6",
                "--branching-ratio",
                "1",
                "--efficiency",
                "0.01",
                "--count-time-s",
                "1",
            ],
            "--count-time-s",
        ),
        (["validity", "--initial-counts", "-5", "--final-counts", "1"], "--initial-counts"),
        (["validity", "--initial-counts", "100", "--final-counts", "-1"], "--final-counts"),
        (["efficiency", "--detector-counts", "10", "--true-counts", "-1"], "--true-counts"),
    ],
)
def test_cli_bad_input_exits_2_naming_the_option(args, option, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["rii", *args]) == 2
    err = capsys.readouterr().err
    assert option in err
    assert not any(tmp_path.iterdir())


def test_decay_between_the_counts_is_not_wear():
    # 7Be counted 100 h apart with no wear: the final count is the initial one decayed
    half_life = 53.22 * 86400.0
    dt = 100.0 * 3600.0
    ci = 1e6
    cf = ci * math.exp(-math.log(2.0) * dt / half_life)
    assert 1.0 - cf / ci == pytest.approx(0.0529, abs=5e-4)  # 5.3 % per 100 h
    assert rii.removed_depth(ci, cf, 10e-6, elapsed=dt, half_life=half_life) == pytest.approx(
        0.0, abs=1e-15
    )
    # uncorrected, the decay reads as 5.3 % of the implanted depth worn
    assert rii.removed_depth(ci, cf, 10e-6) == pytest.approx(0.0529 * 10e-6, rel=1e-2)
    # wear on top of the decay is recovered: a tenth of the layer removed
    worn = 0.9 * cf
    assert rii.removed_depth(ci, worn, 10e-6, elapsed=dt, half_life=half_life) == pytest.approx(
        1e-6, rel=1e-9
    )
    with pytest.raises(InputError, match="half_life"):
        rii.removed_depth(ci, cf, 10e-6, elapsed=dt)


@pytest.mark.parametrize(("ci", "cf"), [(1e4, 9e3), (400.0, 0.0), (1e6, 1e6)])
def test_quadrature_error_is_at_most_the_linear_sum(ci, cf):
    removed, linear = rii.removed_counts(ci, cf)
    same, quad = rii.removed_counts(ci, cf, combine="quadrature")
    assert same == removed
    assert quad == pytest.approx(2.0 * math.sqrt(ci + cf))
    # sqrt(a + b) <= sqrt(a) + sqrt(b) <= sqrt(2 (a + b)), equal at the ends
    assert quad <= linear * (1 + 1e-12) and linear <= math.sqrt(2.0) * quad * (1 + 1e-12)
    with pytest.raises(InputError, match="combine"):
        rii.removed_counts(ci, cf, combine="other")
