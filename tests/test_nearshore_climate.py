"""The bundled nearshore climate of the flap's site (10.9 m) and its depth-limited construction.

``nearshore_10m9_scatter.csv`` is the northern North Sea joint model (Haver et al.) with its
heights limited by depth-induced breaking (:mod:`wearlife.waves.depth_limited`): no state above
the breaking Hs gamma_b h / (H_max/H_s), the probabilities sum to 1, the offshore states below
the last edge are the model's own bins, the saturated row holds the Weibull tail beyond it
(closed form), and the periods' marginal is the offshore one (the period is conserved).
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

from wearlife.config.paths import bundled_folder
from wearlife.errors import InputError
from wearlife.waves.depth_limited import (
    BREAKER_INDEX,
    HMAX_OVER_HS,
    breaking_hs,
    depth_limited_diagram,
)
from wearlife.waves.scatter import discretise_joint_model, load_joint_model, read_scatter

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import nearshore_climate

FILE = bundled_folder() / "nearshore_10m9_scatter.csv"
DEPTH = 10.9


def _rows() -> list[list[str]]:
    with FILE.open(encoding="utf-8") as fh:
        return [r for r in csv.reader(fh) if r and not r[0].startswith("#")]


def test_bundled_climate_is_depth_limited_and_sums_to_one():
    d = read_scatter(FILE)
    raw = np.array([float(r[3]) for r in _rows()[1:]])
    assert raw.sum() == pytest.approx(1.0, abs=1e-5)  # as written, before renormalising
    cap = breaking_hs(DEPTH)
    assert cap == pytest.approx(0.78 * DEPTH / 1.86, rel=1e-12)
    # the highest wave of every state breaks at or below 0.78 h
    assert np.all(HMAX_OVER_HS * d.hs <= BREAKER_INDEX * DEPTH * (1 + 1e-4))
    assert d.hs.max() == pytest.approx(cap, abs=1e-4)
    assert d.period_kind == "Tp"
    assert np.all(d.probability > 0.0)
    # the source is stated in the header, by author and title
    header = FILE.read_text(encoding="utf-8").split("Hs,period")[0]
    for source in ("Haver", "McCowan", "Longuet-Higgins", "Folley and Whittaker"):
        assert source in header


def test_bundled_climate_is_the_scripts_construction():
    d = read_scatter(FILE)
    fresh = nearshore_climate.diagram()
    np.testing.assert_allclose(d.hs, fresh.hs, atol=1e-4)
    np.testing.assert_allclose(d.period, fresh.period, atol=0.05)
    np.testing.assert_allclose(d.probability, fresh.probability, rtol=1e-5, atol=1e-11)


def test_saturated_row_holds_the_weibull_tail_and_periods_are_conserved():
    model = load_joint_model()
    edges = np.arange(0.5, 4.5 + 1e-9, 0.5)
    tp = np.arange(3.0, 21.0 + 1e-9, 2.0)
    near = depth_limited_diagram(model, DEPTH, edges, tp)
    cap = breaking_hs(DEPTH)
    covered = 1.0 - near.truncated_probability
    top = near.hs == cap
    # P(Hs > 4.5 m) of the 3-parameter Weibull, closed form
    tail = np.exp(-(((4.5 - model.hs_location) / model.hs_scale) ** model.hs_shape))
    assert near.probability[top].sum() * covered == pytest.approx(tail, rel=1e-3)
    # below the last edge the states are the model's own bins
    plain = discretise_joint_model(model, edges, tp)
    below = ~top
    scale = (1.0 - plain.truncated_probability) / covered
    np.testing.assert_allclose(near.hs[below], plain.hs, rtol=0, atol=0)
    np.testing.assert_allclose(near.probability[below], plain.probability * scale, rtol=1e-9)
    # the Tp marginal is the offshore one: breaking changes heights, not periods
    # (an independent discretisation of the offshore model in fine bins up to 25 m)
    offshore = discretise_joint_model(model, np.arange(0.5, 25.0 + 1e-9, 0.1), tp)
    for t in np.unique(near.period):
        assert near.probability[near.period == t].sum() == pytest.approx(
            offshore.probability[offshore.period == t].sum(), rel=1e-5
        )


def test_an_edge_above_the_breaking_height_is_refused():
    with pytest.raises(InputError, match="hs_edges"):
        depth_limited_diagram(load_joint_model(), DEPTH, np.array([0.5, 5.0]), np.array([4, 8]))
    with pytest.raises(InputError, match="depth"):
        breaking_hs(0.0)


def test_comment_lines_of_a_scatter_csv_are_skipped(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("# a source line\nHs,period,period_kind,probability\n  # more\n1,8,Tp,1\n")
    d = read_scatter(path)
    assert d.size == 1 and d.hs[0] == 1.0
    path.write_text("# only a comment\n")
    with pytest.raises(InputError, match="header row"):
        read_scatter(path)
