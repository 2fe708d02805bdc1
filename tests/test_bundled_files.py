"""``wearlife:NAME`` in a case names a bundled file: an example copied anywhere still runs."""

import json
import shutil

import pytest

from short_cases import EXAMPLES
from wearlife.cli import main
from wearlife.config import load_case
from wearlife.config.paths import bundled_folder, bundled_names, case_file_path
from wearlife.errors import InputError


def test_bundled_name_relative_and_absolute_paths(tmp_path):
    assert case_file_path("wearlife:rm3_wamit.out", tmp_path, "f") == (
        bundled_folder() / "rm3_wamit.out"
    )
    assert (bundled_folder() / "rm3_wamit.out").is_file()
    assert case_file_path("a/b.csv", tmp_path, "f") == (tmp_path / "a" / "b.csv").resolve()
    assert case_file_path(str(tmp_path / "x.nc"), EXAMPLES, "f") == tmp_path / "x.nc"
    assert {"rm3_wamit.out", "example_record.csv"} <= set(bundled_names())


def test_unknown_bundled_name_is_one_input_error_listing_the_names(tmp_path):
    with pytest.raises(InputError) as err:
        case_file_path("wearlife:rm3.out", tmp_path, "bodies.hydrodynamics")
    assert err.value.field == "bodies.hydrodynamics"
    assert "rm3_wamit.out" in str(err.value)


@pytest.mark.parametrize("name", ["rm3_linear.toml", "rm3_hydraulic.toml", "wear_record.toml"])
def test_an_example_copied_out_of_the_repository_loads_its_bundled_files(name, tmp_path):
    copy = tmp_path / name
    shutil.copy(EXAMPLES / name, copy)
    loaded = load_case(copy)
    config = loaded.config
    if hasattr(config, "bodies"):
        paths = {b.hydrodynamics for b in config.bodies}
        assert paths == {str(bundled_folder() / "rm3_wamit.out")}
    else:
        assert loaded.resolve(config.record.path) == bundled_folder() / "example_record.csv"


def test_the_wear_record_example_runs_from_another_folder(tmp_path, monkeypatch):
    shutil.copy(EXAMPLES / "wear_record.toml", tmp_path / "case.toml")
    monkeypatch.chdir(tmp_path)
    assert main(["run", "case.toml", "-o", "out"]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["record"]["path"] == str(bundled_folder() / "example_record.csv")
