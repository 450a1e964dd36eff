"""The plant <-> controller signal list of the co-simulation, read from the
`connections.json` that packaging writes beside the FMUs (generated from the
one declaration in the Rust code, `src/fmi/models/connections.rs`)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from .archive import CONTROLLER, PLANT, FmuArchive


@dataclass(frozen=True)
class Connection:
    """One signal: an output of the source FMU feeds an input of the target FMU."""

    source: str
    target: str


@dataclass(frozen=True)
class Coupling:
    """The signals from the plant to the controller and back, in exchange order."""

    plant_to_controller: tuple[Connection, ...]
    controller_to_plant: tuple[Connection, ...]


def connections_file(plant: FmuArchive) -> Path:
    """`connections.json` in the directory of the plant's FMU."""
    return plant.path.parent / "connections.json"


def coupling(plant: FmuArchive, controller: FmuArchive) -> Coupling:
    """The pair's connections, each checked to join an output to an input the FMUs declare."""
    path = connections_file(plant)
    try:
        document = json.loads(path.read_text())
    except FileNotFoundError as e:
        raise FileNotFoundError(f"{path}: the connections of the pair (written by `make fmus`)") from e
    instances = {PLANT: "plant", CONTROLLER: "controller"}
    if {document["instances"][name]: name for name in document["instances"]} != {
        PLANT: "plant",
        CONTROLLER: "controller",
    }:
        raise ValueError(f"{path}: expected the instances {instances}")
    fmus = {"plant": plant, "controller": controller}
    links: dict[tuple[str, str], list[Connection]] = {("plant", "controller"): [], ("controller", "plant"): []}
    for c in document["connections"]:
        (source, output), (target, inp) = c["from"], c["to"]
        for instance, name, causality in ((source, output, "output"), (target, inp, "input")):
            fmu = fmus[instance]
            if not fmu.has(name) or fmu.causality(name) != causality:
                raise ValueError(f"{fmu.model}.fmu declares no {causality} {name!r} for the co-simulation")
        links[(source, target)].append(Connection(output, inp))
    return Coupling(tuple(links[("plant", "controller")]), tuple(links[("controller", "plant")]))
