"""A polynomial-chaos expansion (OpenTURNS) of the final altitude error over
the paper's uniform T-p box, on the ensemble FMU through
`hexa_uq.openturns.ensemble_function`: OpenTURNS draws the design, the
function flies the whole design as one ensemble, OpenTURNS fits (LARS model
selection) and reads the moments and Sobol' indices off the coefficients.

Prints the PCE's mean and std beside the design's sample mean and std (m),
and the first-order Sobol' indices of T_amb and p_amb.

    python examples/openturns_pce.py [N]   # design runs (default 40)
"""

from __future__ import annotations

import sys

import openturns as ot

from hexa_uq.openturns import ensemble_function, input_distribution


def main(n: int) -> None:
    ot.RandomGenerator.SetSeed(1)
    distribution = input_distribution()  # T_amb, p_amb independent uniform on the paper's box
    final_altitude_error = ensemble_function().getMarginal(0)  # hold_offset_m of (T, p)
    design = ot.LHSExperiment(distribution, n).generate()
    outputs = final_altitude_error(design)  # one call: n vehicles in one FMU instance
    algorithm = ot.FunctionalChaosAlgorithm(design, outputs, distribution)
    algorithm.run()
    result = algorithm.getResult()
    vector = ot.FunctionalChaosRandomVector(result)
    print(f"pce_mean_m {vector.getMean()[0]!r} pce_std_m {vector.getCovariance()[0, 0] ** 0.5!r}")
    print(f"sample_mean_m {outputs.computeMean()[0]!r} sample_std_m {outputs.computeStandardDeviation()[0]!r}")
    sobol = ot.FunctionalChaosSobolIndices(result)
    for i, name in enumerate(distribution.getDescription()):
        print(f"S1_{name} {sobol.getSobolIndex(i)!r}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 40)
