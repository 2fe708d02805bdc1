r"""The hydraulic PTO component against its analytic linearisation (an independent check).

Reduced configuration (the seed-1 components of :class:`~wearlife.wec.hydraulic_pto.HydraulicPTO`,
parameters chosen so that the small-amplitude physics are linear):

* check valves held open: cracking pressure 0 and an opening ramp whose corner width δ_v is
  far wider than the pressures met (δ_v = 1 GPa ≫ Δ_o = 1 kPa), so each valve's opening
  fraction is σ(ΔP) ≈ sigmoid(ΔP/δ_v) and the two valves on a chamber (A→HP forward, LP→A
  reverse) pass, since the flow law is odd, :math:`Q_{out} = f(\Delta P)[\sigma(\Delta P) +
  \sigma(-\Delta P)]`, a two-way valve of opening 2σ(0) ≈ 1 (sigmoid(u) + sigmoid(−u) = 1);
* laminar valves: a transition Reynolds number so high that Borutzky's eq. 12 stays on its
  laminar branch (pressure drops ≪ ΔP_t = ρλ²/2, λ = νR_t/(2c_dD), here ΔP_t ≈ 1.3 GPa);
  its slope :math:`G_1 = 2c_d^2AD/(\rho\nu R_t)` (:func:`laminar_slope`), so the chamber's
  conductance to the accumulators is :math:`G = 2\sigma(0) G_1`;
* HP and LP accumulators at the same pressure p_0 and 10 m³ of gas: both stay at p_0, the
  motor sees no pressure difference and does not turn; seal friction off.

Linearisation (Yang, Hals & Moan eqs. 5–9; Merritt, *Hydraulic Control Systems*, the oil
spring). Chamber i (area A_i, volume V_i at the mean position) holds oil of reference volume
U_i with :math:`P_i = \beta\ln(U_i/V_i)` and :math:`\dot U_i = -G(P_i - p_0)`. About
:math:`U_0 = V_i e^{p_0/\beta}`:

.. math:: \delta\dot P_i = \frac{\beta}{V_i}\Big(-G e^{-p_0/\beta}\,\delta P_i
          \mp A_i \dot X\Big)

(−: chamber A grows with X; +: chamber B shrinks). The chamber force :math:`\pm A_i\delta P_i`
is then a Maxwell element, the oil spring :math:`K_i = \beta A_i^2/V_i` in series with the
valve damper :math:`c_i = A_i^2 e^{p_0/\beta}/G`, of mechanical impedance (force per velocity)

.. math:: Z_i(\omega) = \frac{K_i c_i}{K_i + i\omega c_i}, \qquad
          F_{pto} = -(Z_A + Z_B)\,\dot X,

equivalent at one frequency to a parallel damper :math:`\Re Z` and spring :math:`\omega\,
(-\Im Z)`. The buoy's heave RAO with this PTO is the frequency-domain solution
:math:`\hat X/a = \hat F_{exc}/[-\omega^2(M + A(\omega)) + i\omega(B(\omega) + Z(\omega)) + C]`.

Energy: the Maxwell element dissipates ½ Re Z ω²|X|² per cycle; in the component that is the
valve loss plus the compressibility exchange (the enthalpy deficit P − Π(P) of the chamber oil,
a fraction ~p_0/β = 1.3e-3 of it, :mod:`wearlife.hydraulics.chamber`).

Tolerances: on the test rig (prescribed motion, no hydrodynamics) the neglected terms are
the second-order ones, |δP|/(4ΔP_t) ~ 1e-4 for the valve law and A|X|/V ~ 1e-4 for the
chamber law, and the BDF2 phase error (ω dt)²/12 ~ 1e-5: 0.1 % and 1 mrad (measured by
``scripts/hydraulic_pto_linearised.py``: 2e-5 in force, 1e-4 in dissipation). On the buoy
the radiation state-space fit adds its error (`test_buoy.py` bounds it by 2 % over
0.3–2 rad/s; measured here ≤ 3e-4): 0.5 % and 5 mrad.
"""

import math

import numpy as np
import pytest

from heave_rig import heave_rig
from wearlife.hydraulics.accumulator import Accumulator
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.check_valve import CheckValve, laminar_slope
from wearlife.hydraulics.motor import Generator, Motor, Shaft
from wearlife.hydraulics.oil import Oil
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.state_space import fit_radiation_state_space
from wearlife.tribology.seal_friction import SealFriction
from wearlife.wec.body import Body
from wearlife.wec.hydraulic_pto import HydraulicPTO
from wearlife.wec.model import Excitation, WecMachine, simulate

P0 = 2.0e6  # Pa, HP = LP pressure
OIL = Oil()
CYLINDER = Cylinder(piston_area=0.01, rod_area=0.0025, stroke=2.0, dead_volume=0.6)
VALVE = CheckValve(
    diameter=0.04,
    transition_reynolds=1.8e6,
    cracking_pressure=0.0,
    opening_range=1.0e3,
    opening_width=1.0e9,
)


def _accumulator() -> Accumulator:
    return Accumulator(precharge_pressure=1.0e6, gas_volume=10.0, initial_pressure=P0)


LINEAR_PTO = PTO(
    oil=OIL,
    cylinder=CYLINDER,
    valve=VALVE,
    high_pressure=_accumulator(),
    low_pressure=_accumulator(),
    motor=Motor(displacement=6.4e-6),
    shaft=Shaft(stiffness=1.0e4, damping=2.0),
    generator=Generator(damping=0.73, inertia=0.2),
    seal=SealFriction(preload=1e-9, pressure_coefficient=0.0, coulomb=0.0, static=0.0, viscous=0.0),
)


def _softplus(x: float) -> float:
    return max(x, 0.0) + math.log1p(math.exp(-abs(x)))


def pto_impedance(omega: float, mean_position: float = 0.0) -> complex:
    """Z_A + Z_B [N s/m] of the module docstring at the piston's mean position [m]."""
    beta, cyl, v = OIL.bulk_modulus, CYLINDER, VALVE
    sigma0 = (
        v.opening_width
        / v.opening_range
        * (
            _softplus(-v.cracking_pressure / v.opening_width)
            - _softplus(-(v.cracking_pressure + v.opening_range) / v.opening_width)
        )
    )
    g = 2.0 * sigma0 * laminar_slope(v, OIL.density, OIL.kinematic_viscosity)
    half = cyl.stroke / 2.0
    z = 0.0j
    for area, volume in (
        (cyl.piston_area, cyl.dead_volume + cyl.piston_area * (half + mean_position)),
        (cyl.annulus_area, cyl.dead_volume + cyl.annulus_area * (half - mean_position)),
    ):
        k = beta * area**2 / volume
        c = area**2 * math.exp(P0 / beta) / g
        z += k * c / (k + 1j * omega * c)
    return z


def _steady_harmonic(t: np.ndarray, x: np.ndarray, omega: float) -> complex:
    """Complex amplitude X of x(t) ~ x_mean + Re(X e^{i omega t}) by least squares."""
    design = np.column_stack([np.cos(omega * t), -np.sin(omega * t), np.ones_like(t)])
    re, im, _ = np.linalg.lstsq(design, x, rcond=None)[0]
    return re + 1j * im


def test_reduced_configuration_is_a_maxwell_element_of_comparable_size():
    """The check is not trivial: spring and damper both matter against the buoy's C = ρgπr²."""
    z = pto_impedance(1.0)
    k_eq, c_eq = -z.imag * 1.0, z.real
    assert 0.1 < k_eq / hemisphere(5.0).stiffness < 3.0
    assert 1e5 < c_eq < 1e6
    # the corner frequency K/c of the Maxwell element lies inside the wave band
    assert 0.5 < pto_impedance(1.0).real / pto_impedance(2.0).real < 3.0


@pytest.mark.parametrize("omega", [0.5, 1.0, 2.0])
def test_rig_force_and_valve_loss_match_linearised_impedance(omega):
    """Prescribed X = a sin ωt: chamber force = −Z iω X̂; dissipation = ½ Re Z ω² a²."""
    amplitude, period = 0.01, 2.0 * math.pi / omega
    body = heave_rig()
    res = simulate(
        WecMachine(body=body, components=(HydraulicPTO(pto=LINEAR_PTO),)),
        duration=20.0 + 5 * period,
        dt=0.005,
        output_dt=0.005,
        prescribed=(amplitude, omega),
    )
    sel = res.time > res.time[-1] - 4 * period
    t = res.time[sel]
    x_hat = _steady_harmonic(t, res.position[sel], omega)
    assert abs(x_hat) == pytest.approx(amplitude, rel=1e-6)
    force = _steady_harmonic(t, res.output("pto.oil_force")[sel], omega)
    expected = -pto_impedance(omega) * 1j * omega * x_hat
    assert abs(force) / abs(expected) == pytest.approx(1.0, abs=1e-3)
    assert abs(np.angle(force / expected)) < 1e-3  # rad
    n = round(4 * period / 0.005)
    loss = np.mean(res.output("pto.valves")[-n:] + res.output("pto.compressibility_exchange")[-n:])
    assert loss == pytest.approx(
        0.5 * pto_impedance(omega).real * (omega * amplitude) ** 2, rel=1e-3
    )


@pytest.fixture(scope="module")
def buoy():
    coeffs = hemisphere(5.0)
    rad = fit_radiation_state_space(coeffs, 5)
    body = Body.heave_from_fit(mass=displaced_mass(5.0), coeffs=coeffs, rad=rad)
    return coeffs, body


@pytest.mark.parametrize("omega", [0.6, 1.0, 1.6])
def test_buoy_in_regular_wave_matches_frequency_domain_rao(buoy, omega):
    """Small regular wave (a = 0.01 m): the hydraulic-PTO buoy reaches the linear RAO."""
    coeffs, body = buoy
    a_w, b_w, f_w = coeffs.at(np.array([omega]))
    wave = 0.01  # m, wave amplitude
    mean_position = P0 * (CYLINDER.piston_area - CYLINDER.annulus_area) / coeffs.stiffness
    z_pto = pto_impedance(omega, mean_position)
    z_total = (
        -(omega**2) * (body.mass[0, 0] + a_w[0]) + 1j * omega * (b_w[0] + z_pto) + coeffs.stiffness
    )
    rao = f_w[0] / z_total
    period, dt = 2.0 * math.pi / omega, 0.01
    duration = max(25 * period, 150.0)
    grid = np.arange(round(duration / dt) + 2) * dt
    force = wave * np.abs(f_w[0]) * np.cos(omega * grid + np.angle(f_w[0]))
    res = simulate(
        WecMachine(
            body=body,
            components=(HydraulicPTO(pto=LINEAR_PTO),),
            excitation=Excitation(dt=dt, force=force),
        ),
        duration=duration,
        dt=dt,
        output_dt=0.05,
    )
    sel = res.time > res.time[-1] - 8 * period
    x_td = _steady_harmonic(res.time[sel], res.position[sel], omega) / wave
    assert abs(x_td) / abs(rao) == pytest.approx(1.0, abs=5e-3)
    assert abs(np.angle(x_td / rao)) < 5e-3  # rad
    # the PTO changes the answer: the RAO without it differs by far more than the tolerance
    free = f_w[0] / (z_total - 1j * omega * z_pto)
    assert abs(abs(free) / abs(rao) - 1.0) > 0.1
