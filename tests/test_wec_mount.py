"""The mount every component kernel acts through (wearlife.wec.mount).

For each mounted component, on three DOFs with the mount between DOF 2 (a) and DOF 0 (b):

* the kernel's force on a is +f and on b is -f (Newton's third law), DOF 1 and the forces of
  other components are kept, the motion is not touched;
* f and the outputs are those of the same component on one DOF moving with the relative
  motion x_a - x_b, v_a - v_b (the kinematics of the mount, computed independently here);
* the fixed reference (``other = None``) is that one DOF alone.
"""

from __future__ import annotations

import numpy as np
import pytest

from paper_pto import paper_pto
from wearlife.dynamics.end_stops import EndStops
from wearlife.wec.end_stops import EndStopsComponent
from wearlife.wec.forces import LinearPTO, MooringSpring, QuadraticDrag
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.linear_generator import LinearGenerator
from wearlife.wec.mount import Mounted

N = 3
XA, XB, VA, VB = 2.3, -0.6, 0.45, -0.8  # past the upper stop, alone and relative
STOPS = EndStops(lower=-1.5, upper=2.0, law="hunt_crossley", damping=0.5)


class _Dofs:
    """Stand-in body: DOFs named a, b, c."""

    n_dof = N

    def dof_index(self, d):
        return "abc".index(d or "a")


COMPONENTS = [
    lambda **m: LinearPTO(damping=2.0e5, stiffness=3.0e4, **m),
    lambda **m: QuadraticDrag(coefficient=4.0e4, **m),
    lambda **m: MooringSpring(stiffness=5.0e4, **m),
    lambda **m: EndStopsComponent(stops=STOPS, **m),
    lambda **m: HydraulicPTO(pto=paper_pto(), **m),
    lambda **m: LinearGenerator(
        force_constant=1.0e3, coil_resistance=0.5, load_resistance=2.0, **m
    ),
]


def _call(comp, positions, velocities, body):
    n = body.n_dof
    x0 = np.zeros(n)
    y = comp.initial_state(body, x0) * 1.05  # away from rest, so the states matter
    p = comp.parameters(body)
    aux = np.zeros(3 * n + len(comp.outputs))
    aux[:n], aux[n : 2 * n] = positions, velocities
    aux[2 * n : 3 * n] = 5.0  # forces of other components, kept
    dy = np.zeros(y.size)
    comp.kernel(0.0, y, p, dy, aux, n, 0, 0, 3 * n)
    return aux, dy


@pytest.mark.parametrize("make", COMPONENTS)
def test_between_two_dofs_is_one_dof_on_the_relative_motion(make):
    both = make(dof="c", other="a")
    aux, dy = _call(both, [XB, 0.3, XA], [VB, -0.2, VA], _Dofs())
    assert aux[:N].tolist() == [XB, 0.3, XA] and aux[N : 2 * N].tolist() == [VB, -0.2, VA]
    f = aux[2 * N + 2] - 5.0
    assert aux[2 * N + 0] - 5.0 == pytest.approx(-f, rel=1e-14, abs=1e-9)
    assert aux[2 * N + 1] == 5.0

    class _One:
        n_dof = 1

        def dof_index(self, d):
            return 0

    one = make()
    aux1, dy1 = _call(one, [XA - XB], [VA - VB], _One())
    assert f == pytest.approx(aux1[2] - 5.0, rel=1e-12, abs=1e-9)
    assert f != 0.0
    np.testing.assert_allclose(aux[3 * N :], aux1[3:], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(dy, dy1, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("make", COMPONENTS)
def test_fixed_reference_is_the_one_dof(make):
    aux, _ = _call(make(dof="c"), [XB, 0.3, XA], [VB, -0.2, VA], _Dofs())
    assert aux[2 * N + 0] == 5.0 and aux[2 * N + 1] == 5.0
    assert aux[2 * N + 2] != 5.0


def test_static_force_and_relative_position_follow_the_mount():
    m = Mounted(dof="c", other="a")
    body = _Dofs()
    assert m.relative(body, np.array([XB, 0.3, XA])) == pytest.approx(XA - XB)
    assert m.spread(body, 2.0).tolist() == [-2.0, 0.0, 2.0]
    assert m.mount_parameters(body).tolist() == [2.0, 0.0]
    assert Mounted(dof="b").mount_parameters(body).tolist() == [1.0, -1.0]
    pto = HydraulicPTO(pto=paper_pto(), dof="c", other="a")
    one = HydraulicPTO(pto=paper_pto(), dof="c")
    f = one.static_force(body)[2]
    assert f != 0.0
    assert pto.static_force(body).tolist() == [-f, 0.0, f]


def test_units_follow_the_dof_type():
    """A pitch DOF's outputs are in rad, rad/s and N m; a heave DOF's in m, m/s and N."""
    from wearlife.wec.body import Body
    from wearlife.wec.model import layout

    body = Body(
        dofs=("a__Heave", "a__Pitch"),
        mass=np.eye(2),
        added_mass_inf=np.zeros((2, 2)),
        stiffness=np.eye(2),
        ar=np.zeros((0, 0)),
        br=np.zeros((0, 2)),
        cr=np.zeros((2, 0)),
        dr=np.zeros((2, 2)),
    )
    lay = layout(body, ())
    units = dict(zip(lay.output_names, lay.output_units, strict=True))
    assert [units[f"a__Heave.{o}"] for o in ("position", "velocity", "net_force")] == [
        "m",
        "m/s",
        "N",
    ]
    assert [units[f"a__Pitch.{o}"] for o in ("position", "velocity", "net_force")] == [
        "rad",
        "rad/s",
        "N m",
    ]
