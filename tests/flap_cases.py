"""WEC-Sim's OSWEC flap and a hydraulic circuit for its cylinders, as test fixtures.

WEC-Sim's OSWEC example: hinge at z = -8.9 m, flap mass 127 000 kg, moment of inertia
1.85e6 kg m^2 about the centre of mass at z = -3.9 m (the rotation centre of the shipped
capytaine coefficients), rotary PTO damping 1.2e7 N m s/rad, water depth 10.9 m. The
cylinder pins (3 m above the hinge on the flap, 4 m fore and aft on the base) and the
circuit are this project's choice, sized for the flap's moments.
"""

import dataclasses
import math
from importlib.resources import as_file, files

import xarray as xr

from paper_pto import paper_pto
from wearlife.hydraulics.accumulator import Accumulator
from wearlife.hydraulics.chamber import Cylinder
from wearlife.hydraulics.motor import Generator, Shaft
from wearlife.hydraulics.pto import PTO
from wearlife.hydro.hinge import HingedBody
from wearlife.hydro.load import load_hydrodynamics

FLAP = HingedBody(
    body="oswec_flap",
    hinge=(0.0, 0.0, -8.9),
    reference_point=(0.0, 0.0, -3.9),
    mass=127_000.0,
    center_of_mass=(0.0, 0.0, -3.9),
    inertia=1.85e6,
)
DAMPING = 1.2e7  # N m s/rad, WEC-Sim OSWEC example
HINGE = (0.0, -8.9)  # (x, z) in the plane the flap turns in [m]
ROD_END = (0.0, -5.9)  # 3 m above the hinge on the flap
BARRELS = ((4.0, -8.9), (-4.0, -8.9))  # on the base, 4 m fore and aft of the hinge


def oswec_dataset() -> xr.Dataset:
    """The shipped flap coefficients (six DOFs about the centre of mass)."""
    with as_file(files("wearlife") / "data" / "oswec_flap_capytaine.nc") as path:
        return load_hydrodynamics(path)


def flap_pto() -> PTO:
    """The paper's circuit scaled for a flap: a 250 mm bore, 3 m stroke cylinder.

    Forces ~0.7 MN at ~15 MPa (moments ~2 MN m per cylinder at a 2.4 m arm), a 300 cm^3/rad
    motor, 2 m^3 accumulators, and a generator damping holding the working pressure near
    13-18 MPa; the seal preload and pressure coefficient scale with the circumference.
    """
    base = paper_pto()
    bore, rod = 0.25, 0.125
    scale = bore / 0.072
    return dataclasses.replace(
        base,
        cylinder=Cylinder(
            piston_area=math.pi * bore**2 / 4,
            rod_area=math.pi * rod**2 / 4,
            stroke=3.0,
            dead_volume=0.01,
        ),
        valve=dataclasses.replace(base.valve, diameter=0.1),
        high_pressure=Accumulator(precharge_pressure=12e6, gas_volume=2.0, initial_pressure=18e6),
        low_pressure=Accumulator(precharge_pressure=1e6, gas_volume=2.0, initial_pressure=2e6),
        motor=dataclasses.replace(base.motor, displacement=3e-4, inertia=1.0),
        shaft=Shaft(stiffness=1e5, damping=20.0),
        generator=Generator(damping=55.0, inertia=5.0),
        seal=dataclasses.replace(
            base.seal,
            preload=base.seal.preload * scale,
            pressure_coefficient=base.seal.pressure_coefficient * scale,
        ),
    )
