//! Component-wise saturation `sigma_[lo, hi]` of (34)-(35).

use crate::numerics::lanes::Real;
use nalgebra::Vector3;

/// `sigma_[lo, hi](x)` of (35): `lo` below, `hi` above, `x` between.
/// The same rule as [`Real::saturate`], which the lane kernels use.
pub fn saturate(x: f64, lo: f64, hi: f64) -> f64 {
    x.saturate(lo, hi)
}

/// Component-wise saturation (34) onto the box `[lo, hi]`.
pub fn saturate_box(x: &Vector3<f64>, lo: &Vector3<f64>, hi: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from_fn(|i, _| saturate(x[i], lo[i], hi[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_is_equation_35() {
        assert_eq!(saturate(-7.0, -5.8, 5.8), -5.8);
        assert_eq!(saturate(7.0, -5.8, 5.8), 5.8);
        assert_eq!(saturate(1.5, -5.8, 5.8), 1.5);
        assert_eq!(saturate(-5.8, -5.8, 5.8), -5.8);
        let lo = Vector3::new(-5.8, -5.8, 2.7);
        let hi = Vector3::new(5.8, 5.8, 54.6);
        let s = saturate_box(&Vector3::new(-10.0, 3.0, 100.0), &lo, &hi);
        assert_eq!(s, Vector3::new(-5.8, 3.0, 54.6));
        assert_eq!(saturate_box(&Vector3::new(0.0, 0.0, 0.0), &lo, &hi).z, 2.7);
    }
}
