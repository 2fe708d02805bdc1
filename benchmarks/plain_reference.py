"""The plain reference of the WEC benchmarks: the core's equations in pure Python, solve_ivp.

:func:`pure_python` turns the core's assembled (numba) right-hand side into pure Python, with
every numba function it calls made pure too; :func:`solve_plain` integrates it with
``scipy.integrate.solve_ivp`` (stiff, adaptive) and evaluates outputs at the samples.
Imported as a sibling module by ``wec_speed.py`` and ``rm3_hydraulic_speed.py``.
"""

import types

import numpy as np
from numba.core.registry import CPUDispatcher
from scipy.integrate import solve_ivp


def pure_python(dispatcher, _memo=None):
    """The ``.py_func`` of a numba function, with the numba functions it calls made pure too.

    Both the globals the code refers to and its closure cells (the assembled right-hand side
    is a closure over the body and component kernels) are replaced.
    """
    memo = {} if _memo is None else _memo
    if dispatcher in memo:
        return memo[dispatcher]
    func = dispatcher.py_func
    namespace = dict(func.__globals__)
    cells = None
    if func.__closure__ is not None:
        cells = tuple(
            types.CellType(
                pure_python(c.cell_contents, memo)
                if isinstance(c.cell_contents, CPUDispatcher)
                else c.cell_contents
            )
            for c in func.__closure__
        )
    clone = types.FunctionType(func.__code__, namespace, func.__name__, func.__defaults__, cells)
    memo[dispatcher] = clone
    for name in func.__code__.co_names:  # the globals the code refers to
        value = func.__globals__.get(name)
        if isinstance(value, CPUDispatcher):
            namespace[name] = pure_python(value, memo)
    return clone


def tagged_output(layout, tag: str) -> str:
    """The name of the one output of an assembled machine's ``layout`` tagged ``tag``."""
    names = [n for n, t in zip(layout.output_names, layout.output_tags, strict=True) if tag in t]
    if len(names) != 1:
        raise KeyError(f"{len(names)} outputs tagged {tag!r}: {names}; need one")
    return names[0]


def solve_plain(a, duration, out_dt, outputs, *, method="BDF", rtol=1e-6, atol_scale=1e-6):
    """solve_ivp on the assembled machine ``a`` (no controller); returns (time, outputs, calls).

    ``a`` is :func:`wearlife.wec.model.assemble`'s result; ``outputs`` are output names,
    evaluated at the samples ``0, out_dt, ...`` from the dense solution with the same
    right-hand side (``atol`` = ``atol_scale`` x the state scales).
    """
    rhs = pure_python(a.rhs)
    p, fexc = a.p, a.fexc
    n, n_aux = a.y0.size, a.layout.n_outputs
    calls = [0]

    def fun(t, y):
        calls[0] += 1
        dy = np.empty(n)
        rhs(t, y, p, fexc, False, dy, np.empty(n_aux))
        return dy

    sol = solve_ivp(
        fun,
        (0.0, duration),
        a.y0.copy(),
        method=method,
        rtol=rtol,
        atol=atol_scale * a.typ,
        dense_output=True,
    )
    if sol.status < 0:
        raise RuntimeError(sol.message)
    grid = np.arange(round(duration / out_dt) + 1) * out_dt
    names = a.layout.output_names
    index = [names.index(k) for k in outputs]
    values = np.empty((len(outputs), grid.size))
    aux, dy = np.empty(n_aux), np.empty(n)
    states = sol.sol(grid).T
    for i in range(grid.size):
        rhs(grid[i], states[i], p, fexc, False, dy, aux)
        values[:, i] = aux[index]
    return grid, dict(zip(outputs, values, strict=True)), calls[0]
