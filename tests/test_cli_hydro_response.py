"""`wearlife hydro response`: RAOs and PTO power printed as JSON / a table; bad input exit 2."""

import json
from pathlib import Path

import numpy as np
import pytest

from wearlife.cli import main

DATA = Path(__file__).parent / "data"
ARGS = ["hydro", "response", str(DATA / "rm3_wamit.out"), "--rho", "1000"]


def test_json_gives_consistent_amplitudes_phases_and_power(capsys):
    status = main(
        [
            *ARGS,
            "--between",
            "float",
            "spar",
            "--pto-damping",
            "1.2e6",
            "--period",
            "8",
            "--period",
            "10",
            "--height",
            "2.5",
            "--json",
        ]
    )
    assert status == 0
    out = json.loads(capsys.readouterr().out)
    assert out["between"] == ["float", "spar"] and out["wave_amplitude"] == 1.25
    for row in out["periods"]:
        phasor = {
            k: row[k]["amplitude"] * np.exp(1j * np.radians(row[k]["phase_deg"]))
            for k in ("float", "spar", "relative")
        }
        # stroke = float - spar; power = 1/2 B omega^2 |stroke|^2 (already at a = H/2)
        assert phasor["relative"] == pytest.approx(phasor["float"] - phasor["spar"], rel=1e-9)
        expected = 0.5 * 1.2e6 * row["omega"] ** 2 * row["relative"]["amplitude"] ** 2
        assert row["mean_power"] == pytest.approx(expected, rel=1e-12)
    assert out["periods"][0]["omega"] == pytest.approx(2 * np.pi / 8)


def test_table_and_coupling_switch(capsys):
    assert (
        main([*ARGS, "--between", "float", "spar", "--pto-damping", "1.2e6", "--period", "8"]) == 0
    )
    assert "relative" in capsys.readouterr().out
    base = [*ARGS, "--between", "float", "spar", "--pto-damping", "1.2e6", "--period", "12"]
    main([*base, "--json"])
    coupled = json.loads(capsys.readouterr().out)["periods"][0]["relative"]["amplitude"]
    main([*base, "--no-coupling", "--json"])
    dropped = json.loads(capsys.readouterr().out)["periods"][0]["relative"]["amplitude"]
    assert dropped != pytest.approx(coupled, rel=0.01)


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (["--period", "8"], "holds several"),
        (["--between", "float", "plate", "--period", "8"], "--between"),
        (["--between", "float", "spar", "--period", "-8"], "--period"),
        (["--between", "float", "spar", "--period", "1"], "omega"),
        (["--between", "float", "spar", "--period", "8", "--pto-damping", "-1"], "pto.damping"),
        (["--between", "float", "spar", "--period", "8", "--height", "1e154"], "H/L = 1e+152"),
        (["--between", "float", "spar", "--period", "8", "--height", "1e200"], "breaks"),
        (["--between", "float", "spar", "--period", "8", "--height", "14.3"], "1/7"),
    ],
)
def test_bad_input_exits_2_with_one_line(extra, words, capsys):
    assert main([*ARGS, *extra]) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1


def test_table_headers_keep_their_units_whole(capsys):
    assert (
        main([*ARGS, "--between", "float", "spar", "--pto-damping", "1.2e6", "--period", "8"]) == 0
    )
    out = capsys.readouterr().out
    for header in ("T [s]", "|x| float [m/m]", "|x| relative [m/m]", "phase [deg]"):
        assert header in out, header
    assert "power/a^2 [kW/m^2]" in out and "…" not in out
