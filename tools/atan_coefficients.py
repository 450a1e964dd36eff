"""The polynomial of `model/src/numerics/trig.rs`: prints its coefficients and bound.

`atan(r) = r + r z P(z)`, `z = r^2`, for `|r| <= tan(pi/8)` (the reduced argument of
the three-sector reduction there). `P` is the degree-10 Chebyshev fit of
`g(z) = (atan(sqrt z) / sqrt z - 1) / z` on `[0, tan(pi/8)^2]` (1e-4 margin for the
rounded sector test), computed in 50 digits and rounded to `f64`. Prints the
coefficients (constant term first) and the largest `|z (P(z) - g(z))|` over the
interval, the truncation error relative to `r`, as a power of two.

    python3 tools/atan_coefficients.py   # needs mpmath (pip install mpmath==1.3.0)

A tool run once by hand, not part of the build or of `hexa_uq`.
"""

import mpmath as mp  # type: ignore[import-not-found,import-untyped,unused-ignore]

DEGREE = 10


def g(z: mp.mpf) -> mp.mpf:
    """`(atan(sqrt z) / sqrt z - 1) / z`, `-1/3` at `z = 0`."""
    if z == 0:
        return mp.mpf(-1) / 3
    s = mp.sqrt(z)
    return (mp.atan(s) / s - 1) / z


def main() -> None:
    mp.mp.dps = 50
    z_max = (mp.sqrt(2) - 1) ** 2 * mp.mpf("1.0001")
    highest_first = mp.chebyfit(g, [0, z_max], DEGREE + 1)
    coefficients = [float(c) for c in reversed(highest_first)]
    worst = mp.mpf(0)
    for i in range(4001):
        z = z_max * i / 4000
        p = mp.mpf(0)
        for c in reversed(coefficients):
            p = p * z + mp.mpf(c)
        worst = max(worst, abs(z * (p - g(z))))
    for c in coefficients:
        print(f"    {c!r},")
    print(f"max |z (P(z) - g(z))| = 2^{float(mp.log(worst, 2)):.1f}")


if __name__ == "__main__":
    main()
