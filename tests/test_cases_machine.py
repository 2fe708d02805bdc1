"""The one WEC runner's shared reports, on hand-made records (no simulation: closed forms).

What every WEC case kind reports through :mod:`wearlife.machine_run` is found by output tag:
the statistics window, the PTO's stroke (its tagged output, else its mount's x_a - x_b), oil
conservation, pressures and the seal's columns only where the tags exist, and the energy
budget keyed by component name. The runs of the three kinds (same numbers as before they
shared the runner) are checked by tests/test_wec_baseline.py and the case tests.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from wearlife.machine_run import (
    MachineRun,
    Window,
    hydraulic_columns,
    oil_conservation,
    pressures,
    stroke_of,
    tagged_figures,
)
from wearlife.wec.component import Output
from wearlife.wec.model import WecResult

T = np.linspace(0.0, 10.0, 101)


@dataclass(frozen=True)
class Part:
    """A component as the runner sees it: a name, a mount and its outputs."""

    name: str
    outputs: tuple[Output, ...]
    dof: str | None = None
    other: str | None = None


def _result(outputs: dict[str, tuple[np.ndarray, str]]) -> WecResult:
    """A record of ``name -> (values, tags)`` outputs, as :func:`simulate` writes them."""
    data = {
        name: ("time", values, {"units": "-", "role": "signal"} | ({"tags": tags} if tags else {}))
        for name, (values, tags) in outputs.items()
    }
    return WecResult(xr.Dataset(data, coords={"time": T}, attrs={"dof": "a__Heave"}))


def _run(sim: WecResult, parts: tuple[Part, ...]) -> MachineRun:
    machine = SimpleNamespace(components=parts)
    return MachineRun(
        case=SimpleNamespace(machine=machine),
        sim=sim,
        window=Window.of(SimpleNamespace(stats_window=(2.0, 8.0)), T),
        pto=parts[0],
        stops=None,
        stroke=np.zeros_like(T),
        stroke_velocity=np.zeros_like(T),
    )


def test_the_window_brackets_its_span_and_defaults_to_the_whole_record():
    w = Window.of(SimpleNamespace(stats_window=(2.0, 8.0)), T)
    assert (T[w.first], T[w.last]) == (2.0, 8.0)
    assert w.sel.sum() == w.last - w.first + 1 == 61
    whole = Window.of(SimpleNamespace(stats_window=None), T)
    assert whole.span == (0.0, 10.0) and whole.sel.all()


def test_the_stroke_is_the_tagged_output_else_the_mount_difference():
    xa, xb, s = np.sin(T), 0.3 * np.cos(T), 2.0 * np.sin(T)
    sim = _result({"a__Heave.position": (xa, ""), "b__Heave.position": (xb, "")})
    mounted = Part("pto", (), dof="a__Heave", other="b__Heave")
    np.testing.assert_array_equal(stroke_of(sim, mounted, "position", "a__Heave"), xa - xb)
    to_the_sea_bed = Part("pto", ())
    assert stroke_of(sim, to_the_sea_bed, "position", "a__Heave") is sim.output("a__Heave.position")
    linkage = _result({"a__Heave.position": (xa, ""), "cyl.stroke": (s, "stroke")})
    np.testing.assert_array_equal(stroke_of(linkage, Part("cyl", ()), "position", "a__Heave"), s)


def test_a_machine_without_hydraulic_tags_has_no_oil_pressure_or_seal_reports():
    sim = _result({"pto.force": (np.ones_like(T), "pto_force")})
    run = _run(sim, (Part("pto", ()),))
    assert oil_conservation(run) is None
    assert pressures(run) == {} and hydraulic_columns(run) == {}
    assert tagged_figures(run, None) == {}


def test_oil_conservation_and_pressures_follow_the_tags_of_each_component():
    leak = 1.0 + 1e-3 * T / T[-1]  # a circuit that loses nothing and one that gains 0.1 %
    pa, pb = 1e7 + 1e5 * np.sin(T), 2e6 + 0.0 * T
    sim = _result(
        {
            "pto.oil_volume": (np.full_like(T, 0.2), "oil_volume"),
            "pto.pressure_a": (pa, "chamber_pressure"),
            "pto.pressure_b": (pb, "chamber_pressure"),
            "pto.normal_force": (5e3 + 0.0 * T, "seal_normal_force"),
            "cyl2.oil_volume": (0.2 * leak, "oil_volume"),
        }
    )
    run = _run(sim, (Part("pto", ()), Part("cyl2", ())))
    oil = oil_conservation(run)
    assert oil["by_component"]["pto"] == 0.0
    assert oil["by_component"]["cyl2"] == pytest.approx(1e-3, rel=1e-12)
    assert oil["relative_change"] == oil["by_component"]["cyl2"]
    p = pressures(run, ("mean", "min", "max"))
    assert set(p) == {"chamber_a", "chamber_b"}  # no accumulator tags: no accumulator keys
    assert p["chamber_a"]["max"] == pytest.approx(np.max(pa[run.window.sel]), rel=1e-15)
    assert p["chamber_b"] == {"mean": 2e6, "min": 2e6, "max": 2e6}
    assert set(hydraulic_columns(run)) == {"pressure_a", "pressure_b", "normal_force"}
    assert set(tagged_figures(run, None)) == {"pressures"}
