"""The direct-drive linear generator between the RM3 float and spar (rm3_direct_drive.toml).

* loaded so that it is an ideal damper (R_c = 0, K_f^2 / R_L = 1.2e6 N s/m) it gives the
  relative heave amplitude and mean PTO power of examples/rm3_linear.toml within 0.5 %
  (the same machine: Polinder et al.'s generator is a damper of K_f^2 / (R_c + R_L));
* with its coil resistance (the example) the energy budget closes within 1 % with the
  copper loss in it, the copper loss is R_c / (R_c + R_L) of the absorbed power and the load
  gets the rest; the frequency domain, with the generator as its equivalent damper, agrees;
* bad generator input is one InputError naming the field.
"""

from __future__ import annotations

import tomllib
import warnings
from pathlib import Path

import pytest

from wearlife.cases import run_case
from wearlife.config import parse_case
from wearlife.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
DIRECT = ROOT / "examples" / "rm3_direct_drive.toml"
LINEAR = ROOT / "examples" / "rm3_linear.toml"
SHORT = {"ramp": 80.0, "duration": 120.0, "stats_window": [80.0, 120.0]}


def _data(path, **generator):
    data = tomllib.loads(path.read_text())
    data["sea_state"].update(SHORT)
    if generator:
        data["components"][0].update(generator)
    return data


def _run(path, **generator):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the RM3 spar's radiation fit is 3.7 % (documented)
        return run_case(parse_case(_data(path, **generator), path)).summary


@pytest.fixture(scope="module")
def linear():
    return _run(LINEAR)


def test_ideal_generator_is_the_linear_damper(linear):
    ideal = _run(DIRECT, coil_resistance=0.0, load_resistance=1200.0**2 / 1.2e6)
    for key in ("relative_amplitude",):
        assert ideal["motion"]["steady"][key] == pytest.approx(
            linear["motion"]["steady"][key], rel=0.005
        )
    assert ideal["motion"]["pto_power_mean"] == pytest.approx(
        linear["motion"]["pto_power_mean"], rel=0.005
    )
    assert ideal["energy_balance"]["generator_mean_power"] == pytest.approx(
        linear["energy_balance"]["generator_mean_power"], rel=0.005
    )
    assert ideal["energy_balance"]["losses_J"].get("copper_loss", 0.0) == 0.0


def test_losses_close_the_budget_and_split_by_resistance(linear):
    data = tomllib.loads(DIRECT.read_text())
    rc = data["components"][0]["coil_resistance"]
    rl = data["components"][0]["load_resistance"]
    s = _run(DIRECT)
    budget = s["energy_balance"]
    assert abs(budget["relative_residual"]) < 0.01
    copper = budget["losses_J"]["copper_loss"]
    load = budget["pto_J"]
    assert copper > 0.0
    assert copper / (copper + load) == pytest.approx(rc / (rc + rl), rel=1e-6)
    fd = s["frequency_domain"]
    assert s["motion"]["steady"]["relative_amplitude"] == pytest.approx(
        fd["relative_amplitude"], rel=0.01
    )
    assert s["motion"]["pto_power_mean"] == pytest.approx(fd["pto_power_mean"], rel=0.01)


@pytest.mark.parametrize(
    ("key", "value", "match"),
    [
        ("force_constant", 0.0, r"^generator\.force_constant = 0\.0: must be > 0"),
        ("load_resistance", -1.0, r"^generator\.load_resistance = -1\.0: must be >= 0"),
        ("between", ["float", "plate"], r"^components\.0\.between = .*'plate' is not a body"),
        ("bogus", 1.0, r"^components\.0\.bogus = 1\.0: unknown key"),
        ("type", "dynamo", r"^components\.0 = .*type must be one of"),
    ],
)
def test_bad_generator_input_is_one_input_error(key, value, match):
    data = _data(DIRECT)
    data["components"][0][key] = value
    with pytest.raises(InputError, match=match):
        parse_case(data, DIRECT)


def test_the_generator_is_one_file_and_one_registry_line():
    from wearlife.wec.linear_generator import LinearGenerator
    from wearlife.wec.registry import COMPONENTS

    assert COMPONENTS["linear_generator"] is LinearGenerator
    registry = (ROOT / "src" / "wearlife" / "wec" / "registry.py").read_text()
    assert registry.count("LinearGenerator") == 2  # its import and its line
