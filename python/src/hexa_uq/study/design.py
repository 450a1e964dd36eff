"""A study's design: the samples it flies, drawn by a sampler or read from
a file, and how they were chosen (kept in the study's plan)."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..flight import Ambient, Sample


@dataclass(frozen=True)
class Design:
    samples: tuple[Sample, ...]
    source: dict[str, Any]  # how they were chosen: sampler, n, seed, box; or the file

    def as_json(self) -> dict[str, Any]:
        rows = [[s.ambient.temperature_k, s.ambient.pressure_pa] for s in self.samples]
        record: dict[str, Any] = {"source": self.source, "T_amb_p_amb": rows}
        names = parameter_names(self.samples)
        if names:  # absent from the paper's design, so its plans read as before
            record["parameters"] = {"names": names, "rows": [[v for _, v in s.parameters] for s in self.samples]}
        return record


def parameter_names(samples: Sequence[Sample]) -> list[str]:
    """The uncertain parameters (other than the ambient) of a design, in order."""
    return list(dict.fromkeys(name for s in samples for name, _ in s.parameters))


def read_samples(path: Path) -> list[Sample]:
    """The rows of a CSV file with columns `T_amb` (K) and `p_amb` (Pa), in order.
    Values are passed to the FMU as they are: it judges what is physical."""
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = {"T_amb", "p_amb"} - set(reader.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(sorted(missing))} (need T_amb in K, p_amb in Pa)")
        samples: list[Sample] = []
        for row_number, row in enumerate(reader, start=2):
            try:
                ambient = Ambient(float(row["T_amb"]), float(row["p_amb"]))
            except ValueError as e:
                raise ValueError(f"{path}, line {row_number}: {e}") from e
            samples.append(Sample(len(samples), ambient))
    if not samples:
        raise ValueError(f"{path}: no samples")
    return samples
