"""The Diesel engine cycle: crank kinematics, cylinder pressure, ring-pack gas flow, ring motion.

The MSU thesis on Diesel piston-ring wear, chapters 3-4. :mod:`wearlife.engine.cycle` assembles
one 720-degree cycle.
Crank angle convention for the whole package: theta = 0 at top dead centre at the start of the
intake stroke, firing TDC at theta = 2*pi, one cycle is [0, 4*pi). Piston position is measured
from TDC, positive towards the crankshaft (down).
"""
