"""A one-DOF test rig: a unit mass on a unit spring in heave, no added mass, no radiation.

The component checks prescribe its motion (the body is then not integrated) or drive it with a
component alone, so only the component's own physics is in the result.
"""

import numpy as np

from wearlife.wec.body import Body


def heave_rig() -> Body:
    """The rig body (``body__Heave``): m = 1 kg, k = 1 N/m, no radiation states."""
    return Body.heave(
        mass=1.0,
        added_mass_inf=0.0,
        stiffness=1.0,
        ar=np.zeros((0, 0)),
        br=np.zeros(0),
        cr=np.zeros(0),
    )
