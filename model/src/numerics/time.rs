//! The one rule for comparing instants (s): two times are the same instant if
//! they differ by no more than [`RELATIVE_TOLERANCE`] of the larger magnitude.
//!
//! Why relative: the times compared here are sums and products of step sizes,
//! whose rounding error grows with their magnitude (a master that adds 1 ms
//! 150 000 times is off by up to about 1e-9 s at 150 s), while two genuinely
//! different instants of this project are at least 1e-5 s apart.

/// Relative tolerance of [`is_close`].
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// True if `a` and `b` (s) are the same instant up to rounding:
/// `|a - b| <= 1e-9 max(|a|, |b|)`. Non-finite times are never close.
pub fn is_close(a: f64, b: f64) -> bool {
    // Without the finiteness test an infinity would be close to every time:
    // `|-inf - t| = inf <= 1e-9 inf = inf`.
    a.is_finite() && b.is_finite() && (a - b).abs() <= RELATIVE_TOLERANCE * a.abs().max(b.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_is_close_and_a_real_difference_is_not() {
        let summed = (0..150_000).fold(0.0, |t, _| t + 1e-3);
        assert_ne!(summed, 150.0, "the sum is not exact: the case the tolerance exists for");
        assert!(is_close(summed, 150.0));
        assert!(is_close(0.0, 0.0));
        assert!(!is_close(150.0, 150.0 + 1e-5));
        assert!(!is_close(0.0, 1e-300));
        assert!(!is_close(1.0, f64::NAN));
        assert!(!is_close(f64::INFINITY, f64::INFINITY));
        assert!(!is_close(f64::NEG_INFINITY, 0.13));
        assert!(!is_close(0.13, f64::INFINITY));
    }
}
