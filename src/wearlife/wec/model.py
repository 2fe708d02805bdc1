"""Assemble a body, its components and a controller into one compiled right-hand side; run it.

:func:`simulate` lays the states, parameters and outputs of the body
(:mod:`wearlife.wec.body`) and of each component (:mod:`wearlife.wec.component`) end to end,
composes the body's and the components' numba kernels into one right-hand side, and runs the
stiff solver (:mod:`wearlife.wec.solver`). The composed right-hand side is a numba closure
compiled once per machine topology (which component kernels, in which order, with which
array offsets) and process; the solver itself is compiled once and cached on disk, taking
the right-hand side as a first-class function. A new component is a new class: neither
this module nor the solver changes.

The result is a :class:`WecResult`: an :class:`xarray.Dataset` of every output and
component state by name (``"pto.pressure_a"``, ``"body__Heave.position"``), the cumulative
energies (``"energy.generator"``) and the clamp flag, with the energy budget assembled from
the outputs' roles.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr
from numba import njit

from wearlife.errors import InputError, SimulationError, check_positive
from wearlife.hydro.dataset import SEPARATOR
from wearlife.wec import solver
from wearlife.wec.body import (
    DOF_OUTPUTS,
    SCALAR_OUTPUTS,
    SCALAR_ROLES,
    UNITS,
    Body,
    body_finish,
    body_start,
)
from wearlife.wec.component import POWER_ROLES, Component
from wearlife.wec.controller import Controller, NullController
from wearlife.wec.kernel_cache import generated_rhs


@dataclass(frozen=True, kw_only=True)
class Excitation:
    """Wave excitation force sampled on a uniform grid from t = 0 (linear in between).

    Attributes
    ----------
    dt : float
        Grid spacing [s].
    force : numpy.ndarray
        F_exc(k dt) [N], shape (n_grid,) for one DOF or (n_grid, n_dof).
    """

    dt: float
    force: np.ndarray

    @property
    def duration(self) -> float:
        """Time covered [s]."""
        return self.dt * (np.shape(self.force)[0] - 1)

    @classmethod
    def still_water(cls, duration: float, n_dof: int = 1, dt: float = 1.0) -> Excitation:
        """No waves: zero force over ``duration`` [s] (and a step beyond)."""
        return cls(dt=dt, force=np.zeros((int(np.ceil(duration / dt)) + 3, n_dof)))


@dataclass(frozen=True, kw_only=True)
class WecMachine:
    """A WEC: body, force components, an optional controller and the wave excitation.

    Without a ``controller`` (:mod:`wearlife.wec.controller`) the machine runs free.
    """

    body: Body
    components: tuple[Component, ...] = ()
    controller: Controller | None = None
    excitation: Excitation | None = None


@dataclass(frozen=True, kw_only=True)
class Layout:
    """Where each part's states, parameters and outputs sit in the flat arrays."""

    state_names: list[str]
    output_names: list[str]
    output_roles: list[str]
    output_units: list[str]
    output_tags: list[tuple[str, ...]]
    state_tags: list[tuple[str, ...]]
    states: dict[str, slice]
    outputs: dict[str, slice]
    params: dict[str, slice]
    n_states: int
    n_outputs: int


@dataclass(frozen=True)
class WecResult:
    """A run: its :class:`xarray.Dataset` and the energy budget from the outputs' roles."""

    dataset: xr.Dataset
    fallback_steps: int = 0

    @property
    def time(self) -> np.ndarray:
        """Sample times [s]."""
        return self.dataset["time"].values

    def output(self, name: str) -> np.ndarray:
        """One output or state by name (``"pto.pressure_a"``)."""
        if name not in self.dataset:
            raise KeyError(f"no output {name!r}; outputs: {', '.join(self.dataset.data_vars)}")
        return self.dataset.variables[name].values

    def tagged(self, tag: str, component: str | None = None) -> list[str]:
        """Names of the outputs and states tagged ``tag`` (:data:`wearlife.wec.component.TAGS`).

        In the order the components declare them.

        With ``component``, only that component's (``"pto"`` -> ``"pto.normal_force"``).
        """
        prefix = None if component is None else f"{component}."
        variables = self.dataset.variables  # no DataArray built per output: this is called often
        return [
            str(k)
            for k in self.dataset.data_vars
            if tag in variables[k].attrs.get("tags", "").split(",")
            and (prefix is None or str(k).startswith(prefix))
        ]

    def by_tag(self, tag: str, component: str | None = None) -> np.ndarray:
        """The one output tagged ``tag`` (of ``component`` when given), e.g. the seal force.

        Raises ``KeyError`` when no output or more than one carries the tag: a machine with
        two PTOs must name the component.
        """
        names = self.tagged(tag, component)
        if len(names) != 1:
            where = "" if component is None else f" of {component!r}"
            raise KeyError(f"{len(names)} outputs{where} tagged {tag!r}: {names}; need one")
        return self.dataset[names[0]].values

    @property
    def dof(self) -> str:
        """The DOF the convenience properties refer to (the controlled / first DOF)."""
        return self.dataset.attrs["dof"]

    @property
    def position(self) -> np.ndarray:
        """Position of :attr:`dof` [m]."""
        return self.output(f"{self.dof}.position")

    @property
    def velocity(self) -> np.ndarray:
        """Velocity of :attr:`dof` [m/s]."""
        return self.output(f"{self.dof}.velocity")

    @property
    def clamped(self) -> np.ndarray:
        """Where the controller held the body (latched) at the sample."""
        return self.dataset["clamped"].values.astype(bool)

    @property
    def prescribed(self) -> bool:
        """Whether the body motion was prescribed."""
        return bool(self.dataset.attrs["prescribed"])

    @property
    def energies(self) -> dict[str, np.ndarray]:
        """Cumulative energies [J] of the power outputs (and the controller's declared loss)."""
        return {
            str(k)[len("energy.") :]: self.dataset.variables[k].values
            for k in self.dataset.data_vars
            if str(k).startswith("energy.")
        }

    def _names(self, role: str) -> list[str]:
        variables = self.dataset.variables
        return [str(k) for k in self.dataset.data_vars if variables[k].attrs.get("role") == role]

    def stored(self) -> dict[str, np.ndarray]:
        """Stored energies [J] per sample, by output name (``"buoy"``, ``"pto.oil"``...)."""
        variables = self.dataset.variables
        return {
            variables[k].attrs["energy_name"]: variables[k].values for k in self._names("stored")
        }

    def energy_balance(self, start: int = 0, stop: int = -1) -> dict:
        """Energy budget between samples ``start`` and ``stop`` [J].

        ``input`` is the absorbed wave power (F_exc − F_r)·V (role ``"input"``) for a
        coupled run and the power the prescribed motion delivers (``drive``) otherwise;
        ``residual`` = input − useful − Σ losses − Δ stored (the body's own stored energy is
        excluded for a prescribed run).
        """
        e = {k: float(v[stop] - v[start]) for k, v in self.energies.items()}
        stored = {k: float(v[stop] - v[start]) for k, v in self.stored().items()}
        variables = self.dataset.variables
        roles = {
            variables[k].attrs["energy_name"]: variables[k].attrs["role"]
            for k in self.dataset.data_vars
            if "energy_name" in variables[k].attrs
        }
        if "controller_loss" in self.dataset.attrs:
            roles[self.dataset.attrs["controller_loss"]] = "loss"
        if self.prescribed:
            stored.pop("buoy")
            inp = e["drive"]
        else:
            inp = sum(e[k] for k, r in roles.items() if r == "input")
        useful = {k: e[k] for k, r in roles.items() if r == "useful"}
        losses = {k: e[k] for k, r in roles.items() if r == "loss"}
        residual = inp - sum(useful.values()) - sum(losses.values()) - sum(stored.values())
        return {
            "input": inp,
            "useful": useful,
            "generator": sum(useful.values()),
            "losses": losses,
            "stored_change": stored,
            "residual": residual,
            "relative_residual": residual / inp if inp else float("nan"),
        }


# ---- assembly ----------------------------------------------------------------------------


#: units of the DOF outputs of a rotation (Roll, Pitch, Yaw)
ROTATION_UNITS = {"position": "rad", "velocity": "rad/s"}
ROTATIONS = ("Roll", "Pitch", "Yaw")


def _dof_units(output: str, dof: str) -> str:
    """Units of a DOF output: m, m/s, N for a translation; rad, rad/s, N m for a rotation."""
    if dof.rsplit(SEPARATOR, 1)[-1] in ROTATIONS:
        return ROTATION_UNITS.get(output, "N m")
    return UNITS[output]


def layout(body: Body, components: Sequence[Component]) -> Layout:
    """States, outputs and parameter blocks of a machine, by name."""
    state_names = body.state_names()
    output_names = body.output_names()
    n = body.n_dof
    roles = ["signal"] * (len(DOF_OUTPUTS) * n) + [SCALAR_ROLES[o] for o in SCALAR_OUTPUTS]
    units = [_dof_units(o, d) for o in DOF_OUTPUTS for d in body.dofs]
    units += [UNITS[o] for o in SCALAR_OUTPUTS]
    tags: list[tuple[str, ...]] = [()] * len(units)
    state_tags: list[tuple[str, ...]] = [()] * len(state_names)
    states = {"body": slice(0, len(state_names))}
    outputs = {"body": slice(0, len(output_names))}
    names = [c.name for c in components]
    if len(set(names)) != len(names) or "body" in names or "radiation" in names:
        raise InputError("components", names, "component names must be unique, not 'body'")
    for c in components:
        s0, o0 = len(state_names), len(output_names)
        state_names += [f"{c.name}.{s.name}" for s in c.states]
        output_names += [f"{c.name}.{o.name}" for o in c.outputs]
        roles += [o.role for o in c.outputs]
        units += [o.units for o in c.outputs]
        tags += [o.tags for o in c.outputs]
        state_tags += [s.tags for s in c.states]
        states[c.name] = slice(s0, len(state_names))
        outputs[c.name] = slice(o0, len(output_names))
    return Layout(
        state_names=state_names,
        output_names=output_names,
        output_roles=roles,
        output_units=units,
        output_tags=tags,
        state_tags=state_tags,
        states=states,
        outputs=outputs,
        params={},
        n_states=len(state_names),
        n_outputs=len(output_names),
    )


def _bind(kernel, n, s0, p0, a0):
    """A component kernel called at its own offsets into the flat arrays."""

    @njit(inline="always")
    def call(t, y, p, dy, aux):
        kernel(t, y, p, dy, aux, n, s0, p0, a0)

    return call


def _chain(first, second):
    """Two component calls in sequence."""

    @njit(inline="always")
    def both(t, y, p, dy, aux):
        first(t, y, p, dy, aux)
        second(t, y, p, dy, aux)

    return both


@njit(inline="always")
def _no_components(t, y, p, dy, aux):
    """The empty component chain."""


def _closure_rhs(n, nz, parts):
    """The right-hand side as a numba closure (compiled per process; any kernel)."""
    call = _no_components
    for kernel, s0, p0, a0 in parts:
        bound = _bind(kernel, n, s0, p0, a0)
        call = bound if call is _no_components else _chain(call, bound)

    def rhs(t, y, p, fexc, clamped, dy, aux):
        body_start(t, y, p, clamped, aux, n)
        call(t, y, p, dy, aux)
        body_finish(t, y, p, fexc, clamped, dy, aux, n, nz)

    return njit(solver.RHS_SIGNATURE, error_model="numpy")(rhs)


_RHS_CACHE: dict[tuple, Callable] = {}


def assembled_rhs(key: tuple) -> Callable:
    """The compiled right-hand side of a topology ``(n_dof, n_z, ((kernel, offsets...), ...))``.

    Generated as a small module calling the body and component kernels at their offsets,
    compiled by numba with ``cache=True`` (on disk, in ``$NUMBA_CACHE_DIR`` or
    ``~/.cache/wearlife``, so a new process loads it); a kernel that cannot be imported by
    name is composed as a numba closure instead (compiled once per process).
    """
    if key not in _RHS_CACHE:
        n, nz, parts = key
        _RHS_CACHE[key] = generated_rhs(n, nz, parts) or _closure_rhs(n, nz, parts)
    return _RHS_CACHE[key]


# ---- run ---------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class Assembled:
    """A machine as the solver's arrays: compiled rhs, parameters, initial state, weights.

    ``rhs(t, y, p, fexc, clamped, dy, aux)`` is the assembled right-hand side;
    ``controller`` the controller (:class:`~wearlife.wec.controller.NullController` when
    the machine has none) and ``cp`` its parameters; ``typ`` the typical state scales;
    ``positive`` and ``positive_aux`` the states and outputs that must stay > 0; ``power``
    the output columns integrated into energies.
    """

    layout: Layout
    rhs: Callable
    p: np.ndarray
    fexc: np.ndarray
    controller: Controller
    cp: np.ndarray
    y0: np.ndarray
    typ: np.ndarray
    positive: np.ndarray
    positive_aux: np.ndarray
    power: np.ndarray
    dof: str


def assemble(
    model: WecMachine,
    *,
    duration: float,
    initial_position: Sequence[float] | float | None = None,
    initial_velocity: Sequence[float] | float | None = None,
    prescribed: tuple[float, float] | None = None,
) -> Assembled:
    """Lay out ``model`` and compile its right-hand side (see :func:`simulate`)."""
    body = model.body
    n = body.n_dof
    comps = tuple(model.components)
    lay = layout(body, comps)
    exc = model.excitation or Excitation.still_water(duration, n)
    fexc = np.ascontiguousarray(np.asarray(exc.force, dtype=float).reshape(-1, n))
    if exc.duration < duration:
        raise InputError(
            "excitation.duration", exc.duration, f"must cover the simulated duration {duration:g} s"
        )
    controller = NullController() if model.controller is None else model.controller
    k_ctrl = body.dof_index(controller.dof)
    # parameters: body block, then each component's
    pres = None if prescribed is None else (np.full(n, float(prescribed[0])), float(prescribed[1]))
    blocks = [body.parameters(clamp_dof=k_ctrl, excitation_dt=float(exc.dt), prescribed=pres)]
    parts = []
    p0 = blocks[0].size
    for c in comps:
        pc = np.asarray(c.parameters(body), dtype=float)
        s, o = lay.states[c.name], lay.outputs[c.name]
        parts.append((c.kernel, s.start, p0, o.start))
        blocks.append(pc)
        p0 += pc.size
    cp = controller.parameters(body, outputs=lay.output_names, prescribed=prescribed is not None)
    return Assembled(
        layout=lay,
        rhs=assembled_rhs((n, body.n_radiation, tuple(parts))),
        p=np.concatenate(blocks),
        fexc=fexc,
        controller=controller,
        cp=np.ascontiguousarray(cp, dtype=float),
        y0=_initial_state(body, comps, initial_position, initial_velocity, prescribed),
        typ=np.concatenate([body.state_scales()] + [[s.scale for s in c.states] for c in comps]),
        positive=np.array(
            [i for i, (_, s) in enumerate(_all_states(body, comps)) if s], dtype=np.int64
        ),
        positive_aux=np.array(
            [
                lay.outputs[c.name].start + j
                for c in comps
                for j, o in enumerate(c.outputs)
                if o.positive
            ],
            dtype=np.int64,
        ),
        power=np.array(
            [i for i, r in enumerate(lay.output_roles) if r in POWER_ROLES], dtype=np.int64
        ),
        dof=body.dofs[k_ctrl],
    )


def simulate(
    model: WecMachine,
    *,
    duration: float,
    dt: float,
    output_dt: float,
    tolerance: float = solver.NEWTON_TOLERANCE,
    initial_position: Sequence[float] | float | None = None,
    initial_velocity: Sequence[float] | float | None = None,
    prescribed: tuple[float, float] | None = None,
    progress: Callable[[float], None] | None = None,
) -> WecResult:
    """Simulate ``model`` for ``duration`` [s] with the BDF2 step ``dt`` [s].

    Parameters
    ----------
    model : WecMachine
        Body, components, controller, excitation (``None``: still water).
    duration, dt, output_dt : float
        Simulated time, solver step and output interval (a multiple of dt) [s].
    tolerance : float
        Newton convergence threshold (relative and absolute, per state scale).
    initial_position, initial_velocity : float or sequence, optional
        X and V at t = 0 per DOF [m, m/s]; by default the static equilibrium under the
        components' forces at rest, at rest.
    prescribed : (amplitude, omega), optional
        Drive the components by X = a sin(ωt) of every DOF [m, rad/s] instead of the body's
        dynamics (a PTO alone on a test rig); ``model.controller`` is then ignored.
    progress : callable, optional
        Called with the completed fraction after each of ~50 chunks (the chunked
        integration gives the same result as one call).

    Raises
    ------
    SimulationError
        If the state leaves its physical domain (message names time and state).
    """
    check_positive("solver.dt", dt, "s")
    check_positive("simulation.duration", duration, "s")
    check_positive("solver.output_dt", output_dt, "s")
    check_positive("solver.newton_tolerance", tolerance)
    a = assemble(
        model,
        duration=duration,
        initial_position=initial_position,
        initial_velocity=initial_velocity,
        prescribed=prescribed,
    )
    lay, y0, power = a.layout, a.y0, a.power
    out_every = round(output_dt / dt)
    if out_every < 1 or abs(out_every * dt - output_dt) > 1e-9 * output_dt:
        raise InputError(
            "solver.output_dt", output_dt, f"must be a whole multiple of dt = {dt:g} s"
        )
    n_steps = round(duration / dt)
    nst = y0.size
    loss = a.controller.loss
    n_energy = power.size + (0 if loss is None else 1)
    loss_column = -1 if loss is None else power.size
    cs = np.array(a.controller.initial_state(), dtype=float)
    resume = np.full(solver.resume_size(nst, n_energy), -1.0)
    # chunks of whole output intervals, ~2 % of the run each, when progress is reported
    chunk = (
        n_steps if progress is None else max(out_every, (n_steps // 50) // out_every * out_every)
    )
    chunks: list[tuple[np.ndarray, ...]] = []
    done, n_sub, status = 0, 0, 0
    while done < n_steps:
        m = min(chunk, n_steps - done)
        status, t_fail, y_fail, *out, sub = solver.integrate(
            a.rhs,
            a.controller.event,
            y0,
            a.p,
            a.fexc,
            a.cp,
            cs,
            a.typ,
            a.positive,
            a.positive_aux,
            power,
            lay.n_outputs,
            n_energy,
            loss_column,
            float(tolerance),
            float(dt),
            int(m),
            int(out_every),
            resume,
        )
        n_sub += sub
        chunks.append(tuple(out))
        if status != 0:
            break
        done += m
        if progress is not None:
            progress(done / n_steps)
    out_y, out_aux, out_e, out_clamped = (np.concatenate(k) for k in zip(*chunks, strict=True))
    if status != 0:
        state = ", ".join(f"{k}={v:.6g}" for k, v in zip(lay.state_names, y_fail, strict=True))
        raise SimulationError(
            f"simulation left its domain at t = {t_fail:.6g} s (NaN, or an oil/gas volume "
            f"<= 0); last valid state: {state}"
        )
    time = np.arange(out_y.shape[0]) * (out_every * dt)
    return WecResult(
        _dataset(
            lay,
            model.body,
            time,
            out_y,
            out_aux,
            out_e,
            out_clamped,
            dof=a.dof,
            prescribed=prescribed is not None,
            controller_loss=None if loss is None else (loss, loss_column),
        ),
        fallback_steps=int(n_sub),
    )


def _all_states(body: Body, comps: Sequence[Component]):
    for _ in body.state_names():
        yield body, False
    for c in comps:
        for s in c.states:
            yield c, s.positive


def static_equilibrium(stiffness: np.ndarray, force: np.ndarray, dofs: Sequence[str]) -> np.ndarray:
    r"""Static position X of C X = F on the DOFs that have stiffness; 0 on the others.

    A DOF whose row and column of C are zero (surge of a floating body: no hydrostatic
    restoring, and no mooring is modelled) keeps X = 0: nothing sets its position, so none is
    assumed. The equilibrium exists only if no static force acts on such a DOF; otherwise
    :class:`~wearlife.errors.InputError` asks for ``initial_position``.

    Parameters
    ----------
    stiffness : numpy.ndarray
        C (n x n) [N/m, N, N m].
    force : numpy.ndarray
        Static force F on each DOF [N, N m].
    dofs : sequence of str
        DOF names (for the message).
    """
    c = np.asarray(stiffness, dtype=float)
    f = np.asarray(force, dtype=float)
    scale = float(np.max(np.abs(c))) if c.size else 0.0
    stiff = (np.abs(c).max(axis=0) > 1e-12 * scale) | (np.abs(c).max(axis=1) > 1e-12 * scale)
    if stiff.all():
        return np.linalg.solve(c, f)
    loose = np.flatnonzero(~stiff & (np.abs(f) > 1e-9 * max(float(np.max(np.abs(f))), 1.0)))
    if loose.size:
        raise InputError(
            "initial_position",
            None,
            f"no static equilibrium: DOF {dofs[loose[0]]} has no stiffness but a static force "
            f"of {f[loose[0]]:.4g}; give the initial position",
        )
    x = np.zeros(f.size)
    if stiff.any():
        x[stiff] = np.linalg.solve(c[np.ix_(stiff, stiff)], f[stiff])
    return x


def _initial_state(body, comps, x0, v0, prescribed) -> np.ndarray:
    n = body.n_dof
    if prescribed is not None:
        x = np.zeros(n)
        v = np.full(n, float(prescribed[0]) * float(prescribed[1]))
    else:
        if x0 is None:
            f_static = sum((c.static_force(body) for c in comps), np.zeros(n))
            x = (
                static_equilibrium(body.stiffness, f_static, body.dofs)
                if n > 1
                else f_static / body.stiffness[0]
            )
        else:
            x = np.broadcast_to(np.asarray(x0, dtype=float), (n,)).copy()
        v = np.zeros(n) if v0 is None else np.broadcast_to(np.asarray(v0, float), (n,)).copy()
    parts = [x, v, np.zeros(body.n_radiation)]
    parts += [np.asarray(c.initial_state(body, x), dtype=float) for c in comps]
    return np.concatenate(parts)


def _dataset(
    lay: Layout,
    body: Body,
    time,
    out_y,
    out_aux,
    out_e,
    out_clamped,
    *,
    dof: str,
    prescribed: bool,
    controller_loss: tuple[str, int] | None,
) -> xr.Dataset:
    power_names = [lay.output_names[i] for i, r in enumerate(lay.output_roles) if r in POWER_ROLES]
    short = {name: name.rsplit(".", 1)[-1] for name in lay.output_names}
    counts: dict[str, int] = {}
    for name in lay.output_names:
        counts[short[name]] = counts.get(short[name], 0) + 1
    energy_name = {
        name: short[name] if counts[short[name]] == 1 else name for name in lay.output_names
    }
    data = {}
    for i, name in enumerate(lay.output_names):
        attrs = {"units": lay.output_units[i], "role": lay.output_roles[i]}
        if lay.output_tags[i]:
            attrs["tags"] = ",".join(lay.output_tags[i])
        if lay.output_roles[i] in (*POWER_ROLES, "stored"):
            attrs["energy_name"] = energy_name[name]
        data[name] = ("time", out_aux[:, i].copy(), attrs)
    n_body = 2 * body.n_dof
    for i, name in enumerate(lay.state_names[n_body:], start=n_body):
        attrs = {"role": "state"}
        if lay.state_tags[i]:
            attrs["tags"] = ",".join(lay.state_tags[i])
        data[name] = ("time", out_y[:, i].copy(), attrs)
    for k, name in enumerate(power_names):
        data[f"energy.{energy_name[name]}"] = ("time", out_e[:, k].copy(), {"units": "J"})
    attrs = {
        "dof": dof,
        "prescribed": int(prescribed),
        "n_radiation": body.n_radiation,
        "dofs": ",".join(body.dofs),
    }
    if controller_loss is not None:
        name, col = controller_loss
        data[f"energy.{name}"] = ("time", out_e[:, col].copy(), {"units": "J"})
        attrs["controller_loss"] = name
    data["clamped"] = ("time", out_clamped.astype(np.int8), {"units": "1"})
    return xr.Dataset(
        data,
        coords={"time": ("time", time, {"units": "s"})},
        attrs=attrs,
    )


__all__ = [
    "Assembled",
    "Excitation",
    "Layout",
    "WecMachine",
    "WecResult",
    "assemble",
    "layout",
    "simulate",
]
