"""Hydraulic power take-off of the WEC of Yang, Hals & Moan: its parts' physics and parameters.

Cylinder chambers, check valves, gas accumulators, motor + shaft + generator, latching.

Each module holds the scalar physics kernels (numba, ``cache=True``) and a frozen parameter
dataclass; :mod:`wearlife.hydraulics.pto` assembles the parameters. The PTO as a component of
the WEC model, coupled to the body and integrated by the one stiff solver, is
:mod:`wearlife.wec.hydraulic_pto`.
"""
