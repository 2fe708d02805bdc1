"""Design studies: the settings of a case varied over designs, each evaluated over the climate.

``spec`` reads the ``[study]`` table, ``designs`` makes the designs (grid, Latin hypercube,
Sobol') and their validated cases, ``evaluate`` runs every design's sea states and turns them
into metrics as ``wearlife sweep`` and ``wearlife reliability`` do, ``front`` finds the feasible
non-dominated designs, ``run`` writes a study folder (``wearlife study``).
"""
