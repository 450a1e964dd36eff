"""The surrogate's figure (matplotlib, Agg, PNG): for each output, the
expansion against the held-out runs it was not fitted on, and its Sobol'
indices beside the Saltelli ones."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from numpy.typing import NDArray

from .figures import _save

UNITS = {"hold_offset_m": ("m", 1.0), "peak_horizontal_error_m": ("cm", 100.0)}


def surrogate_figure(
    path: Path, result: dict[str, Any], flown: NDArray[np.float64], predicted: NDArray[np.float64]
) -> Path:
    """Row j: output j's PCE vs flown scatter (held-out runs) and its indices, PCE and Saltelli."""
    outputs = result["outputs"]
    fig, axes = plt.subplots(len(outputs), 2, figsize=(11, 4.2 * len(outputs)), squeeze=False, layout="constrained")
    for j, summary in enumerate(outputs):
        unit, factor = UNITS.get(summary["output"], ("m", 1.0))
        scatter, bars = axes[j]
        x, y = flown[:, j] * factor, predicted[:, j] * factor
        scatter.plot(x, y, ".", color="tab:blue", label=f"{len(x)} held-out runs")
        reach = [float(min(x.min(), y.min())), float(max(x.max(), y.max()))]
        scatter.plot(reach, reach, "-", color="tab:gray", lw=0.8, label="PCE = flown")
        held, loo = summary["held_out"], 1 - summary["leave_one_out"]["q2"]
        scatter.set_title(f"{summary['label']}: held-out RMSE {held['relative_rmse']:.1e} std, 1 - Q2 {loo:.1e}")
        scatter.set_xlabel(f"flown ({unit})")
        scatter.set_ylabel(f"PCE ({unit})")
        scatter.legend(fontsize=8, loc="upper left")
        scatter.grid(True, alpha=0.3)
        rows = summary["indices"]
        positions = np.arange(len(rows))
        pce = np.array([r["pce"] for r in rows])
        low = pce - np.array([r["pce_interval"][0] for r in rows])
        high = np.array([r["pce_interval"][1] for r in rows]) - pce
        bars.bar(positions - 0.18, pce, 0.34, yerr=[low, high], capsize=4, color="tab:blue", label="PCE")
        if all("saltelli" in r for r in rows):
            saltelli = [r["saltelli"] for r in rows]
            errors = [r["saltelli_half_width"] for r in rows]
            bars.bar(positions + 0.18, saltelli, 0.34, yerr=errors, capsize=4, color="tab:orange", label="Saltelli")
        bars.set_xticks(positions, [f"{r['index']} {r['parameter']}" for r in rows])
        bars.set_ylim(-0.1, 1.15)
        bars.set_ylabel("Sobol' index (1)")
        bars.set_title(f"indices of the {summary['label']} (bars: 95 % intervals)")
        bars.grid(True, axis="y", alpha=0.3)
        bars.legend(fontsize=8, loc="upper left")
    fig.suptitle(f"Polynomial chaos of degree {result['degree']} on {result['design']['runs']} runs")
    return _save(fig, path)
