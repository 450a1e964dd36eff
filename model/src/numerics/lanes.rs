//! The number type of the one implementation of the plant's derivative and the
//! controller's sample: [`Real`], implemented by `f64` (one vehicle) and by
//! [`Lanes`] (a fixed-width structure of arrays, one vehicle per lane).
//!
//! # Why the lanes give the scalar bits
//! Every operation of [`Real`] on [`Lanes`] is the `f64` operation applied to
//! each lane on its own: `+ - * /` and `sqrt` are correctly rounded in IEEE
//! 754, in a SIMD register as in a scalar one, and the comparisons and
//! selections ([`Real::max_of`], [`Real::clamp_to`], [`Real::saturate`],
//! [`Real::select_less`]) and the sign operations ([`Real::abs`],
//! [`Real::copysign`]) are written as the same branches and bit operations
//! for both types. Rust never contracts `a b + c` into a fused multiply-add
//! on its own, so enabling FMA for a lane kernel does not change a result.
//! The controller's transcendental functions (three `atan2` and two `asin`
//! per sample, none in the derivative) are written once over [`Real`] from
//! these operations ([`crate::numerics::trig`]), so they too give each lane
//! the scalar bits; [`Real::map`] and [`Real::zip_map`] remain for a scalar
//! function applied lane by lane. No operation mixes lanes, so a lane that
//! goes to NaN or infinity leaves the others' bits alone.
//!
//! The AVX2 lane kernel runs on `avx::AvxLanes` instead (x86-64 only): four
//! lanes in one AVX register, each operation one AVX instruction with the
//! same IEEE 754 result (its documentation gives the instruction of each
//! rule), because LLVM packs the lane loops of [`Lanes`] only in part.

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
    /// `|x|`, lane by lane (the sign bit cleared, NaN included).
    fn abs(self) -> Self;
    /// The magnitude of `self` with the sign bit of `sign`, lane by lane.
    fn copysign(self, sign: Self) -> Self;
    /// `if self < other { then } else { otherwise }`, lane by lane (an
    /// ordered compare: false when either is NaN).
    fn select_less(self, other: Self, then: Self, otherwise: Self) -> Self;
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
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn select_less(self, other: Self, then: Self, otherwise: Self) -> Self {
        if self < other { then } else { otherwise }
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
/// instructions of the width the enclosing function is compiled for where
/// it packs them (not always: see `avx::AvxLanes`, the AVX2 kernel's type).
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
    #[inline(always)]
    fn abs(self) -> Self {
        Self(map_lanes(&self.0, f64::abs))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        Self(zip_lanes(&self.0, &sign.0, f64::copysign))
    }
    #[inline(always)]
    fn select_less(self, other: Self, then: Self, otherwise: Self) -> Self {
        Self::from_fn(|i| self.0[i].select_less(other.0[i], then.0[i], otherwise.0[i]))
    }
}

/// Four lanes in one AVX register of four `f64`: the number type the AVX2
/// copy of the ensemble's lane kernel flies ([`crate::sim::ensemble`]), and
/// the type its lane groups are stored in while that kernel is chosen.
///
/// # Why a type of its own
/// [`Lanes`] leaves the packing to LLVM, which does it only in part: the
/// operations of one element of an array are packed (SLP vectoriser), but a
/// loop over the elements of an array of [`Lanes`] (the RK4 combinations of
/// [`crate::numerics::rk4::step_array`], the small arrays of the
/// derivative) is often vectorised across the *elements* instead, each
/// vector gathered lane by lane from elements 64 bytes apart and scattered
/// back. Here every operation is one AVX instruction, so there is nothing
/// left to (mis)vectorise; and four lanes in one register, rather than
/// eight in two, keep the derivative's working set within the sixteen AVX
/// registers more often (fewer spills to the stack).
///
/// # The same bits as `f64`
/// `vaddpd`, `vsubpd`, `vmulpd`, `vdivpd` and `vsqrtpd` are the correctly
/// rounded IEEE 754 operations of `+ - * /` and `sqrt`; negation flips the
/// sign bit (`vxorpd` with `-0.0`), as `-x` does. `vmaxpd a, b` is `if a > b
/// { a } else { b }` and `vminpd a, b` is `if a < b { a } else { b }` (the
/// second operand when either is NaN or both are zeros): exactly
/// [`Real::max_of`] and [`Real::min_of`]. [`Real::clamp_to`] is those two in
/// its order (`max(lo, x)`, then `min(hi, .)`), and [`Real::saturate`] picks
/// `lo` with an ordered `x < lo` mask over `min(hi, x)`;
/// [`Real::select_less`] is that ordered mask (`vcmpltpd`, false for NaN) and
/// `vblendvpd`. [`Real::abs`] clears the sign bit (`vandnpd` with `-0.0`) and
/// [`Real::copysign`] ors the sign bit of its argument (`vandpd`) into that,
/// as `f64::abs` and `f64::copysign` do. No fused
/// multiply-add is used. [`Real::map`] and [`Real::zip_map`] apply the scalar
/// function lane by lane. No operation mixes lanes.
///
/// # Safety of the AVX instructions
/// The operations execute AVX instructions, which is sound only on a
/// processor that has them. Every value is made on such a processor:
/// [`AvxLanes::from_array`], the constructor from numbers, takes the
/// [`Avx2`] proof of the check, and the operations make values only from
/// values. [`Real::splat`], which the generic kernels call for their
/// constants and to which `Real` gives no argument for a proof, is called
/// with `AvxLanes` only by code instantiated with this type: the ensemble's
/// kernel on lane groups that were made with the proof (in the AVX2 copy of
/// its dispatch, or for its first controller sample), and the tests after
/// the same check; debug builds check the processor in it as well.
#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)] // the AVX intrinsics: see "Safety of the AVX instructions" above
pub(crate) mod avx {
    use super::Real;
    pub(crate) use crate::numerics::isa::Avx2;
    use std::arch::x86_64::{
        __m256d, _CMP_EQ_OQ, _CMP_LT_OQ, _CMP_UNORD_Q, _mm256_add_pd, _mm256_and_pd, _mm256_andnot_pd,
        _mm256_blendv_pd, _mm256_cmp_pd, _mm256_div_pd, _mm256_max_pd, _mm256_min_pd, _mm256_movemask_pd,
        _mm256_mul_pd, _mm256_or_pd, _mm256_set1_pd, _mm256_sqrt_pd, _mm256_sub_pd, _mm256_xor_pd,
    };
    use std::ops::{Add, Div, Mul, Neg, Sub};

    /// `$f` of the registers of the arguments, an `AvxLanes`; `$f` an AVX
    /// intrinsic on `__m256d` (with its const generic arguments, if any).
    macro_rules! avx {
        ($f:ident $(::<$c:ident>)? ($($x:expr),*)) => {{
            // SAFETY: values of AvxLanes exist only where the processor has
            // AVX2 (see "Safety of the AVX instructions" on the type).
            unsafe { AvxLanes($f $(::<$c>)? ($($x.0),*)) }
        }};
    }

    /// Lanes 0-3 of one AVX register.
    #[derive(Debug, Clone, Copy)]
    #[repr(transparent)]
    pub(crate) struct AvxLanes(__m256d);

    /// Lanes per value.
    pub(crate) const WIDTH: usize = 4;

    impl AvxLanes {
        /// The lanes `x`, on a processor that `_proof` shows has AVX2.
        #[inline(always)]
        pub(crate) fn from_array(x: [f64; WIDTH], _proof: Avx2) -> Self {
            Self::from_array_of_value(x)
        }

        /// The lanes `x` where a value of this type already exists (so the
        /// processor has AVX2): the private constructor of the operations.
        #[inline(always)]
        fn from_array_of_value(x: [f64; WIDTH]) -> Self {
            // SAFETY: `__m256d` is 32 bytes of four f64 in lane order, and
            // every bit pattern is valid for both types.
            Self(unsafe { std::mem::transmute::<[f64; WIDTH], __m256d>(x) })
        }

        /// The four lanes.
        #[inline(always)]
        pub(crate) fn to_array(self) -> [f64; WIDTH] {
            // SAFETY: as in `from_array_of_value`.
            unsafe { std::mem::transmute::<__m256d, [f64; WIDTH]>(self.0) }
        }

        /// Lane `i` (< 4).
        #[inline(always)]
        pub(crate) fn lane(self, i: usize) -> f64 {
            self.to_array()[i]
        }

        /// Lane `i` (< 4) replaced by `x`.
        #[inline(always)]
        pub(crate) fn set_lane(&mut self, i: usize, x: f64) {
            let mut lanes = self.to_array();
            lanes[i] = x;
            *self = Self::from_array_of_value(lanes);
        }

        /// Bit `i` set where lane `i` is `== 0.0` (ordered: NaN is not).
        #[inline(always)]
        pub(crate) fn zero_mask(self) -> u32 {
            let zero = Self::splat(0.0);
            movemask(avx!(_mm256_cmp_pd::<_CMP_EQ_OQ>(self, zero)))
        }

        /// Bit `i` set where lane `i` is NaN.
        #[inline(always)]
        pub(crate) fn nan_mask(self) -> u32 {
            movemask(avx!(_mm256_cmp_pd::<_CMP_UNORD_Q>(self, self)))
        }
    }

    /// The sign bits of the four lanes of `x` as bits 0-3.
    #[inline(always)]
    fn movemask(x: AvxLanes) -> u32 {
        // SAFETY: as in `avx!`; the result is in 0..16.
        unsafe { _mm256_movemask_pd(x.0) as u32 }
    }

    macro_rules! avx_op {
        ($trait:ident, $method:ident, $intrinsic:ident) => {
            impl $trait for AvxLanes {
                type Output = Self;
                #[inline(always)]
                fn $method(self, rhs: Self) -> Self {
                    avx!($intrinsic(self, rhs))
                }
            }
        };
    }
    avx_op!(Add, add, _mm256_add_pd);
    avx_op!(Sub, sub, _mm256_sub_pd);
    avx_op!(Mul, mul, _mm256_mul_pd);
    avx_op!(Div, div, _mm256_div_pd);

    impl Neg for AvxLanes {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            let sign = Self::splat(-0.0);
            avx!(_mm256_xor_pd(self, sign))
        }
    }

    impl Real for AvxLanes {
        #[inline(always)]
        fn splat(x: f64) -> Self {
            debug_assert!(
                is_x86_feature_detected!("avx2"),
                "AvxLanes made on a processor without AVX2"
            );
            // SAFETY: see "Safety of the AVX instructions" on the type.
            unsafe { AvxLanes(_mm256_set1_pd(x)) }
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            avx!(_mm256_sqrt_pd(self))
        }
        #[inline(always)]
        fn map(self, f: impl Fn(f64) -> f64) -> Self {
            Self::from_array_of_value(self.to_array().map(f))
        }
        #[inline(always)]
        fn zip_map(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
            let (a, b) = (self.to_array(), other.to_array());
            Self::from_array_of_value([f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])])
        }
        #[inline(always)]
        fn max_of(self, other: Self) -> Self {
            avx!(_mm256_max_pd(self, other))
        }
        #[inline(always)]
        fn min_of(self, other: Self) -> Self {
            avx!(_mm256_min_pd(self, other))
        }
        #[inline(always)]
        fn clamp_to(self, lo: Self, hi: Self) -> Self {
            // `if x < lo { x = lo }` is `lo > x ? lo : x`, then `if x > hi
            // { x = hi }` is `hi < x ? hi : x`.
            hi.min_of(lo.max_of(self))
        }
        #[inline(always)]
        fn saturate(self, lo: Self, hi: Self) -> Self {
            // `x > hi ? hi : x`, then `lo` where `x < lo` (ordered).
            let inner = hi.min_of(self);
            let below = avx!(_mm256_cmp_pd::<_CMP_LT_OQ>(self, lo));
            avx!(_mm256_blendv_pd(inner, lo, below))
        }
        #[inline(always)]
        fn abs(self) -> Self {
            // The sign bit cleared: `!(-0.0) & x`.
            let sign = Self::splat(-0.0);
            avx!(_mm256_andnot_pd(sign, self))
        }
        #[inline(always)]
        fn copysign(self, sign: Self) -> Self {
            // `|self|` with the sign bit of `sign`: `(!(-0.0) & self) | (-0.0 & sign)`.
            let sign_bit = Self::splat(-0.0);
            let sign_only = avx!(_mm256_and_pd(sign_bit, sign));
            avx!(_mm256_or_pd(self.abs(), sign_only))
        }
        #[inline(always)]
        fn select_less(self, other: Self, then: Self, otherwise: Self) -> Self {
            let less = avx!(_mm256_cmp_pd::<_CMP_LT_OQ>(self, other));
            avx!(_mm256_blendv_pd(otherwise, then, less))
        }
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
    fn saturation_is_equation_35() {
        // sigma_[lo, hi](x): lo below, hi above, x between (the bounds themselves kept).
        assert_eq!((-7.0f64).saturate(-5.8, 5.8), -5.8);
        assert_eq!(7.0f64.saturate(-5.8, 5.8), 5.8);
        assert_eq!(1.5f64.saturate(-5.8, 5.8), 1.5);
        assert_eq!((-5.8f64).saturate(-5.8, 5.8), -5.8);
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
        same(a.abs(), &|i| x(i).abs(), "abs");
        same(a.copysign(b), &|i| x(i).copysign(y(i)), "copysign");
        same(
            a.select_less(b, c, a),
            &|i| x(i).select_less(y(i), z(i), x(i)),
            "select_less",
        );
        let (lo, hi) = (Lanes::splat(-1.0), Lanes::splat(2.0));
        same(a.clamp_to(lo, hi), &|i| x(i).clamp_to(-1.0, 2.0), "clamp");
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn every_avx_operation_is_the_scalar_one_in_each_lane() {
        use super::avx::AvxLanes;
        use crate::numerics::isa::{InstructionSet, Supported};
        let Some(proof) = Supported::check(InstructionSet::Avx2).and_then(Supported::avx2) else {
            return;
        };
        // Lanes 0-3 or 4-7 of `lanes(shift)`, so that every awkward value is met.
        let half = |shift: usize, upper: usize| Lanes::<4>::from_fn(|i| lanes(shift).lane(4 * upper + i));
        let v = |shift: usize, upper: usize| AvxLanes::from_array(half(shift, upper).0, proof);
        // (1, 7, 3): lanes 6 apart, so max_of / min_of meet -0.0 against +0.0.
        for (s0, s1, s2) in [(0, 3, 5), (1, 2, 6), (4, 7, 1), (5, 5, 5), (2, 6, 0), (1, 7, 3)] {
            for upper in [0, 1] {
                let (a, b, c) = (v(s0, upper), v(s1, upper), v(s2, upper));
                let (x, y, z) = (half(s0, upper), half(s1, upper), half(s2, upper));
                let same = |got: AvxLanes, want: Lanes<4>, what: &str| {
                    for i in 0..4 {
                        assert_eq!(got.lane(i).to_bits(), want.lane(i).to_bits(), "{what} lane {i}");
                    }
                };
                same(a + b, x + y, "+");
                same(a - b, x - y, "-");
                same(a * b, x * y, "*");
                same(a / b, x / y, "/");
                same(-a, -x, "neg");
                same(a.sqrt(), x.sqrt(), "sqrt");
                same(a.map(f64::atan), x.map(f64::atan), "atan");
                same(a.zip_map(b, f64::atan2), x.zip_map(y, f64::atan2), "atan2");
                same(a.max_of(b), x.max_of(y), "max");
                same(a.min_of(b), x.min_of(y), "min");
                same(a.saturate(b, c), x.saturate(y, z), "saturate");
                same(a.abs(), x.abs(), "abs");
                same(a.copysign(b), x.copysign(y), "copysign");
                same(a.select_less(b, c, a), x.select_less(y, z, x), "select_less");
                same(a.clamp_to(b, c), x.clamp_to(y, z), "clamp, any bounds");
                let (lo, hi) = (AvxLanes::splat(-1.0), AvxLanes::splat(2.0));
                same(
                    a.clamp_to(lo, hi),
                    x.clamp_to(Lanes::splat(-1.0), Lanes::splat(2.0)),
                    "clamp",
                );
                same(AvxLanes::splat(-0.0), Lanes::splat(-0.0), "splat");
                let mut d = a;
                d.set_lane(2, -7.5);
                same(d, Lanes::from_fn(|i| if i == 2 { -7.5 } else { x.lane(i) }), "set_lane");
                let zero = (0..4).filter(|&i| x.lane(i) == 0.0).fold(0, |m, i| m | 1 << i);
                let nan = (0..4).filter(|&i| x.lane(i).is_nan()).fold(0, |m, i| m | 1 << i);
                assert_eq!(a.zero_mask(), zero, "zero_mask of {x:?}");
                assert_eq!(a.nan_mask(), nan, "nan_mask of {x:?}");
            }
        }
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
        // The sign operations and the ordered select.
        assert_eq!((-0.0f64).abs().to_bits(), 0.0f64.to_bits());
        assert_eq!(2.0.copysign(-0.0), -2.0);
        assert_eq!((-3.0).copysign(1.0), 3.0);
        assert_eq!(1.0.select_less(2.0, 7.0, 9.0), 7.0);
        assert_eq!(2.0.select_less(2.0, 7.0, 9.0), 9.0);
        assert_eq!(f64::NAN.select_less(2.0, 7.0, 9.0), 9.0);
        assert_eq!(1.0.select_less(f64::NAN, 7.0, 9.0), 9.0);
    }
}
