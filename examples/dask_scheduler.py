"""A Monte Carlo study on a Dask scheduler: the script starts a LocalCluster
(two single-threaded worker processes here; on a cluster, `dask scheduler`
and `dask worker` instead), passes its address to `hexa-uq mc --scheduler`
through the Python API, and prints each sample's final altitude error and
peak horizontal error (m) from the study's samples.csv.

The workers receive the FMU archives from the client (no shared file
system needed) and keep one FMU instance each, reused from sample to sample.

    python examples/dask_scheduler.py OUT [N]   # N samples (default 8), seed 1, into OUT/
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from distributed import LocalCluster

from hexa_uq.cli import main as hexa_uq


def main(out: Path, n: int) -> None:
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster:
        command = ["mc", "--scheduler", cluster.scheduler_address, "--n", str(n), "--seed", "1"]
        if hexa_uq([*command, "--out", str(out), "--no-report"]) != 0:
            raise SystemExit("hexa-uq mc failed")
    with (out / "samples.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    print("index T_amb_K p_amb_Pa hold_offset_m peak_horizontal_error_m")
    for row in rows:
        print(row["index"], row["T_amb"], row["p_amb"], row["hold_offset_m"], row["peak_horizontal_error_m"])


if __name__ == "__main__":
    main(Path(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 8)
