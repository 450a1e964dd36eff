//! The accuracy of [`super::atan2`] and [`super::asin`] against the
//! double-double reference, their exact cases, and the lanes' bits.

use super::double_double::{self, Dd};
use super::{asin, atan2};
use crate::numerics::lanes::Lanes;
use std::f64::consts::{FRAC_PI_2, PI};

/// How many `f64` lie between `got` and the `f64` nearest the exact value
/// `exact` (0: correctly rounded), for a finite nonzero `exact`.
fn ulps_from_rounded(got: f64, exact: Dd) -> u64 {
    let rounded = exact.hi + exact.lo;
    assert_eq!(got.signum(), rounded.signum(), "sign of {got} against {rounded}");
    got.abs().to_bits().abs_diff(rounded.abs().to_bits())
}

/// A reproducible stream of uniform numbers in `[0, 1)` (SplitMix64).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `(y, x)` pairs: dense angles in every quadrant on radii from 1e-200 to
/// 1e200, random pairs (uniform and log-uniform magnitudes), and tiny and
/// huge ratios.
fn atan2_arguments() -> Vec<(f64, f64)> {
    let mut args = Vec::new();
    for i in 0..=20_000 {
        let angle = PI * (i as f64 / 10_000.0 - 1.0);
        for radius in [1e-200, 1e-8, 0.37, 1.0, 52.0, 1e8, 1e200] {
            args.push((radius * angle.sin(), radius * angle.cos()));
        }
    }
    let mut u = Uniform(20);
    for _ in 0..100_000 {
        let sign = |u: &mut Uniform| if u.next() < 0.5 { -1.0 } else { 1.0 };
        args.push((sign(&mut u) * u.next(), sign(&mut u) * u.next()));
        let magnitude = |u: &mut Uniform| 10f64.powf(40.0 * u.next() - 20.0);
        args.push((sign(&mut u) * magnitude(&mut u), sign(&mut u) * magnitude(&mut u)));
    }
    for (y, x) in [
        (1e-300, 1.0),
        (1.0, 1e-300),
        (-1e300, 1e-300),
        (3e-200, -7.0),
        (1e150, -1e-150),
    ] {
        args.push((y, x));
        args.push((-y, x));
    }
    args
}

#[test]
fn the_reference_agrees_with_std_within_its_one_ulp() {
    // glibc's atan2 and asin are within 1 ulp: a wrong reference would show here.
    for (y, x) in atan2_arguments().into_iter().step_by(7) {
        assert!(
            ulps_from_rounded(y.atan2(x), double_double::atan2(y, x)) <= 1,
            "atan2({y}, {x})"
        );
    }
    for i in 1..=20_000 {
        let x = i as f64 / 20_000.0;
        assert!(ulps_from_rounded(x.asin(), double_double::asin(x)) <= 1, "asin({x})");
    }
}

#[test]
fn atan2_is_within_two_ulps_of_the_rounded_angle_in_every_quadrant() {
    let mut worst = (0, 0.0, 0.0);
    for (y, x) in atan2_arguments() {
        let ulps = ulps_from_rounded(atan2(y, x), double_double::atan2(y, x));
        if ulps > worst.0 {
            worst = (ulps, y, x);
        }
    }
    eprintln!(
        "atan2: at most {} ulps from the rounded angle (at atan2({}, {}))",
        worst.0, worst.1, worst.2
    );
    assert!(worst.0 <= 2, "{} ulps at atan2({}, {})", worst.0, worst.1, worst.2);
}

/// `x` in `[-1, 1]`: a dense grid, the last few thousand `f64` below 1,
/// tiny values, random values.
fn asin_arguments() -> Vec<f64> {
    let mut args: Vec<f64> = (0..=200_000).map(|i| i as f64 / 100_000.0 - 1.0).collect();
    let below_one = (1..5000).map(|k| f64::from_bits(1f64.to_bits() - k));
    args.extend(below_one);
    args.extend((0..600).map(|k| 10f64.powf(-(k as f64) / 2.0)));
    let mut u = Uniform(21);
    args.extend((0..100_000).map(|_| 2.0 * u.next() - 1.0));
    let mirrored: Vec<f64> = args.iter().map(|x| -x).collect();
    args.extend(mirrored);
    args.retain(|&x| x != 0.0);
    args
}

#[test]
fn asin_is_within_two_ulps_of_the_rounded_angle_on_minus_one_to_one() {
    let mut worst = (0, 0.0);
    for x in asin_arguments() {
        let ulps = ulps_from_rounded(asin(x), double_double::asin(x));
        if ulps > worst.0 {
            worst = (ulps, x);
        }
    }
    eprintln!(
        "asin: at most {} ulps from the rounded angle (at asin({}))",
        worst.0, worst.1
    );
    assert!(worst.0 <= 2, "{} ulps at asin({})", worst.0, worst.1);
}

#[test]
fn both_are_odd_and_atan2_keeps_each_quadrant() {
    for (y, x) in atan2_arguments().into_iter().step_by(3) {
        let angle = atan2(y, x);
        assert_eq!(atan2(-y, x).to_bits(), (-angle).to_bits(), "atan2(-{y}, {x})");
        let quadrant = match (y > 0.0, x > 0.0) {
            (true, true) => 0.0..=FRAC_PI_2,
            (true, false) => FRAC_PI_2..=PI,
            (false, false) => -PI..=-FRAC_PI_2,
            (false, true) => -FRAC_PI_2..=0.0,
        };
        assert!(quadrant.contains(&angle), "atan2({y}, {x}) = {angle}");
    }
    for x in asin_arguments().into_iter().step_by(3) {
        assert_eq!(asin(-x).to_bits(), (-asin(x)).to_bits(), "asin(-{x})");
    }
}

#[test]
fn the_exact_cases_are_ieee_754s() {
    let bits = |x: f64| x.to_bits();
    // Signed zeros: atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi, atan2(+-0, x > 0) = +-0.
    assert_eq!(bits(atan2(0.0, 0.0)), bits(0.0));
    assert_eq!(bits(atan2(-0.0, 0.0)), bits(-0.0));
    assert_eq!(bits(atan2(0.0, -0.0)), bits(PI));
    assert_eq!(bits(atan2(-0.0, -0.0)), bits(-PI));
    for x in [1e-300, 0.5, 1.0, 7.0, 1e300] {
        assert_eq!(bits(atan2(0.0, x)), bits(0.0), "atan2(0, {x})");
        assert_eq!(bits(atan2(-0.0, x)), bits(-0.0), "atan2(-0, {x})");
        assert_eq!(bits(atan2(0.0, -x)), bits(PI), "atan2(0, -{x})");
        assert_eq!(bits(atan2(-0.0, -x)), bits(-PI), "atan2(-0, -{x})");
        for zero in [0.0, -0.0] {
            assert_eq!(bits(atan2(x, zero)), bits(FRAC_PI_2), "atan2({x}, {zero})");
            assert_eq!(bits(atan2(-x, zero)), bits(-FRAC_PI_2), "atan2(-{x}, {zero})");
        }
    }
    // One infinite argument: the IEEE 754 angle.
    assert_eq!(atan2(f64::INFINITY, 3.0), FRAC_PI_2);
    assert_eq!(atan2(-2.0, f64::INFINITY).to_bits(), (-0.0f64).to_bits());
    assert_eq!(atan2(2.0, f64::NEG_INFINITY), PI);
    // asin at the ends and at zero.
    assert_eq!(bits(asin(1.0)), bits(FRAC_PI_2));
    assert_eq!(bits(asin(-1.0)), bits(-FRAC_PI_2));
    assert_eq!(bits(asin(0.0)), bits(0.0));
    assert_eq!(bits(asin(-0.0)), bits(-0.0));
    // asin(1/2) = pi/6 within an ulp.
    assert!(ulps_from_rounded(asin(0.5), double_double::asin(0.5)) <= 1);
    // NaN in, NaN out; outside [-1, 1], NaN.
    for (y, x) in [(f64::NAN, 1.0), (1.0, f64::NAN), (f64::NAN, -0.0), (0.0, f64::NAN)] {
        assert!(atan2(y, x).is_nan(), "atan2({y}, {x})");
    }
    assert!(asin(f64::NAN).is_nan() && asin(1.0 + f64::EPSILON).is_nan() && asin(-2.0).is_nan());
}

#[test]
fn every_lane_gives_the_scalar_bits() {
    let args = atan2_arguments();
    let awkward = [0.0, -0.0, 1.0, -1.0, f64::NAN, f64::INFINITY, 1e-310, -0.7];
    let mut pairs: Vec<(f64, f64)> = args.into_iter().step_by(11).collect();
    pairs.extend(awkward.iter().flat_map(|&y| awkward.iter().map(move |&x| (y, x))));
    let check = |y: [f64; 8], x: [f64; 8], lane_atan2: [f64; 8], lane_asin: [f64; 8]| {
        for i in 0..8 {
            assert_eq!(
                lane_atan2[i].to_bits(),
                atan2(y[i], x[i]).to_bits(),
                "atan2({}, {})",
                y[i],
                x[i]
            );
            let a = (y[i] / 3.0).clamp(-1.0, 1.0);
            assert_eq!(lane_asin[i].to_bits(), asin(a).to_bits(), "asin({a})");
        }
    };
    for chunk in pairs.chunks_exact(8) {
        let y: [f64; 8] = std::array::from_fn(|i| chunk[i].0);
        let x: [f64; 8] = std::array::from_fn(|i| chunk[i].1);
        let third = |v: [f64; 8]| Lanes(v.map(|v| (v / 3.0).clamp(-1.0, 1.0)));
        let (ly, lx) = (Lanes(y), Lanes(x));
        check(y, x, atan2(ly, lx).0, asin(third(y)).0);
        #[cfg(target_arch = "x86_64")]
        {
            use crate::numerics::isa::{InstructionSet, Supported};
            use crate::numerics::lanes::avx::AvxLanes;
            if let Some(proof) = Supported::check(InstructionSet::Avx2).and_then(Supported::avx2) {
                // Two registers of four lanes each: lanes 0-3 and 4-7.
                let avx =
                    |v: [f64; 8], upper: usize| AvxLanes::from_array(std::array::from_fn(|i| v[4 * upper + i]), proof);
                let (third_y, mut lane_atan2, mut lane_asin) = (third(y).0, [0.0; 8], [0.0; 8]);
                for upper in [0, 1] {
                    let (ay, ax) = (avx(y, upper), avx(x, upper));
                    lane_atan2[4 * upper..4 * upper + 4].copy_from_slice(&atan2(ay, ax).to_array());
                    lane_asin[4 * upper..4 * upper + 4].copy_from_slice(&asin(avx(third_y, upper)).to_array());
                }
                check(y, x, lane_atan2, lane_asin);
            }
        }
    }
}
