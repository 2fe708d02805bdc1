"""Infeasible operating states: found, listed with their time and wear, and the declared policy.

A state is infeasible when its control could not meet the stroke target within the pressure
cap (``control.feasible = 0``) or when its mean sealed pressure exceeds the seal's pressure
rating. Moving such states to a locked survival removes exactly their share of the wear:
the life becomes :math:`T / (1 - s)` with :math:`s` their share when operated.
"""

import json

import numpy as np
import pytest

from test_operating_window import small_case
from wearlife.cli import main
from wearlife.config.long_term import LongTermSection
from wearlife.errors import InputError
from wearlife.reliability.infeasible import CONTROL_FEASIBLE, declare_infeasible
from wearlife.reliability.long_term import NOT_OPERATING, StateResult, long_term_life
from wearlife.reliability.operating_window import operating_window
from wearlife.sweep.states import read_sweep
from wearlife.waves.scatter import ScatterDiagram

K = 1e-17  # m^2/N
Q = np.array([0.1, 0.3, 0.4, 0.2])


def _state(v: float, p: float, sealed: float, feasible: float | None = None) -> StateResult:
    extras = {} if feasible is None else {CONTROL_FEASIBLE: feasible}
    return StateResult(
        mean_sliding_speed=v,
        mean_contact_pressure=p,
        wear_rate=K * p * v,
        mean_sealed_pressure=sealed,
        extras=extras,
    )


def _results() -> list[StateResult]:
    # idle, feasible at 20 MPa, control infeasible at 30 MPa, feasible at 40 MPa
    return [
        NOT_OPERATING,
        _state(0.2, 6e6, 20e6, 1.0),
        _state(0.4, 7e6, 30e6, 0.0),
        _state(0.5, 8e6, 40e6, 1.0),
    ]


def _diagram() -> ScatterDiagram:
    hs = np.array([0.3, 1.5, 3.0, 4.0])
    return ScatterDiagram(hs=hs, period=np.full(4, 9.0), period_kind="Tp", probability=Q)


def test_control_and_rating_reasons_and_shares_against_a_hand_computation():
    results = _results()
    declared = declare_infeasible(results, policy="operate", seal_pressure_rating=35e6)
    assert declared.reasons == ((), (), ("control",), ("seal_rating",))
    assert declared.results == tuple(results)  # "operate" changes nothing
    s = declared.summary(_diagram(), results)
    rates = Q * np.array([0.0, 6e6 * 0.2, 7e6 * 0.4, 8e6 * 0.5])
    assert s["count"] == 2 and [x["index"] for x in s["states"]] == [2, 3]
    assert s["probability"] == pytest.approx(0.6, rel=1e-12)
    assert s["wear_share_operated"] == pytest.approx(rates[2:].sum() / rates.sum(), rel=1e-12)
    assert s["states"][1]["mean_sealed_pressure"] == 40e6
    # without a rating only the control is checked
    assert declare_infeasible(results, policy="operate").indices == [2]


def test_moving_to_locked_survival_removes_exactly_the_listed_share_of_the_wear():
    results = _results()
    operate = declare_infeasible(results, policy="operate", seal_pressure_rating=35e6)
    survival = declare_infeasible(results, policy="survival", seal_pressure_rating=35e6)
    share = operate.summary(_diagram(), results)["wear_share_operated"]
    a = long_term_life(_diagram(), operate.results, allowed_wear=2e-4)
    b = long_term_life(_diagram(), survival.results, allowed_wear=2e-4)
    assert b.life.hours == pytest.approx(a.life.hours / (1.0 - share), rel=1e-12)
    window = operating_window(b, LongTermSection(cut_in_hs=0.5), survival.indices)
    assert window.modes == ("idle", "operating", "survival", "survival")
    assert window.probability["survival"] == pytest.approx(0.6, rel=1e-12)


def test_unknown_policy_is_refused():
    with pytest.raises(InputError, match="infeasible_policy"):
        declare_infeasible(_results(), policy="ignore")


def test_sweep_lists_states_over_the_seal_rating_and_survival_lengthens_the_life(tmp_path, capsys):
    operate = tmp_path / "operate"
    assert main(["sweep", str(small_case(tmp_path)), "-o", str(operate), "--no-progress"]) == 0
    _, diagram, results = read_sweep(operate)
    sealed = np.array([r.mean_sealed_pressure for r in results if r.operating])
    rating = float(np.median(sealed))  # about half the operating states are over it
    over = [i for i, r in enumerate(results) if r.operating and r.mean_sealed_pressure > rating]
    assert 0 < len(over) < len(sealed)
    lives = {}
    for policy in ("operate", "survival"):
        extra = f'seal_pressure_rating = {rating!r}\ninfeasible_policy = "{policy}"'
        out = tmp_path / f"rated-{policy}"
        case = small_case(tmp_path, extra)
        assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 0
        err = capsys.readouterr().err
        assert f"{len(over)} operating states are infeasible" in err and "seal_rating" in err
        lt = json.loads((out / "summary.json").read_text())["long_term"]
        declared = lt["infeasible_states"]
        assert [s["index"] for s in declared["states"]] == over
        assert declared["probability"] == pytest.approx(diagram.probability[over].sum())
        lives[policy] = (lt["life"]["hours"], declared["wear_share_operated"], lt)
    base = json.loads((operate / "summary.json").read_text())["long_term"]
    assert lives["operate"][0] == base["life"]["hours"]
    life, share, lt = lives["survival"]
    assert life == pytest.approx(base["life"]["hours"] / (1.0 - share), rel=1e-9)
    assert lt["probability"]["survival"] == pytest.approx(
        base["probability"]["survival"] + diagram.probability[over].sum(), rel=1e-9
    )


def test_bad_policy_in_a_case_file_is_a_one_line_error(tmp_path, capsys):
    case = small_case(tmp_path, 'infeasible_policy = "ignore"')
    out = tmp_path / "never"
    assert main(["sweep", str(case), "-o", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert "infeasible_policy" in err and len(err.splitlines()) == 1
    assert not out.exists()


def test_seal_rating_must_be_positive():
    with pytest.raises(ValueError, match="seal_pressure_rating"):
        LongTermSection(seal_pressure_rating=-1.0)
