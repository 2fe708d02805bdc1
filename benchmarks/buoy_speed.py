"""Speed of the WEC kernel on the linear buoy: Yang, Hals & Moan's 1500 s ``wec_linear`` run.

Run: ``python benchmarks/buoy_speed.py``. Prints, for radiation orders 3, 5 and 8, the first
call (compilation of the assembled right-hand side or cache load included) and the CPU time of
the best of three further calls of :func:`wearlife.wec.model.simulate` with the
:class:`~wearlife.wec.forces.LinearPTO` component (BDF2, dt = 0.01 s), with steps per second.
(The explicit RK4 buoy this replaced ran the same 1500 s in 0.065 s CPU against 0.114 s for the
BDF2 kernel, measured in one process before its removal (issue 12): 0.05 s in a case that
spends seconds on the sea synthesis and the figures did not earn a second integrator.)
"""

import time

import numpy as np
from timing import best_of

from wearlife.config import load_case
from wearlife.hydro.coefficients import hemisphere
from wearlife.hydro.excitation import excitation_harmonics
from wearlife.hydro.hydrostatics import displaced_mass
from wearlife.hydro.state_space import fit_radiation_state_space
from wearlife.waves.sea import sea_from_config
from wearlife.wec.body import Body
from wearlife.wec.forces import LinearPTO
from wearlife.wec.model import Excitation, WecMachine, simulate


def main() -> None:
    cfg = load_case("examples/wec_linear.toml").config
    sea, _ = sea_from_config(cfg.sea_state)
    coeffs = hemisphere(5.0)
    dt, duration = 0.01, 1500.0
    force = excitation_harmonics(coeffs, sea).force(dt * np.arange(round(duration / dt) + 2))
    for order in (3, 5, 8):
        rad = fit_radiation_state_space(coeffs, order)
        body = Body.heave_from_fit(mass=displaced_mass(5.0), coeffs=coeffs, rad=rad)
        machine = WecMachine(
            body=body,
            components=(LinearPTO(damping=1.2e6),),
            excitation=Excitation(dt=dt, force=force),
        )
        t0 = time.perf_counter()
        simulate(machine, duration=duration, dt=dt, output_dt=0.1)
        first = time.perf_counter() - t0
        wall, cpu, _ = best_of(
            lambda m=machine: simulate(m, duration=duration, dt=dt, output_dt=0.1), repeat=3
        )
        steps = duration / dt
        print(
            f"order {order}: first call {first:.2f} s, then {wall:.3f} s wall / {cpu:.3f} s "
            f"CPU for {steps:.0f} BDF2 steps ({steps / cpu:.3g} steps/s)"
        )


if __name__ == "__main__":
    main()
