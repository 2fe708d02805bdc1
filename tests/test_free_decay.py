"""Heave free decay of the r = 5 m sphere: linear vs nonlinear hydrostatics, end stops."""

import numpy as np
import pytest

from wearlife.dynamics.end_stops import EndStops, count_contacts
from wearlife.dynamics.free_decay import sphere_free_decay
from wearlife.errors import InputError
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.resonance import heave_natural_frequency, heave_natural_period

R = 5.0


@pytest.fixture(scope="module")
def decays():
    return {
        (x0, law): sphere_free_decay(R, x0, hydrostatics=law, duration=16.0)
        for x0 in (1.0, 3.0, 5.0)
        for law in ("linear", "nonlinear")
    }


@pytest.mark.slow
def test_linear_decay_period_matches_frequency_domain_resonance(decays):
    """Period of the decay (second cycle) vs omega_n^2 (M + A(omega_n)) = C: within 1 %."""
    tn = heave_natural_period(hemisphere(R), displaced_mass(R))
    assert decays[1.0, "linear"].periods[1] == pytest.approx(tn, rel=0.01)


@pytest.mark.slow
def test_linear_decay_is_amplitude_independent(decays):
    lin1, lin5 = decays[1.0, "linear"], decays[5.0, "linear"]
    assert lin5.periods[0] == pytest.approx(lin1.periods[0], rel=1e-6)
    assert lin5.peaks[1] / 5.0 == pytest.approx(lin1.peaks[1], rel=1e-6)


@pytest.mark.slow
def test_nonlinear_agrees_with_linear_at_one_metre(decays):
    lin, non = decays[1.0, "linear"], decays[1.0, "nonlinear"]
    assert non.periods[0] == pytest.approx(lin.periods[0], rel=0.01)


@pytest.mark.slow
def test_nonlinear_softening_lengthens_the_period_with_release_height(decays):
    """The waterplane pi (r^2 - x^2) shrinks away from x = 0: softer, longer first period."""
    ratio = [
        decays[x0, "nonlinear"].periods[0] / decays[x0, "linear"].periods[0]
        for x0 in (1.0, 3.0, 5.0)
    ]
    assert 1.0 < ratio[0] < ratio[1] < ratio[2]
    # the first-order Lindstedt estimate for the cubic softening F = -C x (1 - x^2 / 3 r^2),
    # 1 + A^2 / (8 r^2), bounds the 1 m case from above (the amplitude decays within a cycle)
    assert ratio[0] < 1 + 1.0 / (8 * R**2)


@pytest.mark.slow
@pytest.mark.parametrize("law", ["linear", "nonlinear"])
def test_energy_balance(decays, law):
    assert decays[5.0, law].energy_error < 1e-6


def test_end_stops_hold_a_stroke_that_would_be_exceeded():
    stops = EndStops(lower=-1.5, upper=3.5)
    free = sphere_free_decay(R, 3.0, hydrostatics="nonlinear", duration=8.0)
    assert free.position.min() < stops.lower - 0.2  # the stroke would be exceeded
    held = sphere_free_decay(R, 3.0, hydrostatics="nonlinear", duration=8.0, end_stops=stops)
    contacts = count_contacts(held.time, held.position, held.velocity, stops)
    assert contacts.count == 1 and contacts.side[0] == -1
    # penetration below the undamped spring's v0 sqrt(m / k) (buoyancy and damping help)
    inertia = displaced_mass(R) + hemisphere(R).added_mass_inf
    depth = stops.lower - held.position.min()
    assert 0.0 < depth < contacts.impact_speed[0] * (inertia / stops.stiffness) ** 0.5
    assert held.end_stop_energy > 0.01 * held.radiated_energy
    assert held.energy_error < 0.01


def test_bad_hydrostatics_name():
    with pytest.raises(InputError, match="hydrostatics"):
        sphere_free_decay(R, 1.0, hydrostatics="exact")


def test_natural_frequency_solves_the_resonance_condition():
    coeffs = hemisphere(R)
    w = heave_natural_frequency(coeffs, 2.7e5)
    a = float(np.interp(w, coeffs.omega, coeffs.added_mass))
    assert w**2 * (2.7e5 + a) == pytest.approx(coeffs.stiffness, rel=1e-9)
    # heavier body, lower resonance
    assert heave_natural_frequency(coeffs, 5.4e5) < w
    with pytest.raises(InputError, match="no heave resonance"):
        heave_natural_frequency(coeffs, 1e12)
