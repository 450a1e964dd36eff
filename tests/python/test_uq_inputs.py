"""Uncertain inputs without flying: the --uncertain parser and its refusals,
each distribution's sample moments through every sampler's inverse-CDF
mapping (against the closed-form moments), Latin hypercube strata through
the mapping, the paper's default drawn bit for bit as before, the
barometric formula against the ISA tables and the paper's pressure bound,
and the checks against what the FMUs declare."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from SALib.sample import sobol as sobol_design
from scipy import stats

from hexa_uq.analysis.sobol_indices import saltelli_samples
from hexa_uq.flight import OK, REJECTED, Ambient, RunSettings, Sample
from hexa_uq.fmu.archive import CLOSED_LOOP, ENSEMBLE, FmuArchive, default_fmu_dir, fmu_path
from hexa_uq.modes.ensemble import EnsembleRunner, shared_parameters
from hexa_uq.samplers import barometric
from hexa_uq.samplers.box import P_RANGE_PA, T_RANGE_K, Box
from hexa_uq.samplers.inputs import NOMINAL, SITE_ALTITUDE, InputSpace
from hexa_uq.samplers.registry import SAMPLERS, draw, unit_points
from hexa_uq.samplers.uncertain import UncertainInputError, parse_uncertain
from hexa_uq.signals import STUDY
from hexa_uq.study.parameters import check_parameters_for_mode, check_space

DATA = Path(__file__).parent / "data"


def normal_pdf(x: float) -> float:
    return math.exp(-x * x / 2) / math.sqrt(2 * math.pi)


def normal_cdf(x: float) -> float:
    return 0.5 * (1 + math.erf(x / math.sqrt(2)))


def truncnorm_moments(mean: float, std: float, low: float, high: float) -> tuple[float, float]:
    a, b = (low - mean) / std, (high - mean) / std
    z = normal_cdf(b) - normal_cdf(a)
    shift = (normal_pdf(a) - normal_pdf(b)) / z
    return mean + std * shift, std**2 * (1 + (a * normal_pdf(a) - b * normal_pdf(b)) / z - shift**2)


# Each distribution as the user writes it, with its mean and variance in closed form (not from scipy).
CASES = {
    "x_uniform=uniform(2.0,5.0)": (3.5, 9 / 12),
    "x_normal=normal(9.392,0.05)": (9.392, 0.05**2),
    "x_truncnorm=truncnorm(1.0,2.0,0.0,3.0)": truncnorm_moments(1.0, 2.0, 0.0, 3.0),
    "x_lognormal=lognormal(0.5,0.25)": (
        math.exp(0.5 + 0.25**2 / 2),
        (math.exp(0.25**2) - 1) * math.exp(2 * 0.5 + 0.25**2),
    ),
    "x_triangular=triangular(5.2,5.25,5.4)": (
        (5.2 + 5.25 + 5.4) / 3,
        (5.2**2 + 5.25**2 + 5.4**2 - 5.2 * 5.25 - 5.2 * 5.4 - 5.25 * 5.4) / 18,
    ),
    "x_beta=beta(2.0,5.0,10.0,14.0)": (10 + 4 * 2 / 7, 16 * 2 * 5 / (49 * 8)),
}
SPACE = InputSpace(NOMINAL, uncertain=tuple(parse_uncertain(text) for text in CASES))


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_each_distribution_has_its_mean_and_variance_through_each_sampler(sampler: str) -> None:
    n = 2**14  # a power of 2 for Sobol' balance
    samples = draw(sampler, n, 3, SPACE)
    for j, (text, (mean, variance)) in enumerate(CASES.items()):
        name = text.split("=")[0]
        values = np.array([dict(s.parameters)[name] for s in samples])
        assert [s.parameters[j][0] for s in samples[:1]] == [name]
        # 4 standard errors of the mean, and of the variance (sqrt((mu4 - sigma^4) / n)).
        kurtosis = float(stats.kurtosis(values, fisher=False))
        assert abs(values.mean() - mean) < 4 * math.sqrt(variance / n), (text, values.mean(), mean)
        assert abs(values.var() - variance) < 4 * variance * math.sqrt((kurtosis - 1) / n), (text, values.var())
    # Independent inputs: no two coordinates correlate beyond 4 standard errors (1 / sqrt(n)).
    table = np.array([[v for _, v in s.parameters] for s in samples])
    correlations = np.corrcoef(stats.rankdata(table, axis=0), rowvar=False)
    assert np.all(np.abs(correlations[np.triu_indices(len(CASES), 1)]) < 4 / math.sqrt(n))


def test_the_uncertain_parameters_do_not_move_the_nominal_ambient() -> None:
    samples = draw("mc", 5, 1, SPACE)
    assert {(s.ambient.temperature_k, s.ambient.pressure_pa) for s in samples} == {(293.15, 101325.0)}


def test_latin_hypercube_strata_land_in_the_strata_of_each_cdf() -> None:
    n = 40
    samples = draw("lhs", n, 8, SPACE)
    # The scipy distribution of each, built here from the documented mapping.
    frozen = {
        "x_uniform": stats.uniform(loc=2.0, scale=3.0),
        "x_normal": stats.norm(loc=9.392, scale=0.05),
        "x_truncnorm": stats.truncnorm(-0.5, 1.0, loc=1.0, scale=2.0),
        "x_lognormal": stats.lognorm(0.25, scale=math.exp(0.5)),
        "x_triangular": stats.triang(0.25, loc=5.2, scale=0.2),
        "x_beta": stats.beta(2.0, 5.0, loc=10.0, scale=4.0),
    }
    for name, distribution in frozen.items():
        probabilities = distribution.cdf([dict(s.parameters)[name] for s in samples])
        strata = np.floor(probabilities * n + 1e-9).astype(int)
        assert sorted(strata) == list(range(n)), name


def test_a_swapped_mapping_is_seen_by_the_moments() -> None:
    # triangular(low, mode, high) with a mode off the middle: a swap of mode and high moves the mean.
    values = np.array(
        [
            dict(s.parameters)["x"]
            for s in draw("sobol", 4096, 1, InputSpace(NOMINAL, uncertain=(parse_uncertain("x=triangular(0,1,4)"),)))
        ]
    )
    assert abs(values.mean() - 5 / 3) < 0.01
    assert values.min() >= 0.0 and values.max() <= 4.0


def test_the_papers_design_is_drawn_bit_for_bit_as_before_uncertain_inputs() -> None:
    # Drawn by hexa_uq before this change (the file says which commit), for the same seeds.
    before = json.loads((DATA / "paper_box_samples.json").read_text())
    for sampler in SAMPLERS:
        now = [[s.ambient.temperature_k, s.ambient.pressure_pa] for s in draw(sampler, 37, 11, Box())]
        assert now == before[sampler], sampler
        assert all(s.parameters == () for s in draw(sampler, 37, 11, InputSpace()))
        # And the scaling of the unit points that code did, low + u (high - low).
        unit = unit_points(sampler, 37, 11)
        low, high = np.array([T_RANGE_K[0], P_RANGE_PA[0]]), np.array([T_RANGE_K[1], P_RANGE_PA[1]])
        assert np.array_equal(np.array(now), low + unit * (high - low))
    saltelli = [[s.ambient.temperature_k, s.ambient.pressure_pa] for s in saltelli_samples(Box(), 16, 5)]
    assert saltelli == before["saltelli"]
    bounds = {"num_vars": 2, "names": ["T", "p"], "bounds": [list(T_RANGE_K), list(P_RANGE_PA)]}
    salib = sobol_design.sample(bounds, 16, calc_second_order=False, scramble=True, seed=5)
    assert np.array_equal(np.array(saltelli), salib)


def test_naming_the_papers_inputs_explicitly_draws_the_same_samples() -> None:
    explicit = InputSpace(
        uncertain=(parse_uncertain("T_amb=uniform(273.15,313.15)"), parse_uncertain("p_amb=uniform(78417,101325)"))
    )
    assert draw("lhs", 20, 4, explicit) == draw("lhs", 20, 4, InputSpace())


def test_an_extra_input_is_one_more_dimension_after_the_ambient() -> None:
    space = InputSpace(uncertain=(parse_uncertain("m_t=normal(9.392,0.05)"),))
    assert space.names() == ["T_amb", "p_amb", "m_t"]
    samples = saltelli_samples(space, 8, 2)
    assert len(samples) == 8 * (3 + 2)
    assert [name for name, _ in samples[0].parameters] == ["m_t"]


def test_a_prefix_of_a_saltelli_design_is_the_design_of_the_smaller_base_in_any_dimension() -> None:
    # What `sobol_convergence` relies on: the first N' (d + 2) rows of base N are base N'.
    space = InputSpace(uncertain=(parse_uncertain("m_t=normal(9.392,0.05)"),))
    big, small = (saltelli_samples(space, base, 3) for base in (64, 16))
    assert [(s.ambient, s.parameters) for s in big[: 16 * 5]] == [(s.ambient, s.parameters) for s in small]


def test_the_parser_reads_each_form_and_refuses_the_rest() -> None:
    parsed = parse_uncertain(" J[3] = beta( 2, 5, 1.9 , 2.1 ) ")
    assert (parsed.name, parsed.distribution, parsed.arguments) == ("J[3]", "beta", (2.0, 5.0, 1.9, 2.1))
    assert parse_uncertain("m_t=normal(9.392,0.05)").text() == "m_t=normal(9.392,0.05)"
    refusals = {
        "m_t=gauss(9.392,0.05)": "unknown distribution 'gauss'",
        "m_t=normal(9.392)": "normal takes 2 arguments, normal\\(mean,std\\), not 1",
        "V=triangular(5.2,5.4)": "takes 3 arguments",
        "m_t normal(9.392,0.05)": "write NAME=DIST\\(ARGS\\)",
        "m_t=normal(9.392,abc)": "must be numbers",
        "m_t=normal(9.392,0)": "std must be positive",
        "V=triangular(5.2,5.5,5.4)": "the mode must lie in",
        "V=uniform(5.4,5.2)": "low must be below high",
        "V=beta(0,1,0,1)": "alpha must be positive",
        "V=normal(nan,1)": "finite",
    }
    for text, reason in refusals.items():
        with pytest.raises(UncertainInputError, match=reason):
            parse_uncertain(text)


def test_the_space_refuses_repeated_and_conflicting_inputs() -> None:
    m_t = parse_uncertain("m_t=normal(9.392,0.05)")
    with pytest.raises(ValueError, match="m_t more than once"):
        InputSpace(uncertain=(m_t, m_t))
    with pytest.raises(ValueError, match="derives p_amb"):
        InputSpace(SITE_ALTITUDE, uncertain=(parse_uncertain("p_amb=uniform(80000,90000)"),))
    with pytest.raises(ValueError, match="draws nothing"):
        InputSpace(NOMINAL)
    with pytest.raises(ValueError, match="troposphere"):
        InputSpace(SITE_ALTITUDE, altitude_m=(0.0, 12000.0))


def test_the_barometric_formula_gives_the_isa_tables_and_the_papers_bound() -> None:
    isa = barometric.ISA_SEA_LEVEL_K
    # ISA (ICAO Doc 7488) troposphere: pressure at 500, 1000, 2000 m, in Pa.
    for altitude, table in ((0.0, 101325.0), (500.0, 95461.0), (1000.0, 89875.0), (2000.0, 79495.0)):
        assert abs(float(barometric.pressure_pa(altitude, isa)) - table) < 1.0, altitude
    # The paper's lower pressure, 0.7739 atm = 78417 Pa, is 2000 m at 0 degC.
    assert abs(float(barometric.pressure_pa(2000.0, 273.15)) - 78417.0) < 1.0
    heights = np.linspace(0.0, 2000.0, 21)
    assert np.all(np.diff(barometric.pressure_pa(heights, 273.15)) < 0)  # p falls with h
    assert float(barometric.pressure_pa(1000.0, 313.15)) > float(barometric.pressure_pa(1000.0, 273.15))


def test_the_site_altitude_model_spans_the_papers_pressures_and_correlates_t_and_p() -> None:
    site = InputSpace(SITE_ALTITUDE)
    assert site.names() == ["T_amb", "h_site"]
    low, high = site.supports()["p_amb"]
    assert abs(low - 78417.0) < 1.0 and high == 101325.0
    samples = draw("sobol", 4096, 2, site)
    t = np.array([s.ambient.temperature_k for s in samples])
    p = np.array([s.ambient.pressure_pa for s in samples])
    assert np.all((p >= low - 1e-6) & (p <= high + 1e-6))
    assert np.all((t >= 273.15) & (t <= 313.15))
    # A warmer column loses less pressure: T and p correlate; on the paper's box they do not.
    assert np.corrcoef(t, p)[0, 1] > 0.03
    box = draw("sobol", 4096, 2, InputSpace())
    box_t, box_p = (np.array([getattr(s.ambient, k) for s in box]) for k in ("temperature_k", "pressure_pa"))
    assert abs(np.corrcoef(box_t, box_p)[0, 1]) < 0.03
    # Each sample's p is the formula at its own T (the altitude inverted from p lies in the range).
    altitude = t / barometric.LAPSE_K_PER_M * (1 - (p / barometric.SEA_LEVEL_PA) ** (1 / barometric.EXPONENT))
    assert np.all((altitude > -1e-6) & (altitude < 2000.0 + 1e-6))
    assert np.histogram(altitude, bins=4, range=(0, 2000))[0].min() > 900  # uniform in h


def test_a_name_the_fmu_does_not_declare_as_a_real_parameter_is_refused() -> None:
    fmus = default_fmu_dir()
    for text, reason in {
        "m_tt=normal(9.392,0.05)": "no parameter of that name in HexaAirship.fmu",
        "r[1]=uniform(0,1)": "causality output",
        "mission=uniform(0,1)": "not a real number",
    }.items():
        with pytest.raises(ValueError, match=reason.replace("[", "\\[")):
            check_space(InputSpace(uncertain=(parse_uncertain(text),)), "closed-loop", fmus)


def test_a_bounded_distribution_outside_the_declared_range_is_refused_by_its_support() -> None:
    # m_t is declared in [0.1, 1000] kg; uniform(0.05, 10) can draw below it.
    space = InputSpace(uncertain=(parse_uncertain("m_t=uniform(0.05,10)"),))
    with pytest.raises(ValueError, match=re.escape("m_t=uniform(0.05,10.0) has values in [0.05, 10]")):
        check_space(space, "closed-loop", default_fmu_dir())
    # Inside it: accepted, with the FMU's units.
    units = check_space(InputSpace(uncertain=(parse_uncertain("m_t=uniform(9,10)"),)), "cosim", default_fmu_dir())
    assert units == {"T_amb": "K", "p_amb": "Pa", "m_t": "kg"}


def test_the_ensemble_refuses_any_parameter_but_the_per_vehicle_ambient() -> None:
    check_parameters_for_mode("ensemble", ["T_amb", "p_amb"])
    check_parameters_for_mode("closed-loop", ["T_amb", "p_amb", "m_t"])
    with pytest.raises(
        ValueError, match=r"cannot vary m_t.*only T_amb and p_amb per vehicle.*--mode closed-loop, cosim"
    ):
        check_parameters_for_mode("ensemble", ["T_amb", "p_amb", "m_t"])


def test_the_ensemble_runner_itself_rejects_a_sample_with_a_shared_parameter() -> None:
    # The study refuses such a design before flying; the runner would not silently drop the parameter either.
    with_mass = Sample(3, Ambient(293.15, 101325.0), (("m_t", 9.5),))
    reason = shared_parameters(with_mass)
    assert reason is not None and "varies only T_amb and p_amb per vehicle, not m_t" in reason
    assert shared_parameters(Sample(3, Ambient(293.15, 101325.0))) is None
    fmus = {model: FmuArchive(fmu_path(model)) for model in (ENSEMBLE, CLOSED_LOOP)}
    runner = EnsembleRunner(fmus, RunSettings("ensemble", STUDY))
    try:
        flights = runner.fly_chunk([Sample(0, Ambient(293.15, 101325.0)), with_mass])
    finally:
        runner.close()
    assert [f.status for f in flights] == [OK, REJECTED]
    assert flights[1].message == reason
