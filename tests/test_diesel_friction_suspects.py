"""The groove-filling alternative of scripts/diesel_friction_suspects.py against closed forms
(choked filling of a volume, the instant limit, lag through a narrow passage). No engine
cycle is solved here; the script's table is checked through docs/numbers.json (test_docs)."""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from wearlife.engine.ring_dynamics import RingMotion

PATH = Path(__file__).resolve().parents[1] / "scripts" / "diesel_friction_suspects.py"
GAMMA, R, T, CD = 1.3, 287.0, 599.15, 0.65
CLEARANCE = 0.244e-3


@pytest.fixture(scope="module")
def script():
    spec = importlib.util.spec_from_file_location("diesel_friction_suspects", PATH)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclass resolves annotations through it
    spec.loader.exec_module(module)
    return module


def _seated(n: int) -> RingMotion:
    """Ring on the bottom flank throughout: the groove back sees the cylinder, P1."""
    zero = np.zeros(n)
    return RingMotion(position=zero, force=zero, behind_pressure=zero)


def _fill(script, p1, dt, area, volume):
    return script.groove_filled(
        _seated(p1.size),
        CLEARANCE,
        p1,
        np.full(p1.size, 1e5),
        dt,
        area=area,
        volume=volume,
        temperature=T,
        cd=CD,
        gamma=GAMMA,
        r_gas=R,
    )


def test_choked_filling_rises_at_the_closed_form_rate(script):
    # source 10 MPa from a groove at 1 MPa: choked (p_g < 0.546 p_s), so
    # dP_g/dt = R T/V * C_d A p_s sqrt(2 gamma/(R (gamma-1) T)) sqrt(x^(2/g) - x^((g+1)/g)), x = x_c
    volume, area, dt = 991e-9, 1e-7, 1e-6
    p_s = 1e7
    x_c = (2.0 / (GAMMA + 1.0)) ** (GAMMA / (GAMMA - 1.0))
    psi = x_c ** (2.0 / GAMMA) - x_c ** ((GAMMA + 1.0) / GAMMA)
    mdot = CD * area * p_s * math.sqrt(2.0 * GAMMA / (R * (GAMMA - 1.0) * T)) * math.sqrt(psi)
    rate = R * T / volume * mdot
    # 1 MPa with a 50-sample pulse of 10 MPa: the groove stays near 1 MPa between pulses and
    # the flow into it stays choked through the pulse (rise 50 * rate * dt = 9 kPa)
    n, start, k = 1000, 500, 20
    p1 = np.full(n, 1e6)
    p1[start : start + 50] = p_s
    out = _fill(script, p1, dt, area, volume)
    assert out[start] < 0.5 * p_s
    # from sample start the source is constant: a constant choked inflow
    assert out[start + k] - out[start] == pytest.approx(rate * k * dt, rel=1e-6)


def test_a_wide_passage_follows_the_source(script):
    # tau = V/(C_d A sqrt(gamma R T)) ~ 5e-8 s << the 1e-5 s step: the instant behind pressure
    n = 720
    theta = np.linspace(0.0, 4.0 * math.pi, n, endpoint=False)
    p1 = 1e5 + 4e6 * np.exp(-(((theta - 2.0 * math.pi) / 0.3) ** 2))
    out = _fill(script, p1, 1e-5, area=1e-3, volume=991e-9)
    assert np.max(np.abs(out - p1)) < 2e-3 * p1.max()


def test_a_narrow_passage_lags_and_cuts_the_peak(script):
    n = 720
    theta = np.linspace(0.0, 4.0 * math.pi, n, endpoint=False)
    p1 = 1e5 + 4e6 * np.exp(-(((theta - 2.0 * math.pi) / 0.3) ** 2))
    out = _fill(script, p1, 1e-5, area=2e-7, volume=991e-9)
    assert out.max() < 0.95 * p1.max()
    assert int(np.argmax(out)) > int(np.argmax(p1))
