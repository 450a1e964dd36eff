"""The files a study writes: atomically written files, the output tables
and the ensemble (Zarr), the figures, and report.md."""
