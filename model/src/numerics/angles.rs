//! The one `atan2` of the controller's hot path.
//!
//! For `x > 0` the angle of `(x, y)` is `atan(y / x)`: the quotient is
//! rounded once (relative error at most 2^-53) and `atan` damps a relative
//! error of its argument (`|t atan'(t) / atan(t)| <= 1`), so the result is
//! within a few ulps of a correctly rounded `atan2`, in fewer instructions
//! than glibc's `atan2`, which handles every quadrant and special case
//! (docs/performance.md has the count).
//! Every other case (`x <= 0`, signed zeros, NaN) is left to `f64::atan2`.

/// `atan2(y, x)` in rad, through `atan(y / x)` when `x > 0`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    if x > 0.0 { (y / x).atan() } else { y.atan2(x) }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place.
    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE))
    }

    #[test]
    fn agrees_with_atan2_within_two_ulps_in_the_right_half_plane() {
        let mut worst = 0.0f64;
        for i in 0..=2000 {
            // Angles from -pi/2 to pi/2 (ends left out) on radii from 1e-8 to 1e8.
            let half_pi = std::f64::consts::FRAC_PI_2 * (1.0 - 1e-6);
            let angle = half_pi * (i as f64 / 1000.0 - 1.0);
            for radius in [1e-8, 0.37, 1.0, 52.0, 1e8] {
                let (y, x) = (radius * angle.sin(), radius * angle.cos());
                if x > 0.0 {
                    worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
                }
            }
        }
        assert!(worst <= 2.0, "{worst} ulps");
        // Tiny and huge quotients: atan(t) -> t and -> pi/2.
        assert_eq!(atan2(1e-300, 1.0), 1e-300);
        assert_eq!(atan2(1.0, 1e-300), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2(-1e300, 1e-300), -std::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn the_left_half_plane_zeros_and_nan_are_atan2s() {
        for (y, x) in [
            (0.3, -0.9),
            (-0.3, -0.9),
            (0.0, -1.0),
            (-0.0, -1.0),
            (0.0, 0.0),
            (-0.0, 0.0),
            (1.0, 0.0),
            (-1.0, -0.0),
            (f64::INFINITY, 1.0),
        ] {
            assert_eq!(atan2(y, x).to_bits(), y.atan2(x).to_bits(), "atan2({y}, {x})");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
    }
}
