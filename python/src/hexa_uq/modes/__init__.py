"""The ways of flying a sample (closed loop, co-simulation pair, ensemble),
one module each behind the `SampleRunner` interface of `mode`, named in
`registry.MODES`."""
