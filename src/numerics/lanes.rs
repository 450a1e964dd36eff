//! The number type of the one implementation of the plant's derivative and the
//! controller's sample: [`Real`], implemented by `f64` (one vehicle) and by
//! [`Lanes`] (a fixed-width structure of arrays, one vehicle per lane).
//!
//! # Why the lanes give the scalar bits
//! Every operation of [`Real`] on [`Lanes`] is the `f64` operation applied to
//! each lane on its own: `+ - * /` and `sqrt` are correctly rounded in IEEE
//! 754, in a SIMD register as in a scalar one, and the comparisons and
//! selections ([`Real::max_of`], [`Real::clamp_to`], [`Real::saturate`]) are
//! written as the same branches for both types. Rust never contracts `a b + c`
//! into a fused multiply-add on its own, so enabling FMA for a lane kernel does
//! not change a result. The transcendental functions (`atan`, `asin`) are the
//! scalar `std` functions applied lane by lane ([`Real::map`]): the
//! controller calls five of them per sample, the derivative none. No operation
//! mixes lanes, so a lane that goes to NaN or infinity leaves the others'
//! bits alone.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A scalar-like number: `f64`, or [`Lanes`] of independent `f64`.
///
/// Every generic kernel of the crate is written once over this trait; the
/// scalar path instantiates it with `f64`, the ensemble with [`Lanes`].
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// Square root, lane by lane (correctly rounded).
    fn sqrt(self) -> Self;
    /// `f` of every lane (for the transcendental functions).
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
    /// `f` of every pair of lanes.
    fn zip_map(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self;
    /// `if x > y { x } else { y }`, lane by lane (NaN `x` gives `y`).
    fn max_of(self, other: Self) -> Self;
    /// `if x < y { x } else { y }`, lane by lane (NaN `x` gives `y`).
    fn min_of(self, other: Self) -> Self;
    /// `f64::clamp`'s rule for `lo <= hi`: `lo` below, then `hi` above, else
    /// `x` (NaN stays NaN), lane by lane.
    fn clamp_to(self, lo: Self, hi: Self) -> Self;
    /// `sigma_[lo, hi](x)` of (35) [docs/model.md section 7]: `lo` if `x < lo`,
    /// else `hi` if `x > hi`, else `x`, lane by lane.
    fn saturate(self, lo: Self, hi: Self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
    #[inline(always)]
    fn zip_map(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        f(self, other)
    }
    #[inline(always)]
    fn max_of(self, other: Self) -> Self {
        if self > other { self } else { other }
    }
    #[inline(always)]
    fn min_of(self, other: Self) -> Self {
        if self < other { self } else { other }
    }
    #[inline(always)]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        let mut x = self;
        if x < lo {
            x = lo;
        }
        if x > hi {
            x = hi;
        }
        x
    }
    #[inline(always)]
    fn saturate(self, lo: Self, hi: Self) -> Self {
        if self < lo {
            lo
        } else if self > hi {
            hi
        } else {
            self
        }
    }
}

/// `[f(0), f(1), ..., f(N - 1)]`, always inlined: the kernels build their
/// small arrays with it rather than with `std::array::from_fn`, whose out-of-line
/// copies would be compiled for the baseline instruction set, not for the
/// lane kernel's (see [`crate::sim::ensemble`]).
#[inline(always)]
pub fn array<R: Real, const N: usize>(mut f: impl FnMut(usize) -> R) -> [R; N] {
    let mut out = [R::splat(0.0); N];
    let mut i = 0;
    while i < N {
        out[i] = f(i);
        i += 1;
    }
    out
}

/// `x` in every lane of every element.
#[inline(always)]
pub fn splat_array<R: Real, const N: usize>(x: &[f64; N]) -> [R; N] {
    array(|i| R::splat(x[i]))
}

/// `[f(a_0, b_0), ...]` lane by lane, always inlined.
#[inline(always)]
fn zip_lanes<const W: usize>(a: &[f64; W], b: &[f64; W], f: impl Fn(f64, f64) -> f64) -> [f64; W] {
    let mut out = [0.0; W];
    let mut i = 0;
    while i < W {
        out[i] = f(a[i], b[i]);
        i += 1;
    }
    out
}

/// `[f(a_0), ...]` lane by lane, always inlined.
#[inline(always)]
fn map_lanes<const W: usize>(a: &[f64; W], f: impl Fn(f64) -> f64) -> [f64; W] {
    let mut out = [0.0; W];
    let mut i = 0;
    while i < W {
        out[i] = f(a[i]);
        i += 1;
    }
    out
}

/// `W` independent `f64`, one vehicle per lane (structure of arrays). The
/// operations loop over the lanes, which the compiler turns into SIMD
/// instructions of the width the enclosing function is compiled for.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes<const W: usize>(pub [f64; W]);

impl<const W: usize> Lanes<W> {
    /// Lane `i`.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> f64 {
        self.0[i]
    }
    /// The lanes of `f(i)` for `i` in `0..W`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let mut out = [0.0; W];
        let mut i = 0;
        while i < W {
            out[i] = f(i);
            i += 1;
        }
        Self(out)
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<const W: usize> $trait for Lanes<W> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                Self(zip_lanes(&self.0, &rhs.0, |a, b| a $op b))
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<const W: usize> Neg for Lanes<W> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(map_lanes(&self.0, |x| -x))
    }
}

impl<const W: usize> Real for Lanes<W> {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; W])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Self(map_lanes(&self.0, f64::sqrt))
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self(map_lanes(&self.0, f))
    }
    #[inline(always)]
    fn zip_map(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Self(zip_lanes(&self.0, &other.0, f))
    }
    #[inline(always)]
    fn max_of(self, other: Self) -> Self {
        Self(zip_lanes(&self.0, &other.0, f64::max_of))
    }
    #[inline(always)]
    fn min_of(self, other: Self) -> Self {
        Self(zip_lanes(&self.0, &other.0, f64::min_of))
    }
    #[inline(always)]
    fn clamp_to(self, lo: Self, hi: Self) -> Self {
        Self::from_fn(|i| self.0[i].clamp_to(lo.0[i], hi.0[i]))
    }
    #[inline(always)]
    fn saturate(self, lo: Self, hi: Self) -> Self {
        Self::from_fn(|i| self.0[i].saturate(lo.0[i], hi.0[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values that exercise rounding, signed zeros, infinities and NaN.
    const AWKWARD: [f64; 8] = [0.1, -0.0, 3.7e-300, -2.5, f64::INFINITY, f64::NAN, 1e308, 0.0];

    fn lanes(shift: usize) -> Lanes<8> {
        Lanes::from_fn(|i| AWKWARD[(i + shift) % 8])
    }

    #[test]
    fn every_operation_is_the_scalar_one_in_each_lane() {
        let (a, b, c) = (lanes(0), lanes(3), lanes(5));
        let same = |lanes: Lanes<8>, scalar: &dyn Fn(usize) -> f64, what: &str| {
            for i in 0..8 {
                assert_eq!(lanes.lane(i).to_bits(), scalar(i).to_bits(), "{what} lane {i}");
            }
        };
        let (x, y, z) = (|i| a.lane(i), |i| b.lane(i), |i| c.lane(i));
        same(a + b, &|i| x(i) + y(i), "+");
        same(a - b, &|i| x(i) - y(i), "-");
        same(a * b, &|i| x(i) * y(i), "*");
        same(a / b, &|i| x(i) / y(i), "/");
        same(-a, &|i| -x(i), "neg");
        same(a.sqrt(), &|i| x(i).sqrt(), "sqrt");
        same(a.map(f64::atan), &|i| x(i).atan(), "atan");
        same(a.zip_map(b, f64::atan2), &|i| x(i).atan2(y(i)), "atan2");
        same(a.max_of(b), &|i| x(i).max_of(y(i)), "max");
        same(a.min_of(b), &|i| x(i).min_of(y(i)), "min");
        same(a.saturate(b, c), &|i| x(i).saturate(y(i), z(i)), "saturate");
        let (lo, hi) = (Lanes::splat(-1.0), Lanes::splat(2.0));
        same(a.clamp_to(lo, hi), &|i| x(i).clamp_to(-1.0, 2.0), "clamp");
    }

    #[test]
    fn the_selections_follow_their_rules() {
        assert_eq!(f64::NAN.max_of(0.0), 0.0);
        assert!(0.0.max_of(f64::NAN).is_nan());
        assert_eq!((-0.0f64).max_of(0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(7.0.min_of(3.0), 3.0);
        // clamp is f64::clamp for ordered bounds, NaN included.
        for x in [-3.0, -1.0, 0.5, 2.0, 9.0, f64::NEG_INFINITY] {
            assert_eq!(x.clamp_to(-1.0, 2.0), x.clamp(-1.0, 2.0));
        }
        assert!(f64::NAN.clamp_to(-1.0, 2.0).is_nan());
        // (35): the bounds themselves and the interior.
        assert_eq!((-7.0).saturate(-5.8, 5.8), -5.8);
        assert_eq!(7.0.saturate(-5.8, 5.8), 5.8);
        assert_eq!(1.5.saturate(-5.8, 5.8), 1.5);
    }
}
