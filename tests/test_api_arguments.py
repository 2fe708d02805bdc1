"""The Python API: arguments of the wrong type are the CLI's InputError, and an in-memory case
runs as it is (its edits included), not as the file it came from."""

import json
import tomllib

import pytest

import wearlife
from adversarial_corpus import buoy_case, snapshot
from wearlife.config import parse_case
from wearlife.errors import InputError


def _life(folder) -> float:
    return json.loads((folder / "summary.json").read_text())["long_term"]["life"]["hours"]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ({"workers": "2"}, r"^--workers = '2': must be an integer >= 1"),
        ({"workers": True}, r"^--workers = True: must be an integer"),
        ({"workers": 0}, r"^--workers = 0: must be >= 1"),
        ({"resume": "yes"}, r"^--resume = 'yes': must be True or False"),
        ({"scatter": 3}, r"^--scatter = 3: must be a folder path"),
        ({"scheduler": 8786}, r"^--scheduler = 8786: must be an address"),
    ],
)
def test_sweep_arguments_of_the_wrong_type_are_input_errors(tmp_path, arguments, message):
    case = buoy_case(tmp_path)
    before = snapshot(tmp_path)
    with pytest.raises(InputError, match=message):
        wearlife.sweep(case, tmp_path / "out", **arguments)
    assert snapshot(tmp_path) == before


def test_run_and_sweep_refuse_a_case_that_is_neither_a_path_nor_a_case(tmp_path):
    with pytest.raises(InputError, match=r"^CASE = 3: must be a case file"):
        wearlife.run(3)
    with pytest.raises(InputError, match=r"^--output = None: must be a folder path"):
        wearlife.sweep(buoy_case(tmp_path), None)


def test_sweep_of_an_edited_in_memory_case_runs_the_edit(tmp_path):
    """Archard's life ~ 1/K: the edited case's life is that of the file with the same edit."""
    case = buoy_case(tmp_path)
    scatter = tmp_path / "scatter.csv"
    data = tomllib.loads(case.read_text())
    data["wear"]["wear_coefficient"] = 2e-17  # the file's 1e-17, doubled
    edited = parse_case(data, case)

    original = wearlife.sweep(case, tmp_path / "original", scatter=scatter).folder
    written = tmp_path / "k2.toml"
    written.write_text(
        case.read_text().replace("wear_coefficient = 1e-17", "wear_coefficient = 2e-17")
    )
    from_file = wearlife.sweep(written, tmp_path / "file", scatter=scatter).folder
    case.unlink()  # the in-memory case needs no file
    in_memory = wearlife.sweep(edited, tmp_path / "memory", scatter=scatter).folder

    assert _life(in_memory) == pytest.approx(_life(from_file), rel=1e-12)
    assert _life(in_memory) == pytest.approx(_life(original) / 2, rel=1e-9)  # no running-in
