"""Statistics, convergence metrics and per-sample metrics on synthetic
histories with known answers; the static hold-offset formula against
numbers worked out by hand from Table 1-2."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_uq.analysis.buoyancy import Buoyancy, HoldOffsetModel
from hexa_uq.analysis.metrics import sample_metrics
from hexa_uq.analysis.statistics import bands, convergence_metric
from hexa_uq.flight import Ambient
from hexa_uq.signals import STUDY


def test_bands_of_a_known_ensemble() -> None:
    # Sample n (0..100) is n * f(k, j): mean 50 f; with numpy's linear method
    # the 2.5th percentile of 0..100 sits exactly on 2.5, the 97.5th on 97.5.
    f = np.array([[1.0, -2.0], [0.5, 3.0], [0.0, 7.0]])
    histories = np.arange(101.0)[:, None, None] * f[None]
    rng = np.random.default_rng(0)
    histories = histories[rng.permutation(101)]  # order does not matter
    stats = bands(histories)
    assert np.allclose(stats.mean, 50.0 * f, rtol=0, atol=1e-12)
    assert np.allclose(stats.low, np.minimum(2.5 * f, 97.5 * f), rtol=0, atol=1e-12)
    assert np.allclose(stats.high, np.maximum(2.5 * f, 97.5 * f), rtol=0, atol=1e-12)
    assert np.allclose(stats.width(), 95.0 * np.abs(f), rtol=0, atol=1e-12)


def test_percentiles_interpolate_linearly_between_samples() -> None:
    # Four samples 0, 1, 2, 10: the 97.5th percentile is at rank 0.975 * 3 = 2.925,
    # i.e. 2 + 0.925 * (10 - 2) = 9.4; the 2.5th at rank 0.075, i.e. 0.075.
    histories = np.array([0.0, 1.0, 2.0, 10.0]).reshape(4, 1, 1)
    stats = bands(histories)
    assert abs(stats.high[0, 0] - 9.4) < 1e-12 and abs(stats.low[0, 0] - 0.075) < 1e-12


def test_convergence_metric_of_constant_histories() -> None:
    # r(t, n) = c_n for t in [0, 150]: integral |c_n|^2 * 150, so
    # delta(n_s) = sqrt(150 * mean_{n <= n_s} |c_n|^2).
    time: NDArray[np.float64] = np.linspace(0.0, 150.0, 15001)
    c = np.array([[3.0, 4.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]])  # |c|^2 = 25, 1, 3
    vectors = np.broadcast_to(c[:, None, :], (3, len(time), 3)).astype(np.float64)
    expected = np.sqrt(150.0 * np.array([25.0, 13.0, 29.0 / 3.0]))
    assert np.allclose(convergence_metric(time, vectors), expected, rtol=1e-13, atol=0)


def test_convergence_metric_integrates_with_the_trapezoidal_rule() -> None:
    # x(t) = t e1 on [0, T] with step h: the trapezoidal sum of t^2 is T^3/3 + T h^2/6.
    big_t, h = 150.0, 0.01
    time = np.arange(15001, dtype=np.float64) * h
    vectors = np.zeros((1, len(time), 3))
    vectors[0, :, 0] = time
    expected = np.sqrt(big_t**3 / 3.0 + big_t * h**2 / 6.0)
    assert abs(convergence_metric(time, vectors)[0] - expected) < 1e-9 * expected


def test_sample_metrics_of_a_synthetic_flight() -> None:
    time = np.linspace(0.0, 10.0, 1001)
    history = np.zeros((len(time), len(STUDY)))
    column = {name: i for i, name in enumerate(STUDY)}
    history[:, column["r_ref[3]"]] = 5.0
    history[:, column["r[3]"]] = 5.0 - 0.3
    # A horizontal error that peaks at 3-4-5 = 0.5 m at t = 4 s.
    bump = np.exp(-((time - 4.0) ** 2))
    history[:, column["r[1]"]] = 0.3 * bump
    history[:, column["r_ref[2]"]] = -0.4 * bump
    history[-1, column["r[1]"]] = 0.4  # and a final error of (0.4, 0, -0.3): 0.5 m
    m = sample_metrics(history, STUDY, predicted_offset_m=-0.25)
    assert abs(m.peak_horizontal_error_m - 0.5) < 1e-12
    assert abs(m.final_position_error_m - 0.5) < 1e-12
    assert abs(m.hold_offset_m + 0.3) < 1e-12
    assert abs(m.hold_offset_difference_m + 0.05) < 1e-12


TABLE_1 = Buoyancy(volume_m3=5.3, gravity_m_s2=9.81, empty_mass_kg=9.392, r_air_j_kg_k=286.9, r_helium_j_kg_k=2077.0)
NOMINAL = Ambient(293.15, 101325.0)


def test_static_offset_formula_at_the_corners_of_the_box() -> None:
    model = HoldOffsetModel(TABLE_1, TABLE_1, k1_z_per_s2=0.7, controller_nominal=NOMINAL)
    # By hand: rho_air = p / (286.9 T), rho_He = p / (2077 T), net = 5.3 g (rho_air - rho_He) - 9.392 g;
    # at 20 degC, 1 atm: rho_air = 1.204748, rho_He = 0.166414, net = -38.1494 N, m = 10.27399 kg;
    # 40 degC, 0.7739 atm: rho_air = 0.872808, rho_He = 0.120563, net = -53.0240 N;
    # 0 degC, 1 atm: rho_air = 1.292959, rho_He = 0.178599, net = -34.1966 N.
    hot_thin = model.offset_m(Ambient(313.15, 0.7739 * 101325.0))
    assert abs(hot_thin - (-53.0240 + 38.1494) / (10.27399 * 0.7)) < 2e-5
    assert abs(hot_thin + 2.068) < 1e-3
    cold_dense = model.offset_m(Ambient(273.15, 101325.0))
    assert abs(cold_dense - (-34.1966 + 38.1494) / (10.27399 * 0.7)) < 2e-5
    assert abs(cold_dense - 0.550) < 1e-3
    # A controller told the true ambient predicts no offset anywhere.
    for ambient in (Ambient(313.15, 78417.0), Ambient(273.15, 101325.0), Ambient(300.0, 90000.0)):
        assert abs(model.offset_m(ambient, ambient)) < 1e-12
    assert model.offset_m(NOMINAL) == 0.0
