"""The pressure at a site's altitude: the barometric formula of a
troposphere whose temperature falls linearly with height (the ISA's lapse
rate), for the site-altitude ambient model.

    p(h) = p0 (1 - L h / T0)^(g0 M / (R L))

With the ISA's sea-level temperature T0 = 288.15 K it is the ISA
troposphere (1000 m: 89 875 Pa). The site-altitude model puts the sampled
air temperature in T0: at 0 degC and 2000 m that gives 78 417 Pa = 0.7739
atm, the lower end of the paper's pressure range (docs/model.md section 8),
which the ISA's own T0 (79 495 Pa) and the isothermal formula at 0 degC,
p0 exp(-g0 M h / (R T)) (78 901 Pa), do not give. A warmer column loses
pressure more slowly, so the sampled T and p are correlated the way air is."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

SEA_LEVEL_PA = 101325.0  # p0
ISA_SEA_LEVEL_K = 288.15  # T0 of the ISA
LAPSE_K_PER_M = 0.0065  # L, the ISA troposphere's temperature gradient
GRAVITY_M_S2 = 9.80665  # g0, standard gravity
MOLAR_MASS_KG_MOL = 0.0289644  # M, dry air
GAS_CONSTANT_J_MOL_K = 8.3144598  # R, universal
EXPONENT = GRAVITY_M_S2 * MOLAR_MASS_KG_MOL / (GAS_CONSTANT_J_MOL_K * LAPSE_K_PER_M)  # g0 M / (R L), about 5.2559
TROPOPAUSE_M = 11000.0  # where the ISA's linear profile ends


def pressure_pa(altitude_m: ArrayLike, base_temperature_k: ArrayLike) -> NDArray[np.float64]:
    """p at altitude `altitude_m` (m) of a column whose temperature at h = 0 is `base_temperature_k` (K)."""
    h = np.asarray(altitude_m, dtype=np.float64)
    t0 = np.asarray(base_temperature_k, dtype=np.float64)
    pressure: NDArray[np.float64] = SEA_LEVEL_PA * (1.0 - LAPSE_K_PER_M * h / t0) ** EXPONENT
    return pressure
