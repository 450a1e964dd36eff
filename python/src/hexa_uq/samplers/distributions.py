"""The distributions an uncertain input may follow, each written with the
arguments a user thinks in (bounds, mean and standard deviation, mode) and
mapped onto its scipy.stats distribution (whose `ppf` maps the samplers'
unit-cube points). The mapping of each is stated in `SIGNATURES`, which
`--help` and docs/uq.md show."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Distribution:
    name: str
    arguments: tuple[str, ...]  # what the user writes, in order
    scipy: str  # the scipy.stats call it becomes, in those arguments
    check: Callable[[Sequence[float]], str | None]  # why the arguments are invalid, or None
    build: Callable[[Sequence[float]], Any]  # the frozen scipy.stats distribution

    def signature(self) -> str:
        return f"{self.name}({','.join(self.arguments)})"


def _ordered(low: float, high: float) -> str | None:
    return None if low < high else f"low must be below high, not {low:g} >= {high:g}"


def _positive(name: str, value: float) -> str | None:
    return None if value > 0.0 else f"{name} must be positive, not {value:g}"


def _uniform(a: Sequence[float]) -> Any:
    from scipy import stats

    low, high = a
    return stats.uniform(loc=low, scale=high - low)


def _normal(a: Sequence[float]) -> Any:
    from scipy import stats

    mean, std = a
    return stats.norm(loc=mean, scale=std)


def _truncnorm(a: Sequence[float]) -> Any:
    from scipy import stats

    mean, std, low, high = a
    return stats.truncnorm((low - mean) / std, (high - mean) / std, loc=mean, scale=std)


def _lognormal(a: Sequence[float]) -> Any:
    from scipy import stats

    mu, sigma = a
    return stats.lognorm(sigma, scale=math.exp(mu))


def _triangular(a: Sequence[float]) -> Any:
    from scipy import stats

    low, mode, high = a
    return stats.triang((mode - low) / (high - low), loc=low, scale=high - low)


def _beta(a: Sequence[float]) -> Any:
    from scipy import stats

    alpha, beta, low, high = a
    return stats.beta(alpha, beta, loc=low, scale=high - low)


def _check_triangular(a: Sequence[float]) -> str | None:
    low, mode, high = a
    if not low <= mode <= high:
        return f"the mode must lie in [low, high], not {mode:g} outside [{low:g}, {high:g}]"
    return _ordered(low, high)


def _check_truncnorm(a: Sequence[float]) -> str | None:
    _, std, low, high = a
    return _positive("std", std) or _ordered(low, high)


def _check_beta(a: Sequence[float]) -> str | None:
    alpha, beta, low, high = a
    return _positive("alpha", alpha) or _positive("beta", beta) or _ordered(low, high)


_ALL = (
    Distribution("uniform", ("low", "high"), "uniform(loc=low, scale=high-low)", lambda a: _ordered(*a), _uniform),
    Distribution("normal", ("mean", "std"), "norm(loc=mean, scale=std)", lambda a: _positive("std", a[1]), _normal),
    Distribution(
        "truncnorm",
        ("mean", "std", "low", "high"),
        "truncnorm(a=(low-mean)/std, b=(high-mean)/std, loc=mean, scale=std)",
        _check_truncnorm,
        _truncnorm,
    ),
    Distribution(
        "lognormal",
        ("mu", "sigma"),
        "lognorm(s=sigma, scale=exp(mu)): the log of the value is normal(mu, sigma)",
        lambda a: _positive("sigma", a[1]),
        _lognormal,
    ),
    Distribution(
        "triangular",
        ("low", "mode", "high"),
        "triang(c=(mode-low)/(high-low), loc=low, scale=high-low)",
        _check_triangular,
        _triangular,
    ),
    Distribution(
        "beta",
        ("alpha", "beta", "low", "high"),
        "beta(a=alpha, b=beta, loc=low, scale=high-low)",
        _check_beta,
        _beta,
    ),
)
DISTRIBUTIONS: dict[str, Distribution] = {d.name: d for d in _ALL}


def signatures() -> str:
    """Each distribution, its arguments and the scipy.stats call it becomes (for --help)."""
    return "; ".join(f"{d.signature()} = scipy.stats.{d.scipy}" for d in _ALL)
