"""Every number ``wearlife run`` prints in its generic table carries its unit (from the registry
of summary units, the units docs/outputs.md lists)."""

import json
import re

from short_cases import EXAMPLES
from wearlife.cli import main
from wearlife.cli.summary_table import labelled
from wearlife.results import summary_unit

ROW = re.compile(r"^│ (\S+) (\[[^\]]+\])? *│")


def test_moments_take_the_unit_of_their_quantity_and_shape_moments_none():
    assert summary_unit("statistics.normal_force.std") == "N"
    assert summary_unit("statistics.velocity.max_abs") == "m/s"
    assert summary_unit("motion.position.kurtosis") == "1"
    assert summary_unit("statistics.normal_force.cov") == "1"
    assert summary_unit("statistics.pressure.mean") is None
    assert labelled("life.hours") == "life.hours [h]"
    assert labelled("sliding.turning_points") == "sliding.turning_points [-]"


def test_every_row_of_the_record_table_has_its_unit(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["run", str(EXAMPLES / "wear_record.toml"), "-o", str(out)]) == 0
    rows = [ROW.match(line) for line in capsys.readouterr().out.splitlines()]
    rows = [m for m in rows if m and m.group(1) != "quantity"]
    summary = json.loads((out / "summary.json").read_text())
    printed = {m.group(1) for m in rows}
    numeric = {
        f"{section}.{key}"
        for section in ("sliding", "wear", "life")
        for key, value in summary[section].items()
        if isinstance(value, float | int) and not isinstance(value, bool)
    }
    assert printed == numeric
    assert all(m.group(2) for m in rows), [m.group(0) for m in rows if not m.group(2)]
