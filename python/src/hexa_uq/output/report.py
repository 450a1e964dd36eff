"""`hexa-uq report DIR`: the figures and report.md of a finished study,
read back from its output files (no FMU needed)."""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import signals
from ..analysis.buoyancy import Buoyancy, HoldOffsetModel
from ..analysis.statistics import PERCENTILES
from ..flight import Ambient
from . import figures
from .atomic import atomic_write
from .files import CONVERGENCE_CSV, SAMPLES_CSV, STATISTICS_CSV, SUMMARY

# Section 5 of the paper (Figs. 11-12): what it reports for its 100 samples.
AIR_GAS_CONSTANT_J_KG_K = 286.9  # R_air (56), for the densities a design drew
PAPER_SPREADS = {
    "horizontal_m": ("less than 5 cm", 0.05),
    "altitude_m": ("about 70 cm", 0.70),
    "attitude_deg": ("less than 0.3 deg", 0.3),
}


@dataclass(frozen=True)
class Study:
    directory: Path
    summary: dict[str, Any]
    bands: figures.BandData
    convergence: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]
    samples: list[dict[str, str]]

    def column(self, name: str, ok_only: bool = True) -> NDArray[np.float64]:
        rows = [r for r in self.samples if r["status"] == "ok" or not ok_only]
        values: NDArray[np.float64] = np.array([float(r[name]) for r in rows])
        return values

    def offset_model(self) -> HoldOffsetModel:
        m = self.summary["hold_offset_model"]
        return HoldOffsetModel(
            Buoyancy(**m["plant"]), Buoyancy(**m["controller"]), m["k1_z_per_s2"], Ambient(**m["controller_nominal"])
        )


def load(directory: Path) -> Study:
    summary = json.loads((directory / SUMMARY).read_text())
    table = np.loadtxt(directory / STATISTICS_CSV, delimiter=",", skiprows=1)
    header = (directory / STATISTICS_CSV).read_text().split("\n", 1)[0].split(",")
    low, high = (f"p{p:g}" for p in PERCENTILES)

    def pick(kind: str) -> dict[str, NDArray[np.float64]]:
        return {s: table[:, header.index(f"{s}_{kind}")] for s in signals.STATISTICS}

    bands = figures.BandData(table[:, 0], pick("mean"), pick(low), pick(high))
    conv = np.loadtxt(directory / CONVERGENCE_CSV, delimiter=",", skiprows=1, ndmin=2)
    with (directory / SAMPLES_CSV).open(newline="") as f:
        samples = list(csv.DictReader(f))
    return Study(directory, summary, bands, (conv[:, 0], conv[:, 1], conv[:, 2]), samples)


def _relative(path: Path, start: Path) -> str:
    return Path(os.path.relpath(path, start)).as_posix()


def write_report(
    directory: Path,
    *,
    nominal: Path | None = None,
    compare: Path | None = None,
    sensitivity: Path | None = None,
    convergence: Path | None = None,
    ambient_compare: Sequence[Path] = (),
    surrogate: Path | None = None,
) -> Path:
    study = load(directory)
    s = study.summary
    figure_dir = directory / "figures"
    paths = figures.study_figures(figure_dir, study.bands, study.convergence, s["succeeded"])
    model = study.offset_model()
    measured = s["controller_ambient"] == "measured"

    def predicted(t: NDArray[np.float64], p: NDArray[np.float64]) -> NDArray[np.float64]:
        def one(a: float, b: float) -> float:
            return model.offset_m(Ambient(a, b), Ambient(a, b) if measured else None)

        values: NDArray[np.float64] = np.vectorize(one)(t, p)
        return values

    paths["scatter"] = figures.offset_scatter(
        figure_dir / "fig16_final_altitude_error_scatter.png",
        temperature_k=study.column("T_amb"),
        pressure_pa=study.column("p_amb"),
        offset_m=study.column("hold_offset_m"),
        predicted=predicted,
        title=f"Final altitude error over the ambient ({s['controller_ambient']} controller)",
    )
    other = load(compare) if compare is not None else None
    if other is not None:
        order = {"nominal": 0, "measured": 1}  # the paper's controller first
        pair = sorted(
            [(s["controller_ambient"], study.bands), (other.summary["controller_ambient"], other.bands)],
            key=lambda item: order.get(item[0], 2),
        )
        paths["comparison"] = figures.controller_ambient_comparison(
            figure_dir / "fig17_controller_ambient_comparison.png", pair
        )
    text = render(study, paths, other, nominal, sensitivity, convergence=convergence, surrogate=surrogate)
    for other_inputs in ambient_compare:
        text += "\n".join(ambient_model_section(study, load(other_inputs)))
    with atomic_write(directory / "report.md") as f:
        f.write(text)
    return directory / "report.md"


def render(
    study: Study,
    paths: dict[str, Path],
    other: Study | None,
    nominal: Path | None,
    sensitivity: Path | None,
    *,
    convergence: Path | None = None,
    surrogate: Path | None = None,
) -> str:
    s, d = study.summary, study.directory
    spread = s["spread_95"]
    lines = [
        "# Uncertainty study of the hexa-rotor airship",
        "",
        f"Mode `{s['mode']}`"
        + (f" (communication step {s['communication_step_s'] * 1e3:g} ms)" if s["mode"] == "cosim" else "")
        + f", controller ambient `{s['controller_ambient']}`, design {json.dumps(s['design'])}.",
        f"{s['samples']} samples, {s['succeeded']} succeeded, **{s['excluded']} excluded** from the statistics.",
        "",
    ]
    if s.get("failed_missions"):
        lines += [
            f"**{s['failed_missions']} mission(s) failed**: status `altitude_lost`, the FMU's `thrust_saturated` "
            "turned true (the vertical force command stayed at its bound F_max[3]: at that ambient the vehicle "
            "cannot hold its altitude). They are listed below and excluded from the statistics.",
            "",
        ]
    if s["excluded_samples"]:
        lines += ["| excluded sample | status | FMU message |", "|---|---|---|"]
        lines += [f"| {e['index']} | {e['status']} | {e['message']} |" for e in s["excluded_samples"]]
        lines.append("")
    lines += [
        "## Spreads: this study beside the paper",
        "",
        "Spread = the widest 95 % band (97.5th minus 2.5th percentile over the samples at one instant) "
        "over the 150 s mission. Percentiles: `numpy.percentile` with its default linear interpolation.",
        "",
        "| quantity | paper (Section 5) | this study |",
        "|---|---|---|",
        f"| horizontal position x, y | {PAPER_SPREADS['horizontal_m'][0]} | {spread['horizontal_m'] * 100:.2f} cm |",
        f"| altitude z | {PAPER_SPREADS['altitude_m'][0]} | {spread['altitude_m'] * 100:.1f} cm |",
        f"| attitude φ, θ, ψ | {PAPER_SPREADS['attitude_deg'][0]} | {spread['attitude_deg']:.3f} deg |",
        f"| force command | large (follows the lift) | {spread['force_command_n']:.2f} N |",
        f"| aerostatic lift | proportional to the air density | {spread['lift_n']:.2f} N |",
        "",
    ]
    corners = s["static_offset_over_box_corners_m"]
    offsets = s["hold_offset_m"]
    lines += [
        "Why they differ: with Table 1-2 and the equations of docs/model.md, the static hold-altitude "
        f"offset dF / (m K1₃₃) alone spans {corners['min']:+.2f} m to {corners['max']:+.2f} m over the corners "
        "of the T-p box (docs/model.md section 9), so the altitude band of this model is necessarily wider than "
        "the paper's 70 cm; and the restoring torque d F_b (9) of the plant uses the true air density while the "
        "controller compensates with the nominal one, which widens the attitude band during manoeuvres. The model "
        "follows the equations; it is not tuned to the paper's figures.",
        "",
        "## Hold-altitude offset against the static formula",
        "",
        f"Measured offset z(150 s) − 5 m at the end of the final hold: {offsets['min']:+.4f} m to "
        f"{offsets['max']:+.4f} m; largest difference from dF / (m K1₃₃): "
        f"{offsets['largest_difference_from_formula']:.1e} m (per sample in `samples.csv`).",
        "",
    ]
    extremes, bounds = s["command_extremes"], s["command_bounds"]
    torque = ", ".join(
        f"{x:.3g} of {b:g}" for x, b in zip(extremes["max_abs_torque_command_n_m"], bounds["T_max_n_m"], strict=True)
    )
    f_low, f_high = extremes["force_command_range_n"]
    lines += [
        f"Commands over all samples and instants: max |T̄ᵢ| = {torque} N m (T_max); "
        f"|F̄| from {f_low:.2f} N to {f_high:.2f} N (Table 2 bounds the vertical component to "
        f"[{bounds['F_min_n'][2]:g}, {bounds['F_max_n'][2]:g}] N).",
        "",
        "## Figures",
        "",
    ]
    captions = {
        "convergence": "Convergence metrics (61)-(62) against the number of samples (paper Fig. 10).",
        "position": "Position statistics (paper Fig. 11).",
        "attitude": "Attitude statistics (paper Fig. 12).",
        "torque": "Torque command statistics (paper Fig. 13).",
        "force": "Force magnitude command statistics (paper Fig. 14).",
        "lift": "Aerostatic lift statistics (paper Fig. 15).",
        "scatter": "Final altitude error of each sample over (T, p) on the static formula's contours.",
        "comparison": "Altitude band with the nominal and with the measured controller ambient.",
    }
    if nominal is not None:
        lines += nominal_section(nominal, d)
    for key, caption in captions.items():
        if key in paths:
            lines += [f"**{caption}**", "", f"![{key}]({_relative(paths[key], d)})", ""]
    if other is not None:
        o = other.summary["spread_95"]
        lines += [
            f"With the `{other.summary['controller_ambient']}` controller ({_relative(other.directory, d)}): "
            f"altitude spread {o['altitude_m'] * 100:.2f} cm, horizontal {o['horizontal_m'] * 100:.2f} cm, "
            f"attitude {o['attitude_deg']:.3f} deg.",
            "",
        ]
        if o["attitude_deg"] >= 0.8 * spread["attitude_deg"]:
            lines += [
                "The attitude band hardly changes when the controller knows the ambient, although that removes "
                "the restoring-torque and lift mismatch: in this model the attitude spread comes mostly from the "
                "tilt command thetabar = asin(nbar_1) of (39)-(42), which for a given horizontal force varies "
                "inversely with the force magnitude |F̄| — and |F̄| follows the lift from sample to sample.",
                "",
            ]
    if sensitivity is not None:
        lines += sensitivity_section(sensitivity, d)
    if convergence is not None:
        lines += convergence_section(convergence, d)
    if surrogate is not None:
        lines += surrogate_section(surrogate, d)
    lines += [
        "## Files",
        "",
        "`samples.csv` (per sample: ambient, status, FMU message, metrics), `histories.zarr` (xarray/Zarr: every "
        "successful sample's time histories), `statistics.csv` (mean, 2.5th and 97.5th percentile of each signal "
        "every 0.01 s), `convergence.csv`, `summary.json`, `figures/`.",
        "",
    ]
    return "\n".join(lines)


def ambient_of(study: Study) -> str:
    """The `--ambient` model a study drew (the box for studies before it and --samples files)."""
    return str(study.summary.get("design", {}).get("inputs", {}).get("ambient", "box"))


def ambient_model(study: Study) -> str:
    """The ambient model a study drew (`--ambient`; studies before it, and --samples files: the box),
    and its other uncertain inputs, as `--uncertain` names them."""
    inputs = study.summary.get("design", {}).get("inputs", {})
    ambient = ambient_of(study)
    extra = [
        f"{u['name']}={u['distribution']}({','.join(f'{v:g}' for v in u.get('arguments', {}).values())})"
        for u in inputs.get("inputs", [])
        if u.get("name") not in ("T_amb", "p_amb", "h_site")
    ]
    return " + ".join([ambient, *extra])


def ambient_model_section(study: Study, other: Study) -> list[str]:
    """Two studies of different ambient models (e.g. site-altitude and the
    paper's independent box) side by side: what each drew, and the 95 %
    bands of the final errors (docs/uq.md)."""
    low_q, high_q = PERCENTILES
    pair = [(ambient_model(s), s) for s in (study, other)]

    def band(s: Study, name: str, scale: float, unit: str) -> tuple[str, float]:
        values = s.column(name) * scale
        low, high = np.percentile(values, PERCENTILES)
        return f"{low:.3f} to {high:.3f} {unit} (width {high - low:.3f})", float(high - low)

    rows: dict[str, list[str]] = {}
    widths: dict[str, list[float]] = {}
    for _, s in pair:
        t, p = s.column("T_amb"), s.column("p_amb")
        density = p / (AIR_GAS_CONSTANT_J_KG_K * t)
        rows.setdefault("samples (ok)", []).append(str(len(t)))
        rows.setdefault("T drawn", []).append(f"{t.min() - 273.15:.1f} to {t.max() - 273.15:.1f} degC")
        rows.setdefault("p drawn", []).append(f"{p.min():.0f} to {p.max():.0f} Pa")
        rows.setdefault("air density drawn", []).append(f"{density.min():.4f} to {density.max():.4f} kg/m^3")
        correlation = float(np.corrcoef(t, p)[0, 1]) if len(t) > 2 else float("nan")
        rows.setdefault("correlation of T and p", []).append(f"{correlation:+.2f}")
        for label, name, scale, unit in (
            ("final altitude error", "hold_offset_m", 1.0, "m"),
            ("peak horizontal error", "peak_horizontal_error_m", 100.0, "cm"),
        ):
            text, width = band(s, name, scale, unit)
            rows.setdefault(f"{label}, {low_q:g}-{high_q:g} percentile", []).append(text)
            widths.setdefault(label, []).append(width)
    (a, _), (b, _) = pair
    lines = [
        f"## Uncertain inputs: `{a}` beside `{b}`",
        "",
        f"This study ({a}) and {_relative(other.directory, study.directory)} ({b}). "
        + (
            "The hold offset follows the air density p / (R_air T) (docs/model.md section 9): a model that draws "
            "T and p together draws another range of densities than the independent box, and so another altitude "
            "band."
            if ambient_of(study) != ambient_of(other)
            else "Both draw the same ambient model; the bands differ by the other inputs the second one draws."
        ),
        "",
        f"| | `{a}` | `{b}` |",
        "|---|---|---|",
        *(f"| {label} | {x} | {y} |" for label, (x, y) in rows.items()),
        "",
    ]
    for label, (x, y) in widths.items():
        ratio = f"{x / y:.2f} times" if y > 0 else "against a zero"
        lines.append(f"- The {label}'s band under `{a}` is {ratio} its width under `{b}`.")
    return [*lines, ""]


def nominal_section(directory: Path, start: Path) -> list[str]:
    """The nominal mission's section-9 facts and Figs. 6-9."""
    m = json.loads((directory / "metrics.json").read_text())
    lines = [
        "### Nominal mission (20 degC, 1 atm; paper Figs. 6-9)",
        "",
        "| ramp | lag at its end | steady lag K2/K1 x speed | overshoot | settled within 5 cm after |",
        "|---|---|---|---|---|",
    ]
    for leg in m["legs"]:
        lines.append(
            f"| {leg['axis']} {leg['ramp_s'][0]:.0f}-{leg['ramp_s'][1]:.0f} s | {leg['lag_at_ramp_end_m']:.3f} m | "
            f"{leg['steady_ramp_lag_K2_over_K1_times_speed_m']:.3f} m | {leg['overshoot_m'] * 100:.2f} cm | "
            f"{leg['settling_time_5cm_s']:.1f} s |"
        )
    lines += [
        "",
        f"Hover thrust at the end of the mission {m['hover_thrust_at_hold_ends_n'][-1]:.2f} N "
        f"(m g - F_b = {m['hover_thrust_m_g_minus_lift_n']:.2f} N; the paper's text says 42.1 N, which Table 1 "
        f"does not give), rotor speed {m['hover_rotor_speed_at_hold_ends_rad_s'][-1]:.1f} rad/s.",
        "",
    ]
    for png in sorted((directory / "figures").glob("fig0*.png")):
        lines += [f"![{png.stem}]({_relative(png, start)})", ""]
    return lines


def sensitivity_section(directory: Path, start: Path) -> list[str]:
    with (directory / "sensitivity.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    lines = [
        "## Sensitivity (Sobol' indices)",
        "",
        "| output | parameter | S1 | ±95 % | ST | ±95 % |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['output']} | {r['parameter']} | {float(r['S1']):.3f} | {float(r['S1_conf']):.3f} | "
            f"{float(r['ST']):.3f} | {float(r['ST_conf']):.3f} |"
        )
    lines += ["", f"![sensitivity]({_relative(directory / 'figures' / 'sobol_indices.png', start)})", ""]
    return lines


def convergence_section(directory: Path, start: Path) -> list[str]:
    """`hexa-uq convergence`: the band widths against n_s and the final Sobol' indices."""
    summary = json.loads((directory / "convergence.json").read_text())
    with (directory / "band_convergence.csv").open(newline="") as f:
        bands = list(csv.DictReader(f))
    lines = [
        "## Convergence (band widths against samples, Sobol' indices against runs)",
        "",
        f"{summary['monte_carlo']['n']} Monte Carlo samples and a Saltelli design of {summary['saltelli']['runs']} "
        f"runs, `--mode {summary['mode']}` (flown in {summary['monte_carlo']['wall_time_s']:.0f} s and "
        f"{summary['saltelli']['wall_time_s']:.0f} s).",
        "",
        "| n_s | final altitude error: 95 % band width (bootstrap 95 % interval) | peak horizontal error: the same |",
        "|---|---|---|",
    ]
    by_output: dict[str, dict[str, dict[str, str]]] = {}
    for row in bands:
        by_output.setdefault(row["n_s"], {})[row["output"]] = row
    for n_s, rows in by_output.items():
        z, xy = rows["hold_offset_m"], rows["peak_horizontal_error_m"]
        lines.append(
            f"| {n_s} | {float(z['width']):.3f} m ({float(z['low']):.3f}-{float(z['high']):.3f}) | "
            f"{float(xy['width']) * 100:.2f} cm ({float(xy['low']) * 100:.2f}-{float(xy['high']) * 100:.2f}) |"
        )
    lines += ["", f"![convergence]({_relative(directory / 'figures' / 'convergence.png', start)})", ""]
    return lines


def surrogate_section(directory: Path, start: Path) -> list[str]:
    """`hexa-uq surrogate`: the expansions' errors and their Sobol' indices beside Saltelli's."""
    from .surrogate_text import error_table, index_table, runs_line

    result = json.loads((directory / "surrogate.json").read_text())
    return [
        "## Polynomial-chaos surrogate (OpenTURNS)",
        "",
        runs_line(result),
        "",
        *error_table(result),
        "",
        *index_table(result),
        "",
        f"![surrogate]({_relative(directory / 'figures' / 'surrogate.png', start)})",
        "",
    ]
