"""The WEC kernel with the hydraulic PTO: conservation, energy balance, convergence, latching.

Standalone PTO checks drive the piston by a prescribed sinusoid; coupled checks use the
documented surrogate hemisphere (2-state radiation) of ``tests/surrogate_buoy.py``.
"""

import dataclasses

import numpy as np
import pytest
from scipy import stats

from heave_rig import heave_rig
from paper_pto import paper_pto
from surrogate_buoy import hemisphere_surrogate, surrogate_excitation
from wearlife.errors import InputError, SimulationError
from wearlife.hydraulics.accumulator import gas_pressure
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.latching import Latching
from wearlife.wec.forces import QuadraticDrag
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.latching import LatchController
from wearlife.wec.model import WecMachine, assemble, simulate

LATCH = Latching(enabled=True, rule="duration", duration=6.0, position_limit=0.2)
DURATION = 300.0
#: a test rig: the body is not integrated when the motion is prescribed
RIG = heave_rig()


def simulate_wec(buoy, pto, excitation, *, latching=None, drag=None, **kw):
    """The surrogate buoy with the hydraulic PTO (and drag, latching) on the WEC kernel."""
    comps = (HydraulicPTO(pto=pto),) + (() if drag is None else (QuadraticDrag(coefficient=drag),))
    machine = WecMachine(
        body=buoy,
        components=comps,
        excitation=excitation,
        controller=None if latching is None else LatchController(latching=latching),
    )
    return simulate(machine, **kw)


def simulate_prescribed(pto, *, amplitude, omega, **kw):
    """The PTO alone, driven by X = a sin(ωt)."""
    return simulate(
        WecMachine(body=RIG, components=(HydraulicPTO(pto=pto),)),
        prescribed=(amplitude, omega),
        **kw,
    )


@pytest.fixture(scope="module")
def prescribed():
    return simulate_prescribed(
        paper_pto(), amplitude=0.5, omega=0.6, duration=60.0, dt=0.01, output_dt=0.01
    )


@pytest.fixture(scope="module")
def sea():
    return surrogate_excitation(duration=DURATION, dt=0.05, seed=3)[0]


def _run(sea, *, latching=None, dt=0.01, tighten=1.0, duration=DURATION):
    return simulate_wec(
        hemisphere_surrogate(),
        paper_pto().tightened(tighten),
        sea,
        duration=duration,
        dt=dt,
        output_dt=0.05,
        latching=latching,
    )


@pytest.fixture(scope="module")
def runs(sea):
    return {False: _run(sea), True: _run(sea, latching=LATCH)}


def test_prescribed_oil_mass_conserved(prescribed):
    oil = prescribed.output("pto.oil_volume")
    assert np.max(np.abs(oil / oil[0] - 1.0)) < 1e-3 * 1e-6  # far inside the 0.1 % target


@pytest.mark.parametrize("latched", [False, True])
def test_coupled_oil_mass_conserved(runs, latched):
    oil = runs[latched].output("pto.oil_volume")
    assert np.max(np.abs(oil / oil[0] - 1.0)) < 1e-9


def test_prescribed_energy_balance(prescribed):
    eb = prescribed.energy_balance()
    assert eb["input"] > 0.0
    assert abs(eb["relative_residual"]) < 0.01
    assert abs(eb["relative_residual"]) < 1e-4  # what it actually achieves
    assert eb["generator"] > 0.5 * eb["input"]
    assert all(v >= 0.0 for k, v in eb["losses"].items() if k != "compressibility_exchange")


@pytest.mark.parametrize("latched", [False, True])
def test_coupled_energy_balance(runs, latched):
    eb = runs[latched].energy_balance()
    assert eb["input"] > 0.0
    assert abs(eb["relative_residual"]) < 0.01
    if latched:
        assert eb["losses"]["latching"] > 0.0


def test_orifice_valve_model_runs_with_closed_energy_budget(sea):
    base = paper_pto()
    pto = dataclasses.replace(base, valve=dataclasses.replace(base.valve, model="orifice"))
    r = simulate_wec(hemisphere_surrogate(), pto, sea, duration=100.0, dt=0.01, output_dt=0.05)
    assert abs(r.energy_balance()["relative_residual"]) < 0.01
    assert r.energy_balance()["losses"]["valves"] > 0.0


def test_high_pressure_accumulator_follows_isentrope_of_integrated_inflow(prescribed):
    """HP pressure vs eq. 15 with the inflow integrated from the recorded valve/motor flows."""
    r = prescribed
    pto = paper_pto()
    q_in = r.output("pto.flow_ah") + r.output("pto.flow_bh") - r.output("pto.flow_motor")
    inflow = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(r.time) * (q_in[1:] + q_in[:-1]))])
    hp = pto.high_pressure
    expected = gas_pressure(
        hp.initial_gas_volume - inflow, hp.precharge_pressure, hp.gas_volume, hp.gamma
    )
    assert np.max(np.abs(r.output("pto.pressure_hp") / expected - 1.0)) < 2e-3


def _statistics(r):
    sel = r.time >= 100.0
    v = r.velocity[sel]
    return np.array(
        [
            np.mean(np.abs(v)),
            np.std(v),
            np.std(r.position[sel]),
            np.mean(r.output("pto.normal_force")[sel]),
            r.energy_balance()["generator"],
        ]
    )


@pytest.mark.parametrize("latched", [False, True])
@pytest.mark.parametrize(("dt", "tighten"), [(0.005, 1.0), (0.01, 10.0)])
def test_convergence_in_step_and_regularisation(sea, runs, latched, dt, tighten):
    base = _statistics(runs[latched])
    other = _statistics(_run(sea, latching=LATCH if latched else None, dt=dt, tighten=tighten))
    assert np.max(np.abs(other / base - 1.0)) < 0.01


def test_latch_holds_piston_and_raises_kurtosis(runs):
    r = runs[True]
    assert r.clamped.mean() > 0.1
    assert np.max(np.abs(r.velocity[r.clamped])) < 1e-12
    sel = r.time >= 100.0
    k_on = stats.kurtosis(r.position[sel], fisher=False)
    k_off = stats.kurtosis(runs[False].position[sel], fisher=False)
    assert k_on > k_off + 0.2


def test_force_rule_limits(sea, runs):
    """Holding force 0: the latch never holds (the buoy is never force-free at a reversal);
    an unreachable holding force: the cap ``max_duration`` acts exactly as a fixed hold."""
    never = _run(
        sea,
        latching=Latching(enabled=True, rule="force", release_force=0.0, position_limit=0.2),
        duration=100.0,
    )
    assert not never.clamped.any()
    capped = _run(
        sea,
        latching=Latching(
            enabled=True,
            rule="force",
            release_force=1e12,
            max_duration=LATCH.duration,
            position_limit=LATCH.position_limit,
        ),
    )
    np.testing.assert_allclose(capped.position, runs[True].position, rtol=0, atol=1e-12)


def test_stroke_overrun_raises_simulation_error(sea):
    short = dataclasses.replace(
        paper_pto(),
        cylinder=Cylinder(piston_area=4.07e-3, rod_area=1.02e-3, stroke=0.6, dead_volume=1e-4),
    )
    with pytest.raises(SimulationError, match=r"t = .* s .*position="):
        simulate_wec(hemisphere_surrogate(), short, sea, duration=100.0, dt=0.01, output_dt=0.05)


def test_chunked_run_with_progress_matches_single_call(sea, runs):
    seen = []
    r = simulate_wec(
        hemisphere_surrogate(),
        paper_pto(),
        sea,
        duration=DURATION,
        dt=0.01,
        output_dt=0.05,
        latching=LATCH,
        progress=seen.append,
    )
    ref = runs[True]
    assert len(seen) > 10 and seen[-1] == 1.0 and np.all(np.diff(seen) > 0)
    assert r.time.shape == ref.time.shape
    np.testing.assert_allclose(r.position, ref.position, rtol=0, atol=1e-6)
    for name, e in ref.energies.items():
        np.testing.assert_allclose(r.energies[name][-1], e[-1], rtol=1e-6, atol=1e-3)


def test_core_agrees_with_independent_stiff_integrator(sea):
    """Independent method: scipy's adaptive BDF on the core's own right-hand side (no latch).

    The reference (rtol 1e-8) is converged to ~1e-7 m (Radau 1e-10 agrees); the core's fixed
    dt = 0.01 s BDF2 stays within 2 % of the heave std pointwise over 20 s, and refining its
    step to 0.0025 s brings it closer.
    """
    from scipy.integrate import solve_ivp

    duration = 20.0
    machine = WecMachine(
        body=hemisphere_surrogate(), components=(HydraulicPTO(pto=paper_pto()),), excitation=sea
    )
    a = assemble(machine, duration=duration)
    aux = np.empty(a.layout.n_outputs)

    def fun(t, y):
        dy = np.empty(y.size)
        a.rhs(t, np.ascontiguousarray(y), a.p, a.fexc, False, dy, aux)
        return dy

    t_eval = np.arange(round(duration / 0.05) + 1) * 0.05
    ref = solve_ivp(
        fun, (0.0, duration), a.y0, method="BDF", rtol=1e-8, t_eval=t_eval, atol=1e-8 * a.typ
    )
    assert ref.success
    err = {
        dt: np.max(np.abs(_run(sea, dt=dt, duration=duration).position - ref.y[0]))
        for dt in (0.01, 0.0025)
    }
    assert err[0.01] < 0.02 * np.std(ref.y[0])
    assert err[0.0025] < 0.5 * err[0.01]


@pytest.fixture(scope="module")
def dragged(sea):
    """The unlatched surrogate run with Morison drag C_d = 1 on π r² (r = 5 m)."""
    drag = 0.5 * 1025.0 * 1.0 * np.pi * 25.0
    return drag, simulate_wec(
        hemisphere_surrogate(),
        paper_pto(),
        sea,
        drag=drag,
        duration=DURATION,
        dt=0.01,
        output_dt=0.01,
    )


def test_drag_dissipation_closes_the_energy_budget(dragged):
    """The drag loss column is ∫ B_q |V|³ dt, and the budget still closes with it."""
    drag, r = dragged
    eb = r.energy_balance()
    assert abs(eb["relative_residual"]) < 0.01
    direct = np.trapezoid(drag * np.abs(r.velocity) ** 3, r.time)
    assert eb["losses"]["viscous_drag"] == pytest.approx(direct, rel=2e-3)
    assert eb["losses"]["viscous_drag"] > 0.02 * eb["input"]


def test_drag_damps_the_fast_motion_most(runs, dragged):
    """Quadratic damping cuts the peak velocity by a larger fraction than the mean speed."""
    free, r = runs[False], dragged[1]
    sel_f, sel_d = free.time >= 100.0, r.time >= 100.0
    peak = np.max(np.abs(r.velocity[sel_d])) / np.max(np.abs(free.velocity[sel_f]))
    mean = np.mean(np.abs(r.velocity[sel_d])) / np.mean(np.abs(free.velocity[sel_f]))
    assert peak < mean < 1.0


def test_negative_drag_is_refused():
    with pytest.raises(InputError, match=r"buoy\.drag"):
        QuadraticDrag(coefficient=-1.0)
