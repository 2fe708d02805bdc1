"""Can Table 4's per-speed rows give a steady wear rate that falls with speed?

Each row was fitted to the measured steady rate at its speed, c_i = gamma_i P_i / (pi D T)
(the thesis's eq. 5.23), and the measured rates fall with speed. On a model's wear power P_i
the rate falls from one speed to the next only if P_i / P_{i+1} > gamma_{i+1} / gamma_i.
For the case and each input variant of :data:`wearlife.sweep.diesel_sensitivity.VARIANTS`
(new ring, no feedback) this prints, per speed step, that ratio for the thesis friction rule's
metal-contact work and for the Greenwood-Tripp asperity-contact work of the same films, and
whether every step falls. Usage::

    python scripts/diesel_per_speed_trend.py [case.toml]
"""

from __future__ import annotations

import argparse
import copy
import itertools
import tomllib
from pathlib import Path

from wearlife.cases.diesel import simulate
from wearlife.config import LoadedCase, parse_case
from wearlife.engine.cycle import with_friction_model
from wearlife.sweep.diesel_sensitivity import VARIANTS
from wearlife.wear.fire_ring import TABLE4
from wearlife.wear.mixed_regime_wear import contact_power, wear_integrals

CASE = Path(__file__).resolve().parents[1] / "examples" / "diesel_12l.toml"
#: Variants that change the wear law or the coefficients, not the friction work.
NOT_WORK = ("per-speed", "floor share")


def _steps(values: list[float]) -> list[float]:
    return [a / b for a, b in itertools.pairwise(values)]


def _row(name: str, loaded: LoadedCase, needed: list[float]) -> str:
    engine, _, results = simulate(loaded)
    lam_h = loaded.config.lubrication.lambda_hydrodynamic
    rule = [
        wear_integrals(
            with_friction_model(r, engine, "thesis"),
            wear_law="continuous",
            lambda_hydrodynamic=lam_h,
        ).mean_wear_power
        for r in results
    ]
    contact = [contact_power(with_friction_model(r, engine, "load_sharing")) for r in results]
    cells = []
    for work in (rule, contact):
        steps = _steps(work)
        falls = all(s > n for s, n in zip(steps, needed, strict=True))
        cells += [
            f"{work[0] / work[-1]:.3g}",
            " / ".join(f"{s:.2f}" for s in steps),
            "yes" if falls else "no",
        ]
    return f"| {name} | " + " | ".join(cells) + " |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", nargs="?", default=str(CASE))
    path = Path(parser.parse_args().case)
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    loaded = parse_case(data, path)
    speeds = loaded.config.engine.speeds_rpm
    needed = _steps([1.0 / TABLE4[int(n)].gamma for n in speeds])
    print("gamma ratio each speed step needs: " + " / ".join(f"{n:.2f}" for n in needed) + "\n")
    print(
        "| variant | thesis rule: P first/last | per step | falls | "
        "asperity contact: P first/last | per step | falls |"
    )
    print("|---|---|---|---|---|---|---|")
    print(_row("case as given", loaded, needed))
    for v in VARIANTS:
        if v.name.startswith(NOT_WORK):
            continue
        changed = copy.deepcopy(data)
        v.change(changed)
        print(_row(v.name, parse_case(changed, path), needed), flush=True)


if __name__ == "__main__":
    main()
