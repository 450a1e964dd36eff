"""Adapters over FMPy for the airship FMUs: the archives and where they are,
FMI 2.0 and FMI 3.0 instances (FMPy's wrappers and the hot-loop calls bound
raw), the one resolver of variable names to value references, and the
co-simulation pair's connections. Nothing here knows about studies."""
