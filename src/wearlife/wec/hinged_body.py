r"""The Cummins body of a hinged flap: one DOF, the hinge angle θ (Yang, Hals & Moan eq. 1).

.. math:: (I_\theta + A_{\theta\theta}(\infty))\,\ddot\theta = M_{exc}(t) - M_r
          - C_{\theta\theta}\,\theta + \sum_c M_c

with :math:`I_\theta`, :math:`A_{\theta\theta}`, :math:`C_{\theta\theta}` and the excitation
moment of :class:`wearlife.hydro.hinge.HingedBody`, and the radiation memory moment
:math:`M_r` by the state-space fit of :func:`wearlife.hydro.state_space.fit_kernel` on the one
coordinate (Perez & Fossen 2009). Positions are in rad, forces in N m on this DOF.
"""

from __future__ import annotations

import xarray as xr

from wearlife.errors import InputError
from wearlife.hydro.dataset import heave_coefficients
from wearlife.hydro.hinge import HingedBody
from wearlife.hydro.state_space import RadiationStateSpace, fit_kernel
from wearlife.wec.body import Body


def hinged_body(
    hinged: HingedBody,
    ds: xr.Dataset,
    *,
    order: int | str = 6,
    omega_max: float | None = 6.0,
) -> tuple[Body, RadiationStateSpace, xr.Dataset]:
    """The time-domain body of ``hinged`` on the six-DOF dataset ``ds``.

    Parameters
    ----------
    hinged : HingedBody
        Hinge, mass and inertia of the body.
    ds : xarray.Dataset
        Hydrodynamics holding the body's six DOFs (:mod:`wearlife.hydro.dataset`).
    order : int or "auto"
        Radiation states (2 to 10), or chosen by the fit errors.
    omega_max : float, optional
        Upper end of the fitted band [rad/s]; 6 rad/s keeps the OSWEC fit within 1 % in the
        frequency domain (its damping turns negative near 16 rad/s, a BEM artefact).

    Returns
    -------
    (Body, RadiationStateSpace, xarray.Dataset)
        The body (DOF :attr:`HingedBody.dof`), its radiation fit with the fit errors, and the
        one-DOF dataset of the hinge angle (for the excitation and the frequency domain).
    """
    one = hinged.dataset(ds)
    c = heave_coefficients(one, hinged.dof)
    if not c.stiffness > 0.0:
        raise InputError(
            "hinge.mass",
            hinged.mass,
            f"leaves the body unstable about its hinge: restoring {c.stiffness:.4g} N m/rad <= 0 "
            "(the weight's moment exceeds the buoyancy's)",
        )
    fit = fit_kernel(c.omega, c.added_mass, c.damping, c.added_mass_inf, order, omega_max=omega_max)
    body = Body(
        dofs=(hinged.dof,),
        mass=[[hinged.moment_of_inertia]],
        added_mass_inf=[[c.added_mass_inf]],
        stiffness=[[c.stiffness]],
        ar=fit.a,
        br=fit.b.reshape(-1, 1),
        cr=fit.c.reshape(1, -1),
        dr=[[fit.d]],
    )
    return body, fit, one
