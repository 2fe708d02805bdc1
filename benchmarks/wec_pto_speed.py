"""Speed of the WEC kernel with the hydraulic PTO on the bundled WEC case (1500 s).

Run: ``python benchmarks/wec_pto_speed.py``. Prints the first-call time (cache load or JIT of
the assembled right-hand side), then the best of three wall and CPU times of the integration
alone (model built before, excitation synthesis excluded), the real-time factor and the step
and state counts, for latching off and on.
"""

import dataclasses
import warnings

from timing import best_of

from wearlife.cases.wec import model_from_config
from wearlife.config import load_case
from wearlife.wec.model import simulate


def main() -> None:
    warnings.filterwarnings("ignore")
    cfg = load_case("examples/wec_sphere.toml").config
    model = model_from_config(cfg)
    duration, dt = cfg.sea_state.duration, cfg.solver.dt
    kw = dict(duration=duration, dt=dt, output_dt=cfg.solver.output_dt)
    wall, _, sim = best_of(lambda: simulate(model.machine, **kw), repeat=1)
    print(f"first_call_seconds {wall:.2f}  (JIT compile or cache load included)")
    n_states = sum(1 for k in sim.dataset.data_vars if sim.dataset[k].attrs.get("role") == "state")
    for name, ctrl in (("off", None), ("on", model.machine.controller)):
        machine = dataclasses.replace(model.machine, controller=ctrl)
        wall, cpu, _ = best_of(lambda m=machine: simulate(m, **kw), repeat=3)
        print(
            f"latching_{name}: core_seconds {wall:.3f} (CPU {cpu:.3f})  realtime_factor "
            f"{duration / cpu:.0f}  steps {round(duration / dt)}  states {n_states + 2}"
        )


if __name__ == "__main__":
    main()
