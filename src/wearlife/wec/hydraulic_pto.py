r"""The hydraulic PTO of Yang, Hals & Moan as a WEC component (their eqs. 5–15, Fig. 2).

Double-acting cylinder (chambers A, B) → four check valves in a rectifying bridge
(A→HP, B→HP, LP→A, LP→B) → high-pressure accumulator → motor → shaft → generator →
low-pressure accumulator → back to the chambers; the piston seal rubs on the bore. The
physics are the functions of :mod:`wearlife.hydraulics.chamber`, :mod:`~.check_valve`,
:mod:`~.accumulator`, :mod:`~.motor` and :mod:`wearlife.tribology.seal_friction`; this module
only connects them. The piston moves with its mount (:mod:`wearlife.wec.mount`: one body DOF,
or the relative motion of two bodies), and its force along the mount is
:math:`F_{pto} = P_A A_A - P_B A_B - F_f(V)` (oil force minus seal friction).

States: ``U_A, U_B`` (chamber oil as reference volume [m³]), ``Vg_H, Vg_L`` (accumulator gas
volumes [m³]), ``omega_m`` (motor speed [rad/s]), ``theta`` (shaft twist [rad]),
``omega_g`` (generator speed [rad/s]).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wearlife.errors import InputError
from wearlife.hydraulics.accumulator import gas_energy, gas_pressure
from wearlife.hydraulics.chamber import (
    chamber_energy,
    chamber_pressure,
    chamber_volumes,
    compressibility_exchange,
    initial_oil,
)
from wearlife.hydraulics.check_valve import VALVE_MODELS, check_valve_flow
from wearlife.hydraulics.motor import motor_leakage, motor_loss_torque
from wearlife.hydraulics.pto import PTO
from wearlife.tribology.seal_friction import seal_friction_force, seal_normal_force
from wearlife.wec.component import Output, State, StepCost, parameter_array, step_cost
from wearlife.wec.mount import Mounted, mount_force, mount_motion

#: parameter array of the kernel after its mount, in order (dotted attributes of
#: :class:`HydraulicPTO`)
PARAMETERS = (
    "pto.cylinder.piston_area",
    "pto.cylinder.annulus_area",
    ("half_stroke", lambda c: c.pto.cylinder.stroke / 2.0),
    "pto.cylinder.dead_volume",
    "pto.oil.bulk_modulus",
    "pto.oil.density",
    "pto.oil.kinematic_viscosity",
    ("valve_model", lambda c: VALVE_MODELS[c.pto.valve.model]),
    "pto.valve.discharge_coefficient",
    "pto.valve.area",
    "pto.valve.diameter",
    "pto.valve.transition_reynolds",
    "pto.valve.orifice_transition",
    "pto.valve.cracking_pressure",
    "pto.valve.opening_width",
    "pto.valve.opening_range",
    "pto.high_pressure.precharge_pressure",
    "pto.high_pressure.gas_volume",
    "pto.low_pressure.precharge_pressure",
    "pto.low_pressure.gas_volume",
    "pto.high_pressure.gamma",
    "pto.motor.displacement",
    "pto.motor.slip_coefficient",
    "pto.motor.viscous_coefficient",
    "pto.motor.friction_coefficient",
    "pto.motor.speed_regularisation",
    "pto.motor.inertia",
    "pto.shaft.stiffness",
    "pto.shaft.damping",
    "pto.generator.inertia",
    "pto.generator.damping",
    "pto.seal.preload",
    "pto.seal.pressure_coefficient",
    "pto.seal.pressure_regularisation",
    "pto.seal.coulomb",
    "pto.seal.static",
    "pto.seal.viscous",
    "pto.seal.stribeck_velocity",
    "pto.seal.static_sharpness",
    "pto.seal.velocity_regularisation",
)

#: states of the circuit (:attr:`HydraulicPTO.states`)
N_STATES = 7
#: a hydraulic circuit's share of an integrator step, in DOF steps (:class:`StepCost`)
HYDRAULIC_STEP = 3.0

OUTPUTS = (
    Output("pressure_a", "Pa", tags=("chamber_pressure",)),
    Output("pressure_b", "Pa", tags=("chamber_pressure",)),
    Output("pressure_hp", "Pa", tags=("accumulator_pressure",)),
    Output("pressure_lp", "Pa", tags=("accumulator_pressure",)),
    Output("oil_force", "N", tags=("oil_force",)),
    Output("friction_force", "N", tags=("seal_friction_force",)),
    Output("normal_force", "N", tags=("seal_normal_force",)),
    Output("flow_ah", "m3/s"),
    Output("flow_bh", "m3/s"),
    Output("flow_la", "m3/s"),
    Output("flow_lb", "m3/s"),
    Output("flow_motor", "m3/s"),
    Output("volume_a", "m3", positive=True),
    Output("volume_b", "m3", positive=True),
    Output("oil_volume", "m3", tags=("oil_volume",)),
    Output("piston", "W", "internal", tags=("absorbed_power",)),
    Output("seal_friction", "W", "loss"),
    Output("valves", "W", "loss", tags=("oil_flow_loss",)),
    Output("compressibility_exchange", "W", "loss", tags=("oil_flow_loss",)),
    Output("motor_leakage", "W", "loss"),
    Output("motor_friction", "W", "loss"),
    Output("shaft_damping", "W", "loss"),
    Output("generator", "W", "useful"),
    Output("oil", "J", "stored"),
    Output("gas", "J", "stored"),
    Output("shaft", "J", "stored"),
    Output("force", "N", tags=("pto_force",)),
    Output("sealed_pressure", "Pa", tags=("sealed_pressure",)),
)


@njit(inline="always")
def hydraulic_pto_kernel(t, y, prm, dy, aux, n, s0, p0, a0):
    """Derivatives, outputs and body force of the hydraulic PTO (order of :data:`PARAMETERS`).

    The calling convention of every component kernel is :mod:`wearlife.wec.component`'s.
    """
    q = p0 + 1  # the parameters after the mount: prm[q + 1] is the first
    aa, ab, half, vdead = prm[q + 1], prm[q + 2], prm[q + 3], prm[q + 4]
    beta, rho, nu = prm[q + 5], prm[q + 6], prm[q + 7]
    model, cd, aval, dval, rt, do, pcr, dv, drange = (
        int(prm[q + 8]),
        prm[q + 9],
        prm[q + 10],
        prm[q + 11],
        prm[q + 12],
        prm[q + 13],
        prm[q + 14],
        prm[q + 15],
        prm[q + 16],
    )
    p0h, v0h, p0l, v0l, gamma = prm[q + 17], prm[q + 18], prm[q + 19], prm[q + 20], prm[q + 21]
    disp, cs, cv, cf, weps, jm = (
        prm[q + 22],
        prm[q + 23],
        prm[q + 24],
        prm[q + 25],
        prm[q + 26],
        prm[q + 27],
    )
    ks, csh, jg, cg = prm[q + 28], prm[q + 29], prm[q + 30], prm[q + 31]
    fpre, kp, dp, muc, mus, muv, vst, kst, veps = (
        prm[q + 32],
        prm[q + 33],
        prm[q + 34],
        prm[q + 35],
        prm[q + 36],
        prm[q + 37],
        prm[q + 38],
        prm[q + 39],
        prm[q + 40],
    )
    xk, vk = mount_motion(prm, p0, aux, n)
    mu = rho * nu
    # chambers
    va, vb = chamber_volumes(xk, aa, ab, half, vdead)
    ua = y[s0]
    ub = y[s0 + 1]
    pa = chamber_pressure(ua, va, beta)
    pb = chamber_pressure(ub, vb, beta)
    # accumulators
    vgh = y[s0 + 2]
    vgl = y[s0 + 3]
    ph = gas_pressure(vgh, p0h, v0h, gamma)
    pl = gas_pressure(vgl, p0l, v0l, gamma)
    # check valves (rectifying bridge)
    q_ah = check_valve_flow(pa - ph, model, cd, aval, dval, nu, rt, rho, do, pcr, drange, dv)
    q_bh = check_valve_flow(pb - ph, model, cd, aval, dval, nu, rt, rho, do, pcr, drange, dv)
    q_la = check_valve_flow(pl - pa, model, cd, aval, dval, nu, rt, rho, do, pcr, drange, dv)
    q_lb = check_valve_flow(pl - pb, model, cd, aval, dval, nu, rt, rho, do, pcr, drange, dv)
    # motor, shaft, generator
    wm = y[s0 + 4]
    th = y[s0 + 5]
    wg = y[s0 + 6]
    dpm = ph - pl
    q_leak = motor_leakage(dpm, disp, cs, mu)
    q_m = disp * wm + q_leak
    t_loss = motor_loss_torque(wm, dpm, disp, cv, cf, mu, weps)
    t_shaft = ks * th + csh * (wm - wg)
    t_gen = cg * wg
    # seal
    fn = seal_normal_force(pa - pb, fpre, kp, dp)
    ff = seal_friction_force(vk, fn, muc, mus, muv, vst, kst, veps)
    f_oil = pa * aa - pb * ab
    f_pto = f_oil - ff
    mount_force(prm, p0, aux, n, f_pto)
    # derivatives
    dy[s0] = q_la - q_ah
    dy[s0 + 1] = q_lb - q_bh
    dy[s0 + 2] = -(q_ah + q_bh - q_m)
    dy[s0 + 3] = -(q_m - q_la - q_lb)
    dy[s0 + 4] = (disp * dpm - t_loss - t_shaft) / jm
    dy[s0 + 5] = wm - wg
    dy[s0 + 6] = (t_shaft - t_gen) / jg
    # outputs (order of OUTPUTS)
    aux[a0] = pa
    aux[a0 + 1] = pb
    aux[a0 + 2] = ph
    aux[a0 + 3] = pl
    aux[a0 + 4] = f_oil
    aux[a0 + 5] = ff
    aux[a0 + 6] = fn
    aux[a0 + 7] = q_ah
    aux[a0 + 8] = q_bh
    aux[a0 + 9] = q_la
    aux[a0 + 10] = q_lb
    aux[a0 + 11] = q_m
    aux[a0 + 12] = va
    aux[a0 + 13] = vb
    aux[a0 + 14] = ua + ub + (v0h - vgh) + (v0l - vgl)
    aux[a0 + 15] = -f_pto * vk
    aux[a0 + 16] = ff * vk
    aux[a0 + 17] = q_ah * (pa - ph) + q_bh * (pb - ph) + q_la * (pl - pa) + q_lb * (pl - pb)
    aux[a0 + 18] = (
        compressibility_exchange(ua, va, pa, beta) * dy[s0]
        + compressibility_exchange(ub, vb, pb, beta) * dy[s0 + 1]
    )
    aux[a0 + 19] = q_leak * dpm
    aux[a0 + 20] = t_loss * wm
    aux[a0 + 21] = csh * (wm - wg) ** 2
    aux[a0 + 22] = t_gen * wg
    aux[a0 + 23] = chamber_energy(ua, va, pa, beta) + chamber_energy(ub, vb, pb, beta)
    aux[a0 + 24] = gas_energy(vgh, ph, gamma) + gas_energy(vgl, pl, gamma)
    aux[a0 + 25] = 0.5 * jm * wm * wm + 0.5 * jg * wg * wg + 0.5 * ks * th * th
    aux[a0 + 26] = f_pto
    aux[a0 + 27] = pa - pb


@dataclass(frozen=True, kw_only=True)
class HydraulicPTO(Mounted):
    """The hydraulic PTO of :class:`wearlife.hydraulics.pto.PTO` on its mount.

    The piston moves with the mount's x_r (:mod:`wearlife.wec.mount`): one body DOF, or
    the relative motion of two (the cylinder between float and spar; the seal slides at
    v_r), and its force :math:`F_{pto}` acts as +F on ``dof`` and -F on ``other`` (the
    reaction on the body holding the cylinder). The piston power :math:`-F_{pto} v_r` is
    the power the bodies deliver to the cylinder.

    Attributes
    ----------
    pto : PTO
        All hydraulic parameters (see each part's class for units).
    dof, other : str or None
        The mount: DOF ``dof`` (the body's first when ``None``) minus DOF ``other``
        (``None``: the fixed reference).
    name : str
        Label in state and output names.
    """

    pto: PTO
    name: str = "pto"

    #: seven stiff states, about three DOF steps a step (the hydraulic RM3 and flap against
    #: the linear ones, :data:`wearlife.config.guards.SECONDS_PER_DOF_STEP`)
    cost: ClassVar[StepCost] = step_cost(OUTPUTS, n_states=N_STATES, step=HYDRAULIC_STEP)

    def __post_init__(self) -> None:
        if self.pto.low_pressure.gamma != self.pto.high_pressure.gamma:
            raise InputError(
                "pto.low_pressure.gamma",
                self.pto.low_pressure.gamma,
                "must equal pto.high_pressure.gamma",
            )

    @property
    def states(self) -> tuple[State, ...]:
        """U_A, U_B, Vg_H, Vg_L, omega_m, theta, omega_g with their scales."""
        d = self.pto.cylinder.dead_volume
        gas = ("accumulator_gas_volume",)  # the high-pressure one first (accumulator_check)
        return (
            State("U_A", d, "m3", True),
            State("U_B", d, "m3", True),
            State("Vg_H", self.pto.high_pressure.gas_volume, "m3", True, gas),
            State("Vg_L", self.pto.low_pressure.gas_volume, "m3", True, gas),
            State("omega_m", 1.0, "rad/s"),
            State("theta", 1e-3, "rad"),
            State("omega_g", 1.0, "rad/s"),
        )

    @property
    def outputs(self) -> tuple[Output, ...]:
        """Pressures, forces, flows, volumes, powers and stored energies."""
        return OUTPUTS

    @property
    def kernel(self):
        """:func:`hydraulic_pto_kernel`."""
        return hydraulic_pto_kernel

    def parameters(self, body) -> np.ndarray:
        """Kernel parameters: the mount, then those of :data:`PARAMETERS`."""
        return np.concatenate([self.mount_parameters(body), parameter_array(self, PARAMETERS)])

    def static_force(self, body) -> np.ndarray:
        """Force at rest with both chambers at the LP pressure: p_L (A_A − A_B) along the mount."""
        cyl = self.pto.cylinder
        return self.spread(
            body, self.pto.low_pressure.initial_pressure * (cyl.piston_area - cyl.annulus_area)
        )

    def initial_state(self, body, x0: np.ndarray) -> np.ndarray:
        """Chambers at the LP pressure, accumulators at their initial pressures, at rest."""
        cyl, beta = self.pto.cylinder, self.pto.oil.bulk_modulus
        va, vb = chamber_volumes(
            self.relative(body, np.asarray(x0, dtype=float)),
            cyl.piston_area,
            cyl.annulus_area,
            cyl.stroke / 2.0,
            cyl.dead_volume,
        )
        pl0 = self.pto.low_pressure.initial_pressure
        return np.array(
            [
                initial_oil(va, pl0, beta),
                initial_oil(vb, pl0, beta),
                self.pto.high_pressure.initial_gas_volume,
                self.pto.low_pressure.initial_gas_volume,
                0.0,
                0.0,
                0.0,
            ]
        )


def accumulator_check(sim, pto: PTO, component: str = "pto") -> dict[str, float]:
    """Least oil held by each accumulator of a run ``sim`` (a ``WecResult``) [m³].

    The gas volumes are the states of ``component`` (the PTO component's name in ``sim``)
    tagged ``accumulator_gas_volume``, the high-pressure one first; the least oil is
    V0 - max(V_gas). Warns when one ran empty (its gas expanded beyond the precharge
    volume V0).
    """
    names = sim.tagged("accumulator_gas_volume", component)
    if len(names) != 2:
        raise KeyError(f"{component!r} has {len(names)} accumulator gas volumes {names}; need 2")
    out = {}
    for key, acc, state in zip(
        ("high_pressure", "low_pressure"), (pto.high_pressure, pto.low_pressure), names, strict=True
    ):
        least = float(acc.gas_volume - np.max(sim.output(state)))
        out[f"{key}_min_oil_volume"] = least
        if least < 0.0:
            warnings.warn(
                f"pto.{key}: the accumulator ran empty (gas expanded {-least:.3g} m^3 beyond "
                "its precharge volume); raise initial_pressure or lower precharge_pressure",
                stacklevel=2,
            )
    return out
