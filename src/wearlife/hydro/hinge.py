r"""A rigid body hinged about a fixed horizontal axis: its one-coordinate hydrodynamics.

A body constrained to rotate by the angle :math:`\theta` about the axis :math:`\hat e` through
the hinge point H (a bottom-hinged flap: an oscillating surge converter) moves its reference
point r (the rotation centre of the file's six DOFs) and turns by

.. math:: \xi = T\,\theta, \qquad
          T = \begin{bmatrix} \hat e \times (r - H) \\ \hat e \end{bmatrix},

the rigid-body kinematic transformation of the six generalised modes (surge, sway, heave,
roll, pitch, yaw) about r: the hinge mode is a generalised mode that is a fixed combination
of the rigid ones (Newman 1994, "Wave effects on deformable bodies"; WEC-Sim's OSWEC, the
flap of which rotates about a hinge below its centre of mass). The normal velocity on the
hull, and so every radiation and excitation quantity, is linear in the modes, hence

.. math:: A_{\theta\theta}(\omega) = T^\top A(\omega)\,T,\quad
          B_{\theta\theta}(\omega) = T^\top B(\omega)\,T,\quad
          A_{\theta\theta}(\infty) = T^\top A(\infty)\,T,\quad
          X_\theta(\omega) = T^\top X(\omega),

the same numbers as a BEM solve with the rotation centre at the hinge (to the solver's precision).

The restoring moment is *not* :math:`T^\top C T`: the hydrostatic stiffness of a rotation
holds the lever arms of the buoyancy and of the weight, which depend on the point turned
about. About the hinge (Newman 1977, "Marine Hydrodynamics", ch. 6, the restoring
coefficients about an arbitrary origin; capytaine's rigid-body hydrostatic stiffness)

.. math:: C_{\theta\theta} = \rho g\,I_{wp} + \rho g V\,(z_B - z_H) - m g\,(z_G - z_H)
          = C_{rr} + \rho g V\,(z_r - z_H) - m g\,(z_G - z_H),

where :math:`C_{rr} = \rho g (I_{wp} + V (z_B - z_r))` is the file's buoyancy stiffness of
the same rotation about r (the waterplane moment :math:`I_{wp}` about the axis is the same
about H and r when H lies below r: this is required), V the displaced volume, m and G the
body's declared mass and centre of mass. The file's own rotational stiffness is taken as the
buoyancy part only, which it is when the file's rotation centre is the centre of mass the
BEM run declared (capytaine's gravity term :math:`-m g (z_G - z_r)` then vanishes), as for
WEC-Sim's OSWEC. The moment of inertia about the hinge is
:math:`I_\theta = I_G + m\,|\hat e \times (G - H)|^2` (Steiner's parallel-axis theorem).

A body that does not move (the OSWEC's base) needs nothing: its DOFs are left out, and its
presence is in the hinged body's coefficients through the joint BEM solve.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from wearlife.errors import InputError, check_positive
from wearlife.hydro.dataset import MODES, build_dataset, dof_name, select_body

#: rotation modes a hinge axis may lie along, and their unit vectors
AXES = {"Roll": (1.0, 0.0, 0.0), "Pitch": (0.0, 1.0, 0.0)}


def _point(field: str, value: Sequence[float]) -> np.ndarray:
    p = np.asarray(value, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InputError(field, value, "must be three finite coordinates (x, y, z) [m]")
    return p


def kinematic_vector(axis: str, hinge: Sequence[float], reference: Sequence[float]) -> np.ndarray:
    r""":math:`T = [\hat e \times (r - H), \hat e]` (module docstring), the six modes per radian.

    Parameters
    ----------
    axis : str
        The hinge axis, ``"Pitch"`` (along y) or ``"Roll"`` (along x).
    hinge, reference : sequence of float
        The hinge point H and the reference point r of the modes [m].
    """
    if axis not in AXES:
        raise InputError("hinge.axis", axis, f"must be one of {', '.join(AXES)}")
    e = np.array(AXES[axis])
    r = _point("hinge.reference_point", reference) - _point("hinge.point", hinge)
    return np.concatenate([np.cross(e, r), e])


@dataclass(frozen=True, kw_only=True)
class HingedBody:
    """A rigid body of a hydrodynamics dataset turning about a hinge (module docstring).

    Attributes
    ----------
    body : str
        The body's name in the dataset (``"oswec_flap"``).
    hinge : sequence of float
        Hinge point H (x, y, z) [m], z positive up from the still water level.
    reference_point : sequence of float
        The point the dataset's six modes of ``body`` are about (the BEM rotation centre) [m].
    mass : float
        Body mass m [kg].
    center_of_mass : sequence of float
        G (x, y, z) [m].
    inertia : float
        Moment of inertia about the axis through G parallel to the hinge axis [kg m^2].
    axis : str
        ``"Pitch"`` (hinge along y, the default) or ``"Roll"``.
    displaced_volume : float, optional
        V [m^3]; by default the dataset's mass of ``body`` over rho (capytaine's rigid-body
        inertia of a hull mesh closed at the waterline is rho V).
    """

    body: str
    hinge: Sequence[float]
    reference_point: Sequence[float]
    mass: float
    center_of_mass: Sequence[float]
    inertia: float
    axis: str = "Pitch"
    displaced_volume: float | None = None

    def __post_init__(self) -> None:
        check_positive("hinge.mass", self.mass, "kg")
        check_positive("hinge.inertia", self.inertia, "kg m^2")
        if self.displaced_volume is not None:
            check_positive("hinge.displaced_volume", self.displaced_volume, "m^3")
        h = _point("hinge.point", self.hinge)
        r = _point("hinge.reference_point", self.reference_point)
        _point("hinge.center_of_mass", self.center_of_mass)
        kinematic_vector(self.axis, h, r)
        horizontal = 0 if self.axis == "Pitch" else 1  # the horizontal axis of the turn plane
        if abs(float(r[horizontal] - h[horizontal])) > 1e-9 * max(1.0, float(np.max(np.abs(r)))):
            raise InputError(
                "hinge.point",
                list(self.hinge),
                "must lie on the vertical through the reference point, in the plane the flap "
                "turns in (the waterplane moment is then the file's)",
            )

    @property
    def dof(self) -> str:
        """The name of the hinge coordinate, ``"<body>__<axis>"`` (the body's rotation)."""
        return dof_name(self.body, self.axis)

    @property
    def kinematics(self) -> np.ndarray:
        """T of :func:`kinematic_vector` for this body."""
        return kinematic_vector(self.axis, self.hinge, self.reference_point)

    @property
    def moment_of_inertia(self) -> float:
        r""":math:`I_\theta = I_G + m |\hat e \times (G - H)|^2` about the hinge [kg m^2]."""
        arm = kinematic_vector(self.axis, self.hinge, self.center_of_mass)[:3]
        return float(self.inertia + self.mass * arm @ arm)

    def volume(self, ds: xr.Dataset) -> float:
        """Displaced volume V [m^3] (the attribute, else the dataset's mass over rho)."""
        if self.displaced_volume is not None:
            return float(self.displaced_volume)
        return float(ds["mass"].sel(body=self.body)) / float(ds.attrs["rho"])

    def stiffness(self, ds: xr.Dataset) -> float:
        r""":math:`C_{\theta\theta}` [N m/rad] about the hinge (module docstring)."""
        sub = select_body(ds, self.body)
        name = self.dof
        c_rr = float(sub["hydrostatic_stiffness"].sel(radiating_dof=name, influenced_dof=name))
        rho, g = float(ds.attrs["rho"]), float(ds.attrs["g"])
        z_h = float(self.hinge[2])
        buoyancy = rho * g * self.volume(ds) * (float(self.reference_point[2]) - z_h)
        weight = self.mass * g * (float(self.center_of_mass[2]) - z_h)
        return c_rr + buoyancy - weight

    def dataset(self, ds: xr.Dataset) -> xr.Dataset:
        """The one-DOF dataset of the hinge angle (:mod:`wearlife.hydro.dataset` layout).

        Its only DOF is :attr:`dof`; inertia, stiffness, A, B, A(inf) and X are those of the
        module docstring, so :func:`~wearlife.hydro.frequency_response.frequency_response`,
        :func:`~wearlife.hydro.dataset.heave_coefficients` and the radiation fits apply as to
        any body.
        """
        sub = select_body(ds, self.body)
        names = [dof_name(self.body, m) for m in MODES]
        have = [str(d) for d in sub["radiating_dof"].values]
        t_all = self.kinematics
        needed = [n for n, t in zip(names, t_all, strict=True) if t != 0.0]
        missing = [n for n in needed if n not in have]
        if missing:
            raise InputError(
                "hinge.body", self.body, f"the dataset lacks the DOFs {', '.join(missing)}"
            )
        t = xr.DataArray([t_all[names.index(n)] for n in needed], dims="d", coords={"d": needed})
        tj = t.rename(d="radiating_dof")
        ti = t.rename(d="influenced_dof")
        pair = {"radiating_dof": needed, "influenced_dof": needed}

        def both(name: str) -> np.ndarray:
            return (sub[name].sel(pair) * tj * ti).sum(("radiating_dof", "influenced_dof")).values

        exc = (sub["excitation_force"].sel(influenced_dof=needed) * ti).sum("influenced_dof")
        one = np.ones((1, 1))
        out = build_dataset(
            omega=sub["omega"].values,
            dofs=[self.dof],
            wave_direction=sub["wave_direction"].values,
            added_mass=both("added_mass")[:, None, None],
            radiation_damping=both("radiation_damping")[:, None, None],
            excitation_force=exc.transpose("omega", "wave_direction").values[:, :, None],
            hydrostatic_stiffness=self.stiffness(ds) * one,
            inertia_matrix=self.moment_of_inertia * one,
            mass={self.body: float(self.mass)},
            added_mass_inf=float(both("added_mass_inf")) * one,
            rho=float(ds.attrs["rho"]),
            g=float(ds.attrs["g"]),
            water_depth=float(ds.attrs["water_depth"]),
            source=f"{ds.attrs.get('source', '')}, {self.body} hinged at {list(self.hinge)} m",
            code=str(ds.attrs.get("code", "")),
        )
        out["added_mass_inf"].attrs["source"] = (
            f"T^T A(inf) T of the file's ({ds['added_mass_inf'].attrs.get('source', '')})"
        )
        return out
