"""The study's design: its uncertain inputs (`inputs`: the ambient model and
the `--uncertain` parameters; `uncertain`: their parser; `distributions`;
`barometric`) and one sampler per module, each named in `registry.SAMPLERS`
(the names `--sampler` accepts), drawing points of the unit cube."""
