"""The cost estimate of a WEC case follows its machine, not its case kind.

One integrator step costs ``SECONDS_PER_DOF_STEP`` per body DOF plus each component's
declared share (``cost.step`` of its class); an output sample keeps ``COLUMNS_PER_DOF`` per
DOF plus each component's declared columns. Checked here: a two-body case with a hydraulic
PTO costs a hydraulic circuit's share more per step than the same case with a linear one,
whichever form names the PTO; the bundled case's estimate is the one it had when the cost
was keyed by kind; and the columns a component declares are those a run keeps.
"""

import copy
import tomllib
from pathlib import Path

import pytest

from heave_rig import heave_rig
from paper_pto import paper_pto
from wearlife.config import guards, load_case, parse_case
from wearlife.dynamics.end_stops import EndStops
from wearlife.wec.end_stops import EndStopsComponent
from wearlife.wec.forces import LinearPTO, QuadraticDrag
from wearlife.wec.hydraulic_pto import HYDRAULIC_STEP, HydraulicPTO
from wearlife.wec.linear_generator import LinearGenerator
from wearlife.wec.linkage_cylinder import LinkageCylinder
from wearlife.wec.model import WecMachine, simulate

ROOT = Path(__file__).resolve().parents[1]
RM3 = ROOT / "examples" / "rm3_hydraulic.toml"


@pytest.fixture(scope="module")
def rm3_forms():
    """The hydraulic RM3 as [pto], as [[components]], and with a linear [pto] instead."""
    data = tomllib.loads(RM3.read_text())
    hydraulic = parse_case(data, RM3).config
    listed = copy.deepcopy(data)
    pto = listed.pop("pto")
    pto.pop("kind")
    listed["components"] = [{"type": "hydraulic_pto", **pto}]
    listed.pop("end_stops", None)
    components = parse_case(listed, RM3).config
    linear = copy.deepcopy(data)
    linear["pto"] = {"kind": "linear", "between": ["float", "spar"], "damping": 1.2e6}
    linear.pop("end_stops", None)
    return hydraulic, components, parse_case(linear, RM3).config


def _step_seconds(cfg) -> float:
    """Estimated seconds of the integrator steps alone (the synthesis term removed)."""
    cost = guards.estimate_cost("wec_bodies", cfg)
    sea, solver = cfg.sea_state, cfg.solver
    synth = sea.duration / (solver.excitation_dt or solver.dt)
    return cost.seconds - synth * sea.n_harmonics * guards.SECONDS_PER_HARMONIC_SAMPLE


def test_a_hydraulic_pto_between_two_bodies_costs_a_circuit_more_per_step(rm3_forms):
    hydraulic, components, linear = rm3_forms
    steps = hydraulic.sea_state.duration / hydraulic.solver.dt
    extra = _step_seconds(hydraulic) - _step_seconds(linear)
    assert extra == pytest.approx(steps * HYDRAULIC_STEP * guards.SECONDS_PER_DOF_STEP)
    # two heave DOFs and the circuit: (2 + 3) DOF steps against the linear case's 2
    assert _step_seconds(hydraulic) / _step_seconds(linear) == pytest.approx(2.5)
    # the machine, not the form of the case file, sets the cost
    assert guards.machine_parts(components) == [HydraulicPTO]
    assert _step_seconds(components) == pytest.approx(_step_seconds(hydraulic))
    assert (
        guards.estimate_cost("wec_bodies", hydraulic).memory_bytes
        > guards.estimate_cost("wec_bodies", linear).memory_bytes
    )


def test_two_hydraulic_cylinders_cost_two_circuits():
    cfg = load_case(ROOT / "examples" / "oswec_hydraulic.toml").config
    steps = cfg.sea_state.duration / cfg.solver.dt
    parts = guards.machine_parts(cfg)
    # two cylinders on the linkage and the hinge stops (state-free: no share of the step)
    assert sum(part is LinkageCylinder for part in parts) == 2 and guards.machine_dofs(cfg) == 1
    assert all(part.cost.step == 0.0 for part in parts if part is not LinkageCylinder)
    per_step = _step_seconds(cfg) / steps
    assert per_step == pytest.approx(guards.SECONDS_PER_DOF_STEP * (1 + 2 * HYDRAULIC_STEP))


def test_the_bundled_case_costs_what_it_did_when_the_cost_followed_the_kind():
    """1e-5 s per step: the constant of the ``wec`` kind before, now 1 DOF + a hydraulic PTO."""
    cfg = load_case(ROOT / "src" / "wearlife" / "data" / "wec_sphere.toml").config
    sea, solver = cfg.sea_state, cfg.solver
    steps = sea.duration / solver.dt
    synth = sea.duration / (solver.excitation_dt or solver.dt)
    before = steps * 1.0e-5 + synth * sea.n_harmonics * 5.0e-9
    assert guards.estimate_cost("wec", cfg).seconds == pytest.approx(before, rel=1e-12)


def test_the_columns_a_component_declares_are_those_a_run_keeps():
    rig = heave_rig()
    parts = (
        HydraulicPTO(pto=paper_pto()),
        QuadraticDrag(coefficient=100.0),
        EndStopsComponent(stops=EndStops(lower=-2.0, upper=2.0), name="stops"),
        LinearGenerator(force_constant=1e3, coil_resistance=0.5, load_resistance=1.0),
        LinearPTO(damping=1e3, name="damper"),
    )

    def columns(components) -> int:
        machine = WecMachine(body=rig, components=components)
        run = simulate(machine, prescribed=(0.5, 0.6), duration=0.2, dt=0.01, output_dt=0.01)
        return len(run.dataset.data_vars)

    bare = columns(())
    for part in parts:
        assert columns((part,)) - bare == type(part).cost.columns, type(part).__name__
