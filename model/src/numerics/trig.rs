//! `atan2` and `asin` written once over [`Real`], without branches: the
//! angles of the controller's hot path (the attitude command (39)-(42) and
//! the attitude error `eps` of (38), the 1-2-3 angles of a rotation matrix,
//! docs/model.md section 1), for one vehicle (`f64`) and for lanes of
//! vehicles alike.
//!
//! # Why not `f64::atan2` and `f64::asin`
//! The lanes must give the scalar run's bits ([`crate::numerics::lanes`]);
//! with the `std` functions that means one call per lane, which keeps the
//! lane kernel from staying in its SIMD registers. Here both paths run the
//! same arithmetic: `+ - * /`, `sqrt` (correctly rounded in IEEE 754),
//! `abs`, `copysign` and the ordered compare-and-select [`Real::select_less`]
//! (exact), in the same order, with no fused multiply-add (Rust does not
//! contract `a b + c`). So a lane equals the scalar result bit for bit by
//! construction, and the results are the same on every target (x86-64,
//! aarch64, Windows): no library call, no table.
//!
//! # The method
//! With `a = |x|`, `b = |y|`, the angle `alpha = atan(b / a)` in `[0, pi/2]`
//! is reduced to `atan(r)` with `|r| <= tan(pi/8)` by one of three sectors,
//! chosen by comparisons (no division before the choice):
//! - `b <= tan(pi/8) a`: `alpha = atan(b / a)`;
//! - `b > tan(3pi/8) a`: `alpha = pi/2 + atan(-a / b)`;
//! - otherwise: `alpha = pi/4 + atan((b - a) / (b + a))` (the tangent of a
//!   difference).
//!
//! For `x < 0` (sign bit set, `-0` included) the angle is `pi - alpha`: the
//! numerator changes sign (`atan` is odd) and the base becomes `pi`,
//! `3pi/4`, `pi/2`. Each base is a pair `hi + lo` (`hi` the `f64` nearest to
//! it, `lo` the rest) and the result is `hi + (r + (r z P(z) + lo))`, its sign
//! that of `y`. `atan(r) = r + r z P(z)` with `z = r^2` and `P` the degree-10
//! polynomial of `tools/atan_coefficients.py` (a Chebyshev fit on
//! `[0, tan^2(pi/8)]`; its truncation error is below `2^-56.9 |r|`).
//! `asin(x) = atan2(x, sqrt((1 - x)(1 + x)))`.
//!
//! # Domain and accuracy
//! `atan2(y, x)`: finite `x`, `y` with `|x| + |y|` below `f64::MAX`; within
//! 2 ulp of the correctly rounded angle (the measured largest error over
//! dense grids of every quadrant, random arguments, tiny and huge ratios
//! is given in the tests, against a double-double reference). `atan2(±0, +0)
//! = ±0`, `atan2(±0, -0) = ±pi`, `atan2(±0, x > 0) = ±0`, `atan2(y, ±0) =
//! ±pi/2` as in IEEE 754; one infinite argument gives the IEEE 754 angle,
//! two give NaN, NaN gives NaN.
//! `asin(x)`: `|x| <= 1`, within 2 ulp; `asin(±1) = ±pi/2` (the `f64`
//! nearest to it), `asin(±0) = ±0`; NaN outside `[-1, 1]`.
//! The model's arguments are direction cosines and entries of rotation
//! matrices (`|x|, |y| <= 1`), well inside these domains.

use crate::numerics::lanes::Real;

/// `tan(pi/8)`, the sector bound of `b / a` below which `r = b / a`.
const TAN_PI_8: f64 = 0.41421356237309503;
/// `tan(3pi/8)`, the sector bound of `b / a` above which `r = -a / b`.
const TAN_3PI_8: f64 = 2.414213562373095;
/// The bases `pi/4, pi/2, 3pi/4, pi` as `f64` nearest (`HI`) and rest (`LO`).
const PI_4_HI: f64 = std::f64::consts::FRAC_PI_4;
const PI_4_LO: f64 = 3.061616997868383e-17;
const PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const PI_2_LO: f64 = 6.123233995736766e-17;
const PI_3_4_HI: f64 = 2.356194490192345;
const PI_3_4_LO: f64 = 9.184850993605148e-17;
const PI_HI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.2246467991473532e-16;
/// The smallest positive `f64` (subnormal): the denominator `b / a` takes
/// when `a = b = 0`, so that `r = 0` rather than NaN; any `a > 0` is at
/// least this, so it changes nothing else.
const SMALLEST_POSITIVE: f64 = 5e-324;

/// `P(z)`, constant term first: `atan(r) = r + r z P(z)`, `z = r^2`,
/// `|r| <= tan(pi/8)` (printed by `tools/atan_coefficients.py`).
const ATAN_P: [f64; 11] = [
    -0.3333333333333333,
    0.19999999999995516,
    -0.14285714284665682,
    0.11111111015187018,
    -0.0909090457530649,
    0.07692183125376892,
    -0.06664510525508936,
    0.05858140904866328,
    -0.050854078345894844,
    0.03923044778479309,
    -0.019175404711104935,
];

/// `atan2(y, x)` in rad, in `[-pi, pi]`, lane by lane (domain and accuracy
/// in the module documentation).
#[inline(always)]
pub fn atan2<R: Real>(y: R, x: R) -> R {
    let zero = R::splat(0.0);
    let (a, b) = (x.abs(), y.abs());
    // -1 where x < 0 (sign bit, so -0 too), else 1: the reflection alpha -> pi - alpha.
    let x_sign = R::splat(1.0).copysign(x);
    let reflect = |then: f64, otherwise: f64| x_sign.select_less(zero, R::splat(then), R::splat(otherwise));
    // The sectors: below (b <= tan(pi/8) a), above (b > tan(3pi/8) a), else middle.
    let (low_bound, high_bound) = (R::splat(TAN_PI_8) * a, R::splat(TAN_3PI_8) * a);
    let above = |then: R, otherwise: R| high_bound.select_less(b, then, otherwise);
    let not_below = |then: R, otherwise: R| low_bound.select_less(b, then, otherwise);
    let numerator = not_below(above(-a, b - a), b);
    let denominator = not_below(above(b, b + a), R::splat(SMALLEST_POSITIVE).max_of(a));
    let base_hi = not_below(
        above(R::splat(PI_2_HI), reflect(PI_3_4_HI, PI_4_HI)),
        reflect(PI_HI, 0.0),
    );
    let base_lo = not_below(
        above(R::splat(PI_2_LO), reflect(PI_3_4_LO, PI_4_LO)),
        reflect(PI_LO, 0.0),
    );
    let r = (numerator * x_sign) / denominator;
    let z = r * r;
    let mut p = R::splat(ATAN_P[10]);
    let mut k = 10;
    while k > 0 {
        k -= 1;
        p = p * z + R::splat(ATAN_P[k]);
    }
    let angle = base_hi + (r + (r * (z * p) + base_lo));
    angle.copysign(y)
}

/// `asin(x)` in rad, in `[-pi/2, pi/2]`, lane by lane, as
/// `atan2(x, sqrt((1 - x)(1 + x)))` (domain and accuracy in the module
/// documentation).
#[inline(always)]
pub fn asin<R: Real>(x: R) -> R {
    let one = R::splat(1.0);
    atan2(x, ((one - x) * (one + x)).sqrt())
}

#[cfg(test)]
mod double_double;
#[cfg(test)]
mod tests;
