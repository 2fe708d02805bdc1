"""The redesigned WEC model gives the figures recorded before the redesign (issue 12).

``tests/data/wec_baseline.json`` was written by ``scripts/wec_baseline.py`` at the commit
named in the file, on the old coupled core (``hydraulics/coupled.py``) and the old RK4 buoy
(``dynamics/buoy.py``). The paper's WEC (what ``wearlife demo`` runs) and
``examples/wec_linear.toml`` must give the same Table 1 statistics, spectral peaks, sliding
speed and life within 0.5 %; a near-zero mean or skewness within 0.5 % of the std or of 1.

The bundled climate case (``examples/wec_sphere.toml``) has since gained the large-motion
components that make it valid over its wave climate (heave drag, nonlinear hydrostatics, end
stops, a 10 m stroke); the demo's case (``data/wec_sphere_published.toml``) is the paper's
machine without them, the baseline's model, so this test runs it as shipped.
"""

import json
import warnings
from importlib.resources import as_file, files
from pathlib import Path

import pytest

from wearlife.cases import run_case
from wearlife.config import load_case

ROOT = Path(__file__).resolve().parents[1]
BASELINE = json.loads((ROOT / "tests" / "data" / "wec_baseline.json").read_text())
TOLERANCE = 0.005


def _lookup(tree, dotted):
    for part in dotted.split("."):
        tree = tree[part]
    return float(tree)


def _summary(case):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if case == "wec_sphere":
            with as_file(files("wearlife") / "data" / "wec_sphere_published.toml") as path:
                return run_case(load_case(path)).summary
        return run_case(load_case(ROOT / "examples" / "wec_linear.toml")).summary


def _scale(case, key, summary):
    """The reference magnitude: the value, or for a mean/skewness near 0 its std or 1."""
    ref = abs(BASELINE[case][key])
    if key.endswith(".mean") and "position" in key:
        ref = max(ref, _lookup(summary, key[: -len("mean")] + "std"))
    if key.endswith(".skewness"):
        ref = max(ref, 1.0)
    return ref


@pytest.mark.slow
@pytest.mark.parametrize("case", ["wec_sphere", "wec_linear"])
def test_figures_within_half_a_percent_of_before_the_redesign(case):
    summary = _summary(case)
    for key, before in BASELINE[case].items():
        after = _lookup(summary, key)
        assert abs(after - before) <= TOLERANCE * _scale(case, key, summary), (key, before, after)
