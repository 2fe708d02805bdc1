"""Continuous fire-ring wear law: contact steady term, floor, running-in on the new face."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from wearlife.constants import SECONDS_PER_HOUR
from wearlife.errors import InputError
from wearlife.wear.mixed_regime_wear import (
    WEAR_LAWS,
    contact_power,
    steady_power,
    wear_integrals,
    worn_width_rate_continuous,
)
from wearlife.wear.running_in import (
    RingGeometry,
    RunningInCoefficients,
    integrals_of_cycle,
    worn_width_closed_form,
    worn_width_rate_over_cycle,
)
from wearlife.wear.worn_profile import CrownGeometry, NodeState, wear_with_feedback

T_R = 3.91e-3
RING = RingGeometry(diameter=0.130, thickness=T_R)
COEF = RunningInCoefficients(alpha=11.3e-16, beta=4.9e-7, gamma=2.71e-16)
U_MEAN = 6.4  # m/s
FLAT = CrownGeometry(face_height=T_R, crown_height=0.0)


def _cycle(n: int = 720):
    """A synthetic cycle: sinusoidal sliding, contact friction only near the reversals."""
    theta = np.linspace(0.0, 4.0 * np.pi, n, endpoint=False)
    u = 10.0 * np.sin(theta)
    lam = 0.5 + 4.0 * np.abs(np.sin(theta))  # thin film at the reversals
    fb = -np.sign(u) * 0.1 * 2000.0 * np.clip((5.0 - lam) / 4.0, 0.0, 1.0)
    ff = fb - 5.0 * u  # contact plus viscous shear
    return SimpleNamespace(piston_velocity=u, boundary_friction=fb, friction_force=ff, lam=lam)


def test_steady_power_limits():
    p0, b0 = 177.5, 150.0
    new = dict(wear_power_new=p0, contact_new=b0, floor_share=0.5)
    assert steady_power(contact_worn=b0, **new) == pytest.approx(p0)  # new face: c
    assert steady_power(contact_worn=0.0, **new) == pytest.approx(0.5 * p0)  # floor
    assert steady_power(contact_worn=2 * b0, **new) == pytest.approx(1.5 * p0)
    # phi = 1: no film dependence at all; phi = 0: pure asperity contact
    assert steady_power(contact_worn=0.0, **{**new, "floor_share": 1.0}) == pytest.approx(p0)
    assert steady_power(contact_worn=0.0, **{**new, "floor_share": 0.0}) == 0.0
    with pytest.raises(InputError, match=r"wear.floor_share = 1.5: must lie in \[0, 1\]"):
        steady_power(contact_worn=b0, **{**new, "floor_share": 1.5})


@pytest.mark.parametrize("phi", [0.0, 0.5, 1.0])
def test_rate_over_a_cycle_has_the_thesis_laws_cycle_mean(phi):
    c = _cycle()
    thesis = worn_width_rate_over_cycle(
        piston_velocity=c.piston_velocity,
        friction_force=c.friction_force,
        film_parameter=c.lam,
        coefficients=COEF,
        geometry=RING,
    )
    p0 = float(np.mean(np.abs(c.friction_force * c.piston_velocity) * (c.lam < 5.0)))
    cont = worn_width_rate_continuous(
        piston_velocity=c.piston_velocity,
        boundary_friction=c.boundary_friction,
        wear_power_new=p0,
        coefficient=COEF.alpha + COEF.gamma,
        face_area=RING.face_area,
        floor_share=phi,
    )
    assert np.mean(cont) == pytest.approx(np.mean(thesis), rel=1e-12)
    # the contact part sits where the asperities carry load, the floor everywhere
    assert np.min(cont) == pytest.approx(phi * np.mean(thesis), rel=1e-9, abs=1e-30)
    assert contact_power(c) == pytest.approx(
        np.mean(np.abs(c.boundary_friction * c.piston_velocity))
    )


def _run(power, running_in_power=None, **kw):
    def node(d: float) -> NodeState:
        return NodeState(depth=d, wear_power=power(d), blowby=1e-4)

    args = dict(
        coefficients=COEF,
        geometry=RING,
        crown=FLAT,
        mean_sliding_speed=U_MEAN,
        hours=500.0,
        limit=0.1e-3,
        max_hours=1e6,
        flat_step=2e-6,
        running_in_power=running_in_power,
    )
    return wear_with_feedback(node, **{**args, **kw})


def test_running_in_term_stays_on_the_new_face_and_steady_term_follows_the_worn_one():
    # the worn face carries a constant steady power P_s != P_0: the closed form is the
    # running-in on P_0 plus gamma P_s t (the alpha term is not scaled by the geometry)
    p0, ps = 177.5, 60.0
    fb = _run(lambda d: ps, running_in_power=p0)
    t = fb.hours * SECONDS_PER_HOUR
    running_in = worn_width_closed_form(
        t,
        alpha=COEF.alpha,
        beta=COEF.beta,
        gamma=0.0,
        mean_wear_power=p0,
        mean_sliding_speed=U_MEAN,
        face_area=RING.face_area,
    )
    exact = running_in + COEF.gamma * ps * t / RING.face_area
    np.testing.assert_allclose(fb.worn_width, exact, rtol=1e-6, atol=1e-13)
    # the thesis law (running-in on the worn face too) differs by the alpha term's share
    thesis = _run(lambda d: ps)
    assert thesis.worn_width[-1] < fb.worn_width[-1]


def test_wear_that_stalls_without_a_floor_and_goes_on_at_the_floor_rate_with_one():
    # the contact vanishes beyond 3 um of depth (film above lambda_h): the thesis law stalls,
    # the continuous law goes on at the floor phi c and reaches the limit at the time the
    # closed form gives
    p0, stall, phi = 177.5, 3e-6, 0.5

    def contact(d):
        return max(1.0 - d / stall, 0.0)

    thesis = _run(lambda d: p0 * contact(d))
    assert thesis.life_hours is None
    assert thesis.worn_width[-1] <= stall * (1.0 + 1e-6)  # saturates at the stall depth

    def power(d):
        return steady_power(
            wear_power_new=p0, contact_new=1.0, contact_worn=contact(d), floor_share=phi
        )

    cont = _run(power, running_in_power=p0)
    assert cont.life_hours is not None and math.isfinite(cont.life_hours)
    c = COEF.gamma * p0 / RING.face_area
    # beyond the stall: dW/dt = alpha e^{-beta U t} P0/A + phi c exactly
    late = cont.hours > 200.0
    rate = np.gradient(cont.worn_width, cont.hours * SECONDS_PER_HOUR)[late]
    excess = COEF.alpha * np.exp(-COEF.beta * U_MEAN * cont.hours[late] * 3600) * p0
    np.testing.assert_allclose(rate, excess / RING.face_area + phi * c, rtol=2e-3)
    # the life lies between the floor-only and the full-rate bounds
    assert 0.1e-3 / c / 3600 < cont.life_hours < 0.1e-3 / (phi * c) / 3600


def test_wear_work_of_the_continuous_law_is_the_metal_contact_part():
    """A starved film just below lambda_h over the whole stroke (lambda 4.8): the printed law
    charges the film's viscous shear as wear work, the continuous law only the boundary
    friction. Closed forms for U = 10 sin(theta): mean |U| = 20/pi, mean U^2 = 50."""
    n = 1440
    theta = np.linspace(0.0, 4.0 * np.pi, n, endpoint=False)
    u = 10.0 * np.sin(theta)
    fb = -np.sign(u) * 0.1 * 2000.0 * (5.0 - 4.8) / 4.0  # 10 N of metal contact
    cycle = SimpleNamespace(
        time=np.linspace(0.0, 0.1, n, endpoint=False),  # one cycle at 1200 rpm
        piston_velocity=u,
        friction_force=fb - 5.0 * u,  # contact plus viscous shear
        boundary_friction=fb,
        film_parameter=np.full(n, 4.8),
        speed_rpm=1200.0,
    )
    contact = wear_integrals(cycle, wear_law="continuous", lambda_hydrodynamic=5.0)
    printed = wear_integrals(cycle, wear_law="thesis", lambda_hydrodynamic=5.0)
    assert contact.mean_wear_power == pytest.approx(10.0 * 20.0 / math.pi, rel=2e-5)
    assert printed.mean_wear_power == pytest.approx(10.0 * 20.0 / math.pi + 5.0 * 50.0, rel=2e-5)
    assert printed.mean_wear_power == pytest.approx(integrals_of_cycle(cycle).mean_wear_power)
    # above lambda_h neither law wears
    lifted = SimpleNamespace(**{**vars(cycle), "film_parameter": np.full(n, 5.2)})
    for law in WEAR_LAWS:
        assert wear_integrals(lifted, wear_law=law, lambda_hydrodynamic=5.0).wear_work == 0.0
    # a record without a boundary friction keeps the printed law
    plain = SimpleNamespace(**{k: v for k, v in vars(cycle).items() if k != "boundary_friction"})
    assert wear_integrals(
        plain, wear_law="continuous", lambda_hydrodynamic=5.0
    ).mean_wear_power == pytest.approx(printed.mean_wear_power)
    with pytest.raises(InputError, match=r"wear\.wear_law"):
        wear_integrals(cycle, wear_law="archard", lambda_hydrodynamic=5.0)
