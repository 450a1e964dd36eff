"""The figures (matplotlib, Agg, PNG), numbered after the paper's: 6-9 the
nominal mission, 10-15 the Monte Carlo statistics; then the hold-offset
scatter, the controller-ambient comparison and the sensitivity indices."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.image
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import TwoSlopeNorm
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator, NullFormatter
from numpy.typing import NDArray

from .. import signals
from ..analysis.metrics import columns
from ..fmu.archive import FmuArchive
from ..samplers.box import ATM_PA

DPI = 110
BAND_COLOUR, MEAN_COLOUR, REFERENCE_COLOUR = "tab:blue", "navy", "tab:orange"
Array = NDArray[np.float64]


@dataclass(frozen=True)
class Quantity:
    """How a signal is shown: its label, display unit and factor from SI."""

    label: str
    unit: str
    factor: float = 1.0


QUANTITIES = {
    "r[1]": Quantity("x", "m"),
    "r[2]": Quantity("y", "m"),
    "r[3]": Quantity("z (altitude)", "m"),
    "phi": Quantity("roll φ", "deg", float(np.degrees(1.0))),
    "theta": Quantity("pitch θ", "deg", float(np.degrees(1.0))),
    "psi": Quantity("yaw ψ", "deg", float(np.degrees(1.0))),
    "F_cmd": Quantity("force command |F̄|", "N"),
    "T_cmd[1]": Quantity("torque command T̄₁", "N m"),
    "T_cmd[2]": Quantity("torque command T̄₂", "N m"),
    "T_cmd[3]": Quantity("torque command T̄₃", "N m"),
    "F_b": Quantity("aerostatic lift F_b", "N"),
}
# Band widths of small signals read better in smaller units.
WIDTH_UNITS = {"m": ("cm", 100.0)}


def _save(fig: Figure, path: Path) -> Path:
    """Draw the figure once at `DPI` (its constrained layout is worked out in
    that draw) and write the rendered pixels as a PNG. `savefig` would draw a
    figure with a layout engine twice: once for the layout, once to print."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.set_dpi(DPI)
    canvas = fig.canvas
    canvas.draw()
    pixels = np.asarray(canvas.buffer_rgba())  # type: ignore[attr-defined]
    matplotlib.image.imsave(path, pixels, format="png", dpi=DPI)
    plt.close(fig)
    return path


def _column_figure(rows: int, title: str, width: float = 9.0) -> tuple[Figure, list[Axes]]:
    fig, axes = plt.subplots(
        rows, 1, figsize=(width, 1.2 + 2.0 * rows), sharex=True, squeeze=False, layout="constrained"
    )
    fig.suptitle(title)
    return fig, list(axes[:, 0])


def _label(ax: Axes, name: str) -> None:
    q = QUANTITIES[name]
    ax.set_ylabel(f"{q.label} ({q.unit})")
    ax.grid(True, alpha=0.3)


def nominal_figures(
    directory: Path,
    *,
    time: Array,
    history: Array,
    names: Sequence[str],
    attitude_command: Array,
    fmu: FmuArchive,
) -> list[Path]:
    """Figs. 6-9: position with its command, attitude with its command, force
    and torque commands, on the nominal mission."""
    paths = []
    position, reference = columns(history, names, signals.POSITION), columns(history, names, signals.REFERENCE)
    fig, axes = _column_figure(3, "Fig. 6 equivalent: position and its command, nominal mission")
    for i, ax in enumerate(axes):
        ax.plot(time, position[:, i], color=MEAN_COLOUR, label="position r")
        ax.plot(time, reference[:, i], "--", color=REFERENCE_COLOUR, label="command r̄")
        _label(ax, signals.POSITION[i])
    axes[0].legend(loc="upper left")
    axes[-1].set_xlabel("time (s)")
    paths.append(_save(fig, directory / "fig06_nominal_position.png"))

    angles = columns(history, names, signals.ATTITUDE)
    fig, axes = _column_figure(3, "Fig. 7 equivalent: attitude (1-2-3 Euler angles) and its command")
    for i, ax in enumerate(axes):
        factor = QUANTITIES[signals.ATTITUDE[i]].factor
        ax.plot(time, angles[:, i] * factor, color=MEAN_COLOUR, label="attitude")
        ax.plot(time, attitude_command[:, i] * factor, "--", color=REFERENCE_COLOUR, label="command")
        _label(ax, signals.ATTITUDE[i])
    axes[0].legend(loc="upper left")
    axes[-1].set_xlabel("time (s)")
    paths.append(_save(fig, directory / "fig07_nominal_attitude.png"))

    force = columns(history, names, (signals.FORCE_COMMAND,))[:, 0]
    fig, axes = _column_figure(1, "Fig. 8 equivalent: force magnitude command")
    axes[0].plot(time, force, color=MEAN_COLOUR, label="|F̄| (32)")
    axes[0].axhline(fmu.start_real("F_max[3]"), color="grey", ls=":", label="F_max,3 (Table 2)")
    axes[0].axhline(fmu.start_real("F_min[3]"), color="grey", ls="-.", label="F_min,3 (Table 2)")
    axes[0].legend(loc="center right")
    _label(axes[0], signals.FORCE_COMMAND)
    axes[0].set_xlabel("time (s)")
    paths.append(_save(fig, directory / "fig08_nominal_force_command.png"))

    torque = columns(history, names, signals.TORQUE_COMMAND)
    fig, axes = _column_figure(3, "Fig. 9 equivalent: torque command (bounds ±T_max are far off scale)")
    for i, ax in enumerate(axes):
        ax.plot(time, torque[:, i], color=MEAN_COLOUR)
        bound = fmu.start_real(f"T_max[{i + 1}]")
        ax.text(0.99, 0.9, f"T_max = {bound:g} N m", transform=ax.transAxes, ha="right", va="top", fontsize=8)
        _label(ax, signals.TORQUE_COMMAND[i])
    axes[-1].set_xlabel("time (s)")
    paths.append(_save(fig, directory / "fig09_nominal_torque_command.png"))
    return paths


@dataclass(frozen=True)
class BandData:
    """Statistics of one study as read back from statistics.csv."""

    time: Array
    mean: dict[str, Array]
    low: dict[str, Array]
    high: dict[str, Array]


def _band_figure(path: Path, data: BandData, names: Sequence[str], title: str, n: int) -> Path:
    """Left: mean and 95 % band; right: the band's width."""
    rows = len(names)
    fig, axes = plt.subplots(
        rows,
        2,
        figsize=(12, 1.4 + 2.1 * rows),
        sharex=True,
        squeeze=False,
        layout="constrained",
        gridspec_kw={"width_ratios": [3, 2]},
    )
    fig.suptitle(f"{title} ({n} samples; band: 2.5th-97.5th percentile at each instant)")
    for row, name in enumerate(names):
        q = QUANTITIES[name]
        left, right = axes[row]
        low, high = data.low[name] * q.factor, data.high[name] * q.factor
        left.fill_between(data.time, low, high, color=BAND_COLOUR, alpha=0.35, lw=0, label="95 % band")
        left.plot(data.time, data.mean[name] * q.factor, color=MEAN_COLOUR, lw=1.0, label="mean")
        _label(left, name)
        unit, factor = WIDTH_UNITS.get(q.unit, (q.unit, 1.0))
        right.plot(data.time, (high - low) * factor, color=BAND_COLOUR)
        right.set_ylabel(f"band width ({unit})")
        right.grid(True, alpha=0.3)
        right.set_ylim(bottom=0.0)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=9)
    axes[-1, 0].set_xlabel("time (s)")
    axes[-1, 1].set_xlabel("time (s)")
    return _save(fig, path)


def study_figures(
    directory: Path,
    data: BandData,
    convergence: tuple[Array, Array, Array],
    n: int,
) -> dict[str, Path]:
    """Figs. 10-15 of a study."""
    paths = {}
    n_s, delta_p, delta_a = convergence
    fig, axes = _column_figure(2, "Fig. 10 equivalent: convergence metrics (61)-(62)", width=8.0)
    axes[0].plot(n_s, delta_p, "o-", ms=3, color=MEAN_COLOUR)
    axes[0].set_ylabel("δ_p (m √s)")
    axes[1].plot(n_s, delta_a, "o-", ms=3, color=MEAN_COLOUR)
    axes[1].set_ylabel("δ_a (rad √s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[1].set_xlabel("number of samples n_s")
    paths["convergence"] = _save(fig, directory / "fig10_convergence.png")
    for key, file, names, title in (
        ("position", "fig11_position_bands.png", signals.POSITION, "Fig. 11 equivalent: position statistics"),
        ("attitude", "fig12_attitude_bands.png", signals.ATTITUDE, "Fig. 12 equivalent: attitude statistics"),
        ("torque", "fig13_torque_bands.png", signals.TORQUE_COMMAND, "Fig. 13 equivalent: torque command statistics"),
        ("force", "fig14_force_band.png", (signals.FORCE_COMMAND,), "Fig. 14 equivalent: force command statistics"),
        ("lift", "fig15_lift_band.png", (signals.LIFT,), "Fig. 15 equivalent: aerostatic lift statistics"),
    ):
        paths[key] = _band_figure(directory / file, data, names, title, n)
    return paths


def offset_scatter(
    path: Path,
    *,
    temperature_k: Array,
    pressure_pa: Array,
    offset_m: Array,
    predicted: Callable[[Array, Array], Array],
    title: str,
) -> Path:
    """Final altitude error of each sample over (T, p), on the static formula's contours."""
    fig, ax = plt.subplots(figsize=(8.5, 6), layout="constrained")
    t_grid, p_grid = np.meshgrid(
        np.linspace(temperature_k.min(), temperature_k.max(), 60), np.linspace(pressure_pa.min(), pressure_pa.max(), 60)
    )
    surface = predicted(t_grid, p_grid)
    reach = max(float(np.max(np.abs(offset_m))), float(np.max(np.abs(surface))), 1e-3)
    low = min(float(offset_m.min()), float(surface.min()), -1e-3 * reach)
    high = max(float(offset_m.max()), float(surface.max()), 1e-3 * reach)
    levels = MaxNLocator(nbins=12).tick_values(low, high)
    norm = TwoSlopeNorm(vmin=low, vcenter=0.0, vmax=high)
    contours = ax.contour(t_grid - 273.15, p_grid / ATM_PA, surface, levels=levels, colors="grey", linewidths=0.8)
    ax.clabel(contours, fmt=lambda v: f"{v:+.2f} m", fontsize=7)
    points = ax.scatter(
        temperature_k - 273.15,
        pressure_pa / ATM_PA,
        c=offset_m,
        cmap="coolwarm_r",
        norm=norm,
        s=36,
        edgecolor="k",
        lw=0.4,
        zorder=3,
    )
    for set_limits, values in ((ax.set_xlim, temperature_k - 273.15), (ax.set_ylim, pressure_pa / ATM_PA)):
        pad = 0.03 * max(float(np.ptp(values)), 1e-3)
        set_limits(float(values.min()) - pad, float(values.max()) + pad)
    fig.colorbar(points, ax=ax, label="final altitude error z(150 s) − 5 m (m); red: below, blue: above")
    ax.set_xlabel("ambient temperature T (°C)")
    ax.set_ylabel("ambient pressure p (atm)")
    ax.set_title(f"{title}\npoints: flown samples; grey contours: static formula dF / (m K1₃₃)")
    ax.grid(True, alpha=0.3)
    return _save(fig, path)


def controller_ambient_comparison(path: Path, studies: Sequence[tuple[str, BandData]], name: str = "r[3]") -> Path:
    """The altitude band with the nominal and the measured controller, side by side,
    and their band widths on one logarithmic axis."""
    fig = plt.figure(figsize=(13, 7.5), layout="constrained")
    grid = fig.add_gridspec(2, len(studies))
    top = [fig.add_subplot(grid[0, i]) for i in range(len(studies))]
    for ax in top[1:]:
        ax.sharey(top[0])
    bottom = fig.add_subplot(grid[1, :])
    for ax, (label, data) in zip(top, studies, strict=True):
        ax.fill_between(
            data.time, data.low[name], data.high[name], color=BAND_COLOUR, alpha=0.35, lw=0, label="95 % band"
        )
        ax.plot(data.time, data.mean[name], color=MEAN_COLOUR, lw=1.0, label="mean")
        ax.set_title(f"controller ambient: {label}")
        ax.set_xlabel("time (s)")
        _label(ax, name)
        width = np.maximum(data.high[name] - data.low[name], 1e-9)
        bottom.semilogy(data.time, width * 100.0, label=f"{label} controller")
    top[0].legend(loc="lower right")
    bottom.set_ylabel("altitude band width (cm, log scale)")
    bottom.set_xlabel("time (s)")
    bottom.grid(True, which="both", alpha=0.3)
    bottom.legend()
    fig.suptitle("What measuring the ambient buys: altitude statistics with the nominal vs the measured controller")
    return _save(fig, path)


def sensitivity_bars(path: Path, table: Sequence[dict[str, Any]]) -> Path:
    """First-order and total Sobol' indices with their confidence intervals."""
    outputs = sorted({row["output"] for row in table})
    fig, axes = plt.subplots(1, len(outputs), figsize=(5.5 * len(outputs), 4.5), squeeze=False, layout="constrained")
    for ax, output in zip(axes[0], outputs, strict=True):
        rows = [r for r in table if r["output"] == output]
        x = np.arange(len(rows))
        for offset, kind, colour in ((-0.18, "S1", "tab:blue"), (0.18, "ST", "tab:orange")):
            ax.bar(
                x + offset,
                [r[kind] for r in rows],
                0.34,
                yerr=[r[f"{kind}_conf"] for r in rows],
                capsize=4,
                color=colour,
                label={"S1": "first order S1", "ST": "total ST"}[kind],
            )
        names = {"T_amb": "temperature T_amb", "p_amb": "pressure p_amb"}
        ax.set_xticks(x, [names.get(r["parameter"], r["parameter"]) for r in rows])
        ax.set_ylabel("Sobol' index (1)")
        ax.set_title(f"indices of the {output.split(' (')[0]}")
        reach = max(float(r[k] + r[f"{k}_conf"]) for r in rows for k in ("S1", "ST"))
        ax.set_ylim(-0.1, max(1.15, reach + 0.05))
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    fig.suptitle("Sobol' indices (SALib, Saltelli design; bars: 95 % confidence intervals)")
    return _save(fig, path)


def convergence_figure(
    path: Path, bands: Sequence[dict[str, Any]], sobol: Sequence[dict[str, Any]], outputs: dict[str, str]
) -> Path:
    """Band widths against n_s (bootstrap intervals) and Sobol' indices against runs."""
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6), layout="constrained")
    for ax, (output, label) in zip(axes[:2], outputs.items(), strict=True):
        rows = [b for b in bands if b["output"] == output]
        unit, factor = WIDTH_UNITS["m"] if output == "peak_horizontal_error_m" else ("m", 1.0)
        n_s = np.array([r["n_s"] for r in rows], dtype=float)
        width = np.array([r["width"] for r in rows]) * factor
        low, high = (np.array([r[k] for r in rows]) * factor for k in ("low", "high"))
        ax.fill_between(n_s, low, high, color=BAND_COLOUR, alpha=0.25, label="bootstrap 95 % interval")
        ax.plot(n_s, width, "o-", color=MEAN_COLOUR, label="band width, first n_s samples")
        ax.axhline(width[-1], color="grey", lw=0.8, ls="--", label=f"at n_s = {int(n_s[-1])}")
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("samples n_s")
        ax.set_ylabel(f"95 % band width ({unit})")
        ax.set_title(label.split(" (")[0])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[2]
    styles = {"hold_offset_m": "-", "peak_horizontal_error_m": ":"}
    palette = ("tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange", "tab:brown")
    colours = {q: palette[i % len(palette)] for i, q in enumerate(dict.fromkeys(r["parameter"] for r in sobol))}
    for output, style in styles.items():
        for parameter, colour in colours.items():
            rows = [r for r in sobol if r["output"] == output and r["parameter"] == parameter]
            runs = np.array([r["runs"] for r in rows], dtype=float)
            s1, conf = np.array([r["S1"] for r in rows]), np.array([r["S1_conf"] for r in rows])
            name = outputs[output].split(" (")[0]
            ax.plot(runs, s1, style, marker="o", ms=3, color=colour, label=f"S1 of {name}, {parameter}")
            ax.fill_between(runs, s1 - conf, s1 + conf, color=colour, alpha=0.12)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("runs of the Saltelli design, N (d + 2)")
    ax.set_ylabel("first-order Sobol' index (1)")
    ax.set_title("Sobol' indices (shaded: 95 % intervals)")
    ax.set_ylim(-0.1, 1.1)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle("Convergence of the Monte Carlo study")
    return _save(fig, path)
