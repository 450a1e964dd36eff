//! Classic fixed-step fourth-order Runge-Kutta (the paper's MATLAB set-up).

use super::is_close;
use super::lanes::{Real, array};
use nalgebra::SVector;

/// A vector field `x -> dx/dt` (autonomous over a step: the inputs are held,
/// as by the controller's zero-order hold).
pub trait VectorField<R, const N: usize> {
    /// `dx/dt` at `x`.
    fn at(&self, x: &[R; N]) -> [R; N];
}

/// A closure as a [`VectorField`].
pub struct FnField<F>(pub F);

impl<R, const N: usize, F: Fn(&[R; N]) -> [R; N]> VectorField<R, N> for FnField<F> {
    #[inline(always)]
    fn at(&self, x: &[R; N]) -> [R; N] {
        (self.0)(x)
    }
}

/// One RK4 step of length `h` of `dx/dt = f(x)` (autonomous over the step:
/// the inputs are held, as by the controller's zero-order hold).
#[inline]
pub fn step<const N: usize>(
    x: &SVector<f64, N>,
    h: f64,
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
) -> SVector<f64, N> {
    SVector::from(step_array(
        &x.data.0[0],
        h,
        &FnField(|v: &[f64; N]| f(&SVector::from(*v)).data.0[0]),
    ))
}

/// [`step`] on arrays, each component computed as
/// `x + (k1 + (k2 + k3) 2 + k4) (h/6)` with the stages at `x + k1 (h/2)`,
/// `x + k2 (h/2)`, `x + k3 h`, in that order of operations. Generic over the
/// number type ([`Real`]: one vehicle, or one per lane), the step `h` (s)
/// shared. The field is a [`VectorField`] rather than a closure so that a
/// lane kernel can have it inlined (a closure's body is compiled for the
/// instruction set of the function that defines it).
#[inline(always)]
pub fn step_array<R: Real, const N: usize>(x: &[R; N], h: f64, f: &impl VectorField<R, N>) -> [R; N] {
    let half = R::splat(0.5 * h);
    let full = R::splat(h);
    let k1 = f.at(x);
    let k2 = f.at(&array(|i| x[i] + k1[i] * half));
    let k3 = f.at(&array(|i| x[i] + k2[i] * half));
    let k4 = f.at(&array(|i| x[i] + k3[i] * full));
    let sixth = R::splat(h / 6.0);
    let two = R::splat(2.0);
    array(|i| x[i] + (k1[i] + (k2[i] + k3[i]) * two + k4[i]) * sixth)
}

/// Splits an interval of `dt` (s) into `n = ceil(dt / h_max)` equal substeps
/// of `dt / n <= h_max`; a `dt` that [`is_close`] to a multiple of `h_max` is
/// not split further by rounding. Returns `(n, dt / n)`.
pub fn substeps(dt_s: f64, h_max_s: f64) -> (u64, f64) {
    let mut n = ceil(dt_s / h_max_s).max(1.0);
    if n > 1.0 && is_close((n - 1.0) * h_max_s, dt_s) {
        n -= 1.0;
    }
    (n as u64, dt_s / n)
}

/// `x.ceil()`, without the library call that baseline x86-64 (no SSE4.1
/// `roundsd`) makes for it: on `(0, 2^52)` through the truncating conversion
/// to an integer; elsewhere (zeros, negative, every `f64` from 2^52 on is an
/// integer, NaN) by `f64::ceil`.
#[inline]
fn ceil(x: f64) -> f64 {
    const EXACT: f64 = 4_503_599_627_370_496.0; // 2^52
    if x > 0.0 && x < EXACT {
        let whole = x as u64 as f64;
        if whole < x { whole + 1.0 } else { whole }
    } else {
        x.ceil()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn rk4_is_fourth_order_on_a_harmonic_oscillator() {
        let f = |x: &Vector2<f64>| Vector2::new(x[1], -x[0]);
        let err = |h: f64| {
            let n = (1.0 / h).round() as usize;
            let mut x = Vector2::new(1.0, 0.0);
            for _ in 0..n {
                x = step(&x, h, f);
            }
            (x[0] - 1f64.cos()).abs()
        };
        let ratio = err(0.02) / err(0.01);
        assert!((ratio - 16.0).abs() < 1.0, "{ratio}");
    }

    #[test]
    fn the_array_step_is_the_vector_step_bit_for_bit() {
        // x' = (x1 x2, -x0, 3): nonlinear, so that each stage matters.
        let f = |x: &[f64; 3]| [x[1] * x[2], -x[0], 3.0];
        let x = [0.3, -1.7, 2.2];
        let h = 0.013;
        let by_vector = step(&nalgebra::Vector3::from(x), h, |v| {
            nalgebra::Vector3::from(f(&v.data.0[0]))
        });
        let half = 0.5 * h;
        let k1 = f(&x);
        let k2 = f(&[x[0] + k1[0] * half, x[1] + k1[1] * half, x[2] + k1[2] * half]);
        let k3 = f(&[x[0] + k2[0] * half, x[1] + k2[1] * half, x[2] + k2[2] * half]);
        let k4 = f(&[x[0] + k3[0] * h, x[1] + k3[1] * h, x[2] + k3[2] * h]);
        let by_hand: [f64; 3] = std::array::from_fn(|i| x[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * (h / 6.0));
        assert_eq!(step_array(&x, h, &FnField(f)), by_hand);
        assert_eq!(by_vector.data.0[0], by_hand);
    }

    #[test]
    fn ceil_is_f64_ceil() {
        let two52 = 4_503_599_627_370_496.0f64;
        let mut values = vec![
            0.0,
            -0.0,
            1e-300,
            0.5,
            1.0,
            1.0 + f64::EPSILON,
            2.0,
            9.999_999_999_999_998,
            10.0,
            1e15 + 0.5,
        ];
        values.extend([
            two52 - 0.5,
            two52,
            two52 + 2.0,
            1e300,
            f64::INFINITY,
            -0.5,
            -3.5,
            f64::NEG_INFINITY,
        ]);
        values.extend((0..10_000).map(|i| i as f64 * 0.0137));
        for x in values {
            assert_eq!(ceil(x).to_bits(), x.ceil().to_bits(), "ceil({x})");
        }
        assert!(ceil(f64::NAN).is_nan());
    }

    #[test]
    fn substeps_cover_the_interval_without_exceeding_h() {
        assert_eq!(substeps(0.01, 0.001), (10, 0.001));
        assert_eq!(substeps(0.001, 0.001).0, 1);
        let (n, h) = substeps(0.0105, 0.001);
        assert_eq!(n, 11);
        assert!(h <= 0.001 && (h * n as f64 - 0.0105).abs() < 1e-15);
        assert_eq!(substeps(1e-6, 0.001), (1, 1e-6));
        // A step a rounding error longer than 10 h is 10 substeps, not 11.
        assert_eq!(substeps(0.01 * (1.0 + 1e-12), 0.001).0, 10);
        assert_eq!(substeps(0.01 * (1.0 + 1e-6), 0.001).0, 11);
    }
}
