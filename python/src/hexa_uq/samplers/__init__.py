"""The study's design in the T-p box: one module per sampler, each named
in `registry.SAMPLERS` (the names `--sampler` accepts)."""
