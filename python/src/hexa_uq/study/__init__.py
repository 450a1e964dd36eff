"""A study from its design to its output files: the design, the ranges
checked before flying, flying on Dask, the resumable store, and the
commands built on it (nominal, sensitivity, convergence)."""
