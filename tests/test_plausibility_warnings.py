"""Inputs far outside what their quantity is in practice are used, with a warning that names
the unit the number would make sense in (a unit slip gives an absurd answer otherwise)."""

import warnings

import pytest

from short_cases import EXAMPLES
from wearlife.cli import main
from wearlife.config import load_case
from wearlife.config.guards import RANGES, TYPICAL, ImplausibleInputWarning, warn_implausible

YANG = {"wear-coefficient": 1e-17, "contact-pressure": 6e6, "sliding-speed": 0.28}


def _life(capsys, **values):
    options = {**YANG, "allowed-wear": 2e-4, **values}
    args = ["life", "--json"] + [x for k, v in options.items() for x in (f"--{k}", str(v))]
    assert main(args) == 0  # a warning, not a refusal
    return capsys.readouterr()


def test_pressure_in_mpa_is_used_and_warned_about(capsys):
    captured = _life(capsys, **{"contact-pressure": 6.5})
    assert '"hours"' in captured.out
    warning = [line for line in captured.err.splitlines() if line.startswith("warning:")]
    assert warning and "contact_pressure = 6.5 Pa" in " ".join(captured.err.split())
    assert "MPa" in captured.err


def test_allowed_wear_in_mm_is_used_and_warned_about(capsys):
    captured = _life(capsys, **{"allowed-wear": 0.25})
    text = " ".join(captured.err.split())
    assert "allowed_wear = 0.25 m is above" in text and "mm" in text


def test_the_paper_example_gives_no_warning(capsys):
    assert "warning" not in _life(capsys).err


@pytest.mark.parametrize(("field", "low", "high", "unit", "below", "above"), TYPICAL)
def test_each_typical_range_warns_outside_only(field, low, high, unit, below, above):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ImplausibleInputWarning)
        warn_implausible(f"x.{field}", low)
        warn_implausible(f"x.{field}", high)
    for value, hint in ((low / 2, below), (high * 2, above)):
        with pytest.warns(ImplausibleInputWarning, match=unit.replace("^", r"\^")) as record:
            warn_implausible(f"x.{field}", value)
        assert hint in str(record[0].message)


def test_typical_ranges_lie_inside_the_refused_ranges():
    refused = {field: (low, high) for field, low, high, _ in RANGES}
    for field, low, high, *_ in TYPICAL:
        if field in refused:
            assert refused[field][0] <= low < high <= refused[field][1], field


def test_a_case_file_with_a_pressure_in_mpa_warns_on_load(tmp_path):
    text = (EXAMPLES / "wear_record.toml").read_text()
    assert "contact_pressure = 6.0e6" in text
    case = tmp_path / "case.toml"
    case.write_text(text.replace("contact_pressure = 6.0e6", "contact_pressure = 6.0"))
    with pytest.warns(ImplausibleInputWarning, match=r"wear\.contact_pressure = 6 Pa"):
        load_case(case)
