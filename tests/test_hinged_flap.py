"""A bottom-hinged flap (WEC-Sim's OSWEC) in the time domain against the frequency domain.

The flap's six-DOF capytaine coefficients about its centre of mass (the shipped
``oswec_flap_capytaine.nc``) become one coordinate, the hinge angle, by the rigid-body
kinematic transformation (:mod:`wearlife.hydro.hinge`); the time-domain body
(:mod:`wearlife.wec.hinged_body`) with a rotary damper at the hinge is checked against the
impedance solve of the same transformed coefficients
(:func:`wearlife.hydro.frequency_response.frequency_response`), and the transformation
itself against capytaine solving with the rotation centre at the hinge.

WEC-Sim's OSWEC example: hinge at z = -8.9 m, flap mass 127 000 kg, moment of inertia
1.85e6 kg m^2 about the centre of mass at z = -3.9 m, rotary PTO damping 1.2e7 N m s/rad,
water depth 10.9 m; regular wave H = 2.5 m, T = 8 s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from flap_cases import DAMPING, FLAP, oswec_dataset
from wearlife.errors import InputError
from wearlife.hydro.dataset import heave_coefficients
from wearlife.hydro.frequency_response import LinearPTO as FrequencyPTO
from wearlife.hydro.frequency_response import frequency_response
from wearlife.hydro.hinge import HingedBody, kinematic_vector
from wearlife.hydro.resonance import heave_natural_period
from wearlife.waves.sea import regular_sea
from wearlife.wec.hinged_body import hinged_body
from wearlife.wec.model import Excitation, WecMachine, simulate
from wearlife.wec.multibody import excitation_forces
from wearlife.wec.rotary_pto import RotaryPTO

HEIGHT, PERIOD = 2.5, 8.0
RAMP_PERIODS, STEADY_PERIODS = 10, 5


@pytest.fixture(scope="module")
def oswec():
    """The shipped flap coefficients (six DOFs about the centre of mass)."""
    return oswec_dataset()


@pytest.fixture(scope="module")
def flap(oswec):
    """(body, radiation fit, one-DOF dataset) of the hinged flap."""
    return hinged_body(FLAP, oswec)


def _harmonic(t: np.ndarray, x: np.ndarray, omega: float) -> complex:
    return complex(2.0 * np.mean(x * np.exp(-1j * omega * t)))


def test_kinematic_vector_moves_the_centre_of_mass_in_surge():
    """θ about a hinge 5 m below the reference point: surge 5 θ, pitch θ, nothing else."""
    t = kinematic_vector("Pitch", FLAP.hinge, FLAP.reference_point)
    np.testing.assert_allclose(t, [5.0, 0.0, 0.0, 0.0, 1.0, 0.0], atol=1e-15)
    assert FLAP.moment_of_inertia == pytest.approx(1.85e6 + 127_000.0 * 5.0**2)


def test_file_buoyancy_is_the_flap_box(oswec):
    """The file's waterplane and pitch stiffness are those of an 18 m x 1.8 m box.

    C_33 / rho g is the waterplane area 18 x 1.8 m; with V = (file mass) / rho the centre
    of buoyancy from C_55 about the centre of mass lies at -V / (2 A_wp) (a box from the
    waterline down), within 1 cm: the displaced volume the restoring uses is the hull's.
    """
    rho, g = oswec.attrs["rho"], oswec.attrs["g"]
    c = oswec["hydrostatic_stiffness"]

    def entry(mode):
        dof = f"oswec_flap__{mode}"
        return float(c.sel(radiating_dof=dof, influenced_dof=dof))

    area = entry("Heave") / (rho * g)
    assert area == pytest.approx(18.0 * 1.8, rel=1e-3)
    volume = FLAP.volume(oswec)
    i_wp = 18.0 * 1.8**3 / 12.0
    z_b = -3.9 + (entry("Pitch") / (rho * g) - i_wp) / volume
    assert z_b == pytest.approx(-volume / (2.0 * area), abs=0.01)


def test_natural_period_of_free_decay_matches_frequency_domain(flap):
    """Release from 0.05 rad in still water: the second cycle's period within 1 % of T_n.

    T_n solves omega^2 (I + A(omega)) = C of the hinge coordinate.
    """
    body, _, one = flap
    tn = heave_natural_period(heave_coefficients(one, FLAP.dof), FLAP.moment_of_inertia)
    r = simulate(
        WecMachine(body=body),
        duration=3.2 * tn,
        dt=tn / 800,
        output_dt=tn / 800,
        initial_position=0.05,
    )
    x, t = r.position, r.time
    up = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    crossings = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    assert np.diff(crossings)[1] == pytest.approx(tn, rel=0.01)


def _regular(flap, damping, *, steps=400):
    body, _, one = flap
    dt = PERIOD / steps
    duration = (RAMP_PERIODS + STEADY_PERIODS) * PERIOD
    grid = np.arange(round(duration / dt) + 2) * dt
    force = excitation_forces(
        one, [FLAP.dof], regular_sea(HEIGHT, PERIOD), grid, RAMP_PERIODS * PERIOD
    )
    machine = WecMachine(
        body=body,
        components=(RotaryPTO(damping=damping, dof=FLAP.dof),),
        excitation=Excitation(dt=dt, force=force),
    )
    return simulate(machine, duration=duration, dt=dt, output_dt=dt), duration


@pytest.mark.parametrize("damping", [DAMPING, 3.0 * DAMPING])
def test_regular_wave_angle_and_power_match_frequency_domain(flap, damping):
    """Flap angle amplitude and mean PTO power within 1 % of Z theta = M_exc; budget 1 %."""
    _, _, one = flap
    r, duration = _regular(flap, damping)
    t = r.time
    sel = t > duration - (STEADY_PERIODS - 1) * PERIOD - 1e-9
    omega = 2.0 * math.pi / PERIOD
    amplitude = abs(_harmonic(t[sel], r.position[sel], omega))
    i0 = int(np.flatnonzero(sel)[0])
    e = r.energies["pto"]
    power = (e[-1] - e[i0]) / (t[-1] - t[i0])
    pto = FrequencyPTO("oswec_flap", damping=damping, mode="Pitch")
    fr = frequency_response(one, np.array([omega]), dofs=[FLAP.dof], ptos=[pto])
    a = 0.5 * HEIGHT
    assert amplitude == pytest.approx(abs(fr.rao(FLAP.dof)[0]) * a, rel=0.01)
    assert power == pytest.approx(float(fr.pto_power(pto)[0]) * a**2, rel=0.01)
    assert abs(r.energy_balance(i0, -1)["relative_residual"]) < 0.01


def test_radiation_fit_errors_are_small(flap):
    """The one-coordinate fit (6 states to 6 rad/s) within 1 % and 2 % in the two domains."""
    _, fit, _ = flap
    assert fit.frequency_error < 0.01
    assert fit.time_error < 0.02


def test_statically_unstable_flap_is_refused(oswec):
    """A flap heavier than its buoyancy can right about a low hinge gives one clear error."""
    heavy = HingedBody(
        body="oswec_flap",
        hinge=(0.0, 0.0, -8.9),
        reference_point=(0.0, 0.0, -3.9),
        mass=4.0e5,
        center_of_mass=(0.0, 0.0, -3.9),
        inertia=1.85e6,
    )
    with pytest.raises(InputError, match="unstable about its hinge"):
        hinged_body(heavy, oswec)


def test_hinge_off_the_vertical_is_refused():
    with pytest.raises(InputError, match=r"hinge\.point"):
        HingedBody(
            body="oswec_flap",
            hinge=(1.0, 0.0, -8.9),
            reference_point=(0.0, 0.0, -3.9),
            mass=127_000.0,
            center_of_mass=(0.0, 0.0, -3.9),
            inertia=1.85e6,
        )
