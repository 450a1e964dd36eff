"""Sobol' indices of the final altitude error against the indices of the
static hold-offset formula, computed here by quadrature over the T-p box;
the convergence study through the ensemble FMU against the same formula."""

from __future__ import annotations

import csv
from contextlib import nullcontext
from pathlib import Path
from typing import Any

import numpy as np

from hexa_uq.flight import RunSettings
from hexa_uq.fmu.archive import default_fmu_dir
from hexa_uq.samplers.box import P_RANGE_PA, T_RANGE_K, Box
from hexa_uq.signals import STUDY
from hexa_uq.study.convergence import run_convergence
from hexa_uq.study.sensitivity import run_sensitivity


def formula_indices() -> dict[str, float]:
    """First-order indices S_T, S_p of dF / (m K1_33) (Table 1-2) for uniform T, p."""
    v, g, m_t, r_air, r_he, k1 = 5.3, 9.81, 9.392, 286.9, 2077.0, 0.7
    t, p = np.meshgrid(np.linspace(*T_RANGE_K, 401), np.linspace(*P_RANGE_PA, 401), indexing="ij")
    net = v * g * p / (r_air * t) - (m_t + v * p / (r_he * t)) * g
    offset = net / ((m_t + v * 101325.0 / (r_he * 293.15)) * k1)  # plus a constant
    total = offset.var()
    return {"T_amb": float(offset.mean(axis=1).var() / total), "p_amb": float(offset.mean(axis=0).var() / total)}


def test_sobol_indices_of_the_final_altitude_error_match_the_static_formula(dask_client: Any, tmp_path: Path) -> None:
    expected = formula_indices()
    assert abs(expected["T_amb"] - 0.223) < 0.01 and abs(expected["p_amb"] - 0.776) < 0.01
    # The ensemble FMU on the two Dask workers: two chunks of 64 vehicles, one Dask task each
    # (its records equal the closed-loop mode's: test_uq_study.py).
    table = run_sensitivity(
        tmp_path / "sensitivity",
        RunSettings("ensemble", STUDY),
        lambda: nullcontext(dask_client),
        box=Box(),
        base=32,
        seed=1,
        fmu_dir=default_fmu_dir(),
    )
    found = {r["parameter"]: r for r in table if r["output"].startswith("final altitude error")}
    for parameter, s1 in expected.items():
        row = found[parameter]
        print(f"{parameter}: S1 {row['S1']:.3f} ± {row['S1_conf']:.3f} (formula {s1:.3f}), ST {row['ST']:.3f}")
        assert abs(row["S1"] - s1) < 0.12
        # Nearly additive in T and p: total and first-order indices agree.
        assert abs(row["ST"] - s1) < 0.12
        assert 0.0 < row["S1_conf"] < 0.5
    assert found["p_amb"]["S1"] > 2 * found["T_amb"]["S1"]
    with (tmp_path / "sensitivity" / "sensitivity.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and {r["parameter"] for r in rows} == {"T_amb", "p_amb"}
    assert (tmp_path / "sensitivity" / "figures" / "sobol_indices.png").read_bytes()[:4] == b"\x89PNG"


def formula_offset(t: np.ndarray, p: np.ndarray) -> np.ndarray:
    """dF / (m K1_33) of Table 1-2, relative to 20 degC, 1 atm."""
    v, g, m_t, r_air, r_he, k1 = 5.3, 9.81, 9.392, 286.9, 2077.0, 0.7

    def net(t_k: np.ndarray | float, p_pa: np.ndarray | float) -> np.ndarray:
        return np.asarray(v * g * p_pa / (r_air * t_k) - (m_t + v * p_pa / (r_he * t_k)) * g)

    return (net(t, p) - net(293.15, 101325.0)) / ((m_t + v * 101325.0 / (r_he * 293.15)) * k1)


def test_the_convergence_study_through_the_ensemble_matches_the_static_formula(tmp_path: Path) -> None:
    out = tmp_path / "convergence"
    summary = run_convergence(
        out,
        RunSettings("ensemble", STUDY),
        lambda: nullcontext(None),
        fmu_dir=default_fmu_dir(),
        box=Box(),
        n=30,
        base=32,
        seed=2,
        say=lambda _: None,
    )
    with (out / "convergence_samples.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 30 and all(r["status"] == "ok" for r in rows)
    t, p = (np.array([float(r[k]) for r in rows]) for k in ("T_amb", "p_amb"))
    offsets = np.array([float(r["hold_offset_m"]) for r in rows])
    assert np.max(np.abs(offsets - formula_offset(t, p))) < 1e-3  # each mission's final altitude error
    # The band of the 30 is the band of the formula's offsets at those ambients.
    expected_width = float(np.subtract(*np.percentile(formula_offset(t, p), [97.5, 2.5])))
    assert abs(summary["final"]["band_width"]["hold_offset_m"] - expected_width) < 2e-3
    peak = np.array([float(r["peak_horizontal_error_m"]) for r in rows])
    # The lag behind the y ramp (docs/model.md section 9: 2.378 m at its end at 20 degC, 1 atm),
    # below the steady ramp lag K2/K1 x speed = 2.5 m.
    assert np.all((peak > 2.2) & (peak < 2.5)), peak
    with (out / "band_convergence.csv").open(newline="") as f:
        bands = list(csv.DictReader(f))
    assert [int(b["n_s"]) for b in bands] == [10, 30, 10, 30]
    assert all(float(b["low"]) <= float(b["high"]) for b in bands)
    expected = formula_indices()
    final = {r["parameter"]: r for r in summary["final"]["sobol"] if r["output"] == "hold_offset_m"}
    for parameter, s1 in expected.items():
        assert abs(final[parameter]["S1"] - s1) < 0.12, (parameter, final[parameter])
    with (out / "sobol_convergence.csv").open(newline="") as f:
        assert sorted({int(r["runs"]) for r in csv.DictReader(f)}) == [64, 128]
    assert (out / "figures" / "convergence.png").read_bytes()[:4] == b"\x89PNG"
