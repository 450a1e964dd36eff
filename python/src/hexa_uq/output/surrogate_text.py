"""surrogate.md, and the tables the study report takes from it, written from
surrogate.json's contents (`study.surrogate.run_surrogate`)."""

from __future__ import annotations

from typing import Any


def _interval(row: dict[str, Any]) -> str:
    low, high = row["pce_interval"]
    return f"{row['pce']:.4f} (width {high - low:.1e})"


def _saltelli(row: dict[str, Any]) -> str:
    if "saltelli" not in row:
        return "-"
    return f"{row['saltelli']:.4f} ± {row['saltelli_half_width']:.4f}"


def _runs(row: dict[str, Any], key: str) -> str:
    return f"{row[key]:.0f}" if key in row else "-"


def error_table(result: dict[str, Any]) -> list[str]:
    """The expansions' leave-one-out and held-out errors."""
    lines = [
        "| output | 1 - Q2 (leave-one-out) | held-out RMSE / std | held-out max abs / std | held-out std (m) "
        "| PCE mean (m) |",
        "|---|---|---|---|---|---|",
    ]
    for summary in result["outputs"]:
        held = summary["held_out"]
        lines.append(
            f"| {summary['label']} | {1 - summary['leave_one_out']['q2']:.2e} | {held['relative_rmse']:.2e} | "
            f"{held['relative_max_abs']:.2e} | {held['std']:.4g} | {summary['pce_mean']:.4g} |"
        )
    return lines


def index_table(result: dict[str, Any]) -> list[str]:
    """The Sobol' indices of both methods and the runs each needs for the target interval width."""
    target = result["target_width"]
    lines = [
        f"| output | input | index | PCE (95 % bootstrap interval) | Saltelli ± 95 % | PCE runs for width {target:g} | "
        f"Saltelli runs for width {target:g} |",
        "|---|---|---|---|---|---|---|",
    ]
    for summary in result["outputs"]:
        for row in summary["indices"]:
            lines.append(
                f"| {summary['label']} | {row['parameter']} | {row['index']} | {_interval(row)} | {_saltelli(row)} | "
                f"{_runs(row, 'pce_runs_for_target_width')} | {_runs(row, 'saltelli_runs_for_target_width')} |"
            )
    return lines


def runs_line(result: dict[str, Any]) -> str:
    """How many missions each method flew, and in how long."""
    design, held = result["design"], result["held_out"]
    text = (
        f"PCE: {design['runs']} Latin-hypercube runs ({design['flying_s']:.1f} s) + {held['runs']} held-out Monte "
        f"Carlo runs ({held['flying_s']:.1f} s), degree {result['degree']} ({result['basis_size']} terms), "
        f"fitted with {result['bootstrap']['resamples']} bootstrap refits in {result['fitting_s']:.1f} s."
    )
    saltelli = result.get("saltelli")
    if saltelli is not None:
        flying = saltelli.get("flying_s")
        when = f" ({flying:.1f} s)" if isinstance(flying, float) else ""
        text += f" Saltelli: {saltelli['runs']} runs{when}, from {saltelli['directory']}."
    return text


def markdown(result: dict[str, Any], figure: str) -> str:
    lines = [
        "# Polynomial-chaos surrogate",
        "",
        runs_line(result),
        "",
        *error_table(result),
        "",
        "Q2 = 1 - (leave-one-out mean squared error) / (variance of the design's outputs); the held-out runs are a "
        "fresh Monte Carlo sample the expansion was not fitted on.",
        "",
        *index_table(result),
        "",
        f"Runs for width {result['target_width']:g}: the runs each method needs for a 95 % interval of that width, "
        "scaled from its own interval as 1/sqrt(runs) (a PCE needs at least its number of terms). The PCE's interval "
        "is the spread of its indices over designs resampled with replacement: it measures the design's sampling "
        "noise, not the truncation of the expansion, which the held-out errors bound.",
        "",
        f"![surrogate]({figure})",
        "",
    ]
    return "\n".join(lines)
