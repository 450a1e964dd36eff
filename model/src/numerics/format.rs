//! Numbers in messages: the shortest digits that read back as the same
//! `f64`, in plain notation for everyday magnitudes and in scientific
//! notation for the others (`1e-300`, not a decimal expansion of 300 digits;
//! `1.7976931348623157e308`, not 309 digits).

/// `x` as the shortest round-trip text (Rust's `{}` and `{:e}` both give
/// the fewest significant digits that read back as `x`): plain for zero and
/// `1e-4 <= |x| < 1e16` (`0.001`, `150`, `101325`), where it is at most a
/// few characters longer; scientific otherwise, as Python's `repr` does.
pub fn short(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || (1e-4..1e16).contains(&magnitude) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes_are_short_and_round_trip() {
        assert_eq!(short(1e-300), "1e-300");
        assert_eq!(short(f64::MAX), "1.7976931348623157e308");
        assert_eq!(short(0.001), "0.001");
        assert_eq!(short(150.0), "150");
        assert_eq!(short(101_325.0), "101325");
        assert_eq!(short(-2.5e-7), "-2.5e-7");
        assert_eq!(short(f64::NEG_INFINITY), "-inf");
        for x in [
            1e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            0.1 + 0.2,
            -1e22,
            1e16,
            9.9e-5,
        ] {
            let text = short(x);
            assert!(text.len() <= 24, "{text}");
            assert_eq!(text.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x}");
        }
    }
}
