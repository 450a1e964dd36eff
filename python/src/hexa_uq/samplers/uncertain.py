"""`--uncertain NAME=DIST(ARGS)`: the text of one uncertain input parsed into
an `UncertainInput` (the FMU variable, its distribution and the arguments),
refused with the reason when it cannot be read. Whether the FMU declares the
variable as a parameter is the study's check (`study/parameters.py`): this
module knows no FMU."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .distributions import DISTRIBUTIONS, Distribution

# NAME=DIST(ARGS): a variable name as FMI writes it (`m_t`, `J[3]`), a distribution, numbers.
_FORM = re.compile(r"^\s*(?P<name>[A-Za-z_][\w.]*(\[\d+\])?)\s*=\s*(?P<dist>[A-Za-z_]\w*)\s*\((?P<args>[^()]*)\)\s*$")


class UncertainInputError(ValueError):
    """An --uncertain text that cannot be read."""


@dataclass(frozen=True)
class UncertainInput:
    name: str  # the FMU variable
    distribution: str  # a key of DISTRIBUTIONS
    arguments: tuple[float, ...]  # in the order of its `Distribution.arguments`

    @property
    def kind(self) -> Distribution:
        return DISTRIBUTIONS[self.distribution]

    def frozen(self) -> Any:
        """The scipy.stats frozen distribution."""
        return self.kind.build(self.arguments)

    def ppf(self, unit: NDArray[np.float64]) -> NDArray[np.float64]:
        """Points of [0, 1) to values: the inverse CDF."""
        values: NDArray[np.float64] = np.asarray(self.frozen().ppf(unit), dtype=np.float64)
        return values

    def support(self) -> tuple[float, float]:
        """The smallest interval holding every value (infinite ends for normal, lognormal)."""
        low, high = self.frozen().support()
        return float(low), float(high)

    def text(self) -> str:
        return f"{self.name}={self.distribution}({','.join(repr(a) for a in self.arguments)})"

    def as_json(self) -> dict[str, Any]:
        kind = self.kind
        return {
            "name": self.name,
            "distribution": self.distribution,
            "arguments": dict(zip(kind.arguments, self.arguments, strict=True)),
            "scipy": f"scipy.stats.{kind.scipy}",
        }


def parse_uncertain(text: str) -> UncertainInput:
    """`m_t=normal(9.392,0.05)` -> UncertainInput('m_t', 'normal', (9.392, 0.05))."""
    match = _FORM.match(text)
    if match is None:
        raise UncertainInputError(
            f"--uncertain {text!r}: write NAME=DIST(ARGS), e.g. m_t=normal(9.392,0.05) (a variable of the FMU, "
            f"a distribution of {', '.join(DISTRIBUTIONS)}, its arguments separated by commas)"
        )
    name, dist = match["name"], match["dist"]
    kind = DISTRIBUTIONS.get(dist)
    if kind is None:
        raise UncertainInputError(
            f"--uncertain {text!r}: unknown distribution {dist!r}; choose one of "
            + ", ".join(d.signature() for d in DISTRIBUTIONS.values())
        )
    pieces = [p.strip() for p in match["args"].split(",")] if match["args"].strip() else []
    if len(pieces) != len(kind.arguments):
        raise UncertainInputError(
            f"--uncertain {text!r}: {dist} takes {len(kind.arguments)} arguments, {kind.signature()}, not {len(pieces)}"
        )
    try:
        arguments = tuple(float(p) for p in pieces)
    except ValueError as e:
        raise UncertainInputError(f"--uncertain {text!r}: the arguments must be numbers ({e})") from e
    if not all(math.isfinite(a) for a in arguments):
        raise UncertainInputError(f"--uncertain {text!r}: the arguments must be finite")
    reason = kind.check(arguments)
    if reason is not None:
        raise UncertainInputError(f"--uncertain {text!r}: {kind.signature()}: {reason}")
    return UncertainInput(name, dist, arguments)
